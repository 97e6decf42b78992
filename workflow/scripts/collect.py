"""Snakemake adapter for a new study's rule: collect the metrics of its runs into one table."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.provenance import job
from maglev_bridge.pipeline.studies import collect_metrics

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):  # logged; refuses another checkout's package
    collect_metrics(list(sm.input), sm.output[0])
