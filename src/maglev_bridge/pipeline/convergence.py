"""Stage of rule `convergence`: the time-step, cut-off and table-step study of the paper's runs.

For the default and the identified set and both models, the paper's case is run with the
configured cut-off and truncation at dt, 2 dt, dt / 2 and at dt with the shape table's step
``simulation.shape_step`` halved; at dt with modes to ``f_max_check`` (500 Hz) with and without
the static correction, and to the configured cut-off with each other truncation; and on an
irregular guideway (seed ``GRID_SEED``) at the profile's table step ``irregularity.grid_step``
and half it. Each row has the 80 Hz low-passed mid-span peaks, the mid-span deflection and the
force metrics the force rows read (``results/studies/convergence.csv``). The 500 Hz runs and
the 2 dt runs open the dt guard's period error to 5 %: modes above ~300 Hz (the 500 Hz basis'
and, at 2 dt, the pseudo-modes to 400 Hz) are not resolved to 1 %, but follow the < 100 Hz
forces quasi-statically; the study measures what the guard estimates. The stage refuses
(``TimeStepError``, naming ``simulation.dt``) when the Richardson estimate of the error at dt
exceeds ``simulation.dt_guard.convergence_error`` (``timestep``); the table is written first,
so the numbers behind the refusal can be read.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from ..analysis import identification as ident
from ..analysis import metrics
from ..interaction import timestep
from ..interaction.runner import run_case, run_sections
from ..structure.bridge import model_basis
from ..structure.residual import TRUNCATIONS, run_modal
from . import io

COLUMNS = (
    "bridge_acc80_max", "rail_acc80_max", "bridge_defl_max", "force_std", "force_low_amp",
    "force_local_amp",
)  # fmt: skip
WIDE_PERIOD_ERROR = 0.05  # the dt guard's period error for the f_max_check basis and 2 dt
GRID_SEED = 1  # the random profile of the grid-step trials (any seed: the step, not the profile)


def trials(cfg: dict[str, Any], f_max_check: float) -> list[dict[str, Any]]:
    """The runs of one set and model: the study's variable, dt, cut-off, truncation and table
    step (module docstring)."""
    sim, modal = cfg["simulation"], cfg["modal"]
    dt, step, f_max, truncation = sim["dt"], sim["shape_step"], modal["f_max"], modal["truncation"]
    base = {"dt": dt, "f_max": f_max, "truncation": truncation, "shape_step": step,
            "irregularity_seed": None, "grid_step": None}  # fmt: skip
    changes = [
        ("dt", {"dt": 2 * dt}),
        ("dt", {}),
        ("dt", {"dt": dt / 2}),
        ("shape_step", {"shape_step": step / 2}),
        ("cut-off", {"f_max": f_max_check, "truncation": "static"}),
        ("cut-off", {"f_max": f_max_check, "truncation": "none"}),
    ] + [("cut-off", {"truncation": t}) for t in TRUNCATIONS if t != truncation]
    if "irregularity" in cfg:  # the profile's table step, on an irregular guideway
        grid = cfg["irregularity"]["grid_step"]
        changes += [
            ("grid_step", {"irregularity_seed": GRID_SEED, "grid_step": g})
            for g in (grid, grid / 2)
        ]
    return [{"study": study} | base | change for study, change in changes]


def convergence_stage(
    config: dict[str, Any], modal_npzs: dict[str, str | Path], f_max_check: float, csv: str | Path
) -> None:
    spec = ident.unknowns(config["identification"]["unknowns"])
    sets = {"default": config}
    if config["identification"].get("identified"):
        sets["identified"] = ident.apply(config, config["identification"]["identified"], spec)
    rows = []
    for name, cfg in sets.items():
        for model, path in modal_npzs.items():
            bases = {  # the set's own basis where it holds section properties (A_id)
                cfg["modal"]["f_max"]: ident.sample_basis(io.load_npz(path)[0], config, cfg, model),
                f_max_check: model_basis(
                    cfg, model, f_max_check, cfg["modal"]["local_energy_share"]
                ),
            }
            for trial in trials(cfg, f_max_check):
                b = bases[trial["f_max"]]
                sim = cfg["simulation"] | {"dt": trial["dt"], "shape_step": trial["shape_step"]}
                if trial["f_max"] > cfg["modal"]["f_max"] or trial["dt"] > cfg["simulation"]["dt"]:
                    guard = sim["dt_guard"] | {"period_error": WIDE_PERIOD_ERROR}
                    sim = sim | {"dt_guard": guard}
                modal = run_modal(cfg["modal"] | {"truncation": trial["truncation"]})
                sections = run_sections(cfg) | {"simulation": sim, "modal": modal}
                case = {"model": model, "speed_kmh": config["identification"]["speed_kmh"]}
                if trial["irregularity_seed"] is not None:
                    case["irregularity_seed"] = trial["irregularity_seed"]
                    sections["irregularity"] = cfg["irregularity"] | {
                        "grid_step": trial["grid_step"]
                    }
                label = f"{name} {model} " + " ".join(f"{k}={v}" for k, v in trial.items())
                run, meta = run_case(b, case, sections, label)
                m = metrics.run_metrics(run, meta, cfg["metrics"])
                rows.append(
                    {"set": name, "model": model} | trial | {"n_modes": len(b["freq"])}
                    | {"pseudo_modes": meta["pseudo_modes"]}
                    | {c: m.get(c, float("nan")) for c in COLUMNS}
                )  # fmt: skip
    problems = timestep.convergence_messages(
        [r for r in rows if r["study"] == "dt"],
        COLUMNS[:2],
        config["simulation"]["dt_guard"]["convergence_error"],
    )
    if problems:
        refused = Path(csv).with_suffix(".refused.csv")
        io.save_table(refused, pd.DataFrame(rows))
        raise timestep.TimeStepError("; ".join(problems) + f" (numbers: {refused})")
    io.save_table(csv, pd.DataFrame(rows))
