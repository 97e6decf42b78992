"""Snakemake adapter of rule `modal_summary`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.metrics import modal_summary_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    modal_summary_stage(sm.input.a, sm.input.b, sm.params.wavelengths, sm.output.json)
