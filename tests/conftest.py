"""Shared fixtures of the verification ladder (closed_form/, physics/, reproduction/, workflow/):
the default configuration, the paper's reported values, the modal bases of models A and B, the
default runs, and the comparison table of the up-to-date default DAG."""

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from maglev_bridge.analysis.compare import UNIT_SCALE
from maglev_bridge.pipeline import io
from maglev_bridge.pipeline import validate as validation
from maglev_bridge.structure.bridge import model_basis

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "workflow" / "config" / "config.yaml"


SLURM = os.environ.get("MAGLEV_SLURM") == "1"  # opt in (CI does): tests/workflow/test_slurm.py


@pytest.fixture(scope="session", autouse=SLURM)
def slurm_cluster():
    """The one-node SLURM cluster (workflow/slurm/setup.sh), up from the session's start to its
    end when SLURM tests are on. Every snakemake start imports the SLURM executor plugin, which
    asks ``scontrol show config``; with scontrol installed and no controller answering it
    waits out a 10 s timeout. On a machine where slurm was installed and stopped before the
    session, that cost every workflow test 9 s a snakemake start (the suite took 16.0 min
    instead of 8.6 here); on a fresh machine scontrol is absent until this fixture installs it."""
    setup = subprocess.run(
        ["bash", str(ROOT / "workflow/slurm/setup.sh")], capture_output=True, text=True, timeout=600
    )
    assert setup.returncode == 0, setup.stdout[-2000:] + setup.stderr[-2000:]
    yield
    subprocess.run(["bash", str(ROOT / "workflow/slurm/stop.sh")], timeout=120)


@pytest.fixture(scope="session")
def config():
    return validation.load(CONFIG)


REPORTED = io.reported_rows(ROOT / "paper" / "reported.yaml")  # the paper's values, typed once


def reported(row_id: str, si: float):
    """``si`` (an SI value of ours) converted to the unit of reported row ``row_id`` and wrapped
    for ``==`` against the paper's value within the row's tolerance (rel or abs)."""
    row = REPORTED[row_id]
    tol, ours = row["tolerance"], si * UNIT_SCALE[row.get("unit")]
    expected = pytest.approx(row["value"], rel=tol.get("rel"), abs=tol.get("abs"))
    return ours, expected


@pytest.fixture(scope="session")
def bases(config):
    """Modal bases of the default models, as the `modal` rule computes them."""
    m = config["modal"]
    return {
        model: model_basis(config, model, m["f_max"], m["local_energy_share"]) for model in "AB"
    }


@pytest.fixture(scope="session")
def vehicle(config):
    """Train and controller of the default config."""
    from maglev_bridge.vehicle.control import build_controller
    from maglev_bridge.vehicle.train import build_train

    train = build_train(config["train"])
    return train, build_controller(
        config["electromagnet"], config["controller"], train.static_force
    )


@pytest.fixture(scope="session")
def tracks(config, bases, vehicle):
    """Modal track-bridges of models A and B with every mode of the default basis."""
    import numpy as np

    from maglev_bridge.structure.track import modal_track

    train, _ = vehicle
    return {
        m: modal_track(
            b,
            np.arange(len(b["freq"])),
            config["bridge"]["damping"],
            train.magnet_length,
            config["simulation"]["shape_step"],
            config["electromagnet"]["load_model"],
            config["track"]["fastener_damping"] if b["springs"].size else 0.0,
        )
        for m, b in bases.items()
    }


@pytest.fixture(scope="session")
def sections(config):
    """The config sections a coupled run of a base model reads (``runner.run_case``)."""
    from maglev_bridge.interaction.runner import run_sections

    return run_sections(config)


@pytest.fixture(scope="session")
def default_runs(config, bases, sections):
    """The paper's two runs at 100 km/h on the default config (about 1 s each)."""
    from maglev_bridge.interaction.runner import run_case

    return {
        m: run_case(bases[m], config["cases"][f"{m}_100"], sections, f"{m}_100")[0] for m in "AB"
    }


@pytest.fixture(scope="session")
def comparison():
    targets = ["results/paper/comparison.csv", "results/paper/paper.html"]
    run = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", *targets],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    return pd.read_csv(ROOT / targets[0]).set_index("id")


SMOKE_RESULTS = "results/runs/smoke"  # the smoke config's results folder (its key `run`)
SMOKE_TARGETS = [
    f"{SMOKE_RESULTS}/tables/table2.csv",
    f"{SMOKE_RESULTS}/tables/modes_A.csv",
    f"{SMOKE_RESULTS}/tables/modes_B.csv",
    f"{SMOKE_RESULTS}/metrics/A_100.json",
    f"{SMOKE_RESULTS}/metrics/B_100.json",
    f"{SMOKE_RESULTS}/metrics/A_100_L7.2.json",
]
SMOKE = ["--configfile", "workflow/config/smoke.yaml"]


def scratch(path: Path) -> Path:
    """A scratch copy of the workflow (Snakefile copied; workflow/, paper/, src/ linked), so
    results/ of the checkout is never touched."""
    import shutil

    path.mkdir(parents=True, exist_ok=True)
    shutil.copy(ROOT / "Snakefile", path / "Snakefile")
    for name in ("workflow", "paper", "src"):
        (path / name).symlink_to(ROOT / name)
    return path


def cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    """``maglev-bridge ARGS`` as a user runs it (``python -m maglev_bridge``)."""
    return subprocess.run(
        [sys.executable, "-m", "maglev_bridge", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


def descendants(pid: int) -> list[tuple[int, str]]:
    """The processes below ``pid`` (children, theirs, ...), as (pid, command line), found by
    walking the process tree from /proc: a test signals only processes it started, never one
    found by a machine-wide name (another clone's jobs run on the same machine)."""
    children: dict[int, list[int]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            text = stat.read_text()
        except OSError:  # ended while we looked
            continue
        ppid = int(text.rsplit(")", 1)[1].split()[1])  # field 4; the name may hold spaces
        children.setdefault(ppid, []).append(int(stat.parent.name))
    out, todo = [], list(children.get(pid, []))
    while todo:
        child = todo.pop()
        try:
            cmdline = (Path("/proc") / str(child) / "cmdline").read_bytes()
        except OSError:
            continue
        out.append((child, cmdline.replace(b"\0", b" ").decode(errors="replace")))
        todo.extend(children.get(child, []))
    return out


def snakemake_in(workdir: Path, *args: str, cores: int = 2) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", str(cores), *args],
        cwd=workdir,
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="session")
def smoke_run(tmp_path_factory):
    """One uninterrupted run of the smoke DAG's SMOKE_TARGETS in a scratch workdir (read-only
    for the tests that share it: copy it before breaking anything)."""
    workdir = scratch(tmp_path_factory.mktemp("smoke"))
    run = snakemake_in(workdir, *SMOKE_TARGETS, *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir


LADDER = ("closed_form", "physics", "reproduction", "workflow")  # the rungs, in running order


def pytest_collection_modifyitems(items):
    """The verification ladder: every test is marked with its rung (its directory) and runs
    rung by rung, closed forms first, the SLURM scale-out test last (it is the slowest and
    needs nothing after it; ``slurm_cluster`` keeps scontrol answering all session)."""
    for item in items:
        rung = Path(item.path).parent.name
        if rung in LADDER:
            item.add_marker(getattr(pytest.mark, rung))

    def order(item):
        rung = Path(item.path).parent.name
        return (LADDER.index(rung) if rung in LADDER else -1, item.path.name == "test_slurm.py")

    items.sort(key=order)
