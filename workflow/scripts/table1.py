"""Snakemake adapter of rules `resolved_config` and `table1`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.provenance import job
from maglev_bridge.pipeline.tables import resolved_config, table1

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    if sm.rule == "resolved_config":
        resolved_config(sm.params.config, sm.input.defaults, sm.output.yaml)
    else:
        table1(sm.input.resolved, sm.input.defaults, sm.output.csv)
