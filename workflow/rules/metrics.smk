# Post-processing: filters, spectra and scalar metrics; the local-mode study; the comparison.


rule metrics:
    input:
        sim=res("sim/{case}.npz"),
        code=code("metrics"),
    output:
        json=res("metrics/{case}.json"),
        manifest=manifest("metrics", "case"),
    params:
        **job_params("metrics", metrics=config["metrics"]),
    log:
        res("logs/metrics/{case}.log"),
    conda:
        ENV
    script:
        "../scripts/metrics.py"


rule modal_summary:
    input:
        **paper_bases(),
        code=code("modal_summary"),
    output:
        json=res("metrics/modal.json"),
        manifest=manifest("modal_summary"),
    params:
        **job_params("modal_summary", wavelengths=config["modal"]["fig13_wavelengths"]),
    log:
        res("logs/modal_summary.log"),
    conda:
        ENV
    script:
        "../scripts/modal_summary.py"


# Figs. 14-15: what the 7.2, 6.0 and 4.2 m local modes contribute to the full model-A run.
rule local_study:
    input:
        modal=basis(PAPER.track),
        sim=res(f"sim/{config['paper']['local_study_case']}.npz"),
        code=code("local_study"),
    output:
        npz=res("local/study.npz"),
        json=res("metrics/local_modes.json"),
        manifest=manifest("local_study"),
    params:
        **job_params("local_study", wavelengths=config["paper"]["local_wavelengths"],
                     damping=config["bridge"]["damping"], metrics=config["metrics"]),
    log:
        res("logs/local_study.log"),
    conda:
        ENV
    script:
        "../scripts/local_study.py"


# The same study on the identified set's model-A run.
LOCAL_ID_MODEL = (CASE_TABLE[identified_case(config["paper"]["local_study_case"])]["model"]
                  if HAS_IDENTIFIED else "")


rule local_study_identified:
    input:
        modal=basis(LOCAL_ID_MODEL) if HAS_IDENTIFIED else [],
        sim=lambda w: res(f"sim/{identified_case(config['paper']['local_study_case'])}.npz"),
        code=code("local_study"),
    output:
        npz=res("identification/local_study.npz"),
        json=res("identification/local_modes.json"),
        manifest=manifest("local_study_identified"),
    params:
        **job_params("local_study_identified", wavelengths=config["paper"]["local_wavelengths"],
                     damping=lambda w: variant_sections(config, VARIANTS, LOCAL_ID_MODEL)[
                         "bridge"]["damping"], metrics=config["metrics"]),
    log:
        res("logs/local_study_identified.log"),
    conda:
        ENV
    script:
        "../scripts/local_study.py"


rule compare:
    input:
        unpack(comparison_inputs),
        code=code("compare"),
    output:
        csv=res("paper/comparison.csv"),
        manifest=manifest("compare"),
    params:
        **job_params("compare", prominence=config["metrics"]["prominence"],
                     cases=list(comparison_cases())),
    log:
        res("logs/compare.log"),
    conda:
        ENV
    script:
        "../scripts/compare.py"


# The merged config this DAG runs (every --configfile and --config applied), overrides marked.
rule resolved_config:
    input:
        defaults="workflow/config/config.yaml",
        code=code("table1"),
    output:
        yaml=res("config/resolved.yaml"),
        manifest=manifest("resolved_config"),
    params:
        **job_params("resolved_config", config=config),
    log:
        res("logs/resolved_config.log"),
    conda:
        ENV
    script:
        "../scripts/table1.py"


# Table 1: every parameter of the config that ran, with its unit and source.
rule table1:
    input:
        resolved=rules.resolved_config.output.yaml,
        defaults="workflow/config/config.yaml",
        code=code("table1"),
    output:
        csv=res("tables/table1.csv"),
        manifest=manifest("table1"),
    params:
        **job_params("table1"),
    log:
        res("logs/table1.log"),
    conda:
        ENV
    script:
        "../scripts/table1.py"
