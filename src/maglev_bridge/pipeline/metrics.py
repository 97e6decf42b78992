"""Stages of rules `metrics`, `modal_summary` and `local_study`: scalars of runs and bases."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..analysis import metrics
from ..analysis.modal_facts import summary
from ..catalogue import PAPER, PAPER_LOWPASS
from . import io
from .log import log


def metrics_stage(sim_npz: str | Path, metrics_cfg: dict[str, Any], json: str | Path) -> None:
    """Scalar metrics of one coupled run."""
    run, meta = io.load_npz(sim_npz)
    m = metrics.run_metrics(run, meta, metrics_cfg)
    for key in m["end_share_warnings"]:
        log.warning(
            "%s: %s = %.3g > metrics.ringing_limit %g: the record ends ringing, its spectral "
            "amplitudes are those of a cut record (config simulation.free_vibration)",
            m["case"], key, m[key], metrics_cfg["ringing_limit"],
        )  # fmt: skip
    io.save_json(json, m)


def modal_summary_stage(
    npz_a: str | Path, npz_b: str | Path, wavelengths: list[float], json: str | Path
) -> None:
    """Modal facts of Table 2 and Fig. 6 for the comparison."""
    (a, meta_a), (b, meta_b) = io.load_npz(npz_a), io.load_npz(npz_b)
    metas = zip(PAPER, (meta_a, meta_b), strict=True)
    counts = {m: meta["element_counts"]["total"] for m, meta in metas}
    io.save_json(json, summary(a, b, counts, wavelengths))


def local_study_stage(
    modal_npz: str | Path,
    sim_npz: str | Path,
    wavelengths: list[float],
    damping: dict[str, Any],
    metrics_cfg: dict[str, Any],
    npz: str | Path,
    json: str | Path,
) -> None:
    """Figs. 14-15: contributions and generalised loads of single local modes in a full run."""
    from ..analysis import local_study  # the track's shapes: not for a run's metrics job

    basis, _ = io.load_npz(modal_npz)
    run, meta = io.load_npz(sim_npz)
    arrays, summary = local_study.study(
        basis,
        run,
        meta,
        wavelengths,
        damping,
        PAPER_LOWPASS[0],
        metrics_cfg["spectrum_resolution"],
    )
    io.save_npz(npz, arrays, {"case": meta["case"], "wavelengths": wavelengths}, compress=False)
    io.save_json(json, summary)
