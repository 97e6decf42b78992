"""Snakemake adapter of rule `outputs`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.outputs import outputs_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    outputs_stage(sm.input.schema, sm.params.metrics, sm.output.md)
