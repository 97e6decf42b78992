"""No typed number: the reasons of paper/differences.yaml, the docs, the README, the config's
comments and the paper's own prose hold no number that only a result can hold (the scan of
``typed_numbers``); the numbers of ours in the reasons are placeholders, and the rendered paper
prints each reason filled in from the default results."""

import re
from html import unescape

import pytest
import yaml
from typed_numbers import typed, typed_lines

from conftest import ROOT
from maglev_bridge.report import placeholders

DIFFERENCES = yaml.safe_load((ROOT / "paper/differences.yaml").read_text())
PROSE = ["README.md", *(str(p.relative_to(ROOT)) for p in sorted((ROOT / "docs").glob("*.md")))]
PROSE.remove("docs/derivations.md")  # the hand derivations: a source, not a result


@pytest.mark.parametrize("row", list(DIFFERENCES))
def test_a_reason_types_no_number_of_ours(row):
    assert typed(DIFFERENCES[row]["reason"]) == []


@pytest.mark.parametrize("name", PROSE)
def test_the_docs_type_no_number_of_ours(name):
    assert typed_lines((ROOT / name).read_text()) == []


@pytest.mark.parametrize("name", ["workflow/config/config.yaml", "workflow/config/smoke.yaml"])
def test_the_config_comments_type_no_number_of_ours(name):
    lines = (ROOT / name).read_text().splitlines()
    bad = [(i + 1, typed(line.split("#", 1)[1])) for i, line in enumerate(lines) if "#" in line]
    assert [b for b in bad if b[1]] == []


def test_the_papers_prose_types_no_number_of_ours():
    lines = (ROOT / "paper/paper.py").read_text().splitlines()
    bad = [(i + 1, typed(line[2:])) for i, line in enumerate(lines) if line.startswith("# ")]
    assert [b for b in bad if b[1]] == []


def test_the_scan_finds_a_typed_result():
    """The reason of the first drifted case as it was: its identified 0.263, its band ends and
    its default 0.214 are numbers only a result holds; config and paper values are not."""
    old = ("over the unknowns' ranges the 5-95 % band is 0.217-0.267 m/s^2 with spread loads; "
           "both exclude the paper's 0.110; the identified set gives 0.263 against the "
           "default's 0.214 (0.8 m, contiguous magnets), under the 3x criterion")  # fmt: skip
    assert typed(old) == ["0.217", "0.267", "0.263", "0.214"]
    assert typed("measured by hand in 2026: 0.263") == []
    assert typed("## Speed (measured by hand)\n| DAG | 0.263 |\n## Next\n| 0.264 |") == ["0.264"]
    assert typed("{modal.f1_A:.4f} Hz, derivations §3.3, paper Fig. 13, eq. (7)") == []


def test_the_rendered_paper_prints_every_reason_filled_from_the_results(comparison):
    """``comparison`` brings the default DAG up to date. Each reason's placeholders resolve on
    the default results, and the paper (its table of reasons) prints the filled text."""
    page = re.sub(r"<wbr>", "", (ROOT / "results/paper/paper.html").read_text())
    html = " ".join(unescape(re.sub(r"<[^>]+>", " ", page)).split())
    load = placeholders.loader(ROOT / "results")
    for row, entry in DIFFERENCES.items():
        filled = placeholders.fill(entry["reason"], load)
        assert "{" not in filled, row
        words = " ".join(filled.split())
        assert words[:80] in html, row  # the cell wraps; its start is contiguous text
        numbers = re.findall(r"\d+\.\d+", words)
        assert all(n in html for n in numbers), (row, [n for n in numbers if n not in html])
