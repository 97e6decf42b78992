"""Data of the local-mode figures (Figs. 14-16): the local-mode study and the single-mode runs
in, the keyword arguments of ``plotting.panels`` out (see ``run_figures``)."""

from __future__ import annotations

from typing import Any

from ..analysis.signals import amplitude_spectrum
from .run_figures import ACC, ACC_AMP, Run, phases, time_step


def local_mode_accelerations(
    study_npz: Run, study_json: dict[str, Any], sim_a: Run, wavelengths: list[float]
) -> dict[str, Any]:
    """Fig. 14: F-rail acceleration carried by single local modes (low-passed in the study)."""
    arr, _ = study_npz
    info = list(study_json["wavelengths"].values())
    keys = [k for k, w in enumerate(study_json["wavelengths"]) if float(w) in wavelengths]
    cutoff = study_json["cutoff"]
    label = "λ = {wavelength:.2f} m"
    rows = [
        {
            "lines": [
                (
                    arr["t"],
                    arr[f"rail_acc_{k}"],
                    f"{label.format(**info[k])} ({info[k]['freq'][0]:.1f} Hz)",
                )
                for k in keys
            ],
            "ylabel": ACC,
            "phases": phases(sim_a),
            "xlabel": "time [s]",
            "title": "(a) mid-span F-rail acceleration of the local mode pair, "
            f"{cutoff:g} Hz low-pass",
        },
        {
            "lines": [
                (arr[f"spectrum_freq_{k}"], arr[f"spectrum_amp_{k}"], label.format(**info[k]))
                for k in keys
            ],
            "ylabel": ACC_AMP,
            "xlim": (0, cutoff),
            "xlabel": "frequency [Hz]",
            "title": "(b) frequency domain; dashed: v / λ (eq. 10)",
            "vlines": [
                (info[k]["excitation_freq"], f"{info[k]['excitation_freq']:.2f}") for k in keys
            ],
        },
    ]
    return {"rows": rows, "xlabel": "", "height": 2.4, "sharex": False}


def generalised_loads(study_npz: Run, study_json: dict[str, Any], sim_a: Run) -> dict[str, Any]:
    """Fig. 15: generalised loads of the local modes (low-passed in the study)."""
    arr, _ = study_npz
    rows = [
        {
            "lines": [(arr["t"], arr[f"load_{k}"], f"λ = {s['wavelength']:.2f} m")],
            "scale": 1e-3,
            "ylabel": "Q [kN kg$^{-1/2}$]",
            "phases": phases(sim_a),
            "legend_outside": True,
        }
        for k, s in enumerate(study_json["wavelengths"].values())
    ]
    rows[0]["title"] = (
        f"generalised load -Σ φ̄(x_j) f_j of one mode of each pair, {study_json['cutoff']:g} Hz "
        "low-pass"
    )
    return {"rows": rows, "xlabel": "time [s]", "height": 1.7, "phase_legend": True}


def single_mode_force(
    sims: list[Run], labels: list[str], study_json: dict[str, Any], cutoff: float, resolution: float
) -> dict[str, Any]:
    """Fig. 16: suspension force of runs that keep one local mode each (``labels``: their
    wavelengths [m]), spectra up to ``cutoff`` [Hz] with the kept local mode marked."""
    runs = dict(zip(labels, sims, strict=True))
    first = sims[0]
    f0, dt = first[1]["static_force"], time_step(first)
    local = {w: study_json["wavelengths"][f"{float(w):g}"]["freq"] for w in runs}
    rows = [
        {
            "lines": [(r["t"], r["force"][0], f"λ = {w} m") for w, (r, _) in runs.items()],
            "scale": 1e-3,
            "ylabel": "force [kN]",
            "phases": phases(first),
            "title": "(a) leading suspension force, global modes + one local mode pair",
            "xlabel": "time [s]",
        },
        {
            "lines": [
                (*amplitude_spectrum(r["force"][0], dt, resolution, baseline=f0), f"λ = {w} m")
                for w, (r, _) in runs.items()
            ],
            "ylabel": "amplitude [N]",
            "xlim": (0, cutoff),
            "logy": True,
            "ylim": (1e-2, None),
            "xlabel": "frequency [Hz]",
            "title": "(b) frequency domain; dashed: the kept local mode",
            "vlines": [(float(f[0]), f"{w} m") for w, f in local.items() if len(f)],
        },
    ]
    for r in rows:
        r["legend_outside"] = True
    return {"rows": rows, "xlabel": "", "height": 2.5, "sharex": False}
