"""Snakemake adapter of rule `modal`."""

from maglev_bridge.pipeline.modal import modal_stage
from maglev_bridge.pipeline.provenance import job

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    p = sm.params
    v = p.sections
    modal_stage(v["bridge"], v.get("track", {}), p.modal, v["base"], sm.output.npz, sm.output.csv)
