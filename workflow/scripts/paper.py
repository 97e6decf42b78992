"""Snakemake adapter of rules `paper` and `paper_quick`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from pathlib import Path

from maglev_bridge.pipeline.paper import render_paper
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    if "identified" in sm.params.keys():  # the identified runs must have run identify's set
        from maglev_bridge.pipeline.identification import check_identified

        found = next(f for f in sm.input.identification if f.endswith("identified.yaml"))
        check_identified(found, sm.params.identified, sm.params.unknowns)
    declared = [str(f) for f in sm.input]  # every input file, list-valued ones flattened
    pdf = sm.output.get("pdf")  # the full paper only
    render_paper(
        sm.input.source,
        Path.cwd(),
        sm.output.ipynb,
        sm.output.html,
        declared,
        pdf,
        sm.params.results,
    )
