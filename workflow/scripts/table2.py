"""Snakemake adapter of rule `table2`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.provenance import job
from maglev_bridge.pipeline.tables import table2

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    table2(sm.input.a, sm.input.b, sm.params.wavelengths, sm.output.csv)
