"""Stage of every figure rule: load the named inputs, then ``report.registry`` draws them."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from . import io

Paths = list[str | Path]


def load(path: str | Path) -> Any:
    """A result file as the figure data functions take it: npz -> (arrays, meta) with float32
    histories as float64, json -> dict, csv -> DataFrame, paper/reported.yaml -> id -> row."""
    suffix = Path(path).suffix
    if suffix == ".npz":
        arrays, meta = io.load_npz(path)
        return {k: v.astype(float) if v.dtype == np.float32 else v for k, v in arrays.items()}, meta
    if suffix == ".json":
        return io.load_json(path)
    if suffix == ".csv":
        return io.load_table(path)
    if suffix == ".yaml":
        return io.reported_rows(path)
    raise ValueError(f"{path}: no figure loader for '{suffix}' files")


def figure_stage(
    name: str, inputs: dict[str, Any], params: dict[str, Any], style: str | Path, out: Paths
) -> None:
    """Draw figure ``name`` of ``report.registry.FIGURES`` from input paths (a path or a list
    of paths per name) with matplotlib style file ``style``, to every path of ``out``; a
    figure with overlapping texts or a legend over data is refused (``report.layout``)."""
    import matplotlib

    from ..report.registry import FIGURES

    if name not in FIGURES:
        raise KeyError(f"figure {name!r} is not in report.registry.FIGURES: {sorted(FIGURES)}")
    data, plot = FIGURES[name].functions()
    loaded = {
        k: [load(p) for p in v] if isinstance(v, list) else load(v) for k, v in inputs.items()
    }
    from ..report.layout import problems

    with matplotlib.rc_context(fname=str(style)):
        fig = plot(**data(**loaded, **params))
        found = problems(fig)
        if found:  # overlapping labels or a legend over data: not fit to print
            raise ValueError(f"figure {name}: " + "; ".join(found))
        io.save_figure(fig, out)
