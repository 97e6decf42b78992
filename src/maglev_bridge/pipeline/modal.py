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
    """Build a model variant from its sections (``bridge.build``: model and structure entries,
    ``bridge``, ``track``), extract its modes to ``f_max``, write the basis and the mode
    table."""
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
    io.save_npz(npz, basis, meta)
    table = pd.DataFrame(
        {
            "mode": np.arange(1, len(basis["freq"]) + 1),
            "freq_hz": basis["freq"],
            "kind": basis["kind"],
            "wavelength_m": basis["wavelength"],
            "rail_energy_share": basis["rail_share"],
            "description": basis["description"],
        }
    )
    io.save_table(csv, table)
    return meta
