"""The catalogue (``maglev_bridge.catalogue``) names what the project builds once: no model name
(alone or in a results path) is typed anywhere else in src/, workflow/ or paper/, and the
schema, the cases, the study rules and the figures derive their studies from it."""

import ast
import re
from pathlib import Path

import pytest

from maglev_bridge import catalogue
from maglev_bridge.pipeline import cases
from maglev_bridge.pipeline.config import load_schema
from maglev_bridge.pipeline.provenance import imported_modules
from maglev_bridge.report.registry import FIGURES

ROOT = Path(__file__).resolve().parents[2]
MODEL_NAMES = set(catalogue.PAPER)
# a string equal to a model name that is not one: the girder section's area, bridge.girder.A,
# and the ampere, the unit of the magnets' current
NOT_A_MODEL = {
    ("src/maglev_bridge/structure/bridge.py", "girder_section"),
    ("src/maglev_bridge/interaction/state.py", "units"),
}


# a model named in a results path: modal/A.npz, tables/modes_B.csv, sim/A_100.npz
MODEL_PART = re.compile(rf"(?:^|[/_])(?:{'|'.join(sorted(MODEL_NAMES))})(?:[._/]|$)")


def model_path(text: str) -> bool:
    """Whether ``text`` is a path (it has a / or a .) with a model name as one of its parts."""
    return ("/" in text or "." in text) and MODEL_PART.search(text) is not None


def python_literals(path: Path, root: Path) -> list[str]:
    """'file:line' of every string constant equal to a model name, outside NOT_A_MODEL."""
    rel = path.relative_to(root).as_posix()
    tree = ast.parse(path.read_text())
    skipped = [
        range(f.lineno, f.end_lineno + 1)
        for f in ast.walk(tree)
        if isinstance(f, ast.FunctionDef) and (rel, f.name) in NOT_A_MODEL
    ]
    lines = {
        node.lineno
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant) and isinstance(node.value, str)
        and (node.value in MODEL_NAMES or model_path(node.value))
        and not any(node.lineno in r for r in skipped)
    }  # fmt: skip
    return [f"{rel}:{n}" for n in sorted(lines)]


def snakemake_literals(path: Path, root: Path) -> list[str]:
    """'file:line' of every quoted model name outside comments in a Snakemake file."""
    names = "|".join(sorted(MODEL_NAMES))
    pattern = re.compile(rf"""["']({names})["']""")
    quoted = re.compile(r"""["']([^"']*)["']""")
    lines = path.read_text().splitlines()
    rel = path.relative_to(root).as_posix()
    return [
        f"{rel}:{i}"
        for i, line in enumerate(lines, 1)
        if pattern.search(code := line.split("#")[0])
        or any(model_path(q) for q in quoted.findall(code))
    ]


def model_literals(root: Path) -> list[str]:
    found = []
    for path in sorted((root / "src").rglob("*.py")):
        if path.name != "catalogue.py":
            found += python_literals(path, root)
    for path in sorted((root / "paper").rglob("*.py")):
        found += python_literals(path, root)
    for path in sorted((root / "workflow").rglob("*")):
        if path.suffix == ".py":
            found += python_literals(path, root)
        elif path.suffix == ".smk" or path.name == "Snakefile":
            found += snakemake_literals(path, root)
    return found + snakemake_literals(root / "Snakefile", root)


def test_no_model_name_is_typed_outside_the_catalogue():
    assert model_literals(ROOT) == []


def test_a_typed_model_name_is_found(tmp_path):
    (tmp_path / "src/maglev_bridge/report").mkdir(parents=True)
    (tmp_path / "workflow/rules").mkdir(parents=True)
    (tmp_path / "src/maglev_bridge/report/x.py").write_text('M = {"A": 1}\n# "B" in a comment\n')
    (tmp_path / "workflow/rules/x.smk").write_text(
        'x = case_sim("B")  # "A"\ny = res("modal/A.npz")\nz = res("tables/modes_{model}.csv")\n'
    )
    (tmp_path / "paper").mkdir()
    (tmp_path / "paper/p.py").write_text('t = "results/tables/modes_B.csv"\nu = "AB/x"\n')
    (tmp_path / "Snakefile").write_text("# nothing\n")
    assert model_literals(tmp_path) == [
        "src/maglev_bridge/report/x.py:1",
        "paper/p.py:1",
        "workflow/rules/x.smk:1",
        "workflow/rules/x.smk:2",
    ]


def test_the_catalogue_imports_no_floor():
    """Every floor reads the catalogue, so it may import nothing of the package."""
    assert imported_modules(ROOT / "src/maglev_bridge/catalogue.py", ROOT / "src") == set()


def test_schema_cases_and_figures_derive_their_studies_from_the_catalogue():
    schema = load_schema()
    sections = schema["properties"]["studies"]["properties"]
    assert set(sections) == set(catalogue.STUDIES)
    for name, study in catalogue.STUDIES.items():
        assert study.kind in catalogue.KINDS and study.kind in cases.EXPANSIONS
        assert sections[name] == {"$ref": f"#/$defs/study_{study.kind}"}
        assert f"study_{study.kind}" in schema["$defs"]
        spec = FIGURES[study.rule]
        assert (spec.stem, spec.data, spec.group) == (study.stem, study.data, "study")
        assert catalogue.study_of_rule(study.rule) == (name, study)


def test_an_unknown_study_is_refused_naming_it(config):
    with pytest.raises(ValueError, match=r"rule 'viaductt' is not a study rule \(known: \["):
        catalogue.study_of_rule("viaductt")
    bad = config | {"studies": {"viaductt": {"models": ["viaduct"], "speeds_kmh": [100.0]}}}
    with pytest.raises(ValueError, match=r"config key 'studies.viaductt': not a study"):
        cases.expand(bad)


def test_a_basis_is_keyed_by_what_shapes_the_modes(config):
    """``cases.basis_names``: a variant of the train, the controller or the damping shares
    its base model's basis; one of a section or the track has its own; the identified B
    (load model, damping: nothing of B's modes) shares B's."""
    import copy

    c = copy.deepcopy(config)
    c["variants"] |= {
        "A_t": {"base": "A", "train": {"l_s": 0.7}, "controller": {"kv": 20.0}},
        "B_z": {"base": "B", "bridge": {"damping": {"zeta": 0.03}}},
        "B_I": {"base": "B", "bridge": {"girder": {"I_vertical": 1.4}}},
    }
    variants, _ = cases.expand(c)
    names = cases.basis_names(c, variants)
    assert (names["A_t"], names["B_z"], names["B_I"], names["B_id"]) == ("A", "B", "B_I", "B")
    assert names["A_cont"] == "A_cont" and names["A_id"] == "A_id"
