"""The causal analysis of Figs. 14-15: what single local F-rail modes contribute to a full run.

For a wavelength lambda the local mode pair (up/down-track combinations, ``classify.select_modes``)
contributes a_lambda(t) = -sum_pair phi_rail(mid) q''_m(t) to the mid-span F-rail acceleration
(downward positive). The generalised load of a mode is Q_m(t) = -sum_j phi_bar_m(x_j(t)) f_j(t)
(eq. 7's right-hand side), evaluated from the run's forces and magnet positions. When the uniform
train covers the span the positive and negative lobes of the sinusoidal mode cancel and Q is
smallest; entering and leaving, the load front moves over the lobes and Q oscillates at the
excitation frequency f = v / lambda (eq. 10).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..structure.classify import mode_pair, select_by_wavelength
from ..structure.shapes import line_shape
from ..structure.track import modal_track
from .passage import phase_masks
from .signals import amplitude_spectrum, band_peak, lowpass


def study(
    basis: dict[str, np.ndarray],
    run: dict[str, np.ndarray],
    meta: dict[str, Any],
    wavelengths: list[float],
    damping: dict[str, Any],
    cutoff: float,
    resolution: float,
) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """Histories (20 Hz low-passed) and a summary per wavelength; ``run`` keeps every mode."""
    t, nose = run["t"].astype(float), run["x_nose"].astype(float)
    dt = float(t[1] - t[0])
    kept = np.asarray(meta["modes"])
    speed = meta["speed"]
    masks = phase_masks(nose, meta["structure_length"], meta["train_length"])
    offsets = (
        np.asarray(meta["module_offsets"])[:, None] + np.asarray(meta["point_offsets"])[None, :]
    ).ravel()
    arrays: dict[str, np.ndarray] = {"t": t, "x_nose": nose}
    summary: dict[str, Any] = {"speed": speed, "cutoff": cutoff, "wavelengths": {}}
    force = run["force"].astype(float)
    for k, target in enumerate(wavelengths):
        pair = mode_pair(basis, select_by_wavelength(basis, [target])[0])
        cols = np.array([int(np.flatnonzero(kept == m)[0]) for m in pair])
        at = np.array([float(basis["output_x"])])
        phi_mid = line_shape(basis, "rail", int(basis["output_line"]), at, pair)[0]
        acc = lowpass(-(phi_mid @ run["qdd"][cols].astype(float)), dt, cutoff)
        track = modal_track(
            basis, pair[:1], damping, meta["magnet_length"], 0.01, meta["load_model"]
        )
        shapes = track.shapes_at(nose[:, None] + offsets[None, :])[..., 0]  # (n_t, n_pts)
        load = lowpass(-np.einsum("tj,jt->t", shapes, force), dt, cutoff)
        freq, amp = amplitude_spectrum(acc, dt, resolution, baseline=0.0)
        peak_f, peak_a = band_peak(freq, amp, (0.5, cutoff))
        wl = float(basis["wavelength"][pair[0]])
        summary["wavelengths"][f"{target:g}"] = {
            "modes": pair,
            "freq": basis["freq"][pair],
            "wavelength": wl,
            "excitation_freq_nominal": speed / target,
            "excitation_freq": speed / wl,
            "rail_acc_peak_freq": peak_f,
            "rail_acc_peak_amp": peak_a,
            **{f"rail_acc_max_{p}": float(np.abs(acc[mask]).max()) for p, mask in masks.items()},
            **{f"load_max_{p}": float(np.abs(load[mask]).max()) for p, mask in masks.items()},
        }
        arrays |= {
            f"rail_acc_{k}": acc,
            f"load_{k}": load,
            f"spectrum_freq_{k}": freq,
            f"spectrum_amp_{k}": amp,
        }
    return arrays, summary
