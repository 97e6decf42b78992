"""What the project builds, named once: the paper's two models and cut-offs, and the studies.

The structures and models themselves are config entries (``structures``, ``models``: YAML,
``structure.bridge``); this module names the two the paper compares and the studies the
workflow knows. The config schema's study sections, the study rules and their targets
(``workflow/rules/studies.smk``), the study figures of ``report.registry`` and the paper's
study section derive from ``STUDIES``. It imports nothing, so every floor may read it.

A study is an entry here (its kind says how its config entry becomes cases and a table),
its config entry (``studies.<name>``), and, for a figure of its own, a data function in
``report.study_figures``: three files.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperModels:
    """The config models the paper compares: with the F-rail (train-track-bridge, model A) and
    without it (train-bridge, model B); ``paper.cases`` maps these names to their runs."""

    track: str = "A"
    no_track: str = "B"

    def __iter__(self):
        return iter((self.track, self.no_track))


PAPER = PaperModels()

# The paper's low-pass cut-offs of the accelerations [Hz] (paper Figs. 9-10): its rows
# (``*_acc20_*``, ``*_acc80_*`` of paper/reported.yaml), Figs. 9, 10, 12 and 16 and the
# local-mode study (Figs. 14-15) read these; config ``metrics.lowpass`` must hold them.
PAPER_LOWPASS = (20.0, 80.0)

KINDS = ("speed_sweep", "sweep", "irregularity", "track_parameters", "composite")


@dataclass(frozen=True)
class Study:
    """A study: ``kind`` (how its config entry expands into cases and which table it writes,
    ``KINDS``: a models x speeds sweep with the resonance speeds of eq. (10), a plain models x
    speeds sweep, smooth against random guideways, fastener stiffness x bed spacing, the rail
    beds' longitudinal stiffness against a reference model), the rule
    that writes ``results/studies/<name>.csv`` and its figure, and the figure (file stem, data
    and plot functions of ``report``, caption)."""

    kind: str
    rule: str
    stem: str
    data: str
    caption: str
    plot: str = "plotting.panels"


STUDIES: dict[str, Study] = {
    "speed_sweep": Study(
        "speed_sweep",
        "speed_sweep",
        "study_speed_sweep",
        "study_figures.speed_sweep",
        "Speed sweep: responses of the models against speed; dashed: predicted resonance speeds "
        "f = v/λ for the bridge's f1 at the module pitch and the F-rail's local band at the "
        "rail-bed spacing.",
    ),
    "irregularity": Study(
        "irregularity",
        "irregularity_study",
        "study_irregularity",
        "study_figures.irregularity_spread",
        "Smooth guideway (squares) against random profiles (dots).",
        "plotting.spread",
    ),
    "track_parameters": Study(
        "track_parameters",
        "track_parameters",
        "study_track_parameters",
        "study_figures.track_parameters",
        "Design chart: local band, local deflection share, bridge and force responses in "
        "55-75 Hz against fastener stiffness (left) and rail-bed spacing (right).",
        "plotting.design_chart",
    ),
    "composite_action": Study(
        "composite",
        "composite_action",
        "study_composite_action",
        "study_figures.composite_action",
        "Composite action of the F-rail: against the rail beds' longitudinal stiffness, (a) f1 of "
        "model A minus f1 of model B, (b) the lowest local and axial modes, (c) the 80 Hz and "
        "deflection rows relative to uz-only beds; shaded: the physical range of the study's "
        "config entry; dashed: uz-only beds.",
        "plotting.composite_chart",
    ),
    "viaduct": Study(
        "sweep",
        "viaduct",
        "study_viaduct",
        "study_figures.structures_vs_speed",
        "Structures against speed: bridge and F-rail responses at each structure's output "
        "point and the leading point's suspension-force fluctuation.",
    ),
}


def study_of_rule(rule: str) -> tuple[str, Study]:
    """(name, study) of the study whose rule is ``rule``; an unknown rule is refused."""
    for name, study in STUDIES.items():
        if study.rule == rule:
            return name, study
    known = sorted(s.rule for s in STUDIES.values())
    raise ValueError(f"rule {rule!r} is not a study rule (known: {known})")
