"""Snakemake adapter of rule `simulate`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.provenance import job
from maglev_bridge.pipeline.simulate import simulate_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    simulate_stage(
        sm.wildcards.case, sm.params.case, sm.input.modal, sm.params.sections, sm.output.npz
    )
