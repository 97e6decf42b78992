"""Stages of rules `kernel` and `simulate`: compile the coupled loop once, then one coupled run
per job (imports only what the run needs)."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from ..interaction.runner import run_case
from ..interaction.state import SINGLE
from . import io
from .log import log


def simulate_stage(
    name: str,
    case: dict[str, Any],
    modal_npz: str | Path,
    sections: dict[str, dict[str, Any]],
    npz: str | Path,
) -> dict[str, Any]:
    """Coupled run of one case (``runner.run_case``), written to ``npz``; an unstable or failed
    run writes nothing."""
    result, meta = case_run(*io.load_npz(modal_npz), case, sections, name)
    io.save_npz(npz, result.arrays(), meta, compress=False, single=SINGLE)
    return meta


def case_run(
    basis: dict[str, Any],
    basis_meta: dict[str, Any],
    case: dict[str, Any],
    sections: dict[str, dict[str, Any]],
    name: str,
):
    """(histories, meta) of one coupled run on ``basis`` (``runner.run_case``), the meta
    naming the basis' mesh: what rule simulate writes and ``maglev-bridge run`` shows."""
    history, meta = run_case(basis, case, sections, name)
    return history, meta | {"mesh": basis_meta.get("element_counts")}


def compile_stage(sections: dict[str, dict[str, Any]], marker: str | Path) -> float:
    """Compile the coupled loop (``coupling.warm_up``) into numba's cache before the runs of a
    fresh DAG, so that concurrent jobs load it instead of each compiling it; writes the time."""
    from ..interaction.coupling import warm_up
    from ..vehicle.control import build_controller
    from ..vehicle.train import build_train

    t0 = time.perf_counter()
    train = build_train(sections["train"])
    ctrl = build_controller(sections["electromagnet"], sections["controller"], train.static_force)
    warm_up(train, ctrl, sections["simulation"])
    seconds = time.perf_counter() - t0
    log.info("coupled loop compiled or loaded from the numba cache in %.2f s", seconds)
    Path(marker).parent.mkdir(parents=True, exist_ok=True)
    Path(marker).write_text("coupled loop compiled into numba's cache\n")  # no timing: same bytes
    return seconds
