"""Stages of the study rules: speed sweep, random irregularity, track parameters, structures
against speed, any set."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..analysis import studies
from ..catalogue import KINDS
from ..structure.bridge import build, with_track
from ..structure.description import mesh
from ..structure.static import uniform_line_load
from ..vehicle.train import build_train
from . import io
from .config import key_unit
from .log import log


def static_deflection(sections: dict[str, Any], q: float) -> float:
    """Static deflection [m] at a model's output point under a uniform load ``q`` [N/m] over
    its loaded line (the F-rail, or the girder without one); ``sections`` as
    ``structure.bridge.model_sections``."""
    structure = build(sections)
    line, x = structure.output
    loaded = f"rail_{line}" if with_track(sections["model"]) else f"girder_{line}"
    return uniform_line_load(mesh(structure), loaded, q, x)[f"girder_{line}"]


def sweep_table(
    metric_jsons: list[str | Path], models: dict[str, dict[str, Any]], train_cfg: dict[str, Any]
) -> pd.DataFrame:
    """Responses per model and speed, with the dynamic amplification factor DAF = max dynamic
    / static deflection at the output point under the uniform train load (``models``: the
    ``model_sections`` of each model)."""
    train = build_train(train_cfg)
    q = 4 * train.static_force / train.module_pitch
    static = {name: static_deflection(s, q) for name, s in models.items()}
    rows = studies.metric_rows([io.load_json(p) for p in metric_jsons])
    table = pd.DataFrame(rows).sort_values(["model", "speed_kmh"], key=_model_order(models))
    table.insert(4, "static_defl", table["model"].map(static))
    table.insert(5, "daf", table["bridge_defl_max"] / table["static_defl"])
    return table


def _model_order(models: dict[str, Any]):
    """Sort key: models in the study's order, speeds ascending."""
    order = {m: k for k, m in enumerate(models)}
    return lambda col: col.map(order) if col.name == "model" else col


def sweep_stage(
    metric_jsons: list[str | Path],
    models: dict[str, dict[str, Any]],
    train_cfg: dict[str, Any],
    csv: str | Path,
) -> None:
    """Models against speed (kind ``sweep``, e.g. study ``viaduct``): ``sweep_table`` plus the
    number and first length of each structure's spans and its F-rail's ends (empty without
    one)."""
    table = sweep_table(metric_jsons, models, train_cfg)
    spans = {m: s["structure"]["spans"] for m, s in models.items()}
    ends = {m: s["track"]["rail_ends"] if "track" in s else "" for m, s in models.items()}
    table.insert(3, "n_spans", table["model"].map(lambda m: len(spans[m])))
    table.insert(4, "span_m", table["model"].map(lambda m: spans[m][0]))
    table.insert(5, "rail_ends", table["model"].map(ends))
    io.save_table(csv, table)
    log.info("models against speed: %d runs of %s", len(table), ", ".join(models))


def speed_sweep_stage(
    metric_jsons: list[str | Path],
    modal_json: str | Path,
    models: dict[str, dict[str, Any]],
    track: dict[str, Any],
    train_cfg: dict[str, Any],
    csv: str | Path,
) -> dict[str, Any]:
    """Speed sweep: ``sweep_table``, and the resonance speeds of eq. (10) in its range."""
    train = build_train(train_cfg)
    table = sweep_table(metric_jsons, models, train_cfg)
    static = dict(zip(table["model"], table["static_defl"], strict=True))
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


