# Extended studies: one rule per entry of maglev_bridge.catalogue.STUDIES, named after it; each
# writes results/studies/<study>.csv (pipeline.studies.study_stage, by the study's kind) and
# draws its figure (report.registry). A study absent from config["studies"] runs no case.


def study_rule(study):
    """(inputs, params) of a study's rule, by its kind (catalogue.KINDS)."""
    kind = STUDIES[study].kind
    if kind == "track_parameters":  # one basis per variant: the local band comes from it
        return ({"modal": [basis(r["variant"]) for r in TRACK_ROWS],
                 "metrics": [res(f"metrics/{r['case']}.json") for r in TRACK_ROWS]},
                {"variants": TRACK_ROWS})
    if kind == "composite":  # one basis per variant, and the reference model's
        spec, rows = config["studies"][study], composite_rows(config, study)
        return ({"modal": [basis(r["variant"]) for r in rows],
                 "metrics": [res(f"metrics/{r['case']}.json") for r in rows],
                 "reference_modal": basis(spec["reference"])},
                {"variants": rows, "physical_range": spec["physical_range"]})
    inputs = {"metrics": expand(res("metrics/{case}.json"), case=study_cases(study))}
    if kind == "irregularity":
        return inputs, {}
    params = {"models": study_models(study), "train": config["train"]}
    if kind == "speed_sweep":  # resonance speeds from the paper's modes (eq. 10)
        return inputs | {"modal": rules.modal_summary.output.json}, params | {"track": config["track"]}
    return inputs, params


for _study, _spec in STUDIES.items():
    _inputs, _params = study_rule(_study)

    rule:
        name:
            _spec.rule
        input:
            **_inputs,
            style=STYLE,
            code=figure_code(_spec.rule, "studies"),
        output:
            csv=res(f"studies/{_study}.csv"),
            **figure(_spec.rule),
        params:
            **figure_params(_spec.rule, **_params),
        log:
            res(f"logs/studies/{_study}.log"),
        conda:
            ENV
        script:
            "../scripts/studies.py"


# A study of config alone: each entry of config `sweeps` (models x speeds, and vehicles, a
# parameter) runs its cases and writes results/studies/<name>.csv and figures/study_<name>.png.
SWEEPS = list(config.get("sweeps", {}))
if SWEEPS:

    rule sweep:
        input:
            metrics=lambda wc: expand(res("metrics/{case}.json"), case=list(sweep_axes(wc.sweep))),
            style=STYLE,
            code=figure_code("sweep", "studies"),
        output:
            csv=res("studies/{sweep}.csv"),
            png=report(res("figures/study_{sweep}.png"), category="Figures",
                       caption="../report/figure.rst"),
            pdf=res("figures/study_{sweep}.pdf"),
            manifest=manifest("sweep", "sweep"),
        wildcard_constraints:
            sweep="|".join(re.escape(s) for s in SWEEPS),
        params:
            **figure_params("sweep", axes=lambda wc: sweep_axes(wc.sweep)),
        log:
            res("logs/studies/sweep_{sweep}.log"),
        conda:
            ENV
        script:
            "../scripts/studies.py"
