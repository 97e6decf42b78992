"""Snakemake adapter of rule `metrics`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.metrics import metrics_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    metrics_stage(sm.input.sim, sm.params.metrics, sm.output.json)
