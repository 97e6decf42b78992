"""Snakemake adapter of every figure rule: figures.<rule>(**named inputs, **params, out)."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.report import figures

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    inputs = {k: v for k, v in sm.input.items() if k != "code"}
    getattr(figures, sm.rule)(**inputs, **dict(sm.params.items()), out=list(sm.output))
