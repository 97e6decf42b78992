"""Snakemake adapter of rules `identification_design` and `identify`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from pathlib import Path

from maglev_bridge.catalogue import PAPER
from maglev_bridge.pipeline import identification as stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
bases = dict(zip(PAPER, (sm.input.a, sm.input.b), strict=True))
with job(sm):
    if sm.rule == "identify":
        out = Path(sm.output.identified).parent
        designs = {"identification": list(sm.input.design), "uq": list(sm.input.uq)}
        stage.identify_stage(sm.params.config, bases, sm.input.reported, designs, out)
    else:
        batch = int(sm.wildcards.batch)
        stage.design_batch_stage(sm.params.config, bases, sm.input.reported, batch, sm.output.csv)
