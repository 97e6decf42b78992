"""Snakemake adapter of rule `kernel`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.simulate import compile_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    compile_stage(sm.params.sections, sm.output.txt)
