"""Snakemake adapter of rule `modal_summary`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.metrics import modal_summary_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    modal_summary_stage(sm.input.a, sm.input.b, sm.params.wavelengths, sm.output.json)
