# Coupled train-track-bridge simulation, one job per case of config["cases"]. Rule `kernel`
# compiles the coupled loop into numba's cache first, so that the concurrent jobs of a fresh DAG
# load it instead of each compiling it (~20 s each).


KERNEL_SECTIONS = {k: config[k] for k in ("train", "electromagnet", "controller", "simulation")}


rule kernel:
    message:
        "Compile the coupled loop"
    input:
        code=code("kernel"),
    output:
        txt=KERNEL,
        manifest=manifest("kernel"),
    params:
        # the compiled loop depends on the types of these sections' values, not on the values
        # (the warm-up run reads them from snakemake.config): a new value compiles nothing
        **job_params("kernel", sections=list(KERNEL_SECTIONS),
                     types=prov.type_signature(KERNEL_SECTIONS)),
    log:
        res("logs/kernel.log"),
    benchmark:
        res("benchmarks/kernel.tsv")
    conda:
        ENV
    script:
        "../scripts/kernel.py"


rule simulate:
    message:
        "Coupled run of case {wildcards.case}"
    input:
        modal=case_modal,
        kernel=KERNEL,
        code=code("simulate"),
    output:
        npz=res("sim/{case}.npz"),
        manifest=manifest("simulate", "case"),
    params:
        **job_params("simulate", case=case_params, sections=case_sections),
    resources:
        mem_mb=simulate_mem_mb,
        runtime=10,
    group:
        "sims"
    log:
        res("logs/simulate/{case}.log"),
    benchmark:
        res("benchmarks/simulate/{case}.tsv")
    conda:
        ENV
    script:
        "../scripts/simulate.py"
