"""Provenance (``pipeline.provenance``): the import closure of an adapter, canonical params,
fingerprints and manifests, against independent truths: a hand-built package, the modules an
interpreter really loads, and files broken as a user would break them."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from maglev_bridge.pipeline import provenance as prov

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
SCRIPTS = ROOT / "workflow" / "scripts"


def _package(tmp_path: Path) -> Path:
    """A small maglev_bridge look-alike: absolute, relative, from-package and in-function
    imports, a TYPE_CHECKING import, and a module nobody imports."""
    pkg = tmp_path / "maglev_bridge"
    files = {
        "__init__.py": "",
        "a/__init__.py": "",
        "a/one.py": "from . import two\nfrom ..b.three import f\n",
        "a/two.py": "import numpy\n",
        "b/__init__.py": "",
        "b/three.py": (
            "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from ..c import typed\n"
            "def f():\n    from maglev_bridge.c import lazy\n"
        ),
        "c/__init__.py": "",
        "c/typed.py": "",
        "c/lazy.py": "",
        "c/unused.py": "",
    }
    for name, text in files.items():
        (pkg / name).parent.mkdir(parents=True, exist_ok=True)
        (pkg / name).write_text(text)
    (tmp_path / "script.py").write_text("from maglev_bridge.a import one\n")
    return tmp_path


def test_closure_of_a_hand_built_package(tmp_path):
    root = _package(tmp_path)
    got = {
        p.relative_to(root / "maglev_bridge").as_posix()
        for p in prov.closure(root / "script.py", root)
    }
    assert got == {
        "__init__.py",
        "a/__init__.py",
        "a/one.py",
        "a/two.py",
        "b/__init__.py",
        "b/three.py",
        "c/__init__.py",
        "c/lazy.py",
    }  # the TYPE_CHECKING-only module and the unused one are not run


ADAPTERS = sorted(p.stem for p in SCRIPTS.glob("*.py"))


@pytest.mark.parametrize("script", ADAPTERS)
def test_closure_holds_every_module_an_adapter_loads(script):
    """The static closure is a superset of what an interpreter loads when it runs the adapter's
    imports (lazy imports inside functions are in the closure too, so only ⊇ holds)."""
    path = SCRIPTS / f"{script}.py"
    imports = [
        line for line in path.read_text().splitlines() if line.startswith(("from ", "import "))
    ]
    probe = "\n".join(imports) + (
        "\nimport sys, json\nprint(json.dumps(sorted(m for m in sys.modules "
        "if m.split('.')[0] == 'maglev_bridge')))"
    )
    run = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    loaded = set(json.loads(run.stdout))
    files = {
        ".".join(p.relative_to(SRC).with_suffix("").parts).removesuffix(".__init__")
        for p in prov.closure(path, SRC)
    }
    assert loaded <= files, f"{script}: loaded but not in the closure: {sorted(loaded - files)}"


def test_every_module_is_in_some_rules_code_input():
    """Every module under src/ is in the import closure of an adapter, of a figure's registry
    modules or of the paper's notebook, so a change to any of them reruns what runs it: none
    escapes provenance but the command-line tools no rule runs, the validation the Snakefile
    runs before any job (validate, guards: they refuse a config, they make no result) and the
    benchmark contracts' runner, which the test suite runs (tests/physics/test_contracts.py)."""
    from maglev_bridge.report.registry import FIGURES

    roots = [*SCRIPTS.glob("*.py"), ROOT / "paper/paper.py"]
    roots += [SRC / f"maglev_bridge/report/{m}.py" for f in FIGURES.values() for m in f.modules()]
    covered = {p.resolve() for r in roots for p in (r, *prov.closure(r, SRC))}
    tools = {  # python -m ... or the maglev-bridge command line, not a rule
        "pipeline/benchmark.py", "pipeline/diff.py", "pipeline/cli.py", "pipeline/export.py",
        "__main__.py", "analysis/contracts.py", "pipeline/validate.py", "pipeline/guards.py",
    }  # fmt: skip
    modules = {p.relative_to(SRC / "maglev_bridge").as_posix(): p.resolve()
               for p in (SRC / "maglev_bridge").rglob("*.py")}  # fmt: skip
    assert sorted(m for m, p in modules.items() if p not in covered) == sorted(tools)


def test_canonical_params_ignore_key_order_and_keep_floats_as_written():
    a = {"zeta": 0.02, "f_pair": (7.0, 70.0), "nested": {"b": 1, "a": [0.1, 0.2]}}
    b = {"nested": {"a": [0.1, 0.2], "b": 1}, "f_pair": [7.0, 70.0], "zeta": 0.02}
    assert repr(prov.canonical(a)) == repr(
        prov.canonical(b)
    )  # what Snakemake's params trigger sees
    assert prov.digest(a) == prov.digest(b)
    assert repr(prov.canonical({"dt": 1.25e-4})) == "{'dt': 0.000125}"
    assert prov.digest({"zeta": 0.02}) != prov.digest({"zeta": 0.03})
    assert prov.type_signature({"k": 1.0, "n": 3, "m": "spread"}) == {
        "k": "float",
        "m": "str",
        "n": "int",
    }


