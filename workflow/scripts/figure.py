"""Snakemake adapter of every figure rule: ``report.registry.FIGURES[<rule>]`` (or the entry
that params ``figure`` names) drawn from the rule's named inputs (all but ``style`` and
``code``) and its other params."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.figures import figure_stage
from maglev_bridge.pipeline.provenance import declared_params, job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    inputs = {k: v for k, v in sm.input.items() if k not in ("code", "style")}
    params = declared_params(sm)
    name = params.pop("figure", sm.rule)
    figure_stage(name, inputs, params, sm.input.style, [sm.output.png, sm.output.pdf])
