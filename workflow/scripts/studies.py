"""Snakemake adapter of the study rules: the table, then its figure (``report.registry``)."""

from maglev_bridge.pipeline import studies as stages
from maglev_bridge.pipeline.figures import figure_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)


def speed_sweep() -> dict:
    p = sm.params
    info = stages.speed_sweep_stage(
        sm.input.metrics, sm.input.modal, p.models, p.track, p.train, sm.output.csv
    )
    return {"marks": info["resonance"]}


def viaduct() -> dict:
    stages.structures_stage(sm.input.metrics, sm.params.models, sm.params.train, sm.output.csv)
    return {}


def irregularity_study() -> dict:
    stages.irregularity_stage(sm.input.metrics, sm.output.csv)
    return {}


def track_parameters() -> dict:
    stages.track_parameter_stage(
        sm.params.variants, sm.input.modal, sm.input.metrics, sm.output.csv
    )
    return {}


TABLES = {f.__name__: f for f in (speed_sweep, irregularity_study, track_parameters, viaduct)}

with job(sm):
    if sm.rule not in TABLES:
        raise ValueError(f"rule {sm.rule!r} is not a study of this adapter (known: {list(TABLES)})")
    params = TABLES[sm.rule]()
    figure_stage(
        sm.rule, {"csv": sm.output.csv}, params, sm.input.style, [sm.output.png, sm.output.pdf]
    )
