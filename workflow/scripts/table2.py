"""Snakemake adapter of rule `table2`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.tables import table2

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    table2(sm.input.a, sm.input.b, sm.params.wavelengths, sm.output.csv)
