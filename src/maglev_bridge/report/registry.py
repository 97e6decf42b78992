"""Every figure by name: its file stem, its data function and its plot function.

The figure rules of the workflow are named after the keys; ``results/figures/{stem}.{png,pdf}``
is drawn as ``plot(**data(**loaded inputs, **params))`` (``pipeline.figures.figure_stage``).
Rule ``all`` builds the figures of the groups its config asks for, and the Snakefile reads the
stems from here. Functions are named as ``module.function`` within ``report`` and imported
only when a figure is drawn, so reading the registry (every Snakemake start) costs nothing.
A new figure is one entry here, its data function and one rule; a study's figure is named by
its entry of ``maglev_bridge.catalogue.STUDIES`` (group ``study``, named after its rule).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial
from typing import Any

from ..catalogue import STUDIES


@dataclass(frozen=True)
class FigureSpec:
    """One figure: ``data`` turns loaded results and params into ``plot``'s keyword arguments;
    ``fixed`` are keyword arguments of ``data`` that the figure itself sets; ``group`` says
    which targets it belongs to (paper, identified, study, uq); ``caption`` is what the paper
    and the Snakemake report say under it."""

    stem: str
    data: str
    plot: str = "plotting.panels"
    group: str = "paper"
    fixed: tuple[tuple[str, Any], ...] = ()
    caption: str = ""

    def modules(self) -> list[str]:
        """The ``report`` modules (file stems) that hold its data and plot functions."""
        return sorted({name.rsplit(".", 1)[0] for name in (self.data, self.plot)})

    def functions(self) -> tuple[Callable[..., dict[str, Any]], Callable[..., Any]]:
        """(data, plot), imported."""
        data, plot = (_resolve(name) for name in (self.data, self.plot))
        return partial(data, **dict(self.fixed)), plot


def _resolve(name: str) -> Callable[..., Any]:
    module, function = name.rsplit(".", 1)
    return getattr(importlib.import_module(f"{__package__}.{module}"), function)


FIGURES: dict[str, FigureSpec] = {
    "fig05": FigureSpec("fig05_fe_models", "model_figures.fe_models", "drawings.fe_models"),
    "fig06": FigureSpec(
        "fig06_modal_distribution",
        "model_figures.modal_distribution",
        "drawings.modal_distribution",
    ),
    "fig07": FigureSpec("fig07_deflections", "run_figures.deflections"),
    "fig08": FigureSpec("fig08_rail_local_deflection", "run_figures.rail_local_deflection"),
    "fig09": FigureSpec("fig09_accelerations_20hz", "run_figures.accelerations"),
    "fig10": FigureSpec("fig10_accelerations_80hz", "run_figures.accelerations"),
    "fig11": FigureSpec(
        "fig11_force_gap", "run_figures.force_gap", fixed=(("labels", ("model A", "model B")),)
    ),
    "fig11_rail_ends": FigureSpec(
        "fig11_force_gap_rail_ends",
        "run_figures.force_gap",
        fixed=(("labels", ("A, free rail ends", "A, continuous rail")),),
    ),
    "fig12": FigureSpec("fig12_force_spectra", "run_figures.force_spectra"),
    "fig13": FigureSpec(
        "fig13_local_modes", "model_figures.local_modes", "drawings.local_mode_shapes"
    ),
    "fig14": FigureSpec("fig14_local_mode_accelerations", "local_figures.local_mode_accelerations"),
    "fig15": FigureSpec("fig15_generalised_loads", "local_figures.generalised_loads"),
    "fig16": FigureSpec("fig16_single_mode_force", "local_figures.single_mode_force"),
    "fig10_identified": FigureSpec(
        "fig10_accelerations_80hz_identified", "run_figures.accelerations", group="identified"
    ),
    "fig12_identified": FigureSpec(
        "fig12_force_spectra_identified", "run_figures.force_spectra", group="identified"
    ),
    "uq_forest": FigureSpec("uq_forest", "study_figures.uq_forest", "plotting.forest", "uq"),
    # a sweep of config `sweeps` (rule sweep): its responses against its swept value
    "sweep": FigureSpec(
        "",
        "study_figures.sweep",
        group="any",
        caption="A sweep of config "
        "sweeps: its responses against the swept value (the parameter, else the "
        "speed), one line per model and vehicle.",
    ),
    # any study table as bars per case: a rule sets params figure="case_chart", columns, scales
    "case_chart": FigureSpec("", "study_figures.case_chart", "plotting.case_bars", "any"),
}
CAPTIONS = {  # what each figure shows, as the paper and the Snakemake report caption it
    "fig05": "Fig. 5. FE models: A, the twin box girders with the F-rail track, and B, without it.",
    "fig06": "Fig. 6. Modal distribution of model A.",
    "fig07": "Fig. 7. Mid-span dynamic deflections of the F-rail and the bridges.",
    "fig08": "Fig. 8. Local deflection of the F-rail (F-rail minus girder).",
    "fig09": "Fig. 9. Accelerations after a 20 Hz low-pass and their spectra.",
    "fig10": "Fig. 10. Accelerations after an 80 Hz low-pass and their spectra.",
    "fig11": "Fig. 11. Suspension force and gap in time.",
    "fig11_rail_ends": "Fig. 11 for model A with free F-rail ends on the span (default) and with "
    "the rail continuing over rigid approach beds.",
    "fig12": "Fig. 12. Spectra of the suspension force.",
    "fig13": "Fig. 13. Local F-rail modes (F-rail relative to the girder): regular sinusoids "
    "between the rail beds.",
    "fig14": "Fig. 14. F-rail acceleration carried by single local modes (20 Hz low-pass) and its "
    "spectrum; dashed: v/λ.",
    "fig15": "Fig. 15. Generalised loads of the local modes (20 Hz low-pass).",
    "fig16": "Fig. 16. Suspension force of runs that keep the global modes and one local mode "
    "pair each.",
    "fig10_identified": "Fig. 10 on the identified set: accelerations after an 80 Hz low-pass.",
    "fig12_identified": "Fig. 12 on the identified set: suspension-force spectra.",
    "uq_forest": "Every numeric reported value, ours / paper: the paper with its tolerance "
    "(grey), the 5-95 % band over the unknowns for each load model (bars: blue point loads "
    "of eq. (7), purple the spread load of Fig. 2c), the default set (circles) and the "
    "identified set (diamonds). Rows without a band do not depend on the unknowns.",
}
FIGURES = {n: replace(f, caption=CAPTIONS.get(n, f.caption)) for n, f in FIGURES.items()}
FIGURES |= {
    s.rule: FigureSpec(s.stem, s.data, s.plot, "study", caption=s.caption) for s in STUDIES.values()
}


def stems(group: str) -> list[str]:
    """File stems of the figures of one group, in registry order."""
    return [f.stem for f in FIGURES.values() if f.group == group]
