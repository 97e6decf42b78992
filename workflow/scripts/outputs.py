"""Snakemake adapter of rule `outputs`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.outputs import outputs_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    outputs_stage(sm.input.schema, sm.output.md)
