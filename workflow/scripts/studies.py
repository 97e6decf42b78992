"""Snakemake adapter of the study rules: the table, then its figure (``report.registry``)."""

from maglev_bridge.pipeline import studies as stages
from maglev_bridge.pipeline.figures import figure_stage
from maglev_bridge.pipeline.log import log_to

sm = snakemake  # noqa: F821 (snakemake is injected)
out = [sm.output.png, sm.output.pdf]
with log_to(sm.log[0]):
    params = {}
    if sm.rule == "speed_sweep":
        p = sm.params
        info = stages.speed_sweep_stage(
            sm.input.metrics, sm.input.modal, p.bridge, p.track, p.train, sm.output.csv
        )
        params = {"marks": info["resonance"]}
    elif sm.rule == "irregularity_study":
        stages.irregularity_stage(sm.input.metrics, sm.output.csv)
    else:
        stages.track_parameter_stage(
            sm.params.variants, sm.input.modal, sm.input.metrics, sm.output.csv
        )
    figure_stage(sm.rule, {"csv": sm.output.csv}, params, sm.input.style, out)
