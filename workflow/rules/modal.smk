# FE modal extraction of model A (train-track-bridge) and model B (train-bridge).


rule modal:
    message:
        "Modal extraction of model {wildcards.model}"
    input:
        code=code("structure"),
    output:
        npz="results/modal/{model}.npz",
        csv="results/tables/modes_{model}.csv",
    params:
        sections=model_sections,
        modal=config["modal"],
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "results/logs/modal/{model}.log",
    benchmark:
        "results/benchmarks/modal/{model}.tsv"
    conda:
        ENV
    script:
        "../scripts/modal.py"


# Table 2: three lowest overall modes of A and B, six local F-rail modes of A.
rule table2:
    input:
        a="results/modal/A.npz",
        b="results/modal/B.npz",
    output:
        csv="results/tables/table2.csv",
    params:
        wavelengths=config["modal"]["table2_wavelengths"],
    log:
        "results/logs/table2.log",
    conda:
        ENV
    script:
        "../scripts/table2.py"
