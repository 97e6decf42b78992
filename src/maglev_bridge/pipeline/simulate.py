"""Stage of rule `simulate`: one coupled run (imports only what the run needs)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..interaction.runner import run_case
from ..interaction.state import SINGLE
from . import io


def simulate_stage(
    name: str,
    case: dict[str, Any],
    modal_npz: str | Path,
    sections: dict[str, dict[str, Any]],
    npz: str | Path,
) -> dict[str, Any]:
    """Coupled run of one case (``runner.run_case``), written to ``npz``; an unstable or failed
    run writes nothing."""
    basis, basis_meta = io.load_npz(modal_npz)
    result, meta = run_case(basis, case, sections, name)
    meta["mesh"] = basis_meta.get("element_counts")
    io.save_npz(npz, result.arrays(), meta, compress=False, single=SINGLE)
    return meta
