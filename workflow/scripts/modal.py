"""Snakemake adapter of rule `modal`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.modal import modal_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    p = sm.params
    v = p.sections
    modal_stage(v["bridge"], v["track"], p.modal, v["base"], sm.output.npz, sm.output.csv)
