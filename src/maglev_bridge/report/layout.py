"""Whether a drawn figure reads in print: no two pieces of text overlap (tight bounding boxes of
every visible text artist: titles, axis and tick labels, legend entries, annotations), and no
legend hides a plotted point. Each problem is named by its texts or its axes' title; a figure
rule refuses a figure with any (``pipeline.figures.figure_stage``)."""

from __future__ import annotations

from itertools import combinations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.lines import Line2D
from matplotlib.text import Text

OVERLAP_PX = 1.0  # boxes overlapping by less than this (at the figure's dpi) touch, not overlap


def _shown(t: Text) -> bool:
    """A visible, non-empty text whose axes (if any) is visible."""
    if not (t.get_visible() and t.get_text().strip()):
        return False
    return t.axes is None or t.axes.get_visible()


def _undrawn_tick_labels(fig: Figure, renderer) -> set[int]:
    """Tick labels matplotlib keeps but does not draw: their tick lies outside the view."""
    out = set()
    for ax in fig.axes:
        box = ax.get_window_extent(renderer)
        for axis, lo, hi, centre in (
            (ax.xaxis, box.x0, box.x1, lambda b: (b.x0 + b.x1) / 2),
            (ax.yaxis, box.y0, box.y1, lambda b: (b.y0 + b.y1) / 2),
        ):
            for t in [*axis.get_ticklabels(), *axis.get_ticklabels(minor=True)]:
                c = centre(Text.get_window_extent(t, renderer))
                if not lo - 1.0 <= c <= hi + 1.0:
                    out.add(id(t))
    return out


def text_overlaps(fig: Figure) -> list[str]:
    """'"a" / "b"' for every pair of drawn texts whose tight boxes overlap."""
    renderer = fig.canvas.get_renderer()
    undrawn = _undrawn_tick_labels(fig, renderer)
    shown = [t for t in fig.findobj(Text) if _shown(t) and id(t) not in undrawn]
    boxes = [(t, Text.get_window_extent(t, renderer)) for t in shown]  # an arrow is no text
    out = []
    for (a, ba), (b, bb) in combinations(boxes, 2):
        dx = min(ba.x1, bb.x1) - max(ba.x0, bb.x0)
        dy = min(ba.y1, bb.y1) - max(ba.y0, bb.y0)
        if dx > OVERLAP_PX and dy > OVERLAP_PX:
            out.append(f"{a.get_text()!r} / {b.get_text()!r}")
    return out


def legends_over_data(fig: Figure) -> list[str]:
    """The axes (by title or index) whose legend box holds a plotted point of a line."""
    renderer = fig.canvas.get_renderer()
    out = []
    for k, ax in enumerate(fig.axes):
        legend = ax.get_legend()
        if not isinstance(legend, Legend) or not legend.get_visible():
            continue
        box = legend.get_window_extent(renderer)
        for line in ax.get_lines():  # labelled data lines (not axvline marks, "_child")
            if not (isinstance(line, Line2D) and line.get_visible()):
                continue
            if line.get_label().startswith("_"):
                continue
            xy = np.asarray(line.get_xydata(), float)
            if not len(xy):
                continue
            pts = line.get_transform().transform(xy)
            inside = (
                (pts[:, 0] > box.x0) & (pts[:, 0] < box.x1)
                & (pts[:, 1] > box.y0) & (pts[:, 1] < box.y1)
            )  # fmt: skip
            if inside.any():
                out.append(f"axes {ax.get_title(loc='left') or ax.get_title() or k}: its legend "
                           f"covers {line.get_label()!r}")  # fmt: skip
                break
    return out


def problems(fig: Figure) -> list[str]:
    """Every print problem of a drawn figure (empty: it reads)."""
    fig.canvas.draw()
    return [f"texts overlap: {p}" for p in text_overlaps(fig)] + legends_over_data(fig)
