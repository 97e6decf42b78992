"""Stage of rule `paper`: execute the paper's notebook and export one self-contained page."""

from __future__ import annotations

import time
from pathlib import Path

from .log import log


def render_paper(
    source: str | Path,
    root: str | Path,
    ipynb: str | Path,
    html: str | Path,
    declared: list[str] | None = None,
) -> None:
    """Execute the paper's notebook (jupytext text form) in ``root`` and export one
    self-contained HTML page: figures are embedded as data, code cells are hidden. With
    ``declared`` (the result files its rule declares), a first cell sets ``DECLARED``: the
    notebook then reads those files only, and shows a section only if its files are there."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import HTMLExporter

    nb = jupytext.read(source)
    if declared is not None:
        cell = nbformat.v4.new_code_cell(f"DECLARED = {sorted(set(declared))!r}")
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
    ).from_notebook_node(nb)
    Path(html).write_text(body)
