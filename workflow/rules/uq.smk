# How far the identification's unknowns move every reported value, per scenario (each
# combination of the categorical unknowns' choices): config "uq.runs_per_scenario" Sobol' points
# per scenario, each one coupled run per model, in config "uq.batches" jobs (one process each);
# then, with the identification's design joined, the bands and the surrogate's Sobol' indices.

UQ = config.get("uq", {})
# what a UQ batch reads: the identification's config with the values it samples left out
UQ_CONFIG = sampled_out(IDENT_CONFIG) | {"uq": UQ}


rule uq_batch:
    message:
        "UQ batch {wildcards.batch}"
    priority:
        LONG_FIRST
    input:
        **paper_bases(),
        kernel=KERNEL,
        code=code("uq"),
    output:
        csv=res("uq/batches/{batch}.csv"),
        manifest=manifest("uq_batch", "batch"),
    params:
        **job_params("uq_batch", config=UQ_CONFIG, unknown_order=UNKNOWN_ORDER),
    resources:
        mem_mb=1500,
        runtime=60,
    group:
        "uq"
    log:
        res("logs/uq/batch_{batch}.log"),
    benchmark:
        res("benchmarks/uq/batch_{batch}.tsv")
    conda:
        ENV
    script:
        "../scripts/uq.py"


rule uq:
    message:
        "UQ: samples, 5-95 % bands per scenario and Sobol' indices"
    input:
        batches=expand(res("uq/batches/{batch}.csv"), batch=range(UQ.get("batches", 1))),
        design=expand(res("identification/design/{batch}.csv"),
                      batch=range(IDENT.get("batches", 1))),
        reported="paper/reported.yaml",
        comparison=res("paper/comparison.csv"),
        code=code("uq"),
    output:
        samples=res("uq/samples.csv"),
        bands=res("uq/bands.csv"),
        indices=res("uq/indices.csv"),
        surrogates=res("uq/surrogates.csv"),
        manifest=manifest("uq"),
    params:
        **job_params("uq", config=UQ_CONFIG, unknown_order=UNKNOWN_ORDER,
                     sets=uq_set_scenarios()),
    log:
        res("logs/uq/collect.log"),
    conda:
        ENV
    script:
        "../scripts/uq.py"
