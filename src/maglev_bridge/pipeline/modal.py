"""Stage of rule `modal`: FE model, modal basis and the mode table of one model variant."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..structure import modes
from ..structure.bridge import build, imported, with_track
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
    structure entries, ``bridge``, ``track``), its modes extracted to ``f_max``; or, for a
    model entry with ``basis``, the modes up to ``f_max`` of that file (``modal_files``)."""
    if imported(sections["model"]):
        return imported_basis(sections["model"], modal_cfg, model)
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
        **{k: v for k, v in sections.items() if k != "model"},
        "model": model,  # the variant's name (its entry, as an imported basis keeps it, below)
        "model_entry": sections["model"],
        "element_counts": counts,
        "n_nodes": len(mesh.nodes),
        "n_free_dofs": int((~mesh.fixed).sum()),
        "f_max": modal_cfg["f_max"],
        "local_energy_share": modal_cfg["local_energy_share"],
    }
    return basis, meta


PER_MODE = (
    "freq",
    "modal_mass",
    "kind",
    "wavelength",
    "rail_share",
    "diaphragm_share",
    "axial_share",
    "description",
    "phi_girder_uz",
    "phi_girder_ry",
    "phi_rail_uz",
    "phi_rail_ry",
    "spring_delta",
)  # arrays of a basis with modes on the last axis


def imported_basis(
    entry: dict[str, Any], modal_cfg: dict[str, Any], model: str
) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """(basis, meta) of a model entry naming an imported basis: its modes up to ``f_max``;
    a track option that the file contradicts (``f_rail`` without rail lines or fastener
    springs, ``none`` with rail lines) or an ``f_max`` below its first mode is refused, and a
    file that ends below ``f_max`` is logged as a warning (meta ``highest_mode_hz``)."""
    from .modal_files import BasisFileError, read

    basis = read(entry["basis"], entry["output"], entry["length"])
    has_rail = basis["phi_rail_uz"].size > 0
    if with_track(entry) != has_rail:
        raise BasisFileError(
            f"config key 'models.{model}.track': {entry['track']!r}, but {entry['basis']} has "
            f"{'rail lines' if has_rail else 'no rail line'}"
        )
    if has_rail and not basis["springs"].size:
        raise BasisFileError(
            f"{entry['basis']}: an F-rail basis needs its fastener springs (springs.csv, or the "
            "UFF groups 'springs upper' / 'springs lower') for track.fastener_damping"
        )
    keep, top = basis["freq"] <= modal_cfg["f_max"], float(basis["freq"].max())
    if not keep.any():
        raise BasisFileError(
            f"config key 'modal.f_max': {modal_cfg['f_max']:g} Hz is below the lowest mode of "
            f"{entry['basis']} ({basis['freq'][0]:.2f} Hz): no mode to keep (allowed range "
            f"[{basis['freq'][0]:.2f}, 1000])"
        )
    if top < modal_cfg["f_max"]:
        log.warning(
            "model %s: %s ends at %.2f Hz, below modal.f_max = %g Hz: its runs have no modes "
            "between the two",
            model,
            entry["basis"],
            top,
            modal_cfg["f_max"],
        )
    basis = basis | {k: basis[k][..., keep] for k in PER_MODE}
    log.info(
        "model %s: %d imported modes <= %.0f Hz from %s; f1 = %.3f Hz",
        model, int(keep.sum()), modal_cfg["f_max"], entry["basis"], basis["freq"][0],
    )  # fmt: skip
    meta = {"model": model, "element_counts": {"total": 0}, "n_nodes": len(basis["nodes"]),
            "imported": entry["basis"], "f_max": modal_cfg["f_max"], "highest_mode_hz": top,
            "model_entry": entry,
            "local_energy_share": modal_cfg["local_energy_share"]}  # fmt: skip
    return basis, meta
