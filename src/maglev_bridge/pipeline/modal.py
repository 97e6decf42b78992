"""Stage of rule `modal`: FE model, modal basis and the mode table of one model variant."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..structure import modes
from ..structure.bridge import build
from ..structure.description import mesh as build_mesh
from . import io
from .log import log


def modal_stage(
    sections: dict[str, Any],
    modal_cfg: dict[str, Any],
    model: str,
    npz: str | Path,
    csv: str | Path,
) -> dict[str, Any]:
    """``variant_basis``, written: the basis and the mode table."""
    basis, meta = variant_basis(sections, modal_cfg, model)
    io.save_npz(npz, basis, meta)
    io.save_table(csv, mode_table(basis))
    return meta


def mode_table(basis: dict[str, np.ndarray]) -> pd.DataFrame:
    """One row per mode: frequency, kind, wavelength, rail energy share, description."""
    return pd.DataFrame(
        {
            "mode": np.arange(1, len(basis["freq"]) + 1),
            "freq_hz": basis["freq"],
            "kind": basis["kind"],
            "wavelength_m": basis["wavelength"],
            "rail_energy_share": basis["rail_share"],
            "description": basis["description"],
        }
    )


def variant_basis(
    sections: dict[str, Any], modal_cfg: dict[str, Any], model: str
) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """(basis, meta): a model variant built from its sections (``bridge.build``: model and
    structure entries, ``bridge``, ``track``), its modes extracted to ``f_max``."""
    t0 = time.perf_counter()
    structure = build(sections)
    mesh = build_mesh(structure)
    counts = mesh.element_counts()
    log.info(
        "model %s: %s elements (%s), %d nodes", model, counts["total"], counts, len(mesh.nodes)
    )
    try:
        share = modal_cfg["local_energy_share"]
        basis = modes.extract(mesh, modal_cfg["f_max"], share, structure.output)
    except modes.ModalError as e:
        raise modes.ModalError(
            f"model {model}: {e} (check the stiffnesses of the bridge and track sections and "
            "the variant's overrides)"
        ) from e
    seconds = time.perf_counter() - t0
    n_local = int(np.sum(basis["kind"] == "local"))
    log.info(
        "model %s: %d modes <= %.0f Hz (%d local) in %.2f s; f1 = %.3f Hz",
        model,
        len(basis["freq"]),
        modal_cfg["f_max"],
        n_local,
        seconds,
        basis["freq"][0],
    )
    meta = {
        "model": model,
        "element_counts": counts,
        "n_nodes": len(mesh.nodes),
        "n_free_dofs": int((~mesh.fixed).sum()),
        "f_max": modal_cfg["f_max"],
        "local_energy_share": modal_cfg["local_energy_share"],
        **sections,
    }
    return basis, meta
