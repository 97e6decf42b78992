"""Data of the figures drawn from modal bases (Figs. 5, 6, 13): loaded bases in, the keyword
arguments of the ``drawings`` functions out. A basis is ``(arrays, meta)`` of ``io.load_npz``."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..structure.classify import relative_rail_shape, select_by_wavelength

Basis = tuple[dict[str, np.ndarray], dict[str, Any]]


def fe_models(npz_a: Basis, npz_b: Basis) -> dict[str, Any]:
    """Fig. 5: the FE models A and B with their element counts."""
    named = {"Model A (train-track-bridge)": npz_a, "Model B (train-bridge)": npz_b}
    return {
        "models": {name: basis for name, (basis, _) in named.items()},
        "counts": {name: meta["element_counts"]["total"] for name, (_, meta) in named.items()},
    }


def modal_distribution(
    npz_a: Basis, reported: dict[str, dict[str, Any]], f_max: float, wavelengths: list[float]
) -> dict[str, Any]:
    """Fig. 6: every mode of model A below ``f_max`` [Hz], local modes labelled, the paper's
    local band shaded."""
    b, _ = npz_a
    return {
        "band": tuple(reported["local_band"]["value"]),
        "freq": b["freq"],
        "kind": b["kind"],
        "wavelength": b["wavelength"],
        "f_max": f_max,
        "label_wavelengths": tuple(wavelengths),
    }


def local_modes(npz_a: Basis, wavelengths: list[float]) -> dict[str, Any]:
    """Fig. 13: the local F-rail modes nearest to ``wavelengths`` [m], each on the track where
    it moves the rail most relative to its girder."""
    b, _ = npz_a
    shapes = []
    for m in select_by_wavelength(b, wavelengths):
        track = int(np.argmax(np.sum(relative_rail_shape(b, m) ** 2, axis=1)))
        shapes.append(
            {
                "rail": b["phi_rail_uz"][track, :, m],
                "girder": b["phi_girder_uz"][track, :, m],
                "freq": float(b["freq"][m]),
                "wavelength": float(b["wavelength"][m]),
            }
        )
    x_supports = np.unique(b["nodes"][b["springs"][:, 0], 0])
    return {
        "x_rail": b["x_rail"],
        "x_girder": b["x_girder"],
        "x_supports": x_supports,
        "shapes": shapes,
    }
