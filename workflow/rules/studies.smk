# Extended studies: each is one entry of config["studies"] and one rule here.


# Speed sweep of models A and B: responses and DAF against speed, resonance speeds marked.
rule speed_sweep:
    input:
        metrics=expand("results/metrics/{case}.json", case=study_cases("speed_sweep")),
        modal=rules.modal_summary.output.json,
        style=STYLE,
        code=figure_code("speed_sweep", "studies"),
    output:
        csv="results/studies/speed_sweep.csv",
        **figure("speed_sweep"),
    params:
        **job_params("speed_sweep", models=study_models("speed_sweep"), track=config["track"],
                     train=config["train"]),
    log:
        "results/logs/studies/speed_sweep.log",
    conda:
        ENV
    script:
        "../scripts/studies.py"


# Random guideway irregularity (FRA PSD): smooth against several seeds, models A and B.
rule irregularity_study:
    input:
        metrics=expand("results/metrics/{case}.json", case=study_cases("irregularity")),
        style=STYLE,
        code=figure_code("irregularity_study", "studies"),
    output:
        csv="results/studies/irregularity.csv",
        **figure("irregularity_study"),
    params:
        **job_params("irregularity_study"),
    log:
        "results/logs/studies/irregularity.log",
    conda:
        ENV
    script:
        "../scripts/studies.py"


# Fastener stiffness and rail-bed spacing around the default: a design chart.
rule track_parameters:
    input:
        modal=[f"results/modal/{r['variant']}.npz" for r in TRACK_ROWS],
        metrics=[f"results/metrics/{r['case']}.json" for r in TRACK_ROWS],
        style=STYLE,
        code=figure_code("track_parameters", "studies"),
    output:
        csv="results/studies/track_parameters.csv",
        **figure("track_parameters"),
    params:
        **job_params("track_parameters", variants=TRACK_ROWS),
    log:
        "results/logs/studies/track_parameters.log",
    conda:
        ENV
    script:
        "../scripts/studies.py"


# Structures against speed: the 3 x 25 m viaduct (F-rail continuous over the joints) against
# single spans of the same girder, all single track.
rule viaduct:
    input:
        metrics=expand("results/metrics/{case}.json", case=study_cases("viaduct")),
        style=STYLE,
        code=figure_code("viaduct", "studies"),
    output:
        csv="results/studies/viaduct.csv",
        **figure("viaduct"),
    params:
        **job_params("viaduct", models=study_models("viaduct"), train=config["train"]),
    log:
        "results/logs/studies/viaduct.log",
    conda:
        ENV
    script:
        "../scripts/studies.py"
