# Coupled train-track-bridge simulation, one job per case of config["cases"].


rule simulate:
    message:
        "Coupled run of case {wildcards.case}"
    input:
        modal=case_modal,
        code=RUN_CODE,
    output:
        npz="results/sim/{case}.npz",
    params:
        case=case_params,
        sections=case_sections,
    resources:
        mem_mb=simulate_mem_mb,
        runtime=10,
    group:
        "sims"
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    script:
        "../scripts/simulate.py"
