"""Scalar metrics of a coupled run (SI), as the paper reads its figures.

Conventions: deflections and accelerations are mid-span, downward positive; "max" is the
largest value (deflection) or the largest magnitude (acceleration) over the record;
accelerations are zero-phase low-passed at each cut-off of ``lowpass`` first
(``signals.lowpass``). Spectra are single-sided amplitudes, zero-padded to ``resolution`` about
a baseline: 0 for accelerations, the rated value for force and gap
(``signals.amplitude_spectrum``), up to the highest line a band summary reads (top band edge
plus the side-band width). The suspension force and gap of the figures and fluctuation
statistics are those of the leading force point (module 1, magnet 1); the statistics over all
points are given as well. A "distinct" spectral peak in a band is one whose height is at least
``prominence`` times the median level of the neighbouring bands. The spectra assume a record
that ends at rest; ``*_end_share`` measures how far it is from that (``signals.end_share`` over
the last period of the peak in the channel's lowest band), and ``end_share_warnings`` names
those above ``ringing_limit``: their spectral amplitudes hold for this record length only
(config simulation.free_vibration). Every key is a row of ``quantities`` (unit, sign, meaning);
``run_metrics`` refuses one it does not declare.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import quantities
from .signals import amplitude_spectrum, band_peak, end_share, lowpass


def _prominence(
    freq: np.ndarray, amp: np.ndarray, band: tuple[float, float], width: float
) -> float:
    """Peak in ``band`` over the median of the two neighbouring bands of ``width`` [Hz]."""
    _, top = band_peak(freq, amp, band)
    side = ((freq >= band[0] - width) & (freq < band[0])) | (
        (freq > band[1]) & (freq <= band[1] + width)
    )
    floor = float(np.median(amp[side]))
    return top / floor if floor > 0 else float("inf")


def spectrum_summary(
    freq: np.ndarray, amp: np.ndarray, bands: dict[str, list[float]], side_width: float
) -> dict[str, float]:
    """Peak frequency, amplitude and prominence in each named band."""
    out = {}
    for name, band in bands.items():
        f, a = band_peak(freq, amp, tuple(band))
        out |= {
            f"{name}_freq": f,
            f"{name}_amp": a,
            f"{name}_prominence": _prominence(freq, amp, tuple(band), side_width),
        }
    return out


def ringing(
    x: np.ndarray, dt: float, freq: np.ndarray, amp: np.ndarray,
    bands: dict[str, list[float]], baseline: float = 0.0,
) -> float:  # fmt: skip
    """``signals.end_share`` of ``x`` over one period of its spectrum's peak in the lowest of
    ``bands`` (the whole record when that peak is at 0 Hz)."""
    lowest = min(bands.values(), key=lambda b: b[0])
    f_peak, _ = band_peak(freq, amp, (lowest[0], lowest[1]))
    return end_share(x, dt, 1.0 / f_peak if f_peak > 0 else np.inf, baseline)


def run_metrics(
    run: dict[str, np.ndarray], meta: dict[str, Any], cfg: dict[str, Any]
) -> dict[str, Any]:
    """All scalar metrics of one run; ``cfg`` is the config's ``metrics`` section."""
    dt = float(run["t"][1] - run["t"][0])
    res, width = cfg["spectrum_resolution"], cfg["side_band_width"]
    bands = [*cfg["acc_bands"].values(), *cfg["force_bands"].values()]
    f_max = max(b[1] for b in bands) + width  # the highest line a band summary reads
    out: dict[str, Any] = {
        "case": meta["case"],
        "model": meta["model"],
        "speed": meta["speed"],
        "dt": dt,
    }
    lines = ["bridge", "rail"] if "rail_disp" in run else ["bridge"]
    for line in lines:
        disp, acc = run[f"{line}_disp"].astype(float), run[f"{line}_acc"].astype(float)
        out[f"{line}_defl_max"] = float(disp.max())
        for fc in cfg["lowpass"]:
            out[f"{line}_acc{fc:g}_max"] = float(np.abs(lowpass(acc, dt, fc)).max())
        freq, amp = amplitude_spectrum(acc, dt, res, baseline=0.0, f_max=f_max)
        out |= {
            f"{line}_acc_{k}": v
            for k, v in spectrum_summary(freq, amp, cfg["acc_bands"], width).items()
        }
        out[f"{line}_acc_end_share"] = ringing(acc, dt, freq, amp, cfg["acc_bands"])
    if "rail_disp" in run:
        local = run["rail_disp"].astype(float) - run["bridge_disp"].astype(float)
        out["rail_local_defl_max"] = float(local.max())
        out["rail_local_share"] = out["rail_local_defl_max"] / out["rail_defl_max"]
    f0, c0 = meta["static_force"], meta["c0"]
    force, gap = run["force"].astype(float), run["gap"].astype(float)
    front = int(np.argmax(meta["point_offsets"]))  # row 0 is the leading module's rear pair
    out |= {
        "force_std": float(force[0].std()),
        "gap_std": float(gap[0].std()),
        "force_range": float(np.ptp(force[0])),
        "gap_range": float(np.ptp(gap[0])),
        "force_std_front": float(force[front].std()),
        "gap_std_front": float(gap[front].std()),
        "force_range_front": float(np.ptp(force[front])),
        "gap_range_front": float(np.ptp(gap[front])),
        "force_std_all": float(force.std()),
        "gap_std_all": float(gap.std()),
        "force_mean": float(force.mean()),
        "gap_mean": float(gap.mean()),
        "force_rated": f0,
        "gap_rated": c0,
    }
    freq, amp = amplitude_spectrum(force[0], dt, res, baseline=f0, f_max=f_max)
    out |= {
        f"force_{k}": v for k, v in spectrum_summary(freq, amp, cfg["force_bands"], width).items()
    }
    out["force_end_share"] = ringing(force[0], dt, freq, amp, cfg["force_bands"], f0)
    out["end_share_warnings"] = [
        k for k in sorted(out) if k.endswith("_end_share") and out[k] > cfg["ringing_limit"]
    ]
    declared = quantities.run_keys(lines, cfg)
    if sorted(out) != sorted(declared):
        extra, missing = sorted(set(out) - set(declared)), sorted(set(declared) - set(out))
        raise ValueError(f"run metrics not declared in maglev_bridge.quantities.RUN: {extra}; "
                         f"declared but not computed: {missing}")  # fmt: skip
    return out