def composite_stage(
    variants: list[dict[str, Any]],
    modal_npzs: list[str | Path],
    metric_jsons: list[str | Path],
    reference_modal: str | Path,
    csv: str | Path,
) -> None:
    """Composite-action study: per longitudinal bed stiffness, f1 of the model against the
    reference's (``f1_diff``), the lowest local and axial modes and the runs' rows, each also
    relative to the variant with uz-only beds where the study has one."""
    f1_ref = float(io.load_npz(reference_modal)[0]["freq"][0])
    rows = []
    for spec, npz, js in zip(variants, modal_npzs, metric_jsons, strict=True):
        basis, _ = io.load_npz(npz)
        f, kind = basis["freq"], basis["kind"]
        m = io.load_json(js)
        local, axial = f[kind == "local"], f[kind == "axial"]
        rows.append(
            {
                **spec,
                "f1": f[0],
                "f1_reference": f1_ref,
                "f1_diff": f[0] - f1_ref,
                "local_min_hz": local.min(),
                "n_local_below_100": int((local < 100.0).sum()),
                "axial_min_hz": axial.min() if len(axial) else np.nan,
                **{k: m[k] for k in COMPOSITE_ROWS},
            }
        )
    table = pd.DataFrame(rows)
    plain = table[table["bed_longitudinal_stiffness"] == 0]
    for k in COMPOSITE_ROWS:
        table[f"{k}_rel"] = table[k] / plain[k].iloc[0] - 1 if len(plain) else np.nan
    io.save_table(csv, table)
    log.info(
        "composite action: f1 - f1_reference from %+.4f to %+.4f Hz over %d stiffnesses",
        table["f1_diff"].min(),
        table["f1_diff"].max(),
        len(table),
    )


COMPOSITE_ROWS = ("bridge_defl_max", "bridge_acc80_max", "rail_acc80_max", "force_std")


def collect_metrics(metric_jsons: list[str | Path], csv: str | Path) -> None:
    """A study table from any set of runs: one row of the common metrics per case."""
    rows = studies.metric_rows([io.load_json(p) for p in metric_jsons])
    io.save_table(csv, pd.DataFrame(rows))


def sweep_axes_stage(
    metric_jsons: list[str | Path], axes: dict[str, dict[str, Any]], csv: str | Path
) -> dict[str, Any]:
    """Table of a sweep of config ``sweeps`` (``cases.sweep_table_axes``): per case its swept
    values (model, speed, vehicle, parameter) then the study columns; the figure's params (the
    swept columns, the parameter's unit from the config schema)."""
    rows = studies.metric_rows([io.load_json(p) for p in metric_jsons])
    table = pd.DataFrame([axes[r["case"]] | r | axes[r["case"]] for r in rows])
    first = ["case", *next(iter(axes.values()))]
    table = table[first + [c for c in table.columns if c not in first]]
    io.save_table(csv, table)
    swept = [c for c in first if c not in ("case", "model", "speed_kmh")]
    log.info("sweep: %d runs over %s", len(table), ", ".join(["model", "speed_kmh", *swept]))
    return {"swept": swept, "units": {k: key_unit(k) for k in swept if k != "vehicle"}}


def study_stage(
    kind: str, inputs: dict[str, Any], params: dict[str, Any], csv: str | Path
) -> dict[str, Any]:
    """The table of a study of ``kind`` (``catalogue.KINDS``) from its rule's inputs and
    params, and the extra params of its figure."""
    if kind == "speed_sweep":
        info = speed_sweep_stage(
            inputs["metrics"], inputs["modal"], params["models"], params["track"],
            params["train"], csv,
        )  # fmt: skip
        return {"marks": info["resonance"]}
    if kind == "sweep":
        sweep_stage(inputs["metrics"], params["models"], params["train"], csv)
    elif kind == "irregularity":
        irregularity_stage(inputs["metrics"], csv)
    elif kind == "track_parameters":
        track_parameter_stage(params["variants"], inputs["modal"], inputs["metrics"], csv)
    elif kind == "composite":
        composite_stage(
            params["variants"], inputs["modal"], inputs["metrics"],
            inputs["reference_modal"], csv,
        )  # fmt: skip
        return {"physical_range": params["physical_range"]}
    else:
        raise ValueError(f"study kind {kind!r} is unknown (known: {list(KINDS)})")
    return {}