def _made(tmp_path: Path, fingerprint: str = "f" * 64) -> dict:
    """One result written by a job with its manifest, and the provenance its reader expects."""
    result = tmp_path / "results" / "x.json"
    result.parent.mkdir(parents=True)
    result.write_text('{"value": 1.0}\n')
    manifest = tmp_path / "results" / "provenance" / "maker.json"
    prov.write_manifest(
        manifest, "maker", {}, {"p": 1}, {"fingerprint": fingerprint, "inputs": {}}, [str(result)]
    )
    return {"inputs": {str(result): {"fingerprint": "f" * 64, "manifest": str(manifest)}}}


def test_inputs_that_match_their_manifest_are_accepted(tmp_path):
    prov.check_inputs(_made(tmp_path))


def test_an_input_of_another_fingerprint_is_refused_naming_it(tmp_path):
    expected = _made(tmp_path, fingerprint="0" * 64)
    with pytest.raises(prov.ProvenanceError, match=r"x\.json: made by a job of rule `maker`"):
        prov.check_inputs(expected)


def test_an_input_edited_after_its_job_is_refused_naming_it(tmp_path):
    expected = _made(tmp_path)
    (tmp_path / "results" / "x.json").write_text('{"value": 2.0}\n')  # same size, other bytes
    with pytest.raises(prov.ProvenanceError, match=r"x\.json: changed after rule `maker`"):
        prov.check_inputs(expected)


def test_an_input_without_manifest_is_refused_naming_it(tmp_path):
    expected = _made(tmp_path)
    Path(next(iter(expected["inputs"].values()))["manifest"]).unlink()
    with pytest.raises(prov.ProvenanceError, match=r"x\.json: .*missing or unreadable manifest"):
        prov.check_inputs(expected)


def _job(tmp_path: Path, monkeypatch) -> tuple[str, str, list[str]]:
    """(fingerprint, manifest, outputs) of one finished job in ``tmp_path`` (the cwd)."""
    monkeypatch.chdir(tmp_path)
    outputs = ["results/x.json", "results/y.csv"]
    for path, text in zip(outputs, ('{"value": 1.0}\n', "a,b\n1,2\n"), strict=True):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text(text)
    manifest = "results/provenance/maker.json"
    prov.write_manifest(manifest, "maker", {}, {}, {"fingerprint": "f" * 64, "inputs": {}}, outputs)
    return "f" * 64, manifest, outputs


def test_a_current_job_is_not_stale_and_its_digests_are_cached(tmp_path, monkeypatch):
    fp, manifest, outputs = _job(tmp_path, monkeypatch)
    digests = prov.DigestCache()
    assert prov.stale_job(fp, manifest, outputs, digests) is None
    digests.save()
    again = prov.DigestCache()
    assert set(again.known) == set(outputs)
    assert prov.stale_job(fp, manifest, outputs, again) is None and not again.changed


@pytest.mark.parametrize(
    "damage, why",
    [
        ("fingerprint", "with fingerprint ffffffffffff, this config and code give 000000000000"),
        ("no manifest", "missing or unreadable manifest"),
        ("truncated", "results/y.csv: 3 bytes, but rule `maker` wrote 8"),
        ("same size", "results/y.csv: changed after rule `maker` wrote it (same size"),
    ],
)
def test_a_stale_job_says_why(tmp_path, monkeypatch, damage, why):
    """Each way a result stops being current; the same-size edit is found through a digest
    cache made before it (an edit in place changes the file's ctime)."""
    fp, manifest, outputs = _job(tmp_path, monkeypatch)
    digests = prov.DigestCache()
    assert prov.stale_job(fp, manifest, outputs, digests) is None
    if damage == "fingerprint":
        fp = "0" * 64
    elif damage == "no manifest":
        Path(manifest).unlink()
    elif damage == "truncated":
        Path(outputs[1]).write_text("a,b")
    else:
        Path(outputs[1]).write_text("a,b\n1,3\n")
    assert why in prov.stale_job(fp, manifest, outputs, digests)


def test_a_job_with_no_output_left_is_not_stale(tmp_path, monkeypatch):
    """Snakemake rebuilds missing outputs by itself."""
    fp, manifest, outputs = _job(tmp_path, monkeypatch)
    for path in outputs:
        Path(path).unlink()
    assert prov.stale_job(fp, manifest, outputs, prov.DigestCache()) is None
