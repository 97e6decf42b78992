"""Stages of the identification rules: design batches, then the fit and its refinement.

Files (``results/identification/``): ``design/{batch}.csv`` one row per design sample (its
unknowns, ``misfit``, ``stable`` and every comparison value of the paper's A and B runs);
``design.csv`` all of them and the UQ's batches (``source``: the same unknowns over the same
ranges) with the ``objective`` (fit misfit + validation worsening + prior, over the rows of the
runs the fit rows read: ``analysis.identification.models_read``);
``refinement.csv`` the Nelder-Mead evaluations, which run only those models;
``identified.yaml`` the identified set with its misfit, its worsening over every row of both
runs, the objective's models and rows, the start point and sources; ``fit.csv`` the fitted
rows (paper, default, identified, errors).
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from ..analysis import identification as ident
from . import io

log = logging.getLogger("maglev_bridge")


def _bases(modal_npzs: dict[str, str | Path]) -> dict[str, dict[str, np.ndarray]]:
    return {model: io.load_npz(path)[0] for model, path in modal_npzs.items()}


def _row(sample: dict[str, Any], values: dict[str, Any], misfit: float) -> dict[str, Any]:
    return sample | {"misfit": misfit} | values


def objective_value(values, default, sample, spec, config, facts) -> float:
    """Data misfit of the fit rows, plus the growth of every validation row's error beyond the
    default set's (``identification.worsening``; the rows of ``default``), plus
    ``prior_weight`` x the prior distance."""
    cfg = config["identification"]
    data = ident.misfit(values, facts, cfg["fit"])
    worse = ident.worsening(values, default, facts, cfg["fit"])
    return data + worse + cfg["prior_weight"] * ident.prior(sample, spec, config)


def design_batch_stage(
    config: dict[str, Any],
    modal_npzs: dict[str, str | Path],
    reported: str | Path,
    batch: int,
    csv: str | Path,
) -> None:
    """Evaluate design samples batch, batch + n_batches, ... in one process."""
    spec_cfg = config["identification"]
    spec = ident.unknowns(spec_cfg["unknowns"])
    samples = ident.design(spec, spec_cfg["design_per_choice"], spec_cfg["seed"])
    mine = list(range(batch, len(samples), spec_cfg["batches"]))
    bases, facts = _bases(modal_npzs), io.reported_rows(reported)
    rows, t0 = [], time.perf_counter()
    for k, i in enumerate(mine):
        values = ident.evaluate(bases, config, samples[i], spec, f"design {i}")
        misfit = ident.misfit(values, facts, spec_cfg["fit"])  # the fit rows only
        rows.append({"sample": i} | _row(samples[i], values, misfit))
        seconds = time.perf_counter() - t0
        log.info(
            "design sample %d (%d of %d in batch %d): misfit %.3g, %.1f s so far, ETA %.0f s",
            i,
            k + 1,
            len(mine),
            batch,
            misfit,
            seconds,
            seconds * (len(mine) - k - 1) / (k + 1),
        )
    io.save_table(csv, pd.DataFrame(rows))


def identify_stage(
    config: dict[str, Any],
    modal_npzs: dict[str, str | Path],
    reported: str | Path,
    designs: dict[str, list[str | Path]],
    out_dir: str | Path,
) -> dict[str, Any]:
    """Best design sample, refined by bounded Nelder-Mead; writes the files of the docstring.
    ``designs``: source -> its batch tables (the identification's Latin hypercube and the UQ's
    Sobol' points: the same unknowns over the same ranges, one design)."""
    out = Path(out_dir)
    spec_cfg = config["identification"]
    spec = ident.unknowns(spec_cfg["unknowns"])
    facts, bases = io.reported_rows(reported), _bases(modal_npzs)
    names = [u.name for u in spec]
    default_runs = ident.run_models(bases, config, {}, spec, "default set", ident.PAPER_MODELS)
    if default_runs is None:
        raise ValueError("the default set's runs are refused as unstable: nothing to fit from")
    default = {"stable": 1} | ident.values(default_runs)
    # the objective reads the fit rows and the validation rows of the runs that give them
    models = ident.models_read(default_runs, spec_cfg["fit"])
    scored = {"stable": 1} | ident.values({"prominence": default_runs["prominence"]}
                          | {m: default_runs[m] for m in models})  # fmt: skip
    design = scored_design(designs, scored, spec, config, facts)
    io.save_table(out / "design.csv", design)
    best = design.loc[design["objective"].idxmin()]
    start = {n: _plain(best[n]) for n in names}
    log.info(
        "best of %d design samples: %s %d, objective %.3g (fit misfit %.3g) at %s",
        len(design), best["source"], best["sample"], best["objective"], best["misfit"], start,
    )  # fmt: skip
    cache: dict[str, dict[str, Any]] = {}

    def objective(sample: dict[str, Any]) -> float:
        label = f"refine {len(cache) + 1}"
        values = ident.evaluate(bases, config, sample, spec, label, models)
        cache[repr(sample)] = values
        return objective_value(values, scored, sample, spec, config, facts)

    _, history = ident.refine(objective, spec, start, spec_cfg["refine_evaluations"])
    rows = [_row(s, cache[repr(s)], m) for s, m in history]
    io.save_table(out / "refinement.csv", pd.DataFrame(rows))
    refined = min(history, key=lambda h: h[1]) if history else (start, float(best["objective"]))
    sample = refined[0] if refined[1] <= best["objective"] else start
    identified = {n: _rounded(sample[n]) for n in names}  # what the DAG's A_id / B_id run
    values = ident.evaluate(bases, config, identified, spec, "identified set")
    misfit = ident.misfit(values, facts, spec_cfg["fit"])
    result = {
        "identified": identified,
        "misfit": float(misfit),
        "worsening": ident.worsening(values, default, facts, spec_cfg["fit"]),
        "prior_distance": ident.prior(identified, spec, config),
        "misfit_default": ident.misfit(default, facts, spec_cfg["fit"]),
        "objective_models": list(models),
        "objective_rows": sorted(set(scored) & set(facts)),
        "fit": spec_cfg["fit"],
        "design_best": {n: _rounded(start[n]) for n in names}
        | {"objective": float(best["objective"]), "misfit": float(best["misfit"])},
        "evaluations": len(design) + len(history),
        "sources": {u.name: u.source for u in spec},
    }
    (out / "identified.yaml").write_text(
        yaml.safe_dump(result, sort_keys=False, allow_unicode=True)
    )
    io.save_table(out / "fit.csv", fit_table(spec_cfg["fit"], facts, default, values))
    io.save_table(out / "identifiability.csv", ident.identifiability(design, spec, identified))
    log.info(
        "identified %s (misfit %.3g, default %.3g)", identified, misfit, result["misfit_default"]
    )
    return result


def scored_design(
    designs: dict[str, list[str | Path]], default: dict[str, Any], spec, config, facts
) -> pd.DataFrame:
    """The design batches of every source (``identify_stage``), by source and sample, each
    stable sample with its fit ``misfit`` and its ``objective``."""
    design = pd.concat(
        [
            pd.concat([io.load_table(p) for p in csvs]).sort_values("sample").assign(source=src)
            for src, csvs in designs.items()
        ],
        ignore_index=True,
    )
    names = [u.name for u in spec]
    fit = config["identification"]["fit"]
    design["misfit"] = [ident.misfit(row, facts, fit) for row in design.to_dict("records")]
    design["objective"] = [
        objective_value(row, default, {n: _plain(row[n]) for n in names}, spec, config, facts)
        if row["stable"]
        else np.inf
        for row in design.to_dict("records")
    ]
    return design[["source", *(c for c in design.columns if c != "source")]]


def fit_table(
    rows: list[str], facts: dict[str, Any], default: dict[str, Any], identified: dict[str, Any]
) -> pd.DataFrame:
    """results/identification/fit.csv: each fitted row, paper against the default and the
    identified set."""
    return pd.DataFrame(
        [
            {
                "id": row,
                "paper": facts[row]["value"],
                "default": default.get(row, np.nan),
                "identified": identified.get(row, np.nan),
                "rel_error_default": default.get(row, np.nan) / facts[row]["value"] - 1,
                "rel_error_identified": identified.get(row, np.nan) / facts[row]["value"] - 1,
                "tolerance_rel": facts[row]["tolerance"]["rel"],
            }
            for row in rows
        ]
    )


def _plain(value: Any) -> Any:
    return value.item() if hasattr(value, "item") else value


def _rounded(value: Any) -> Any:
    """Four significant digits: the identified set is a physical estimate, not a bit pattern."""
    value = _plain(value)
    return float(f"{value:.4g}") if isinstance(value, float) else value


class IdentificationMismatch(ValueError):
    """The config's identified set is not what rule identify found in this DAG."""


def check_identified(identified_yaml: str | Path, used: dict[str, Any], spec: dict[str, Any]):
    """Refuse, naming each value, a config whose ``identification.identified`` (what the
    identified runs A_id / B_id ran) is not the set rule identify wrote to ``identified_yaml``
    (``analysis.identification.identified_mismatch``), with the block that updates the config."""
    found = yaml.safe_load(Path(identified_yaml).read_text())["identified"]
    bad = ident.identified_mismatch(used, found, spec)
    if bad:
        lines = [f"{name}: config {a!r}, identify {b!r} (tolerance {tol:.3g})"
                 for name, a, b, tol in bad]  # fmt: skip
        block = yaml.safe_dump({"identification": {"identified": found}}, sort_keys=False)
        raise IdentificationMismatch(
            f"{identified_yaml} (rule identify) is not the identified set the runs *_id used "
            f"(workflow/config/config.yaml identification.identified):\n  "
            + "\n  ".join(lines)
            + "\nUpdate the config with its values, then run snakemake again:\n"
            + block
        )
