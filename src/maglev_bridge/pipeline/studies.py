"""Stages of the study rules: speed sweep, random irregularity, track parameters, any set."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..analysis import studies
from ..structure.bridge import build_mesh
from ..structure.static import uniform_line_load
from ..vehicle.train import build_train
from . import io
from .log import log


def speed_sweep_stage(
    metric_jsons: list[str | Path],
    modal_json: str | Path,
    bridge: dict[str, Any],
    track: dict[str, Any],
    train_cfg: dict[str, Any],
    csv: str | Path,
) -> dict[str, Any]:
    """Speed sweep: responses against speed, with the dynamic amplification factor
    DAF = max dynamic / static mid-span deflection under the uniform train load."""
    train = build_train(train_cfg)
    q = 4 * train.static_force / train.module_pitch
    static = {}
    for model in ("A", "B"):
        mesh = build_mesh(bridge, track, model)
        line = "rail_0" if model == "A" else "girder_0"
        static[model] = uniform_line_load(mesh, line, q, bridge["span"] / 2)["girder_0"]
    rows = studies.metric_rows([io.load_json(p) for p in metric_jsons])
    table = pd.DataFrame(rows).sort_values(["model", "speed_kmh"])
    table.insert(4, "static_defl", table["model"].map(static))
    table.insert(5, "daf", table["bridge_defl_max"] / table["static_defl"])
    io.save_table(csv, table)
    m = io.load_json(modal_json)
    local = float(np.median([v["freq"] for v in m["local"].values()]))
    marks = studies.resonance_speeds(
        m["f1_A"],
        train.module_pitch,
        local,
        track["support_spacing"],
        (table["speed_kmh"].min(), table["speed_kmh"].max()),
    )
    log.info(
        "speed sweep: %d runs; predicted resonance speeds %s km/h",
        len(table),
        ", ".join(f"{v:.0f} ({w})" for v, w in marks),
    )
    return {"static": static, "resonance": marks, "f_local": local}


def irregularity_stage(metric_jsons: list[str | Path], csv: str | Path) -> None:
    """Random-irregularity study: each response smooth (seed empty) and per seed."""
    metrics_list = [io.load_json(p) for p in metric_jsons]
    rows = studies.metric_rows(metrics_list)
    for row, m in zip(rows, metrics_list, strict=True):
        row["seed"] = int(m["case"].split("_r")[1]) if "_r" in m["case"] else None
    io.save_table(csv, pd.DataFrame(rows))


def track_parameter_stage(
    variants: list[dict[str, Any]],
    modal_npzs: list[str | Path],
    metric_jsons: list[str | Path],
    csv: str | Path,
) -> None:
    """Track-parameter study: local band, local deflection share, bridge 55-75 Hz response and
    suspension-force high band per fastener stiffness and rail-bed spacing."""
    rows = []
    for spec, npz, js in zip(variants, modal_npzs, metric_jsons, strict=True):
        basis, _ = io.load_npz(npz)
        f = basis["freq"][(basis["kind"] == "local") & (basis["freq"] < 100.0)]
        m = io.load_json(js)
        rows.append(
            {
                **spec,
                "local_min_hz": f.min(),
                "local_median_hz": float(np.median(f)),
                "n_local_below_100": len(f),
                "rail_local_share": m["rail_local_share"],
                "rail_local_defl_max": m["rail_local_defl_max"],
                "bridge_acc80_max": m["bridge_acc80_max"],
                "bridge_acc_local_amp": m["bridge_acc_local_amp"],
                "rail_acc80_max": m["rail_acc80_max"],
                "force_local_amp": m["force_local_amp"],
            }
        )
    io.save_table(csv, pd.DataFrame(rows))


def collect_metrics(metric_jsons: list[str | Path], csv: str | Path) -> None:
    """A study table from any set of runs: one row of the common metrics per case."""
    rows = studies.metric_rows([io.load_json(p) for p in metric_jsons])
    io.save_table(csv, pd.DataFrame(rows))
