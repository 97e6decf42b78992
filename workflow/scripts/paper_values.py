"""Snakemake adapter of rule `paper_values`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.paper_values import paper_values_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    p = sm.params
    inputs = {k: v for k, v in sm.input.items() if k != "code"}
    paper_values_stage(
        inputs,
        p.metrics,
        p.module_pitch,
        p.support_spacing,
        p.sweep_step_kmh,
        sm.output.json,
        p.design_choice,
        p.physical_range,
    )
