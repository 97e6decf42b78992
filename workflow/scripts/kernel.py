"""Snakemake adapter of rule `kernel`: a warm-up run with the config's vehicle and time step
compiles the coupled loop; it reads the values from ``snakemake.config`` because the compiled
code depends only on their types (the rule's params: the section names and their types)."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.provenance import job
from maglev_bridge.pipeline.simulate import compile_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    compile_stage({k: sm.config[k] for k in sm.params.sections}, sm.output.txt)
