"""Snakemake adapter of every figure rule: ``report.registry.FIGURES[<rule>]`` drawn from the
rule's named inputs (all but ``style`` and ``code``) and params."""

from maglev_bridge.pipeline.figures import figure_stage
from maglev_bridge.pipeline.log import log_to

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    inputs = {k: v for k, v in sm.input.items() if k not in ("code", "style")}
    figure_stage(sm.rule, inputs, dict(sm.params.items()), sm.input.style, list(sm.output))
