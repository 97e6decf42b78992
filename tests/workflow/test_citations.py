"""Every citation resolves inside the repository: ``derivations §N`` names a section of
docs/derivations.md, ``paper §Name`` a heading of the paper listed there, ``paper Fig. N`` one
of its 16 figures; no citation of a document that does not ship (the reference rebuild as
"ref §N", the paper's text as "seed") and no issue numbers in config, docs or paper."""

import re
from pathlib import Path

import pytest

from conftest import ROOT

DERIVATIONS = (ROOT / "docs/derivations.md").read_text()
SECTIONS = set(re.findall(r"^## §([\d.]+)\. ", DERIVATIONS, flags=re.M))
PAPER_LIST = DERIVATIONS[DERIVATIONS.index("## The paper's sections") :].split("\n## ", 2)[0]
PAPER_SECTIONS = set(re.findall(r"\*\*([^*]+)\*\*", PAPER_LIST))
PAPER_FIGURES = 16


def texts() -> dict[str, str]:
    """Every file a reader is pointed to or reads a source tag in."""
    patterns = ["workflow/**/*.yaml", "workflow/**/*.smk", "workflow/**/*.py", "docs/*.md",
                "paper/*.py", "paper/*.yaml", "src/**/*.py", "tests/**/*.py", "README.md",
                "Snakefile"]  # fmt: skip
    found = {p for pattern in patterns for p in ROOT.glob(pattern)}
    return {str(p.relative_to(ROOT)): p.read_text() for p in sorted(found) if p.is_file()}


TEXTS = texts()
CITED = re.compile(
    r"derivations\s+(§[\d.]*\d(?:'s)?(?:\s*\(\w+\))?(?:\s*(?:/|,|-|and)\s*§[\d.]*\d)*)"
)
PAPER = re.compile(r"paper §(\w+)")
EXTERNAL = re.compile(r"\(\d{4}\), §[\d.]+ and §[\d.]+")  # a book's own sections, with its year


def paper_section(text: str, at: int) -> str | None:
    """The heading of the paper cited at ``text[at:]`` (a line break may fall inside it)."""
    words = " ".join(text[at : at + 80].split())
    for heading in sorted(PAPER_SECTIONS, key=len, reverse=True):
        if words.startswith(heading) and not words[len(heading) : len(heading) + 1].isalpha():
            return heading
    return None


def test_the_derivations_and_the_paper_sections_are_listed():
    assert {"2", "3.2", "3.3", "3.4", "3.5", "4", "5", "7.2", "7.4", "8", "10"} <= SECTIONS
    assert {"Calculation parameters", "Modal analysis", "Causal analysis"} <= PAPER_SECTIONS


@pytest.mark.parametrize("name", list(TEXTS))
def test_every_citation_finds_its_target(name):
    text = (
        TEXTS[name].replace("derivations §N", "").replace("paper §Name", "")
    )  # the form itself, where it is explained
    if name in ("tests/workflow/test_citations.py", "tests/workflow/typed_numbers.py"):
        return  # the patterns themselves
    bad = []
    for m in CITED.finditer(text):
        bad += [f"derivations §{n}" for n in re.findall(r"§([\d.]*\d)", m.group(1))
                if n not in SECTIONS]  # fmt: skip
    bad += [f"paper §{text[m.start(1) : m.start(1) + 30]}..." for m in PAPER.finditer(text)
            if paper_section(text, m.start(1)) is None]  # fmt: skip
    bad += [f"paper Fig. {n}" for n in re.findall(r"paper Figs?\. (\d+)", text)
            if not 1 <= int(n) <= PAPER_FIGURES]  # fmt: skip
    rest = PAPER.sub("", CITED.sub("", EXTERNAL.sub("", text)))
    if name != "docs/derivations.md":  # its own sections cite each other by § alone
        bad += [f"uncited §: ...{rest[max(0, m.start() - 30) : m.end() + 10]}..."
                for m in re.finditer("§", rest)]  # fmt: skip
    bad += re.findall(r"\bref §[\d.]+|model.reference\b", text)
    bad += re.findall(r"(?:published: seed|the seed's|\bseed (?:Figs?\.|\"))[^\n]{0,30}", text)
    if not name.startswith("tests/"):
        bad += re.findall(r"\bissue \d+", text)
    assert not bad, bad


def test_a_bad_citation_is_found():
    """The checks above can fail: a section, a heading and a figure that do not exist."""
    text = 'derivations §3.9 and paper §Results, "x"; paper Fig. 17; ref §3.3'
    assert re.findall(r"§([\d.]*\d)", CITED.search(text).group(1)) == ["3.9"]
    assert paper_section(text, PAPER.search(text).start(1)) is None
    assert paper_section("paper §Modal\nanalysis:", 7) == "Modal analysis"
    assert re.findall(r"\bref §[\d.]+", text) == ["ref §3.3"]
    assert Path(ROOT / "docs/derivations.md").is_file()
