"""The scan of prose for numbers typed in: a number in a reason, a doc or the README is either
filled in from its result file (a placeholder, report.placeholders) or comes from a source that
is not a result: the config, the paper's reported values, the hand derivations
(docs/derivations.md), a constant or a tolerance of the code and its tests, a citation's year,
or a line or a markdown section whose heading says it is history ("measured by hand",
"CHANGELOG")."""

import ast
import re
from functools import cache
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
NUMBER = re.compile(r"(?<![\w./§-])[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\dA-Za-wyz_/]|\.\d)")
HISTORY = ("measured by hand", "CHANGELOG", "literature-unverified")
NOT_A_VALUE = re.compile(
    r"\{[^{}]*\}"  # a placeholder
    r"|`[^`]*`"  # code: a key, a path, an expression
    r"|(?:§|eqs?\. \(?|Figs?\. |Tables? S?|sec\. |datasets? |\bS)[\d.]+"  # a section, figure, table
    r"|\b(?:19|20)\d\d\b"  # a citation's year
    r"|\b(?:EN|ISO|UIC|CJJ/T) [\d.-]+"  # a standard
    r"|Python\s*>?=?\s*[\d.]+"  # a version
)


def _ranges(text: str) -> str:
    """``text`` with each range a-b written a b (both ends count)."""
    return re.sub(r"(\d)-(\d)", r"\1 \2", text)


def _leaves(tree) -> set[float]:
    if isinstance(tree, dict):
        return set().union(*map(_leaves, tree.values())) if tree else set()
    if isinstance(tree, list):
        return set().union(*map(_leaves, tree)) if tree else set()
    if isinstance(tree, int | float) and not isinstance(tree, bool):
        return {float(tree)}
    return set()


def _code_numbers(path: Path) -> set[float]:
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
            out.add(float(node.value))
    return out


@cache
def allowed() -> frozenset[float]:
    """Every number a source that is not a result holds."""
    out = set()
    for name in (
        "workflow/config/config.yaml",
        "workflow/config/smoke.yaml",
        "paper/reported.yaml",
    ):
        out |= _leaves(yaml.safe_load((ROOT / name).read_text()))
    hand = _ranges((ROOT / "docs/derivations.md").read_text())
    out |= {float(x) for x in NUMBER.findall(hand)}
    for path in [*(ROOT / "src").rglob("*.py"), *(ROOT / "tests").rglob("*.py")]:
        out |= _code_numbers(path)
    return frozenset(abs(x) for x in out)


def typed_lines(text: str) -> list[tuple[int, list[str]]]:
    """(line number, its typed numbers) of each line of ``text`` that has any: the numbers no
    source but a result can hold (ranges a-b count twice)."""
    out, history_section = [], False
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith("#"):  # a heading (markdown) or a comment line opens a section
            history_section = line.startswith("## ") and HISTORY[0] in line
        if history_section or any(h in line for h in HISTORY):
            continue
        plain = NOT_A_VALUE.sub(" ", _ranges(line))
        found = [x for x in NUMBER.findall(plain) if abs(float(x)) not in allowed()]
        if found:
            out.append((number, found))
    return out


def typed(text: str) -> list[str]:
    """Every typed number of ``text`` (``typed_lines``), in order."""
    return [x for _, found in typed_lines(text) for x in found]
