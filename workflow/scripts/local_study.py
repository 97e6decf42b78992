"""Snakemake adapter of rule `local_study`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.metrics import local_study_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    p = sm.params
    local_study_stage(
        sm.input.modal,
        sm.input.sim,
        p.wavelengths,
        p.damping,
        p.metrics,
        sm.output.npz,
        sm.output.json,
    )
