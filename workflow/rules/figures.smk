# One rule per figure, named as in maglev_bridge.report.registry.FIGURES (file stem, data and plot
# function); all run workflow/scripts/figure.py. Inputs are passed by name to the figure's data
# function, loaded (npz, json, csv, paper/reported.yaml); params too. The style file is an input,
# so a style change redraws them.
SPECTRA = {"resolution": config["metrics"]["spectrum_resolution"]}
LOW, HIGH = config["metrics"]["lowpass"]


# Fig. 5: the FE models A and B.
rule fig05:
    input:
        npz_a="results/modal/A.npz",
        npz_b="results/modal/B.npz",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig05"),
    log:
        "results/logs/figures/fig05.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 6: modal distribution of model A within 100 Hz, local and global modes apart.
rule fig06:
    input:
        npz_a="results/modal/A.npz",
        reported="paper/reported.yaml",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig06"),
    params:
        f_max=config["modal"]["fig06_f_max"],
        wavelengths=config["modal"]["fig13_wavelengths"],
    log:
        "results/logs/figures/fig06.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 7: mid-span dynamic deflections of F-rail and bridges.
rule fig07:
    input:
        sim_a=case_sim("A"),
        sim_b=case_sim("B"),
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig07"),
    log:
        "results/logs/figures/fig07.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 8: local deflection of the F-rail in model A.
rule fig08:
    input:
        sim_a=case_sim("A"),
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig08"),
    log:
        "results/logs/figures/fig08.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 9: accelerations after a 20 Hz low-pass, spectra within 20 Hz.
rule fig09:
    input:
        sim_a=case_sim("A"),
        sim_b=case_sim("B"),
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig09"),
    params:
        cutoff=LOW,
        log_spectrum=False,
        **SPECTRA,
    log:
        "results/logs/figures/fig09.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 10: accelerations after an 80 Hz low-pass, spectra within 80 Hz.
rule fig10:
    input:
        sim_a=case_sim("A"),
        sim_b=case_sim("B"),
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig10"),
    params:
        cutoff=HIGH,
        log_spectrum=True,
        **SPECTRA,
    log:
        "results/logs/figures/fig10.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 11: suspension force and gap in time.
rule fig11:
    input:
        sim_a=case_sim("A"),
        sim_b=case_sim("B"),
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig11"),
    log:
        "results/logs/figures/fig11.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 12: spectra of the suspension force.
rule fig12:
    input:
        sim_a=case_sim("A"),
        sim_b=case_sim("B"),
        reported="paper/reported.yaml",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig12"),
    params:
        cutoffs=[LOW, HIGH],
        band=config["metrics"]["force_bands"]["local"],
        **SPECTRA,
    log:
        "results/logs/figures/fig12.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 13: local F-rail mode shapes with the 7.2, 6.0 and 4.2 m wavelengths.
rule fig13:
    input:
        npz_a="results/modal/A.npz",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig13"),
    params:
        wavelengths=config["modal"]["fig13_wavelengths"],
    log:
        "results/logs/figures/fig13.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 14: F-rail acceleration carried by the 7.2 and 4.2 m local modes.
rule fig14:
    input:
        study_npz=rules.local_study.output.npz,
        study_json=rules.local_study.output.json,
        sim_a=f"results/sim/{config['paper']['local_study_case']}.npz",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig14"),
    params:
        wavelengths=config["paper"]["fig14_wavelengths"],
    log:
        "results/logs/figures/fig14.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 15: generalised loads of the local modes.
rule fig15:
    input:
        study_npz=rules.local_study.output.npz,
        study_json=rules.local_study.output.json,
        sim_a=f"results/sim/{config['paper']['local_study_case']}.npz",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig15"),
    log:
        "results/logs/figures/fig15.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 16: suspension force of runs keeping one local mode each.
rule fig16:
    input:
        sims=single_mode_sims(),
        study_json=rules.local_study.output.json,
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig16"),
    params:
        cutoff=HIGH,
        **SPECTRA,
        labels=list(config["paper"]["single_mode_cases"]),
    log:
        "results/logs/figures/fig16.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Figs. 10 and 12 again on the identified set (variants A_id / B_id).
rule fig10_identified:
    input:
        sim_a=lambda w: f"results/sim/{identified_case(config['paper']['cases']['A'])}.npz",
        sim_b=lambda w: f"results/sim/{identified_case(config['paper']['cases']['B'])}.npz",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig10_identified"),
    params:
        cutoff=HIGH,
        log_spectrum=True,
        **SPECTRA,
    log:
        "results/logs/figures/fig10_identified.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule fig12_identified:
    input:
        sim_a=lambda w: f"results/sim/{identified_case(config['paper']['cases']['A'])}.npz",
        sim_b=lambda w: f"results/sim/{identified_case(config['paper']['cases']['B'])}.npz",
        reported="paper/reported.yaml",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig12_identified"),
    params:
        cutoffs=[LOW, HIGH],
        band=config["metrics"]["force_bands"]["local"],
        **SPECTRA,
    log:
        "results/logs/figures/fig12_identified.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# What the paper leaves open: every numeric reported value against the band over the unknowns.
rule uq_forest:
    input:
        comparison="results/paper/comparison.csv",
        bands="results/uq/bands.csv",
        reported="paper/reported.yaml",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("uq_forest"),
    log:
        "results/logs/figures/uq_forest.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


# Fig. 11 for model A with free F-rail ends (default) and a continuous rail (variant A_cont).
rule fig11_rail_ends:
    input:
        sim_a=case_sim("A"),
        sim_b="results/sim/A_cont_100.npz",
        style=STYLE,
        code=FIGURE_CODE,
    output:
        **figure("fig11_rail_ends"),
    log:
        "results/logs/figures/fig11_rail_ends.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"
