"""Snakemake adapter of rule `kernel`."""

from maglev_bridge.pipeline.simulate import compile_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    compile_stage(sm.params.sections, sm.output.txt)
