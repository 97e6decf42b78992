# Validation of the config and helpers shared by the rule files.
import functools
import os
import re
import sys
from pathlib import Path

# One BLAS thread per job (set before any job imports numpy): Snakemake runs jobs side by side,
# one per core, and an idle OpenBLAS pool busy-waits on the core another job runs on (two UQ
# batches side by side: 19.9 s each with the default pool, 11.4 s with one thread). A value the
# user exported wins.
for _threads in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_threads, "1")

import numpy as np

sys.path.insert(0, str(Path(workflow.basedir) / "src"))  # the package, also without install
from maglev_bridge.interaction.timestep import job_memory_mb
from maglev_bridge.pipeline.cases import case_sections as _case_sections, expand as expand_studies
from maglev_bridge.pipeline.cases import identified_name, variant_sections
from maglev_bridge.pipeline.cases import study_cases as _study_cases, track_parameter_rows
from maglev_bridge.pipeline.config import validate as validate_config
from maglev_bridge.pipeline.guards import run_size
from maglev_bridge.report.registry import FIGURES as FIGURE_SPECS, stems as figure_stems

validate_config(config, Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")

VARIANTS, CASE_TABLE = expand_studies(config)  # model variants and every case, studies included
MODELS = list(VARIANTS)
TRACK_ROWS = track_parameter_rows(config, VARIANTS) if "track_parameters" in config.get(
    "studies", {}) else []
CASES = list(CASE_TABLE)
HAS_IDENTIFIED = bool(config.get("identification", {}).get("identified"))
STYLE = "paper/matplotlibrc"


def code(*parts):
    """Source files a rule's outputs depend on: whole floors ("structure") or single modules
    ("pipeline/uq"), so that a change to the code that runs reruns the rule."""
    src = Path(workflow.basedir) / "src" / "maglev_bridge"
    files = []
    for part in parts:
        folder = src / part
        found = sorted(folder.glob("*.py")) if folder.is_dir() else [src / f"{part}.py"]
        files += [str(f.relative_to(workflow.basedir)) for f in found]
    return files


RUN_CODE = code("structure", "vehicle", "interaction")  # everything a coupled run executes
FIGURE_CODE = code("report", "analysis/signals")
ENV = "../envs/maglev.yaml"  # the software of every rule, for --use-conda (the venv otherwise)
KERNEL = "results/logs/kernel/compiled.txt"  # written once the coupled loop is compiled


wildcard_constraints:
    model="|".join(re.escape(m) for m in MODELS),
    case="|".join(re.escape(c) for c in CASES),


def study_cases(study):
    """Cases of one study (empty when the config has no such study)."""
    return _study_cases(config, study) if study in config.get("studies", {}) else []


def study_targets():
    """Table and figure of every study in the config (the figure named by its rule)."""
    rule_of = {"speed_sweep": "speed_sweep", "irregularity": "irregularity_study",
               "track_parameters": "track_parameters"}
    return [path for study in config.get("studies", {}) for path in (
        f"results/studies/{study}.csv", f"results/figures/{FIGURE_SPECS[rule_of[study]].stem}.png")]


def model_sections(wildcards):
    """Bridge and track sections (with overrides) and base model of a model variant: all that
    shapes its modal basis."""
    sections = variant_sections(config, VARIANTS, wildcards.model)
    return {key: sections[key] for key in ("base", "bridge", "track")}


def case_params(wildcards):
    """A case: model variant, speed_kmh, optional mode truncation or irregularity seed."""
    return CASE_TABLE[wildcards.case]


def case_sections(wildcards):
    """Every config section the coupled run of a case reads, its variant's overrides merged."""
    return _case_sections(config, VARIANTS, CASE_TABLE[wildcards.case])


MODES_BOUND = 400  # bridge modes assumed for a job's memory before its modal basis exists


@functools.lru_cache
def basis_modes(model):
    """Modes of a variant's basis, or MODES_BOUND while results/modal/{model}.npz is not made
    (or cannot be read)."""
    try:
        with np.load(f"results/modal/{model}.npz") as f:
            return len(f["freq"])
    except Exception:  # not made yet, or unreadable: the job itself names the file
        return MODES_BOUND


def simulate_mem_mb(wildcards):
    """Memory of a simulate job from the run's size (timestep.job_memory_mb)."""
    case = CASE_TABLE[wildcards.case]
    sections = _case_sections(config, VARIANTS, case)
    return job_memory_mb(run_size(case, sections, basis_modes(case["model"])))


def case_modal(wildcards):
    """The modal basis a case runs on."""
    return f"results/modal/{CASE_TABLE[wildcards.case]['model']}.npz"


def figure(name):
    """PNG (in the Snakemake report) and PDF of figure ``name`` of the registry
    (``maglev_bridge.report.registry``), for a rule's output: **figure(rule name)."""
    stem = FIGURE_SPECS[name].stem
    return {"png": report(f"results/figures/{stem}.png", category="Figures",
                          caption="../report/figure.rst"),
            "pdf": f"results/figures/{stem}.pdf"}


def case_sim(model):
    """The simulation the paper shows as model A or B."""
    return f"results/sim/{config['paper']['cases'][model]}.npz"


def single_mode_sims():
    """Simulations that keep one local mode each (Fig. 16), in config order."""
    return [f"results/sim/{c}.npz" for c in config["paper"]["single_mode_cases"].values()]




def comparison_cases():
    """Result key -> case: the two models and the single-local-mode runs (Fig. 16)."""
    paper = config["paper"]
    return {**paper["cases"], **{f"L{w}": c for w, c in paper["single_mode_cases"].items()}}


def identified_case(case):
    """The identified-set twin of a case (A_100 -> A_id_100)."""
    return identified_name(case, CASE_TABLE[case]["model"])


def comparison_inputs(wildcards):
    """Inputs of rule compare; case metrics are named case_0, case_1, ... in key order, their
    identified-set twins id_case_0, ... (when the config has an identified set)."""
    cases = {f"case_{i}": f"results/metrics/{c}.json"
             for i, c in enumerate(comparison_cases().values())}
    out = {"reported": "paper/reported.yaml", "modal": "results/metrics/modal.json",
           "local": "results/metrics/local_modes.json", **cases}
    if HAS_IDENTIFIED:
        out["id_local"] = "results/identification/local_modes.json"
        out |= {f"id_case_{i}": f"results/metrics/{identified_case(c)}.json"
                for i, c in enumerate(comparison_cases().values())}
    if "uq" in config:
        out["bands"] = "results/uq/bands.csv"
    if "identification" in config:  # the dt guard of the convergence study passed
        out["convergence"] = "results/studies/convergence.csv"
    return out


def final_targets():
    """Every file `snakemake` (rule all) builds."""
    return [
        *expand("results/modal/{model}.npz", model=MODELS),
        *expand("results/tables/modes_{model}.csv", model=["A", "B"]),
        "results/tables/table2.csv",
        *[f"results/figures/{stem}.{ext}" for stem in figure_stems("paper") for ext in ("png", "pdf")],
        *expand("results/sim/{case}.npz", case=CASES),
        *expand("results/metrics/{case}.json", case=CASES),
        "results/tables/table1.csv",
        "results/paper/comparison.csv",
        "results/paper/paper.html",
        "results/README.md",
        *study_targets(),
        *identification_targets(),
    ]


def identification_targets():
    """The identification's files, when the config has an identification section."""
    if "identification" not in config:
        return []
    out = ["results/identification/identified.yaml", "results/identification/fit.csv",
           "results/studies/convergence.csv"]
    if HAS_IDENTIFIED:
        out += [f"results/figures/{stem}.png" for stem in figure_stems("identified")]
    if "uq" in config:
        out += ["results/uq/samples.csv", "results/uq/bands.csv", "results/uq/indices.csv"]
        if HAS_IDENTIFIED:
            out += [f"results/figures/{stem}.png" for stem in figure_stems("uq")]
    return out


def _not_one_of(names):
    """A wildcard regex matching any file stem except ``names`` (before .npz or .json)."""
    return "(?!(?:" + "|".join(re.escape(n) for n in names) + r")\.(?:npz|json)$)[^/]+"


def refuse_target(kind, known, key):
    """Input function of the refusing rules: a target that is not a configured case or model
    variant stops the DAG before any job runs, naming it and what is known."""

    def refuse(wildcards):
        raise ValueError(
            f"{wildcards.name!r} is not a configured {kind} (config key '{key}'; known: "
            f"{', '.join(sorted(known))})"
        )

    return refuse
