# Every figure of report.registry.FIGURES that the paper, the identified set or the UQ draws: its
# inputs (passed by name to the figure's data function, loaded: npz, json, csv, yaml) and params
# below; one named rule each (the figure's name), all run workflow/scripts/figure.py. The style
# file is an input, so a style change redraws them. The study figures are drawn by their study
# rules (studies.smk).
SPECTRA = {"resolution": config["metrics"]["spectrum_resolution"]}
LOW, HIGH = PAPER_LOWPASS  # the paper's figures: its cut-offs
SIMS = {"sim_a": case_sim(PAPER.track), "sim_b": case_sim(PAPER.no_track)}
LOCAL = {"study_npz": res("local/study.npz"), "study_json": res("metrics/local_modes.json")}
LOCAL_SIM = res(f"sim/{config['paper']['local_study_case']}.npz")
REPORTED = "paper/reported.yaml"
FORCE_SPECTRA = {"cutoffs": [LOW, HIGH], "band": config["metrics"]["force_bands"]["local"]}


def identified_sims():
    return {f"sim_{m.lower()}": res(f"sim/{identified_case(config['paper']['cases'][m])}.npz")
            for m in PAPER}


FIGURE_RULES = {  # name -> (inputs, params)
    "fig05": (paper_bases("npz_"), {}),
    "fig06": ({"npz_a": basis(PAPER.track), "reported": REPORTED},
              {"f_max": config["modal"]["fig06_f_max"],
               "wavelengths": config["modal"]["fig13_wavelengths"]}),
    "fig07": (SIMS, {}),
    "fig08": ({"sim_a": case_sim(PAPER.track)}, {}),
    "fig09": (SIMS, {"cutoff": LOW, "log_spectrum": False, **SPECTRA}),
    "fig10": (SIMS, {"cutoff": HIGH, "log_spectrum": True, **SPECTRA}),
    "fig11": (SIMS, {}),
    "fig12": (SIMS | {"reported": REPORTED}, FORCE_SPECTRA | SPECTRA),
    "fig13": ({"npz_a": basis(PAPER.track)},
              {"wavelengths": config["modal"]["fig13_wavelengths"]}),
    "fig14": (LOCAL | {"sim_a": LOCAL_SIM}, {"wavelengths": config["paper"]["fig14_wavelengths"]}),
    "fig15": (LOCAL | {"sim_a": LOCAL_SIM}, {}),
    "fig16": ({"sims": single_mode_sims(), "study_json": LOCAL["study_json"]},
              {"cutoff": HIGH, **SPECTRA, "labels": list(config["paper"]["single_mode_cases"])}),
}
if config["paper"].get("rail_ends_case"):
    FIGURE_RULES["fig11_rail_ends"] = (
        {"sim_a": case_sim(PAPER.track), "sim_b": res(f"sim/{config['paper']['rail_ends_case']}.npz")},
        {})
if HAS_IDENTIFIED:
    FIGURE_RULES |= {
        "fig10_identified": (identified_sims(), {"cutoff": HIGH, "log_spectrum": True, **SPECTRA}),
        "fig12_identified": (identified_sims() | {"reported": REPORTED},
                             FORCE_SPECTRA | SPECTRA),
    }
if "uq" in config:
    FIGURE_RULES["uq_forest"] = ({"comparison": res("paper/comparison.csv"),
                                  "bands": res("uq/bands.csv"), "reported": REPORTED}, {})

for _name, (_inputs, _params) in FIGURE_RULES.items():

    rule:
        name:
            _name
        input:
            **_inputs,
            style=STYLE,
            code=figure_code(_name),
        output:
            **figure(_name),
        params:
            **figure_params(_name, **_params),
        log:
            res(f"logs/figures/{_name}.log"),
        conda:
            ENV
        script:
            "../scripts/figure.py"
