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
import yaml

# The package, also without install, and the workflow's own: this process imports it from src/,
# and so does every job (a job inherits PYTHONPATH, which precedes an install of another
# checkout; provenance.check_package refuses a job that imports any other).
_SRC_DIR = str(Path(workflow.basedir) / "src")
sys.path.insert(0, _SRC_DIR)
if os.environ.get("PYTHONPATH", "").split(os.pathsep)[0] != _SRC_DIR:
    os.environ["PYTHONPATH"] = os.pathsep.join(
        p for p in (_SRC_DIR, os.environ.get("PYTHONPATH")) if p)
from maglev_bridge.interaction.timestep import job_memory_mb
from maglev_bridge.pipeline.cases import case_sections as _case_sections, expand as expand_studies
from maglev_bridge.pipeline.cases import identified_name, modal_sections, structure_length
from maglev_bridge.pipeline.cases import basis_names, variant_model
from maglev_bridge.pipeline.cases import variant_sections
from maglev_bridge.pipeline.cases import study_cases as _study_cases, track_parameter_rows
from maglev_bridge.pipeline.cases import composite_rows, sweep_table_axes
from maglev_bridge.pipeline.validate import validate as validate_config
from maglev_bridge.pipeline.folders import results_folder
from maglev_bridge.pipeline.guards import modal_memory_mb, run_size
from maglev_bridge.structure.residual import run_modal
from maglev_bridge.catalogue import PAPER, PAPER_LOWPASS, STUDIES
from maglev_bridge.pipeline import provenance as prov
from snakemake.iocontainers import Wildcards
from maglev_bridge.report.registry import FIGURES as FIGURE_SPECS

