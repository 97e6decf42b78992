"""Modal facts the paper reports: the rows of Table 2 and the scalars of Fig. 6 and Sec. 3."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..catalogue import PAPER
from ..structure.classify import select_by_wavelength


def table2_rows(
    basis_a: dict[str, np.ndarray], basis_b: dict[str, np.ndarray], wavelengths: list[float]
) -> list[dict[str, Any]]:
    """Table 2 rebuilt: three lowest overall modes of A and B, then the local modes of A
    nearest to ``wavelengths`` (ascending frequency)."""
    rows = []
    for model, basis in zip(PAPER, (basis_a, basis_b), strict=True):
        for m in np.flatnonzero(basis["kind"] == "global")[:3]:
            rows.append(
                {
                    "model": model,
                    "mode_type": "overall",
                    "mode": int(m) + 1,
                    "description": str(basis["description"][m]),
                    "freq_hz": float(basis["freq"][m]),
                    "wavelength_m": np.nan,
                }
            )
    for m in sorted(select_by_wavelength(basis_a, wavelengths)):
        rows.append(
            {
                "model": PAPER.track,
                "mode_type": "local F-rail",
                "mode": int(m) + 1,
                "description": str(basis_a["description"][m]),
                "freq_hz": float(basis_a["freq"][m]),
                "wavelength_m": float(basis_a["wavelength"][m]),
            }
        )
    return rows


def summary(
    basis_a: dict[str, np.ndarray],
    basis_b: dict[str, np.ndarray],
    counts: dict[str, int],
    wavelengths: list[float],
    band_below: float = 100.0,
) -> dict[str, Any]:
    """Scalar modal facts the paper reports (Table 2, Fig. 6), for the comparison."""
    local = basis_a["kind"] == "local"
    f_local = basis_a["freq"][local & (basis_a["freq"] < band_below)]
    globals_a = basis_a["freq"][basis_a["kind"] == "global"]
    return {
        "f1_A": float(basis_a["freq"][0]),
        "f1_B": float(basis_b["freq"][0]),
        "elements_A": counts[PAPER.track],
        "elements_B": counts[PAPER.no_track],
        "first_local": float(f_local.min()),
        "local_band": [float(f_local.min()), float(f_local.max())],
        "n_local_below": int(len(f_local)),
        "band_below": band_below,
        "global_in_55_75": [float(f) for f in globals_a if 55.0 <= f <= 75.0],
        "local": {
            f"{wl:g}": {
                "freq": float(basis_a["freq"][m]),
                "wavelength": float(basis_a["wavelength"][m]),
            }
            for wl, m in zip(wavelengths, select_by_wavelength(basis_a, wavelengths), strict=True)
        },
    }
