"""Tables of the regenerated paper laid out for print (``paper/paper.py``, ``paper/print.css``):
cells with four significant digits, and a table too wide for a portrait page put on a
landscape page, or split into column groups that each repeat the row keys, so that the PDF
holds every column and every row id that the HTML page holds.

The widths are estimates from character counts at the print face's size (``paper/print.css``:
a table cell 0.85 of 9 pt in portrait, 5.5 pt on a landscape page), with an average glyph
0.6 em wide (DejaVu Sans digits and lower case are 0.55-0.64 em); a header counts its
longest word (it wraps at its spaces), and a cell longer than ``WRAP`` characters is text
that wraps too, so it counts as ``WRAP``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import pandas as pd

PT_MM = 25.4 / 72
GLYPH_EM = 0.6
WRAP = 40  # characters: a longer cell wraps at its spaces, a shorter one does not
KEYS_MAX = 3  # leading text columns repeated in every column group of a split table


@dataclass(frozen=True)
class Page:
    """A page orientation's text width [mm], table face [pt] and cell padding [mm]."""

    name: str
    width: float
    font: float
    padding: float


PORTRAIT = Page("portrait", 210 - 2 * 14, 0.85 * 9, 2 * 6 * PT_MM * 0.75)  # 6 px a side
LANDSCAPE = Page("landscape", 297 - 2 * 10, 5.5, 2 * 2 * PT_MM * 0.75)  # figure.wide


def cell(value: Any) -> str:
    """A cell's text: a float to four significant digits (30000000.0 -> 3e+07, not
    30000000.0000), NaN empty, anything else as written; in an identifier (no space: text
    wraps at its spaces) a break opportunity (``<wbr>``, which prints nothing) after each ``_``
    and ``/``."""
    if isinstance(value, float):
        text = "" if math.isnan(value) else f"{value:.4g}"
    else:
        text = "" if value is None else str(value)
    if " " in text:
        return text
    return text.replace("_", "_<wbr>").replace("/", "/<wbr>")


def _chars(df: pd.DataFrame) -> dict[str, int]:
    """Width of each column in characters: the longest word of its header (a header wraps at
    its spaces) or its longest cell, at most WRAP."""
    out = {}
    for c in df.columns:
        head = max(len(w) for w in str(c).split()) if str(c).split() else 0
        longest = max([head, *(len(cell(v).replace("<wbr>", "")) for v in df[c])])
        out[c] = min(longest, WRAP)
    return out


def width(chars: int, page: Page) -> float:
    """Printed width [mm] of a column of ``chars`` characters on ``page``."""
    return chars * GLYPH_EM * page.font * PT_MM + page.padding


def keys(df: pd.DataFrame) -> list[str]:
    """The row keys: the leading columns of text (at most KEYS_MAX; the first column if none)."""
    out = []
    for c in df.columns[:KEYS_MAX]:
        if pd.api.types.is_numeric_dtype(df[c]):
            break
        out.append(c)
    return out or [df.columns[0]]


def layout(df: pd.DataFrame) -> tuple[Page, list[list[str]]]:
    """(page, column groups) that print ``df`` whole: one group on a portrait page if it fits,
    else on a landscape page, else the columns in groups that fit it, each led by the row
    keys (``keys``)."""
    chars = _chars(df)
    total = {p.name: sum(width(n, p) for n in chars.values()) for p in (PORTRAIT, LANDSCAPE)}
    if total["portrait"] <= PORTRAIT.width:
        return PORTRAIT, [list(df.columns)]
    if total["landscape"] <= LANDSCAPE.width:
        return LANDSCAPE, [list(df.columns)]
    lead = keys(df)
    base = sum(width(chars[c], LANDSCAPE) for c in lead)
    groups: list[list[str]] = []
    used = base
    for c in (c for c in df.columns if c not in lead):
        w = width(chars[c], LANDSCAPE)
        if groups and used + w <= LANDSCAPE.width:
            groups[-1].append(c)
            used += w
        else:
            groups.append([*lead, c])
            used = base + w
    return LANDSCAPE, groups
