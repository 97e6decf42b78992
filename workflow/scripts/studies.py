"""Snakemake adapter of the study rules and of rule sweep: the table of the study's kind (or
the sweep's), then its figure."""

from maglev_bridge.pipeline.worker import forward

forward(__file__)  # the job runs in the checkout's worker (pipeline/worker.py)

from maglev_bridge.catalogue import study_of_rule
from maglev_bridge.pipeline.figures import figure_stage
from maglev_bridge.pipeline.provenance import declared_params, job
from maglev_bridge.pipeline.studies import study_stage, sweep_axes_stage

sm = snakemake  # noqa: F821 (snakemake is injected)
with job(sm):
    inputs = {k: getattr(sm.input, k) for k in sm.input.keys() if k not in ("style", "code")}
    if sm.rule == "sweep":
        params = sweep_axes_stage(inputs["metrics"], declared_params(sm)["axes"], sm.output.csv)
    else:
        params = study_stage(
            study_of_rule(sm.rule)[1].kind, inputs, declared_params(sm), sm.output.csv
        )
    figure_stage(
        sm.rule, {"csv": sm.output.csv}, params, sm.input.style, [sm.output.png, sm.output.pdf]
    )
