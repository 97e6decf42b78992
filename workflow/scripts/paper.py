"""Snakemake adapter of rule `paper`."""

from pathlib import Path

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.paper import render_paper

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    render_paper(sm.input.source, Path.cwd(), sm.output.ipynb, sm.output.html)
