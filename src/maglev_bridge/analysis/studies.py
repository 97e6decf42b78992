"""Study tables: the common metric columns per run, the resonance speeds of eq. (10), and
one structure's responses against another's."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .. import quantities

if TYPE_CHECKING:
    import pandas as pd


def resonance_speeds(
    f1: float, pitch: float, f_local: float, spacing: float, v_range: tuple[float, float]
) -> list[tuple[float, str]]:
    """Speeds [km/h] in ``v_range`` where f = v / lambda (eq. 10) meets a natural frequency:
    the bridge's f1 excited at the module pitch (v = f1 d / k) and the F-rail's local band
    excited at the rail-bed spacing (v = f_local s / k), k = 1, 2, ..."""
    out = []
    for f, length, what in ((f1, pitch, "f1 · pitch"), (f_local, spacing, "f_loc · bed")):
        for k in range(1, 40):
            v = 3.6 * f * length / k
            if v_range[0] <= v <= v_range[1]:
                out.append((v, f"{what}/{k}"))
    return sorted(out)


def metric_rows(metrics: list[dict[str, Any]], **extra: Any) -> list[dict[str, Any]]:
    """One row per run with the study columns of ``quantities.STUDY_COLUMNS`` for the runs'
    low-pass cut-offs (NaN where a model has no F-rail)."""
    columns = quantities.study_columns(quantities.cutoffs([k for m in metrics for k in m]))
    rows = []
    for m in metrics:
        row = {"case": m["case"], "model": m["model"], "speed_kmh": 3.6 * m["speed"]}
        row |= {c: m.get(c, np.nan) for c in columns}
        rows.append(row | extra)
    return rows


def structure_ratios(
    table: pd.DataFrame, other: str, reference: str, tolerances: dict[str, float]
) -> pd.DataFrame:
    """Per speed and metric of ``tolerances``: the value of model ``other`` over that of model
    ``reference`` in a study table (one row per model and speed), and whether the change
    exceeds the relative tolerance the paper's row of that metric is held to."""
    import pandas as pd

    a = table[table["model"] == other].set_index("speed_kmh")
    b = table[table["model"] == reference].set_index("speed_kmh")
    speeds = a.index.intersection(b.index)
    if speeds.empty:
        raise ValueError(f"models {other!r} and {reference!r} share no speed in the table")
    rows = []
    for metric, tol in tolerances.items():
        for v in speeds:
            ratio = a.loc[v, metric] / b.loc[v, metric]
            rows.append(
                {
                    "metric": metric,
                    "speed_kmh": v,
                    reference: b.loc[v, metric],
                    other: a.loc[v, metric],
                    "ratio": ratio,
                    "tolerance": tol,
                    "beyond": bool(abs(ratio - 1) > tol),
                }
            )
    return pd.DataFrame(rows)
