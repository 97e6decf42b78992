"""Snakemake adapter of rule `paper`."""

from pathlib import Path

from maglev_bridge.pipeline.paper import render_paper
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    render_paper(sm.input.source, Path.cwd(), sm.output.ipynb, sm.output.html)
