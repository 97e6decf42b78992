"""How far the paper's unknowns move the reported values: bands and Sobol' indices per scenario.

The unknowns are those of the identification (``identification.Unknown``). A categorical one
(the load model: eq. (7) as printed or the uniform load of Fig. 2c) is a modelling choice, not
a random input: every combination of choices is a *scenario*, with its own runs, bands and
indices. Over the ranged unknowns, uniform on their ranges, each scenario runs the same
scrambled Sobol' points (``uq.runs_per_scenario``, a power of two); the identification's
Latin-hypercube design over the same ranges joins them. The bands are percentiles of the runs;
the indices come from a polynomial-chaos surrogate per row and scenario
(``analysis.surrogate``), fitted to the logarithm of the row where it is positive (the rows are
judged by relative error), validated on held-out folds, with bootstrap intervals.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd
from scipy.stats import qmc

from . import surrogate
from .identification import Unknown

INDEX_TARGET = 0.05  # half-width of the dominant total index's interval (docs/model.md, UQ)


def scenarios(spec: list[Unknown]) -> list[dict[str, Any]]:
    """Every combination of the categorical unknowns' choices, in config order."""
    combos: list[dict[str, Any]] = [{}]
    for u in spec:
        if u.categorical:
            combos = [c | {u.name: v} for c in combos for v in u.choices]
    return combos


def scenario_name(sample: dict[str, Any], spec: list[Unknown]) -> str:
    """The scenario of a sample: its choices joined by '+' ('all' without choices)."""
    return "+".join(str(sample[u.name]) for u in spec if u.categorical) or "all"


def ranged(spec: list[Unknown]) -> list[Unknown]:
    return [u for u in spec if not u.categorical]


def design(spec: list[Unknown], runs_per_scenario: int, seed: int) -> list[dict[str, Any]]:
    """The same scrambled Sobol' points (scipy ``qmc``, seeded) over the ranged unknowns in
    every scenario: ``runs_per_scenario`` (a power of two, for the sequence's balance) each."""
    numeric = ranged(spec)
    unit = qmc.Sobol(d=len(numeric), scramble=True, seed=seed).random(runs_per_scenario)
    return [
        combo | {u.name: u.value(x) for u, x in zip(numeric, row, strict=True)}
        for combo in scenarios(spec)
        for row in unit
    ]


def unit_coordinates(samples: pd.DataFrame, spec: list[Unknown]) -> np.ndarray:
    """(runs, ranged unknowns) co-ordinates in [-1, 1] of the samples' ranged unknowns."""
    return np.column_stack(
        [2 * (samples[u.name].astype(float) - u.lo) / (u.hi - u.lo) - 1 for u in ranged(spec)]
    )


def bands(
    samples: pd.DataFrame, reported: dict[str, dict[str, Any]], quantiles=(0.05, 0.5, 0.95)
) -> pd.DataFrame:
    """id, scenario, p05, p50, p95, paper, inside, holds_share, n_runs: percentiles over each
    scenario's stable runs of every reported value the runs determine (relations: the share of
    runs in which they hold)."""
    rows = []
    stable = samples[samples["stable"] == 1]
    for name, runs in stable.groupby("scenario", sort=False):
        for row_id, fact in reported.items():
            if row_id not in runs:
                continue
            values = runs[row_id].astype(float).to_numpy()
            lo, mid, hi = np.quantile(values, quantiles)
            paper = fact.get("value")
            numeric = isinstance(paper, int | float)
            rows.append(
                {
                    "id": row_id,
                    "scenario": name,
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


def band_flags(
    bands_table: pd.DataFrame, comparison: pd.DataFrame, set_scenarios: dict[str, str]
) -> pd.DataFrame:
    """``bands`` with each set's status from the comparison (``status``, ``status_identified``)
    and a flag where it and the band of the set's own scenario disagree (``band_flag``,
    ``band_flag_identified``): a row that matches within its tolerance while the paper's value
    lies outside the band, or the reverse. ``set_scenarios``: status column -> the scenario of
    that set (the default set's and the identified set's load model). Empty where they agree,
    on the other scenario's rows and on relations."""
    out = bands_table.copy()
    status = comparison.set_index("id")
    for column, scenario in set_scenarios.items():
        if column not in status:
            continue
        out[column] = out["id"].map(status[column])
        flag = [
            BAND_FLAGS.get((st, bool(inside)), "")
            if isinstance(inside, bool | np.bool_) and name == scenario
            else ""
            for st, inside, name in zip(out[column], out["inside"], out["scenario"], strict=True)
        ]
        out[column.replace("status", "band_flag")] = flag
    return out


def indices(
    samples: pd.DataFrame,
    spec: list[Unknown],
    row_ids: list[str],
    surrogate_cfg: dict[str, Any],
    seed: int,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(indices, surrogates). ``indices``: id, scenario, unknown, S1, ST and the bounds of their
    95 % bootstrap intervals. ``surrogates``: one row per id and scenario: the expansion's order
    (least leave-one-out error up to ``max_order``), terms, runs, ``log`` (fitted to log y),
    the held-out error ``cv_error`` (1 - Q^2 over ``folds`` folds), the dominant unknown, its
    ST interval's half-width and whether that is within ``INDEX_TARGET``. Refused (unstable)
    runs are left out and counted. Rows constant over a scenario are skipped."""
    names = [u.name for u in ranged(spec)]
    index_rows, model_rows = [], []
    for name, runs in samples.groupby("scenario", sort=False):
        stable = runs[runs["stable"] == 1]
        x = unit_coordinates(stable, spec)
        for row_id in row_ids:
            if row_id not in stable:
                continue
            y = stable[row_id].astype(float).to_numpy()
            if np.ptp(y) <= 1e-12 * max(1.0, np.abs(y).max()):
                continue
            positive = bool(np.all(y > 0))
            y = np.log(y) if positive else y
            order = surrogate.select_order(x, y, surrogate_cfg["max_order"])
            first, total = surrogate.fit(x, y, order).indices()
            s1, st = surrogate.bootstrap_indices(x, y, order, surrogate_cfg["bootstrap"], seed)
            lo1, hi1 = np.quantile(s1, [0.025, 0.975], axis=0)
            lot, hit = np.quantile(st, [0.025, 0.975], axis=0)
            for k, unknown in enumerate(names):
                index_rows.append(
                    {"id": row_id, "scenario": name, "unknown": unknown,
                     "S1": first[k], "S1_lo": lo1[k], "S1_hi": hi1[k],
                     "ST": total[k], "ST_lo": lot[k], "ST_hi": hit[k]}
                )  # fmt: skip
            top = int(np.argmax(total))
            half = (hit[top] - lot[top]) / 2
            model_rows.append(
                {
                    "id": row_id,
                    "scenario": name,
                    "order": order,
                    "terms": surrogate.n_terms(len(names), order),
                    "runs": len(y),
                    "refused_runs": int((runs["stable"] != 1).sum()),
                    "log": positive,
                    "cv_error": surrogate.cv_error(x, y, order, surrogate_cfg["folds"], seed),
                    "dominant": names[top],
                    "dominant_ST": total[top],
                    "dominant_half_width": half,
                    "converged": bool(half <= INDEX_TARGET),
                }
            )
    return pd.DataFrame(index_rows), pd.DataFrame(model_rows)
