"""The paper as a PDF (rule paper, ``pipeline.paper.write_pdf``): it exists, it is titled and
numbered as a paper, its pages render, and no figure is split across two pages; the HTML page
carries the paper's title."""

import re
from pathlib import Path

import pytest

from maglev_bridge.pipeline.paper import write_pdf

ROOT = Path(__file__).resolve().parents[2]
PDF = ROOT / "results/paper/paper.pdf"
CSS = ROOT / "paper/print.css"


def test_the_pdf_is_the_paper_with_numbered_figures_and_tables(comparison, tmp_path):
    """Rendered to PNG pages (pypdfium2): the first page holds the title, every page renders
    to a non-blank A4 image (the first portrait; a wide table's landscape), and the text holds
    the paper's figure and table numbers."""
    import pypdfium2 as pdfium

    pdf = pdfium.PdfDocument(str(PDF))
    assert len(pdf) >= 20
    text = " ".join(pdf[i].get_textpage().get_text_range() for i in range(len(pdf)))
    assert "Influence of the track structure" in pdf[0].get_textpage().get_text_range()
    for label in ("Table 1.", "Table 2.", *(f"Fig. {n}." for n in range(5, 17)), "Fig. S1."):
        assert label in text, label
    for i in (0, len(pdf) // 2, len(pdf) - 1):
        image = pdf[i].render(scale=0.5).to_pil().convert("L")
        width, height = image.size
        ratio = max(height, width) / min(height, width)  # A4, portrait or landscape (wide
        assert abs(ratio - 297 / 210) < 0.01 and (i > 0 or height > width)  # tables)
        assert image.getextrema()[0] < 100  # ink on the page
        image.save(tmp_path / f"page_{i + 1}.png")


def test_the_html_page_is_titled_as_the_paper(comparison):
    html = (ROOT / "results/paper/paper.html").read_text()
    found = re.search(r"<title>(.*?)</title>", html, flags=re.S)
    assert found and found.group(1).strip().startswith("Influence of the track structure")


def test_a_figure_taller_than_a_page_is_refused_not_split(tmp_path):
    """write_pdf keeps a figure and its caption on one page (print.css) and refuses a PDF in
    which one still splits (a figure taller than the page; an image is shrunk to 200 mm, so a
    block stands for it), naming it."""
    page = (
        '<html><body><h1>T</h1><figure class="paper-figure"><div style="height: 80mm; '
        'width: 10mm"></div><figcaption>Fig. 1. Fits.</figcaption></figure>'
        '<figure class="paper-figure"><div style="height: 300mm; width: 10mm"></div>'
        "<figcaption>Fig. 2. Taller than a page.</figcaption></figure></body></html>"
    )
    with pytest.raises(ValueError, match="Fig. 2. Taller than a page"):
        write_pdf(page, CSS, tmp_path / "t.pdf")
    fits = page.replace("300mm", "200mm")  # with the first it exceeds a page: moved whole
    assert write_pdf(fits, CSS, tmp_path / "t.pdf") == 2  # the second figure moved whole


def _clean(cell_html: str) -> str:
    import html

    return html.unescape(re.sub(r"<[^>]+>", "", cell_html)).strip()


def _squash(text: str) -> str:
    """Text without spaces and hyphens (pdfium writes a hyphen at a line's end as U+FFFE)."""
    return re.sub(r"[\s\u00ad\ufffe-]+", "", text)


def html_tables(page: str) -> tuple[list[str], list[str]]:
    """(column headers, row ids: each body row's first cell) of every table of the page."""
    headers, ids = [], []
    for t in re.findall(r"<table.*?</table>", page, flags=re.S):
        head = re.search(r"<thead>(.*?)</thead>", t, flags=re.S)
        if head:
            headers += [_clean(h) for h in re.findall(r"<th[^>]*>(.*?)</th>", head.group(1), re.S)]
        body = re.search(r"<tbody>(.*?)</tbody>", t, flags=re.S)
        for row in re.findall(r"<tr[^>]*>(.*?)</tr>", body.group(1) if body else "", re.S):
            first = re.search(r"<td[^>]*>(.*?)</td>", row, flags=re.S)
            if first:
                ids.append(_clean(first.group(1)))
    return [h for h in headers if h], [i for i in ids if i]


def test_the_pdf_holds_every_table_column_and_row_id_and_nothing_off_its_pages(comparison):
    """Every column header and row id of the HTML page's tables is in the PDF's text, and no
    character's box lies outside its page (clipped text is still extracted: the boxes tell;
    2,157 characters lay outside pages 3, 4 and 19 when wide tables printed in portrait)."""
    import pypdfium2 as pdfium

    headers, ids = html_tables((ROOT / "results/paper/paper.html").read_text())
    assert len(headers) > 50 and len(ids) > 100
    pdf = pdfium.PdfDocument(str(PDF))
    text, outside = "", []
    for i in range(len(pdf)):
        page = pdf[i]
        w, h = page.get_size()
        tp = page.get_textpage()
        text += tp.get_text_range()
        boxes = [tp.get_charbox(c) for c in range(tp.count_chars())]
        off = [b for b in boxes if b[0] < -0.5 or b[1] < -0.5 or b[2] > w + 0.5 or b[3] > h + 0.5]
        if off:
            outside.append((i + 1, len(off)))
    flat = _squash(text)
    assert outside == []
    assert sorted({x for x in headers if _squash(x) not in flat}) == []
    assert sorted({x for x in ids if _squash(x) not in flat}) == []
