"""Snakemake adapter of the study rules: the table, then its figure."""

from maglev_bridge.pipeline import studies as stages
from maglev_bridge.pipeline.log import log_to
from maglev_bridge.report import figures

sm = snakemake  # noqa: F821 (snakemake is injected)
out = [sm.output.png, sm.output.pdf]
with log_to(sm.log[0]):
    if sm.rule == "speed_sweep":
        p = sm.params
        info = stages.speed_sweep_stage(
            sm.input.metrics, sm.input.modal, p.bridge, p.track, p.train, sm.output.csv
        )
        figures.speed_sweep(sm.output.csv, info["resonance"], sm.input.style, out)
    elif sm.rule == "irregularity_study":
        stages.irregularity_stage(sm.input.metrics, sm.output.csv)
        figures.irregularity_spread(sm.output.csv, sm.input.style, out)
    else:
        stages.track_parameter_stage(
            sm.params.variants, sm.input.modal, sm.input.metrics, sm.output.csv
        )
        figures.track_parameters(sm.output.csv, sm.input.style, out)
