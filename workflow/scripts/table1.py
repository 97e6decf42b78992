"""Snakemake adapter of rule `table1`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.tables import table1

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    table1(sm.input.config, sm.output.csv)
