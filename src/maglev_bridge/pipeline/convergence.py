"""Stage of rule `convergence`: the time-step and mode-count study that fixes the default dt.

For the default and the identified set and both models, the paper's case is run at dt, 2 dt,
dt / 2 (modes to ``modal.f_max``) and at dt with modes to ``f_max_check``; each row has the 80 Hz
low-passed mid-span peaks and the mid-span deflection (``results/studies/convergence.csv``).
The stage refuses (``TimeStepError``, naming ``simulation.dt``) when the Richardson estimate of
the error at dt exceeds ``simulation.dt_guard.convergence_error`` (``timestep``); the table is
written first, so the numbers behind the refusal can be read.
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
from . import io

COLUMNS = ("bridge_acc80_max", "rail_acc80_max", "bridge_defl_max")


def convergence_stage(
    config: dict[str, Any], modal_npzs: dict[str, str | Path], f_max_check: float, csv: str | Path
) -> None:
    spec = ident.unknowns(config["identification"]["unknowns"])
    sets = {"default": config}
    if config["identification"].get("identified"):
        sets["identified"] = ident.apply(config, config["identification"]["identified"], spec)
    rows = []
    for name, cfg in sets.items():
        dt = cfg["simulation"]["dt"]
        for model, path in modal_npzs.items():
            basis = io.load_npz(path)[0]
            wide = model_basis(cfg, model, f_max_check, cfg["modal"]["local_energy_share"])
            trials = [(2 * dt, basis, cfg["modal"]["f_max"]), (dt, basis, cfg["modal"]["f_max"])]
            trials += [(dt / 2, basis, cfg["modal"]["f_max"]), (dt, wide, f_max_check)]
            for step, b, f_max in trials:
                sections = run_sections(cfg)
                sections["simulation"] = cfg["simulation"] | {"dt": step}
                case = {"model": model, "speed_kmh": config["identification"]["speed_kmh"]}
                run, meta = run_case(b, case, sections, f"{name} {model} dt={step:g}")
                m = metrics.run_metrics(run, meta, cfg["metrics"])
                rows.append(
                    {
                        "set": name,
                        "model": model,
                        "dt": step,
                        "f_max": f_max,
                        "n_modes": len(b["freq"]),
                    }
                    | {c: m.get(c, float("nan")) for c in COLUMNS}
                )
    problems = timestep.convergence_messages(
        rows, COLUMNS[:2], config["simulation"]["dt_guard"]["convergence_error"]
    )
    if problems:
        refused = Path(csv).with_suffix(".refused.csv")
        io.save_table(refused, pd.DataFrame(rows))
        raise timestep.TimeStepError("; ".join(problems) + f" (numbers: {refused})")
    io.save_table(csv, pd.DataFrame(rows))
