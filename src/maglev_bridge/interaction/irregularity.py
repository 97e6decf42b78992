"""Random vertical guideway irregularity from a PSD (spectral representation, seeded).

PSD: the FRA vertical-profile spectrum S(Omega) = k A_v Omega_c^2 / (Omega^2 (Omega^2 +
Omega_c^2)) [m^2/(rad/m)], Omega in rad/m (US Federal Railroad Administration; Fries & Coffey
1990), which Yau (2009), cited by the paper, used for maglev guideways. One-sided convention:
variance = int S dOmega. The profile r(x) = sum_k sqrt(2 S(Omega_k) dOmega) cos(Omega_k x +
phi_k) over the wavelength band, with jittered Omega_k and random phases from ``seed`` (Shinozuka
& Deodatis 1991). Averaged over a magnet of length l each wave is scaled by sinc(Omega l / 2)
exactly. A cosine taper from zero over the first ``taper`` metres ahead of the train's start lets
the train start in equilibrium.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def fra_psd(omega: np.ndarray, A_v: float, Omega_c: float, k: float) -> np.ndarray:
    """FRA vertical profile PSD [m^2/(rad/m)] at spatial frequencies omega [rad/m]."""
    return k * A_v * Omega_c**2 / (omega**2 * (omega**2 + Omega_c**2))


def magnet_profile(
    x: np.ndarray, cfg: dict[str, Any], seed: int, magnet_length: float, start: float
) -> np.ndarray:
    """Magnet-averaged irregularity [m] (upward positive) at positions x [m]; zero before
    ``start`` and tapered in over ``cfg['taper']``."""
    rng = np.random.default_rng(seed)
    lo, hi = (2 * np.pi / w for w in sorted(cfg["wavelengths"], reverse=True))
    n = cfg["n_waves"]
    d_omega = (hi - lo) / n
    omega = lo + (np.arange(n) + rng.uniform(0, 1, n)) * d_omega
    phase = rng.uniform(0, 2 * np.pi, n)
    amp = np.sqrt(2 * fra_psd(omega, **cfg["psd"]) * d_omega)
    amp *= np.sinc(omega * magnet_length / (2 * np.pi))  # np.sinc(u) = sin(pi u) / (pi u)
    r = np.zeros_like(x, dtype=float)
    for chunk in np.array_split(np.arange(n), max(1, n // 200)):  # bounded memory
        r += (amp[chunk] * np.cos(np.outer(x, omega[chunk]) + phase[chunk])).sum(axis=1)
    ramp = np.clip((x - start) / cfg["taper"], 0.0, 1.0)
    return r * 0.5 * (1 - np.cos(np.pi * ramp))


def rms(cfg: dict[str, Any]) -> float:
    """Standard deviation [m] of the unfiltered profile in the wavelength band (PSD integral)."""
    lo, hi = (2 * np.pi / w for w in sorted(cfg["wavelengths"], reverse=True))
    omega = np.linspace(lo, hi, 20001)
    return float(np.sqrt(np.trapezoid(fra_psd(omega, **cfg["psd"]), omega)))
