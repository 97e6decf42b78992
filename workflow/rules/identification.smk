# Identification of the paper's unknowns (config "identification"): a Latin-hypercube design in
# batches (each batch one process, its runs in sequence), then the fit refined by Nelder-Mead
# from the best point of that design and the UQ's (uq.smk), which sample the same ranges.
# The identified set lives in config "identification.identified"; the DAG runs it as the
# variants A_id / B_id, and tests check that it equals results/identification/identified.yaml.

IDENT = config.get("identification", {})
# what the identification reads: the physics and post-processing sections, not its own result;
# a design batch sets every unknown per sample (sampled_out), `identify` reads their config values
# (the prior's centre, the default set's validation rows)
IDENT_CONFIG = {k: v for k, v in config.items()
                if k in ("structures", "models", "bridge", "track", "train", "electromagnet",
                         "controller", "simulation", "metrics")}
# a run's modal key, and what a sample that shapes the modes (a section property) extracts with
IDENT_CONFIG["modal"] = {k: config["modal"][k] for k in ("f_max", "local_energy_share")} | run_modal(
    config["modal"])
IDENT_CONFIG["identification"] = {k: v for k, v in IDENT.items() if k != "identified"}
# the unknowns' order is the design's (and the UQ's) dimension order: a fingerprint ignores key
# order, so the order is a param of its own
UNKNOWN_ORDER = list(IDENT.get("unknowns", {}))



rule identification_design:
    message:
        "Identification design, batch {wildcards.batch}"
    priority:
        LONG_FIRST
    input:
        **paper_bases(),
        reported="paper/reported.yaml",
        kernel=KERNEL,
        code=code("identification"),
    output:
        csv=res("identification/design/{batch}.csv"),
        manifest=manifest("identification_design", "batch"),
    params:
        **job_params("identification_design", config=sampled_out(IDENT_CONFIG),
                     unknown_order=UNKNOWN_ORDER),
    resources:
        mem_mb=1500,
        runtime=30,
    log:
        res("logs/identification/design_{batch}.log"),
    benchmark:
        res("benchmarks/identification/design_{batch}.tsv")
    conda:
        ENV
    script:
        "../scripts/identification.py"


rule identify:
    message:
        "Identification: best design point, Nelder-Mead refinement"
    priority:
        LONG_FIRST
    input:
        **paper_bases(),
        reported="paper/reported.yaml",
        design=expand(res("identification/design/{batch}.csv"),
                      batch=range(IDENT.get("batches", 1))),
        # the UQ's Sobol' points over the same ranges: one design serves the fit and the bands
        uq=expand(res("uq/batches/{batch}.csv"), batch=range(config.get("uq", {}).get(
            "batches", 1))),
        kernel=KERNEL,
        code=code("identification"),
    output:
        identified=res("identification/identified.yaml"),
        design=res("identification/design.csv"),
        refinement=res("identification/refinement.csv"),
        fit=res("identification/fit.csv"),
        identifiability=res("identification/identifiability.csv"),
        manifest=manifest("identify"),
    params:
        **job_params("identify", config=IDENT_CONFIG, unknown_order=UNKNOWN_ORDER),
    resources:
        mem_mb=1500,
        runtime=60,
    log:
        res("logs/identification/identify.log"),
    benchmark:
        res("benchmarks/identification/identify.tsv")
    conda:
        ENV
    script:
        "../scripts/identification.py"


# The time-step / mode-count convergence study behind simulation.dt, default and identified sets.
rule convergence:
    priority:
        LONG_FIRST
    input:
        **paper_bases(),
        kernel=KERNEL,
        code=code("convergence"),
    output:
        csv=res("studies/convergence.csv"),
        manifest=manifest("convergence"),
    params:
        **job_params("convergence", config={k: v for k, v in config.items() if k in (
            "bridge", "track", "train", "electromagnet", "controller", "simulation", "metrics",
            "modal", "identification", "irregularity")} | built_from(PAPER_MODELS),
            f_max_check=500.0,
            unknown_order=UNKNOWN_ORDER),
    log:
        res("logs/convergence.log"),
    benchmark:
        res("benchmarks/convergence.tsv")
    conda:
        ENV
    script:
        "../scripts/convergence.py"
