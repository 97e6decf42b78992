"""Snakemake adapter of rule `metrics`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.metrics import metrics_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    metrics_stage(sm.input.sim, sm.params.metrics, sm.output.json)
