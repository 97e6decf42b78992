"""Snakemake adapter of rule `convergence`."""

from maglev_bridge.pipeline.convergence import convergence_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    bases = {"A": sm.input.a, "B": sm.input.b}
    convergence_stage(sm.params.config, bases, sm.params.f_max_check, sm.output.csv)
