"""Snakemake adapter of rules `uq_batch` and `uq`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from pathlib import Path

from maglev_bridge.catalogue import PAPER
from maglev_bridge.pipeline import uq as stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    if sm.rule == "uq":
        out = Path(sm.output.samples).parent
        stage.uq_collect_stage(
            sm.params.config,
            sm.input.reported,
            sm.input.batches,
            sm.input.design,
            out,
            sm.input.comparison,
            sm.params.sets,
        )
    else:
        bases = dict(zip(PAPER, (sm.input.a, sm.input.b), strict=True))
        stage.uq_batch_stage(sm.params.config, bases, int(sm.wildcards.batch), sm.output.csv)
