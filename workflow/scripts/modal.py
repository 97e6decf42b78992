"""Snakemake adapter of rule `modal`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.modal import modal_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    p = sm.params
    modal_stage(p.sections, p.modal, sm.wildcards.model, sm.output.npz, sm.output.csv)
