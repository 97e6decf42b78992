"""Stage of rule `paper_values`: the derived numbers the paper's prose quotes that no other
result file holds (``paper/values.json`` of the results folder), computed with the config that
ran, so the paper types no number of ours.

* ``speed_sweep``: the speed of the largest 80 Hz F-rail acceleration and the predicted
  resonance speed (``analysis.studies.resonance_speeds``, eq. 10) nearest to it, within one
  sweep step;
* ``identified_bridge_lines``: the largest spectral lines of the identified set's model-A bridge
  acceleration after the upper low-pass, above the lower cut-off and in the local band, the
  module-passing rate v / pitch, and the mode of model A nearest the first line;
* ``reasons``: the aggregates the reasons of ``paper/differences.yaml`` quote (``reason_values``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..analysis.signals import amplitude_spectrum, band_peak, lowpass
from ..analysis.studies import resonance_speeds
from ..catalogue import PAPER, PAPER_LOWPASS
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
    """Largest lines of a run's bridge acceleration after the paper's upper low-pass
    (``catalogue.PAPER_LOWPASS``)."""
    run, meta = io.load_npz(sim_npz)
    low, high = PAPER_LOWPASS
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
    design_choice: str | None = None,
    physical_range: list[float] | None = None,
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
    values["reasons"] = reason_values(inputs, design_choice, physical_range)
    io.save_json(json, values)


def reason_values(
    inputs: dict[str, str], design_choice: str | None, physical_range: list[float] | None
) -> dict[str, Any]:
    """The aggregates the reasons of ``paper/differences.yaml`` quote
    (``report.placeholders``: ``{values.reasons.<key>...}``), from the inputs there are."""
    out: dict[str, Any] = {
        "rail_coupled_pair": rail_coupled_pair(inputs["modes_a"]),
        "dispersion": dispersion(inputs["modal"]),
    }
    if "design" in inputs and design_choice is not None:
        out["design"] = design_ranges(inputs["design"], design_choice)
    if "composite" in inputs and physical_range is not None:
        out["composite"] = composite_ranges(inputs["composite"], physical_range)
    return out


def _range(values: Any) -> dict[str, float]:
    v = np.asarray(values, dtype=float)
    return {"min": float(v.min()), "max": float(v.max())}


def design_ranges(design_csv: str | Path, choice: str) -> dict[str, Any]:
    """Per value of the design's categorical unknown ``choice`` (the load model): the number of
    stable samples and the range of every numeric column over them (the reasons' "no design
    point reaches")."""
    design = io.load_table(design_csv)
    design = design[design["stable"] == 1]
    numeric = [c for c in design.columns if c != choice and design[c].dtype.kind in "fiu"]
    return {
        str(value): {"n": int(len(rows)), **{c: _range(rows[c]) for c in numeric}}
        for value, rows in design.groupby(choice)
    }


def composite_ranges(csv: str | Path, physical_range: list[float]) -> dict[str, Any]:
    """The composite-action study over the physical bed stiffnesses: f1 of the rail model, its
    difference from the reference's, the drop of the rows against uz-only beds [%], and the
    smallest stiffness at which f1 is no longer below the reference's."""
    table = io.load_table(csv)
    k = table["bed_longitudinal_stiffness"]
    inside = table[(k >= physical_range[0]) & (k <= physical_range[1])]
    drops = {
        c: _range(-100.0 * inside[f"{c}_rel"])
        for c in ("bridge_defl_max", "bridge_acc80_max", "rail_acc80_max")
    }
    stiffer = table[table["f1_diff"] >= 0]["bed_longitudinal_stiffness"]
    return {
        "physical_range": [float(v) for v in physical_range],
        "f1": _range(inside["f1"]),
        "f1_diff": _range(inside["f1_diff"]),
        "drop_pct": drops,
        "a_ge_b_from": float(stiffer.min()) if len(stiffer) else None,
    }


def rail_coupled_pair(modes_csv: str | Path) -> dict[str, Any]:
    """The two global modes of the rail model with the largest share of kinetic energy in the
    F-rail (the pair a displacement criterion may call local)."""
    modes = io.load_table(modes_csv)
    pair = modes[modes["kind"] == "global"].nlargest(2, "rail_energy_share").sort_values("mode")
    return {
        "modes": [int(m) for m in pair["mode"]],
        "freq_hz": [float(f) for f in pair["freq_hz"]],
        "rail_share_pct": _range(100.0 * pair["rail_energy_share"]),
        "description": str(pair["description"].iloc[0]),
    }


def dispersion(modal_json: str | Path) -> dict[str, dict[str, float]]:
    """The curve f^2 = a + b kappa^4 (kappa = 2 pi / lambda, a beam on an elastic bed) through
    the modes nearest the longest and the shortest of the paper's wavelengths, for each one
    between (by its label in ``modal.json``): the curve at that wavelength, at the wavelength
    of the mode nearest it, and that mode's offset from the curve [%]."""
    local = io.load_json(modal_json)["local"]
    by_length = sorted(local, key=float)
    (f_s, l_s), (f_l, l_l) = ((local[k]["freq"], local[k]["wavelength"]) for k in
                              (by_length[0], by_length[-1]))  # fmt: skip
    k_s, k_l = (2 * np.pi / l_s) ** 4, (2 * np.pi / l_l) ** 4
    b = (f_s**2 - f_l**2) / (k_s - k_l)
    a = f_l**2 - b * k_l

    def curve(wavelength: float) -> float:
        return float(np.sqrt(a + b * (2 * np.pi / wavelength) ** 4))

    out = {}
    for label in by_length[1:-1]:
        on_mode = curve(local[label]["wavelength"])
        out[label] = {
            "at_target_hz": curve(float(label)),
            "at_mode_hz": on_mode,
            "mode_offset_pct": 100 * (local[label]["freq"] / on_mode - 1),
        }
    return out
