"""Stage of rule `paper_values`: the derived numbers the paper's prose quotes that no other
result file holds (``results/paper/values.json``), computed with the config that ran, so the
paper types no number of ours.

* ``speed_sweep``: the speed of the largest 80 Hz F-rail acceleration and the predicted
  resonance speed (``analysis.studies.resonance_speeds``, eq. 10) nearest to it, within one
  sweep step;
* ``identified_bridge_lines``: the largest spectral lines of the identified set's model-A bridge
  acceleration after the upper low-pass, above the lower cut-off and in the local band, the
  module-passing rate v / pitch, and the mode of model A nearest the first line.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..analysis.signals import amplitude_spectrum, band_peak, lowpass
from ..analysis.studies import resonance_speeds
from ..catalogue import PAPER
from . import io


def speed_sweep_values(
    sweep_csv: str | Path, modal_json: str | Path, pitch: float, spacing: float, step_kmh: float
) -> dict[str, Any]:
    """Worst speed of the F-rail's 80 Hz acceleration (model A) and the nearest resonance."""
    sweep = io.load_table(sweep_csv)
    a = sweep[sweep["model"] == PAPER.track].set_index("speed_kmh")
    worst = float(a["rail_acc80_max"].idxmax())
    modal = io.load_json(modal_json)
    local = float(np.median([v["freq"] for v in modal["local"].values()]))
    marks = resonance_speeds(
        modal["f1_A"], pitch, local, spacing, (worst - step_kmh, worst + step_kmh)
    )
    near = min(marks, key=lambda m: abs(m[0] - worst)) if marks else None
    return {
        "worst_speed_kmh": worst,
        "window_kmh": step_kmh,
        "nearest_resonance": None if near is None else {"speed_kmh": near[0], "label": near[1]},
    }


def bridge_lines(
    sim_npz: str | Path, modes_csv: str | Path, metrics_cfg: dict[str, Any], pitch: float
) -> dict[str, Any]:
    """Largest lines of a run's bridge acceleration after the upper low-pass."""
    run, meta = io.load_npz(sim_npz)
    low, high = metrics_cfg["lowpass"]
    dt = float(run["t"][1] - run["t"][0])
    freq, amp = amplitude_spectrum(
        lowpass(run["bridge_acc"].astype(float), dt, high), dt, metrics_cfg["spectrum_resolution"]
    )
    f_top, a_top = band_peak(freq, amp, (low, high))
    f_loc, a_loc = band_peak(freq, amp, tuple(metrics_cfg["acc_bands"]["local"]))
    modes = io.load_table(modes_csv)
    nearest = modes.iloc[int((modes["freq_hz"] - f_top).abs().argmin())]
    return {
        "band": [low, high],
        "top": {"freq": f_top, "amplitude": a_top},
        "local": {"freq": f_loc, "amplitude": a_loc},
        "module_rate": meta["speed"] / pitch,
        "nearest_mode": {
            "mode": int(nearest["mode"]),
            "freq_hz": float(nearest["freq_hz"]),
            "description": str(nearest["description"]),
            "rail_energy_share": float(nearest["rail_energy_share"]),
        },
    }


def paper_values_stage(
    inputs: dict[str, str],
    metrics_cfg: dict[str, Any],
    module_pitch: float,
    support_spacing: float,
    sweep_step_kmh: float | None,
    json: str | Path,
) -> None:
    """``values.json`` from the inputs the config has (a study or identified set absent:
    its entry absent)."""
    values: dict[str, Any] = {}
    if "sweep" in inputs:
        values["speed_sweep"] = speed_sweep_values(
            inputs["sweep"], inputs["modal"], module_pitch, support_spacing, sweep_step_kmh
        )
    if "sim_id" in inputs:
        values["identified_bridge_lines"] = bridge_lines(
            inputs["sim_id"], inputs["modes_a"], metrics_cfg, module_pitch
        )
    io.save_json(json, values)