validate_config(config, Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")

# One results folder per config (pipeline.folders): results/ for the default config, else
# results/runs/<name>/; every path a rule reads or writes below is res(...) of it.
_DEFAULT_CONFIG = Path(workflow.basedir) / "workflow" / "config" / "config.yaml"
RESULTS = results_folder(
    config, yaml.safe_load(_DEFAULT_CONFIG.read_text()),
    [f for f in workflow.overwrite_configfiles if Path(f).resolve() != _DEFAULT_CONFIG.resolve()])


def res(path):
    """``path`` inside this config's results folder."""
    return f"{RESULTS}/{path}"


VARIANTS, CASE_TABLE = expand_studies(config)  # model variants and every case, studies included
MODELS = list(VARIANTS)
BASES = basis_names(config, VARIANTS)  # variant -> the variant whose modal job it shares
BASIS_MODELS = list(dict.fromkeys(BASES.values()))  # the modal jobs


def basis(model):
    """The modal basis file a model variant runs on (``cases.basis_names``)."""
    return res(f"modal/{BASES[model]}.npz")


def paper_bases(prefix=""):
    """The bases of the paper's two models as named inputs, ``{prefix}a`` with the F-rail and
    ``{prefix}b`` without (the names from ``catalogue.PAPER``)."""
    return {f"{prefix}{model.lower()}": basis(model) for model in PAPER}

TRACK_ROWS = track_parameter_rows(config, VARIANTS) if "track_parameters" in config.get(
    "studies", {}) else []
CASES = list(CASE_TABLE)
HAS_IDENTIFIED = bool(config.get("identification", {}).get("identified"))
STYLE = "paper/matplotlibrc"


ENV = "../envs/maglev.yaml"  # the software of every rule, for --use-conda (the venv otherwise)
# Snakemake priority of the long single-process jobs (the design's batches, the fit, the
# convergence study): they start first and the short runs fill the other cores around them
# (longest first), so no core idles behind a fit that started last.
LONG_FIRST = 10
KERNEL = res("logs/kernel/compiled.txt")  # written once the coupled loop is compiled
# Inputs that order jobs but carry no data: not in a fingerprint. The kernel reruns only when its
# code or the types of its sections change, and then so does every job after it. (Not ancient():
# Snakemake 9 skips the own inputs of a job below a rerun job whose inputs from it are all
# ancient, so a code change of such a job went unseen.)
CACHE_ONLY = {KERNEL}


wildcard_constraints:
    model="|".join(re.escape(m) for m in BASIS_MODELS),
    case="|".join(re.escape(c) for c in CASES),


def study_cases(study):
    """Cases of one study (empty when the config has no such study)."""
    return _study_cases(config, study) if study in config.get("studies", {}) else []


PAPER_MODELS = list(dict.fromkeys(CASE_TABLE[c]["model"] for c in config["paper"]["cases"].values()))


def built_from(models):
    """The ``models`` and ``structures`` entries that build ``models`` (and no other)."""
    entries = {m: config["models"][m] for m in models}
    return {"models": entries,
            "structures": {e["structure"]: config["structures"][e["structure"]]
                           for e in entries.values() if "structure" in e}}


def study_models(study):
    """What each model or variant of a study is built from (``pipeline.cases.modal_sections``)."""
    spec = config.get("studies", {}).get(study, {})
    return {m: modal_sections(config, VARIANTS, m) for m in spec.get("models", [])}


def study_targets():
    """Table and figure of every study in the config (catalogue.STUDIES) and of every sweep
    of its ``sweeps`` (rule sweep)."""
    stems = {s: STUDIES[s].stem for s in config.get("studies", {})}
    stems |= {s: f"study_{s}" for s in config.get("sweeps", {})}
    return [p for s, stem in stems.items()
            for p in (res(f"studies/{s}.csv"), res(f"figures/{stem}.png"))]  # fmt: skip


def sweep_axes(name):
    """Case -> swept values of the sweep ``name`` of config ``sweeps`` (its table's axes)."""
    return sweep_table_axes(config, name)


def model_sections(wildcards):
    """All that shapes a model variant's modal basis (``pipeline.cases.modal_sections``)."""
    return modal_sections(config, VARIANTS, wildcards.model)


def imported_files(wildcards):
    """The files of an imported modal basis (a UFF file, or a CSV folder's tables) that a
    variant's modes are read from: inputs, so an edited file reruns its modes. None else."""
    entry = config["models"][VARIANTS[wildcards.model]["base"]]
    if "basis" not in entry:
        return []
    path = Path(entry["basis"])
    return sorted(str(f) for f in path.iterdir() if f.is_file()) if path.is_dir() else [str(path)]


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
        with np.load(basis(model)) as f:
            return len(f["freq"])
    except Exception:  # not made yet, or unreadable: the job itself names the file
        return MODES_BOUND


def simulate_mem_mb(wildcards):
    """Memory of a simulate job from the run's size (timestep.job_memory_mb)."""
    case = CASE_TABLE[wildcards.case]
    sections = _case_sections(config, VARIANTS, case)
    length = structure_length(config, VARIANTS, case["model"])
    return job_memory_mb(run_size(case, sections, basis_modes(case["model"]), length))


def modal_mem_mb(wildcards):
    """Memory of a modal job from its mesh (guards.modal_memory_mb); an imported basis 1 GB."""
    built = variant_model(config, VARIANTS, wildcards.model)
    if "structure" not in built:
        return 1000
    return modal_memory_mb(built["structure"], built.get("track"))


def case_modal(wildcards):
    """The modal basis a case runs on."""
    return basis(CASE_TABLE[wildcards.case]["model"])


def figure_stems(group):
    """File stems of the figures of ``group`` that the config draws (a rule of FIGURE_RULES,
    figures.smk), in registry order."""
    return [f.stem for n, f in FIGURE_SPECS.items() if f.group == group and n in FIGURE_RULES]


def figure_params(name, **params):
    """A figure rule's params (``job_params``) and its report caption (the registry's; untracked:
    a caption change redraws nothing)."""
    caption = FIGURE_SPECS[name].caption
    return job_params(name, **params) | {"caption": lambda wildcards, input: caption}


def figure(name):
    """PNG (in the Snakemake report) and PDF of figure ``name`` of the registry
    (``maglev_bridge.report.registry``), for a rule's output: **figure(rule name)."""
    stem = FIGURE_SPECS[name].stem
    return {"png": report(res(f"figures/{stem}.png"), category="Figures",
                          caption="../report/figure.rst"),
            "pdf": res(f"figures/{stem}.pdf"), "manifest": manifest(name)}


def case_sim(model):
    """The simulation the paper shows as model A or B."""
    return res(f"sim/{config['paper']['cases'][model]}.npz")


def single_mode_sims():
    """Simulations that keep one local mode each (Fig. 16), in config order."""
    return [res(f"sim/{c}.npz") for c in config["paper"]["single_mode_cases"].values()]




def comparison_cases():
    """Result key -> case: the two models and the single-local-mode runs (Fig. 16)."""
    paper = config["paper"]
    return {**paper["cases"], **{f"L{w}": c for w, c in paper["single_mode_cases"].items()}}


def identified_case(case):
    """The identified-set twin of a case (A_100 -> A_id_100)."""
    return identified_name(case, CASE_TABLE[case]["model"])


def comparison_inputs(wildcards):
    """Inputs of rule compare; case metrics are named case_0, case_1, ... in key order, their
    identified-set twins id_case_0, ... (when the config has an identified set). Neither the UQ
    nor the convergence study: the comparison is a quick target (the UQ's bands are in
    results/uq/bands.csv)."""
    cases = {f"case_{i}": res(f"metrics/{c}.json")
             for i, c in enumerate(comparison_cases().values())}
    out = {"reported": "paper/reported.yaml", "modal": res("metrics/modal.json"),
           "local": res("metrics/local_modes.json"), **cases}
    if HAS_IDENTIFIED:
        out["id_local"] = res("identification/local_modes.json")
        out |= {f"id_case_{i}": res(f"metrics/{identified_case(c)}.json")
                for i, c in enumerate(comparison_cases().values())}
    return out


def final_targets():
    """Every file `snakemake` (rule all) builds."""
    return [
        *expand(res("modal/{model}.npz"), model=BASIS_MODELS),
        *expand(res("tables/modes_{model}.csv"), model=list(PAPER)),
        res("tables/table2.csv"),
        *[res(f"figures/{stem}.{ext}") for stem in figure_stems("paper") for ext in ("png", "pdf")],
        *expand(res("sim/{case}.npz"), case=CASES),
        *expand(res("metrics/{case}.json"), case=CASES),
        res("tables/table1.csv"),
        res("paper/comparison.csv"),
        res("paper/paper.html"),
        res("paper/paper.pdf"),
        res("paper/quick/paper.html"),
        res("README.md"),
        *study_targets(),
        *identification_targets(),
    ]


def identification_targets():
    """The identification's files, when the config has an identification section."""
    if "identification" not in config:
        return []
    out = [res("identification/identified.yaml"), res("identification/fit.csv"),
           res("studies/convergence.csv")]
    if HAS_IDENTIFIED:
        out += [res(f"figures/{stem}.png") for stem in figure_stems("identified")]
    if "uq" in config:
        out += [res(f"uq/{name}.csv") for name in ("samples", "bands", "indices", "surrogates")]
        if HAS_IDENTIFIED:
            out += [res(f"figures/{stem}.png") for stem in figure_stems("uq")]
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


def refuse_shared_basis(wildcards):
    """Input function of rule shared_basis: a variant that shares another's modal basis has no
    basis file of its own (``cases.basis_names``); the refusal names the one it runs on."""
    raise ValueError(
        f"model variant {wildcards.name!r} runs on the modal basis of {BASES[wildcards.name]!r} "
        f"(the same structure, track and sections): ask for {basis(wildcards.name)}"
    )


def other_folders():
    """A wildcard regex matching the results folder of any config but this one."""
    if RESULTS == "results":
        return r"results/runs/[^/]+"
    own = re.escape(RESULTS.rsplit("/", 1)[1])
    return rf"results(?:/runs/(?!{own}/)[^/]+)?"


def refuse_other_folder(wildcards):
    """Input function of rule other_results_folder: a target in the folder of another config
    (pipeline.folders) stops the DAG, naming where this config's results go."""
    raise ValueError(
        f"{wildcards.folder}/{wildcards.path} is in the results folder of another config: this "
        f"config's results go to {RESULTS}/ (ask for {RESULTS}/{wildcards.path})")


def sampled_out(cfg):
    """``cfg`` with each value that the identification's unknowns sample set to None: a job
    that sets them per sample (the UQ) does not read them."""
    if "unknowns" not in cfg.get("identification", {}):
        return cfg
    from maglev_bridge.analysis.identification import set_key, unknowns

    for u in unknowns(cfg["identification"]["unknowns"]):
        cfg = set_key(cfg, u.key, None)
    return cfg


def identified_check():
    """What the paper checks against rule identify's answer before it prints it: the config's
    identified set (the one the *_id runs use) and the unknowns' ranges; {} without one."""
    ident = config.get("identification", {})
    if not HAS_IDENTIFIED:
        return {}
    return {"identified": ident["identified"], "unknowns": ident["unknowns"]}


def uq_set_scenarios():
    """The comparison's status columns -> the scenario of their set (pipeline.uq.set_scenarios),
    {} without identification unknowns."""
    if "unknowns" not in config.get("identification", {}):
        return {}
    from maglev_bridge.pipeline.uq import set_scenarios

    return set_scenarios(config)


def paper_value_inputs(wildcards):
    """The inputs of rule paper_values, the speed sweep and the identified set (if configured)."""
    out = {"modal": res("metrics/modal.json"), "modes_a": res(f"tables/modes_{PAPER.track}.csv")}
    if "speed_sweep" in config.get("studies", {}):
        out["sweep"] = res("studies/speed_sweep.csv")
    if HAS_IDENTIFIED:
        out["sim_id"] = res(f"sim/{identified_case(config['paper']['cases'][PAPER.track])}.npz")
    if "identification" in config:
        out["design"] = res("identification/design.csv")
    if "composite_action" in config.get("studies", {}):
        out["composite"] = res("studies/composite_action.csv")
    return out


def reason_files(with_uq):
    """The results files the placeholders of paper/differences.yaml read (report.placeholders),
    the UQ's only ``with_uq``."""
    from maglev_bridge.report import placeholders

    text = (Path(workflow.basedir) / "paper" / "differences.yaml").read_text()
    uq = {s.path for s in placeholders.SOURCES.values() if s.uq}
    return [res(f) for f in placeholders.files(text) if with_uq or f not in uq]


def design_choice():
    """The identification's categorical unknown (a column of its design), None without one."""
    from maglev_bridge.analysis.identification import unknowns

    spec = unknowns(config.get("identification", {}).get("unknowns", {}))
    return next((u.name for u in spec if u.categorical), None)


def sweep_step_kmh():
    """The speed sweep's step (the window of its nearest resonance), None without a sweep."""
    spec = config.get("studies", {}).get("speed_sweep", {}).get("speeds_kmh")
    if spec is None:
        return None
    return spec["step"] if isinstance(spec, dict) else float(np.min(np.diff(sorted(spec))))


def paper_inputs(with_uq):
    """Input function of the paper rules, every result the notebook reads (it reads no other,
    pipeline.paper.render_paper), the UQ's only ``with_uq``."""
    uq = tuple(res(f"figures/{stem}") for stem in figure_stems("uq")) + (res("uq/"),)

    def inputs(wildcards):
        out = {
            "source": "paper/paper.py",
            "differences": "paper/differences.yaml",
            "template": "paper/template/offline/index.html.j2",
            "print_css": "paper/print.css",
            "comparison": rules.compare.output.csv,
            "figures": [res(f"figures/{stem}.png") for stem in figure_stems("paper")],
            "tables": [res("tables/table1.csv"), res("tables/table2.csv"),
                       *expand(res("tables/modes_{model}.csv"), model=list(PAPER))],
            "metrics": [rules.modal_summary.output.json,
                        *(res(f"metrics/{c}.json") for c in config["paper"]["cases"].values())],
            "sims": [case_sim(PAPER.track)],
            "local": rules.local_study.output.json,
            "studies": study_targets(),
            "identification": [t for t in identification_targets()
                               if with_uq or not t.startswith(uq)],
            "resolved": rules.resolved_config.output.yaml,
            "values": rules.paper_values.output.json,
            "code": code("paper", "paper/paper.py"),
        }
        out["reasons"] = reason_files(with_uq)
        if "identification" in config:  # its design's ranges: paper_values
            out["identifiability"] = res("identification/identifiability.csv")
        if config["paper"].get("rail_ends_case"):
            out["rail_ends"] = res(f"metrics/{config['paper']['rail_ends_case']}.json")
        if config["paper"].get("euler_cases"):
            out["euler"] = [res(f"metrics/{c}.json")
                            for c in config["paper"]["euler_cases"].values()]
        return out

    return inputs
