"""Global sensitivity of the reported values to the paper's unknowns (Sobol', via SALib).

The unknowns and their ranges are those of the identification (``identification.Unknown``);
every unknown is a factor on [0, 1] mapped to its range (a categorical one by equal bins), so
Saltelli's sampling covers choices and ranges alike. SALib (Herman and Usher 2017) is the
field's standard implementation of Saltelli's estimator and its bootstrap confidence; writing
it again would only add a second, untested copy. With ``calc_second_order=False`` a design of
``base_samples`` N has N (D + 2) rows, each one coupled run per model.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from .identification import Unknown


def problem(spec: list[Unknown]) -> dict[str, Any]:
    """SALib problem over the unit co-ordinates of the unknowns."""
    return {"num_vars": len(spec), "names": [u.name for u in spec], "bounds": [[0, 1]] * len(spec)}


def design(spec: list[Unknown], base_samples: int, seed: int) -> tuple[np.ndarray, list[dict]]:
    """(unit matrix (N (D + 2), D), samples as unknown name -> value), Saltelli/Sobol'."""
    from SALib.sample import sobol

    unit = sobol.sample(problem(spec), base_samples, calc_second_order=False, seed=seed)
    samples = [{u.name: u.value(x) for u, x in zip(spec, row, strict=True)} for row in unit]
    return unit, samples


def bands(
    samples: pd.DataFrame, reported: dict[str, dict[str, Any]], quantiles=(0.05, 0.5, 0.95)
) -> pd.DataFrame:
    """id, p05, p50, p95, paper, inside: percentiles over the stable runs of every numeric
    reported value the runs determine (relations: share of runs in which they hold)."""
    rows = []
    stable = samples[samples["stable"] == 1]
    for row_id, fact in reported.items():
        if row_id not in stable:
            continue
        values = stable[row_id].astype(float).to_numpy()
        lo, mid, hi = np.quantile(values, quantiles)
        paper = fact.get("value")
        numeric = isinstance(paper, int | float)
        rows.append(
            {
                "id": row_id,
                "p05": lo,
                "p50": mid,
                "p95": hi,
                "paper": paper if numeric else np.nan,
                "inside": bool(lo <= paper <= hi) if numeric else np.nan,
                "holds_share": np.nan if numeric else float(values.mean()),
                "n_runs": len(values),
            }
        )
    return pd.DataFrame(rows)


BAND_FLAGS = {
    ("match", False): "match, but the paper's value lies outside the 5-95 % band",
    ("differs", True): "differs, though the 5-95 % band holds the paper's value",
}


def band_flags(bands_table: pd.DataFrame, comparison: pd.DataFrame) -> pd.DataFrame:
    """``bands`` with each set's status from the comparison (``status``, ``status_identified``)
    and a flag where it and the band disagree (``band_flag``, ``band_flag_identified``: a row
    that matches within its tolerance while the paper's value lies outside the band over the
    unknowns, or the reverse; empty where they agree or the row is a relation)."""
    out = bands_table.copy()
    status = comparison.set_index("id")
    for column in ("status", "status_identified"):
        if column not in status:
            continue
        out[column] = out["id"].map(status[column])
        flag = [
            BAND_FLAGS.get((st, bool(inside)), "") if isinstance(inside, bool | np.bool_) else ""
            for st, inside in zip(out[column], out["inside"], strict=True)
        ]
        out[column.replace("status", "band_flag")] = flag
    return out


def indices(
    samples: pd.DataFrame, spec: list[Unknown], row_ids: list[str], seed: int
) -> pd.DataFrame:
    """First-order and total Sobol' indices (with 95 % bootstrap half-widths) of every row on
    every unknown. A refused (unstable) run is given the median of its row, and the count of
    such runs is reported, so the estimator sees a complete design."""
    from SALib.analyze import sobol

    out = []
    stable = samples["stable"] == 1
    for row_id in row_ids:
        if row_id not in samples:
            continue
        y = samples[row_id].astype(float).to_numpy().copy()
        y[~stable.to_numpy()] = np.nanmedian(y[stable.to_numpy()])
        if np.ptp(y) == 0:
            continue
        s = sobol.analyze(problem(spec), y, calc_second_order=False, seed=seed)
        for k, u in enumerate(spec):
            out.append(
                {
                    "id": row_id,
                    "unknown": u.name,
                    "S1": s["S1"][k],
                    "S1_conf": s["S1_conf"][k],
                    "ST": s["ST"][k],
                    "ST_conf": s["ST_conf"][k],
                    "refused_runs": int((~stable).sum()),
                }
            )
    return pd.DataFrame(out)
