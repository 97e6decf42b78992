"""Stages of the UQ rules: Saltelli batches of coupled runs, then bands and Sobol' indices.

Files (``results/uq/``): ``batches/{batch}.csv`` and ``samples.csv``, one row per sample (its
unknowns, ``stable`` and every comparison value of the paper's A and B runs); ``bands.csv``
(id, p05, p50, p95, paper, inside); ``indices.csv`` (id, unknown, S1, ST and their 95 %
half-widths).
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
    """Run samples batch, batch + n_batches, ... of the Saltelli design in one process."""
    spec = ident.unknowns(config["identification"]["unknowns"])
    cfg = config["uq"]
    _, samples = uq.design(spec, cfg["base_samples"], cfg["seed"])
    bases = {model: io.load_npz(path)[0] for model, path in modal_npzs.items()}
    mine = range(batch, len(samples), cfg["batches"])
    rows, t0 = [], time.perf_counter()
    for k, i in enumerate(mine):
        rows.append({"sample": i} | samples[i] | ident.evaluate(bases, config, samples[i], spec))
        if (k + 1) % 8 == 0 or k + 1 == len(mine):
            log.info(
                "UQ batch %d: %d of %d samples, %.1f s",
                batch,
                k + 1,
                len(mine),
                time.perf_counter() - t0,
            )
    io.save_table(csv, pd.DataFrame(rows))


def uq_collect_stage(
    config: dict[str, Any],
    reported: str | Path,
    batch_csvs: list[str | Path],
    out_dir: str | Path,
    comparison: str | Path,
) -> None:
    """samples.csv, bands.csv (with the comparison's statuses and where they disagree with the
    band, ``uq.band_flags``) and indices.csv from the batches."""
    out = Path(out_dir)
    spec = ident.unknowns(config["identification"]["unknowns"])
    samples = pd.concat([io.load_table(p) for p in batch_csvs]).sort_values("sample")
    samples = samples.reset_index(drop=True)
    expected = config["uq"]["base_samples"] * (len(spec) + 2)
    if len(samples) != expected:
        raise ValueError(f"UQ batches hold {len(samples)} samples, the design has {expected}")
    io.save_table(out / "samples.csv", samples)
    facts = io.reported_rows(reported)
    band_table = uq.band_flags(uq.bands(samples, facts), io.load_table(comparison))
    io.save_table(out / "bands.csv", band_table)
    numeric = [r for r in band_table["id"] if isinstance(facts[r].get("value"), int | float)]
    io.save_table(out / "indices.csv", uq.indices(samples, spec, numeric, config["uq"]["seed"]))
    refused = int((samples["stable"] == 0).sum())
    log.info(
        "UQ: %d samples (%d refused as unstable); paper inside the 5-95 %% band for %d of %d "
        "numeric rows",
        len(samples),
        refused,
        int(band_table["inside"].sum()),
        len(numeric),
    )
