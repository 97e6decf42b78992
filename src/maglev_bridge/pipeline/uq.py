"""Stages of the UQ rules: batches of coupled runs per scenario, then bands and Sobol' indices.

Files (``results/uq/``): ``batches/{batch}.csv`` one row per sample of the UQ's design (its
unknowns, ``stable`` and every comparison value of the paper's A and B runs); ``samples.csv``
those and the identification's design, with ``scenario`` and ``source``; ``bands.csv`` per id
and scenario; ``indices.csv`` (id, scenario, unknown, S1, ST and their 95 % bootstrap
intervals); ``surrogates.csv`` (per id and scenario: order, held-out error, convergence).
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

import pandas as pd

from ..analysis import identification as ident
from ..analysis import uq
from . import io

log = logging.getLogger("maglev_bridge")


def uq_batch_stage(
    config: dict[str, Any], modal_npzs: dict[str, str | Path], batch: int, csv: str | Path
) -> None:
    """Run samples batch, batch + n_batches, ... of the UQ's design in one process."""
    spec = ident.unknowns(config["identification"]["unknowns"])
    cfg = config["uq"]
    samples = uq.design(spec, cfg["runs_per_scenario"], cfg["seed"])
    bases = {model: io.load_npz(path)[0] for model, path in modal_npzs.items()}
    mine = range(batch, len(samples), cfg["batches"])
    rows, t0 = [], time.perf_counter()
    for k, i in enumerate(mine):
        rows.append(
            {"sample": i}
            | samples[i]
            | ident.evaluate(
                bases, config, samples[i], spec, f"uq {i} ({samples[i]['load_model']})"
            )
        )
        if (k + 1) % 8 == 0 or k + 1 == len(mine):
            seconds = time.perf_counter() - t0
            log.info(
                "UQ batch %d: %d of %d samples (%.0f %%), %.1f s, ETA %.0f s",
                batch, k + 1, len(mine), 100 * (k + 1) / len(mine), seconds,
                seconds * (len(mine) - k - 1) / (k + 1),
            )  # fmt: skip
    io.save_table(csv, pd.DataFrame(rows))


def uq_collect_stage(
    config: dict[str, Any],
    reported: str | Path,
    batch_csvs: list[str | Path],
    design_csvs: list[str | Path],
    out_dir: str | Path,
    comparison: str | Path,
    sets: dict[str, str],
) -> None:
    """samples.csv (the UQ's batches and the identification's design batches: the same
    unknowns over the same ranges), bands.csv (with each set's status and where it disagrees
    with the band of the set's scenario, ``uq.band_flags``; ``sets`` from ``set_scenarios``),
    indices.csv and surrogates.csv."""
    out = Path(out_dir)
    spec = ident.unknowns(config["identification"]["unknowns"])
    cfg = config["uq"]
    own = pd.concat([io.load_table(p) for p in batch_csvs]).sort_values("sample")
    expected = cfg["runs_per_scenario"] * len(uq.scenarios(spec))
    if len(own) != expected:
        raise ValueError(f"UQ batches hold {len(own)} samples, the design has {expected}")
    design = pd.concat([io.load_table(p) for p in design_csvs]).sort_values("sample")
    design = design.drop(columns=["misfit", "objective"], errors="ignore")
    samples = pd.concat(
        [own.assign(source="uq"), design.assign(source="identification")], ignore_index=True
    )
    samples.insert(1, "scenario", [uq.scenario_name(r, spec) for r in samples.to_dict("records")])
    io.save_table(out / "samples.csv", samples)
    facts = io.reported_rows(reported)
    band_table = uq.band_flags(uq.bands(samples, facts), io.load_table(comparison), sets)
    io.save_table(out / "bands.csv", band_table)
    numeric = [r for r in facts if isinstance(facts[r].get("value"), int | float)]
    index_table, surrogates = uq.indices(samples, spec, numeric, cfg["surrogate"], cfg["seed"])
    io.save_table(out / "indices.csv", index_table)
    io.save_table(out / "surrogates.csv", surrogates)
    refused = int((samples["stable"] == 0).sum())
    log.info(
        "UQ: %d samples in %d scenarios (%d refused as unstable); the dominant total index "
        "known to +-%.2f for %d of %d rows; held-out error median %.3f, worst %.3f (%s)",
        len(samples),
        samples["scenario"].nunique(),
        refused,
        uq.INDEX_TARGET,
        int(surrogates["converged"].sum()),
        len(surrogates),
        surrogates["cv_error"].median(),
        surrogates["cv_error"].max(),
        surrogates.loc[surrogates["cv_error"].idxmax(), ["id", "scenario"]].str.cat(sep=", "),
    )


def set_scenarios(config: dict[str, Any]) -> dict[str, str]:
    """Status column of the comparison -> the scenario of its set (the default set's choices
    from the full config, the identified set's from ``identification.identified``)."""
    spec = ident.unknowns(config["identification"]["unknowns"])
    default = {u.name: ident.get_key(config, u.key) for u in spec if u.categorical}
    out = {"status": uq.scenario_name(default, spec)}
    found = config["identification"].get("identified")
    if found:
        out["status_identified"] = uq.scenario_name(default | found, spec)
    return out
