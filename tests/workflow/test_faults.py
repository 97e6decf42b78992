"""Fault injection on the smoke DAG: a run killed mid-way resumes to the same bytes as an
uninterrupted one, and physically bad inputs are refused with the key named and no output left
behind (damaged intermediates: tests/workflow/test_stale.py).

Each run happens in a scratch copy of the workflow (as in tests/workflow/test_workflow.py).
"""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import SMOKE as SMOKE_ARGS
from conftest import SMOKE_RESULTS, SMOKE_TARGETS, scratch, snakemake_in

TARGETS, SMOKE = SMOKE_TARGETS, SMOKE_ARGS


def command(*args: str) -> list[str]:
    return [sys.executable, "-m", "snakemake", "--cores", "2", *args]


def snakemake(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    return snakemake_in(workdir, *args)


def results(workdir: Path) -> dict[str, bytes]:
    return {
        p.relative_to(workdir).as_posix(): p.read_bytes()
        for p in sorted((workdir / SMOKE_RESULTS).rglob("*"))
        if p.suffix in (".csv", ".npz", ".json") and "benchmarks" not in p.parts
    }


@pytest.fixture
def reference(smoke_run, tmp_path):
    """A private copy of the shared smoke run (results and Snakemake's records)."""
    copy = tmp_path / "reference"
    shutil.copytree(smoke_run, copy, symlinks=True)
    return copy


def test_killed_run_resumes_to_the_same_bytes(smoke_run, tmp_path):
    """kill -9 of the whole Snakemake process group once the first simulation is written, then
    --unlock and --rerun-incomplete: every table, npz and json equals the uninterrupted run's,
    byte for byte (the npz members carry no time stamp, the modes are canonical)."""
    workdir = scratch(tmp_path / "killed")
    proc = subprocess.Popen(
        command(*TARGETS, *SMOKE),
        cwd=workdir,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 300
    while not list((workdir / f"{SMOKE_RESULTS}/sim").glob("*.npz")) and proc.poll() is None:
        assert time.monotonic() < deadline, "no simulation written in 300 s"
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert proc.returncode != 0, "the run ended before it could be killed"
    missing = [t for t in TARGETS if not (workdir / t).exists()]
    assert missing, "every target existed when the run was killed"
    assert snakemake(workdir, "--unlock", *SMOKE).returncode == 0
    resumed = snakemake(workdir, *TARGETS, *SMOKE, "--rerun-incomplete")
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    ours, theirs = results(workdir), results(smoke_run)
    assert sorted(ours) == sorted(theirs)
    differ = [name for name in ours if ours[name] != theirs[name]]
    assert not differ, f"differ from the uninterrupted run: {differ}"


BAD_RUNS = {
    "coupled instability": (
        "bridge: {damping: {zeta: 0.005}}\n",
        f"{SMOKE_RESULTS}/sim/A_100.npz",
        "case A_100: the linearised coupled system is unstable",
    ),
    "histories above the memory limit": (
        "simulation: {memory_limit: 2.2e+9}\ncases: {A_1: {model: A, speed_kmh: 1.0}}\n",
        f"{SMOKE_RESULTS}/sim/A_1.npz",
        "case A_1: its histories need 3.00 GB",  # 58 modes and 10 pseudo-modes
    ),
}


@pytest.mark.parametrize("name", list(BAD_RUNS))
def test_bad_run_is_refused_before_a_step_and_leaves_nothing(reference, name):
    """Refusals that need the modal basis (after `modal`, before the first step)."""
    text, target, message = BAD_RUNS[name]
    (reference / "bad.yaml").write_text(text)
    run = snakemake(reference, target, *SMOKE, "bad.yaml")
    assert run.returncode != 0
    assert message in run.stderr + run.stdout
    assert not (reference / target).exists()


BAD_CONFIGS = {
    "coarse dt": ("simulation: {dt: 0.002}\n", "config key 'simulation.dt': 0.002 s is above"),
    "gains below the levitation stiffness": (
        "controller: {kp: 3000.0}\n",
        "config key 'controller.kp': 3000.0 A/m must exceed i0/c0",
    ),
    "variant with a string": (
        "variants: {Ax: {base: A, track: {k_support: stiff}}}\n"
        "cases: {Ax_100: {model: Ax, speed_kmh: 100.0}}\n",
        "config key 'variants.Ax.track.k_support': 'stiff' is not of type 'number'",
    ),
}


@pytest.mark.parametrize("name", list(BAD_CONFIGS))
def test_bad_config_is_refused_before_any_job(tmp_path, name):
    text, message = BAD_CONFIGS[name]
    workdir = scratch(tmp_path / "bad")
    (workdir / "bad.yaml").write_text(text)
    run = snakemake(workdir, *TARGETS, *SMOKE, "bad.yaml")
    assert run.returncode != 0
    assert message in run.stderr + run.stdout
    assert not (workdir / SMOKE_RESULTS).exists()


def test_one_train_on_models_a_and_b_is_two_modal_jobs_not_four(tmp_path):
    """A basis is keyed by the model, never by the vehicle: cases naming other vehicles (an
    EMS train entry, a sprung mass) on A and B, and variants that change only the train (or
    the damping), schedule the modal jobs of A and B alone; a request for a shared variant's
    own basis is refused naming the one it runs on."""
    import re

    workdir = scratch(tmp_path / "shared")
    (workdir / "train.yaml").write_text(
        "variants:\n  A_t: {base: A, train: {l_s: 0.7}}\n  B_t: {base: B, train: {l_s: 0.7}}\n"
        "cases:\n  A_t_100: {model: A_t, speed_kmh: 100.0}\n"
        "  B_t_100: {model: B_t, speed_kmh: 100.0}\n"
        "  A_110_s1: {model: A, speed_kmh: 110.0, vehicle: beijing_s1}\n"
        "  B_110_s1: {model: B, speed_kmh: 110.0, vehicle: beijing_s1}\n"
        "  B_110_yy: {model: B, speed_kmh: 110.0, vehicle: yang_yau}\n"
    )  # 110 km/h: a speed no sweep of the config runs (a run twice under two names is refused)
    cases = ("A_t_100", "B_t_100", "A_110_s1", "B_110_s1", "B_110_yy")
    targets = [f"{SMOKE_RESULTS}/metrics/{c}.json" for c in cases]
    run = snakemake(workdir, "-n", *targets, *SMOKE, "train.yaml")
    assert run.returncode == 0, run.stderr
    jobs = dict(re.findall(r"^(\w+)\s+(\d+)$", run.stdout, re.M))
    assert jobs["modal"] == "2" and jobs["simulate"] == "5"
    run = snakemake(workdir, "-n", f"{SMOKE_RESULTS}/modal/B_t.npz", *SMOKE, "train.yaml")
    assert run.returncode != 0
    assert "'B_t' runs on the modal basis of 'B'" in run.stderr + run.stdout
    assert f"ask for {SMOKE_RESULTS}/modal/B.npz" in run.stderr + run.stdout


def test_target_that_is_not_a_case_is_named(tmp_path):
    workdir = scratch(tmp_path / "target")
    run = snakemake(workdir, "-n", f"{SMOKE_RESULTS}/sim/A_99.npz", *SMOKE)
    assert run.returncode != 0
    assert "'A_99' is not a configured case (config key 'cases'" in run.stderr + run.stdout
