"""Snakemake adapter of rule `compare`."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.pipeline.compare import compare_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    cases = {key: sm.input[f"case_{i}"] for i, key in enumerate(sm.params.cases)}
    identified = None
    if "id_local" in sm.input.keys():
        identified = {
            "local": sm.input.id_local,
            "cases": {key: sm.input[f"id_case_{i}"] for i, key in enumerate(sm.params.cases)},
        }
    compare_stage(
        sm.input.reported,
        sm.input.modal,
        sm.input.local,
        cases,
        sm.params.prominence,
        sm.output.csv,
        identified,
    )
