"""Snakemake adapter of rule `simulate`."""

from maglev_bridge.pipeline.log import log_to
from maglev_bridge.pipeline.simulate import simulate_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with log_to(sm.log[0]):
    simulate_stage(
        sm.wildcards.case, sm.params.case, sm.input.modal, sm.params.sections, sm.output.npz
    )
