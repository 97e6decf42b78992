# FE modal extraction of model A (train-track-bridge) and model B (train-bridge).


rule modal:
    message:
        "Modal extraction of model {wildcards.model}"
    input:
        code=code("modal"),
        imported=imported_files,
    output:
        npz=res("modal/{model}.npz"),
        csv=res("tables/modes_{model}.csv"),
        manifest=manifest("modal", "model"),
    params:
        **job_params("modal", sections=model_sections,
                     modal={k: config["modal"][k] for k in ("f_max", "local_energy_share")}),
    resources:
        mem_mb=modal_mem_mb,
        runtime=5,
    log:
        res("logs/modal/{model}.log"),
    benchmark:
        res("benchmarks/modal/{model}.tsv")
    conda:
        ENV
    script:
        "../scripts/modal.py"


# Table 2: three lowest overall modes of A and B, six local F-rail modes of A.
rule table2:
    input:
        **paper_bases(),
        code=code("table2"),
    output:
        csv=res("tables/table2.csv"),
        manifest=manifest("table2"),
    params:
        **job_params("table2", wavelengths=config["modal"]["table2_wavelengths"]),
    log:
        res("logs/table2.log"),
    conda:
        ENV
    script:
        "../scripts/table2.py"
