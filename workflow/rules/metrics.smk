# Post-processing: filters, spectra and scalar metrics; the local-mode study; the comparison.


rule metrics:
    input:
        sim="results/sim/{case}.npz",
    output:
        json="results/metrics/{case}.json",
    params:
        metrics=config["metrics"],
    log:
        "results/logs/metrics/{case}.log",
    conda:
        ENV
    script:
        "../scripts/metrics.py"


rule modal_summary:
    input:
        a="results/modal/A.npz",
        b="results/modal/B.npz",
    output:
        json="results/metrics/modal.json",
    params:
        wavelengths=config["modal"]["fig13_wavelengths"],
    log:
        "results/logs/modal_summary.log",
    conda:
        ENV
    script:
        "../scripts/modal_summary.py"


# Figs. 14-15: what the 7.2, 6.0 and 4.2 m local modes contribute to the full model-A run.
rule local_study:
    input:
        modal="results/modal/A.npz",
        sim=f"results/sim/{config['paper']['local_study_case']}.npz",
    output:
        npz="results/local/study.npz",
        json="results/metrics/local_modes.json",
    params:
        wavelengths=config["paper"]["local_wavelengths"],
        damping=config["bridge"]["damping"],
        metrics=config["metrics"],
    log:
        "results/logs/local_study.log",
    conda:
        ENV
    script:
        "../scripts/local_study.py"


# The same study on the identified set's model-A run.
rule local_study_identified:
    input:
        modal="results/modal/A_id.npz",
        sim=lambda w: f"results/sim/{identified_case(config['paper']['local_study_case'])}.npz",
    output:
        npz="results/identification/local_study.npz",
        json="results/identification/local_modes.json",
    params:
        wavelengths=config["paper"]["local_wavelengths"],
        damping=lambda w: variant_sections(config, VARIANTS, "A_id")["bridge"]["damping"],
        metrics=config["metrics"],
    log:
        "results/logs/local_study_identified.log",
    conda:
        ENV
    script:
        "../scripts/local_study.py"


rule compare:
    input:
        unpack(comparison_inputs),
    output:
        csv="results/paper/comparison.csv",
    params:
        prominence=config["metrics"]["prominence"],
        cases=comparison_cases(),
    log:
        "results/logs/compare.log",
    conda:
        ENV
    script:
        "../scripts/compare.py"


rule table1:
    input:
        config="workflow/config/config.yaml",
    output:
        csv="results/tables/table1.csv",
    log:
        "results/logs/table1.log",
    conda:
        ENV
    script:
        "../scripts/table1.py"
