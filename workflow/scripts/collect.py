"""Snakemake adapter for a new study's rule: collect the metrics of its runs into one table."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.studies import collect_metrics

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0] if sm.log else None):
    collect_metrics(list(sm.input), sm.output[0])
