"""Stage of rule `paper`: execute the paper's notebook and export one self-contained page."""

from __future__ import annotations

import time
from pathlib import Path

from .log import log


def title(nb) -> str:
    """The paper's title: the first level-1 heading of its notebook."""
    for cell in nb.cells:
        for line in cell.source.splitlines() if cell.cell_type == "markdown" else ():
            if line.startswith("# "):
                return line[2:].strip()
    return "maglev-bridge paper"


def render_paper(
    source: str | Path,
    root: str | Path,
    ipynb: str | Path,
    html: str | Path,
    declared: list[str] | None = None,
    pdf: str | Path | None = None,
    results: str = "results",
) -> None:
    """Execute the paper's notebook (jupytext text form) in ``root`` and export one
    self-contained HTML page titled as the paper: figures are embedded as data, code cells
    are hidden. With ``declared`` (the result files its rule declares), a first cell sets
    ``DECLARED``: the notebook then reads those files only, and shows a section only if its
    files are there; it reads them from the results folder ``results`` (``RESULTS``). With
    ``pdf``, the same page printed to it (``write_pdf``)."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import HTMLExporter

    nb = jupytext.read(source)
    if declared is not None:
        cell = nbformat.v4.new_code_cell(
            f"DECLARED = {sorted(set(declared))!r}\nRESULTS = {results!r}"
        )
        cell.metadata["tags"] = ["remove-input"]
        nb.cells.insert(1, cell)
    t0 = time.perf_counter()
    NotebookClient(
        nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(root)}}
    ).execute()
    log.info("paper executed in %.1f s", time.perf_counter() - t0)
    Path(ipynb).parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(ipynb))
    body, _ = HTMLExporter(
        exclude_input=True,
        exclude_input_prompt=True,
        exclude_output_prompt=True,
        extra_template_basedirs=[str(Path(source).parent / "template")],
        template_name="offline",  # paper/template/offline: no scripts from CDNs
    ).from_notebook_node(nb, resources={"metadata": {"name": title(nb)}})
    Path(html).write_text(body)
    if pdf is not None:
        write_pdf(body, Path(source).parent / "print.css", pdf)


def write_pdf(html: str, css: str | Path, pdf: str | Path) -> int:
    """Print the page ``html`` to ``pdf`` with the stylesheet ``css`` (A4, numbered pages,
    figures kept whole) by WeasyPrint: CSS paged media from the package registry, no browser.
    A figure that still splits (taller than a page) is refused, naming its caption. Returns the
    page count."""
    from weasyprint import CSS, HTML

    t0 = time.perf_counter()
    document = HTML(string=html).render(stylesheets=[CSS(filename=str(css))])
    split = split_figures(document)
    if split:  # taller than a page: shrink it rather than print it in two halves
        raise ValueError(f"{pdf}: figures split across pages: {split}")
    document.write_pdf(str(pdf))
    log.info("paper printed to %d PDF pages in %.1f s", len(document.pages),
             time.perf_counter() - t0)  # fmt: skip
    return len(document.pages)


def split_figures(document) -> list[str]:
    """Captions of the figures (``figure.paper-figure``; tables may run on) that a rendered
    WeasyPrint document lays out on more than one page."""
    pages: dict[int, set[int]] = {}
    elements = {}
    for number, page in enumerate(document.pages):
        for box in page._page_box.descendants():
            element = getattr(box, "element", None)
            if (
                element is not None
                and element.tag == "figure"
                and "paper-figure" in (element.get("class") or "")
            ):  # a figure; a long table (paper-table) may run over pages
                pages.setdefault(id(element), set()).add(number)
                elements[id(element)] = element
    out = []
    for key, on in pages.items():
        if len(on) > 1:
            caption = elements[key].find(".//figcaption")
            text = "".join(caption.itertext()).strip() if caption is not None else "a figure"
            out.append(text)
    return out
