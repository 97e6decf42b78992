"""A result never outlives what made it: on the smoke DAG, a code change, a failed job after a
config change, a killed job and a damaged input each end in a rebuild or an error naming the
file, and a config change reruns exactly the jobs that read the changed value.

Runs happen in a private copy of the workflow whose ``src/`` and ``workflow/`` are copies (not
links), so a test may edit code without touching the checkout.
"""

import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT, SMOKE, SMOKE_TARGETS, snakemake_in

TARGETS = [  # the smoke targets, Table 1, two figures, and a job below the compiled kernel only
    *SMOKE_TARGETS,
    "results/tables/table1.csv",
    "results/figures/fig06_modal_distribution.png",
    "results/figures/fig07_deflections.png",
    "results/identification/design/0.csv",
]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A complete smoke run of TARGETS in a workdir with its own copy of the code."""
    workdir = tmp_path_factory.mktemp("stale") / "work"
    workdir.mkdir()
    shutil.copy(ROOT / "Snakefile", workdir / "Snakefile")
    ignore = shutil.ignore_patterns("__pycache__", "*.egg-info")
    for name in ("src", "workflow"):
        shutil.copytree(ROOT / name, workdir / name, ignore=ignore)  # copy2: mtimes kept
    (workdir / "paper").symlink_to(ROOT / "paper")
    run = snakemake_in(workdir, *TARGETS, *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir


@pytest.fixture
def work(built, tmp_path):
    """A private copy of the built workdir (results, Snakemake's records, code)."""
    copy = tmp_path / "work"
    shutil.copytree(built, copy, symlinks=True)
    return copy


def jobs(run: subprocess.CompletedProcess) -> list[dict[str, str]]:
    """The jobs a dry run schedules: rule, wildcards, reason and inputs."""
    out, job = [], None
    for line in run.stdout.splitlines():
        head = re.match(r"^(?:local)?rule (\w+):$", line)
        if head:
            job = {"rule": head.group(1), "wildcards": "", "reason": "", "input": ""}
            out.append(job)
            continue
        field = re.match(r"^\s+(reason|wildcards|input): (.*)$", line)
        if job is not None and field:
            job[field.group(1)] = field.group(2)
    return out


def dry(workdir: Path, *args: str) -> list[dict[str, str]]:
    run = snakemake_in(workdir, "-n", *TARGETS, *SMOKE, *args)
    assert run.returncode == 0, run.stderr[-3000:]
    return jobs(run)


def name(job: dict[str, str]) -> str:
    return f"{job['rule']}[{job['wildcards']}]" if job["wildcards"] else job["rule"]


DOWNSTREAM = "Input files updated by another job"


def test_a_full_run_leaves_nothing_to_do(built):
    assert dry(built) == []


MODULES = [  # one or more per floor, and the modules imported by name or only by the paper
    "structure/elements.py",
    "vehicle/control.py",
    "interaction/kernel.py",
    "analysis/signals.py",
    "analysis/metrics.py",
    "report/run_figures.py",
    "report/drawings.py",
    "pipeline/io.py",
    "pipeline/tables.py",
]


@pytest.mark.parametrize("module", MODULES)
def test_a_code_change_reruns_exactly_the_rules_that_import_it(work, module):
    """A comment appended to one module: the jobs that Snakemake reruns for it are exactly the
    jobs whose code input (their adapter's import closure) holds it; every other job it
    schedules is downstream of one of those."""
    path = f"src/maglev_bridge/{module}"
    holders = {name(j) for j in dry(work, "--forceall") if path in j["input"].split(", ")}
    assert holders, f"no job of the smoke targets runs {path}"
    with open(work / path, "a") as f:
        f.write("# a comment: code changed\n")
    scheduled = dry(work)
    direct = {name(j) for j in scheduled if path in j["reason"]}
    assert direct == holders
    for j in scheduled:
        assert name(j) in direct or DOWNSTREAM in j["reason"], (name(j), j["reason"])


SMOKE_CASES = ("A_100", "A_100_L7.2", "B_100")
A_CASES = ("A_100", "A_100_L7.2")
DESIGN = "identification_design[batch=0]"  # sets every unknown per sample
CHANGES = {  # an override -> the jobs that read the changed value (a hand-written spec)
    "bridge: {damping: {zeta: 0.03}}": {f"simulate[case={c}]" for c in SMOKE_CASES},
    "track: {k_support: 8.0e+7}": {"modal[model=A]", DESIGN}
    | {f"simulate[case={c}]" for c in A_CASES},
    "electromagnet: {pole_area: 0.02}": {DESIGN} | {f"simulate[case={c}]" for c in SMOKE_CASES},
    "metrics: {acc_bands: {local: [56.0, 75.0]}}": {DESIGN}
    | {f"metrics[case={c}]" for c in SMOKE_CASES},
    "modal: {fig06_f_max: 90.0}": {"fig06"},
}


@pytest.mark.parametrize("override", list(CHANGES))
def test_a_config_change_reruns_exactly_the_jobs_that_read_it(work, override):
    """Each override reruns the jobs that read it (and the config record), plus what is
    downstream of them; a value set to what it was reruns nothing."""
    (work / "same.yaml").write_text("bridge: {damping: {zeta: 0.02, f_pair: [7.0, 70.0]}}\n")
    assert dry(work, "same.yaml") == []
    (work / "new.yaml").write_text(override + "\n")
    scheduled = dry(work, "new.yaml")
    direct = {name(j) for j in scheduled if DOWNSTREAM not in j["reason"]}
    assert direct == CHANGES[override] | {"resolved_config"}
    assert all("Params have changed" in j["reason"] or DOWNSTREAM in j["reason"] for j in scheduled)


def test_a_failed_job_after_a_config_change_is_rerun_not_kept(work):
    """zeta 0.0 makes model A unstable: the simulation fails and is removed; the same command
    again reruns it (and fails again, naming the case) instead of keeping the metrics of zeta
    0.02 as if they were current."""
    (work / "z0.yaml").write_text("bridge: {damping: {zeta: 0.0}}\n")
    target = "results/metrics/A_100.json"
    for _ in range(2):
        run = snakemake_in(work, target, *SMOKE, "z0.yaml")
        assert run.returncode != 0
        assert "Nothing to be done" not in run.stdout + run.stderr
        assert "case A_100: the linearised coupled system is unstable" in run.stdout + run.stderr


def test_a_killed_simulation_after_a_config_change_is_rerun_not_kept(work):
    """A new dt, and the simulate process killed (as the OOM killer would) while it runs: the
    next dry run schedules the simulation and its metrics again."""
    (work / "dt.yaml").write_text("simulation: {dt: 2.0e-4}\n")
    target = "results/metrics/A_100.json"
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", target, *SMOKE, "dt.yaml"]
    proc = subprocess.Popen(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline, victim = time.monotonic() + 120, None
    while victim is None and proc.poll() is None and time.monotonic() < deadline:
        ps = subprocess.run(["pgrep", "-f", "simulate.py"], capture_output=True, text=True)
        pids = [int(p) for p in ps.stdout.split() if int(p) != proc.pid]
        victim = pids[0] if pids else None
        time.sleep(0.05)
    assert victim is not None, "the simulate job never started"
    os.kill(victim, signal.SIGKILL)
    assert proc.wait(timeout=120) != 0
    scheduled = {name(j) for j in jobs(snakemake_in(work, "-n", target, *SMOKE, "dt.yaml"))}
    assert {"simulate[case=A_100]", "metrics[case=A_100]"} <= scheduled


def test_a_truncated_basis_is_removed_and_rebuilt_to_the_same_bytes(work):
    basis = work / "results/modal/A.npz"
    data = basis.read_bytes()
    basis.write_bytes(data[: len(data) // 2])
    run = snakemake_in(work, *TARGETS, *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "damaged result results/modal/A.npz" in run.stderr
    assert "rule `modal` wrote" in run.stderr
    assert basis.read_bytes() == data


def test_an_input_changed_in_place_is_refused_naming_it(work):
    """Bytes of the basis overwritten, its size kept (no size check sees it): the next job that
    reads it refuses, naming the file and the rule that wrote it."""
    basis = work / "results/modal/A.npz"
    data = bytearray(basis.read_bytes())
    middle = len(data) // 2
    data[middle : middle + 8] = bytes(b ^ 0xFF for b in data[middle : middle + 8])
    basis.write_bytes(bytes(data))
    run = snakemake_in(work, "--forcerun", "table2", "results/tables/table2.csv", *SMOKE)
    assert run.returncode != 0
    assert "results/modal/A.npz: changed after rule `modal` wrote it" in run.stdout + run.stderr
