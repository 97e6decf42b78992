"""Snakemake adapter of rules `paper` and `paper_quick`."""

from pathlib import Path

from maglev_bridge.pipeline.paper import render_paper
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    declared = [str(f) for f in sm.input]  # every input file, list-valued ones flattened
    pdf = sm.output.get("pdf")  # the full paper only
    render_paper(sm.input.source, Path.cwd(), sm.output.ipynb, sm.output.html, declared, pdf)
