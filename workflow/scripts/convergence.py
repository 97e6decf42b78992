"""Snakemake adapter of rule `convergence`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.catalogue import PAPER
from maglev_bridge.pipeline.convergence import convergence_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    bases = dict(zip(PAPER, (sm.input.a, sm.input.b), strict=True))
    convergence_stage(sm.params.config, bases, sm.params.f_max_check, sm.output.csv)
