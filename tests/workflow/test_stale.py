"""A result never outlives what made it: on the smoke DAG, a code change, a failed job after a
config change, a killed job and a damaged input each end in a rebuild or an error naming the
file, and a config change reruns exactly the jobs that read the changed value.

Runs happen in a private copy of the workflow whose ``src/`` and ``workflow/`` are copies (not
links), so a test may edit code without touching the checkout.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT, SMOKE, SMOKE_RESULTS, SMOKE_TARGETS, descendants, snakemake_in

TARGETS = [  # the smoke targets, Table 1, two figures, and a job below the compiled kernel only
    *SMOKE_TARGETS,
    f"{SMOKE_RESULTS}/tables/table1.csv",
    f"{SMOKE_RESULTS}/figures/fig06_modal_distribution.png",
    f"{SMOKE_RESULTS}/figures/fig07_deflections.png",
    f"{SMOKE_RESULTS}/identification/design/0.csv",
]


@pytest.fixture(scope="module")
def built(smoke_run, tmp_path_factory):
    """A complete smoke run of TARGETS in a workdir with its own copy of the code: the
    session's smoke run copied (results, Snakemake's records; its code links replaced by
    copies, mtimes kept), then the targets it lacks."""
    workdir = tmp_path_factory.mktemp("stale") / "work"
    shutil.copytree(smoke_run, workdir, symlinks=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.egg-info")
    for name in ("src", "workflow"):
        (workdir / name).unlink()
        shutil.copytree(ROOT / name, workdir / name, ignore=ignore)  # copy2: mtimes kept
    run = snakemake_in(workdir, *TARGETS, *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir


@pytest.fixture
def work(built, tmp_path):
    """A private copy of the built workdir (results, Snakemake's records, code)."""
    copy = tmp_path / "work"
    shutil.copytree(built, copy, symlinks=True)
    return copy


def plan(workdir: Path, *args: str) -> dict[str, dict]:
    """Every job of TARGETS, by name (``rule[wildcard=value]``, from its manifest's path), with
    its inputs, its outputs and whether Snakemake would run it (``--detailed-summary``). Rows
    are grouped into jobs by the manifests' outputs (the summary's log column is empty
    without Snakemake's records)."""
    run = snakemake_in(workdir, "--detailed-summary", *TARGETS, *SMOKE, *args)
    assert run.returncode == 0, run.stderr[-3000:]
    job_of = {}  # output -> its job's manifest
    for manifest in (workdir / f"{SMOKE_RESULTS}/provenance").rglob("*.json"):
        relative = str(manifest.relative_to(workdir))
        job_of[relative] = relative
        job_of |= dict.fromkeys(json.loads(manifest.read_text())["outputs"], relative)
    rows = [
        line.split("\t") for line in run.stdout.splitlines() if line.startswith(f"{SMOKE_RESULTS}/")
    ]
    by_manifest: dict[str, dict] = {}
    for output, _date, rule, log, inputs, _shell, _status, todo in rows:
        key = job_of.get(output) or (rule, log)  # a failed job's manifest is gone: its log
        job = by_manifest.setdefault(key, {"outputs": set(), "run": False})
        job["outputs"].add(output)
        job["inputs"] = set(inputs.split(",")) if inputs != "-" else set()
        job["run"] |= todo != "no update"
        if output.startswith(f"{SMOKE_RESULTS}/provenance/"):
            job["name"] = name(rule, output)
    return {job["name"]: job for job in by_manifest.values()}


def name(rule: str, manifest: str) -> str:
    """``simulate[case=A_100]`` from results/provenance/simulate/case-A_100.json."""
    stem = Path(manifest).stem
    if Path(manifest).parent.name == "provenance":
        return rule
    key, value = stem.split("-", 1)
    return f"{rule}[{key}={value}]"


def scheduled(jobs: dict[str, dict]) -> set[str]:
    return {n for n, j in jobs.items() if j["run"]}


def roots(jobs: dict[str, dict]) -> set[str]:
    """Scheduled jobs that read no output of another scheduled job: those that rerun for a
    reason of their own."""
    made = {o for n in scheduled(jobs) for o in jobs[n]["outputs"]}
    return {n for n in scheduled(jobs) if not jobs[n]["inputs"] & made}


def downstream(jobs: dict[str, dict], start: set[str]) -> set[str]:
    """``start`` and every job that reads, directly or not, an output of one of them."""
    out, todo = set(start), list(start)
    while todo:
        made = jobs[todo.pop()]["outputs"]
        for n, j in jobs.items():
            if n not in out and j["inputs"] & made:
                out.add(n)
                todo.append(n)
    return out


@pytest.fixture(scope="module")
def built_plan(built):
    """The plan of the complete run (every job, its inputs and outputs; nothing to do)."""
    return plan(built)


def test_a_full_run_leaves_nothing_to_do(built_plan):
    assert scheduled(built_plan) == set()


MODULES = [  # one per floor, a module imported by name (drawings) and one every job runs (io);
    # tests/workflow/test_provenance.py shows every module in some rule's code input
    "structure/elements.py",
    "vehicle/control.py",
    "interaction/kernel.py",
    "analysis/metrics.py",
    "report/drawings.py",
    "pipeline/io.py",
]


@pytest.mark.parametrize("module", MODULES)
def test_a_code_change_reruns_exactly_the_rules_that_import_it(work, built_plan, module):
    """A statement appended to one module: Snakemake reruns exactly the jobs whose code input
    (their adapter's import closure) holds it, and what is downstream of them."""
    path = f"src/maglev_bridge/{module}"
    holders = {n for n, j in built_plan.items() if path in j["inputs"]}
    assert holders, f"no job of the targets runs {path}"
    with open(work / path, "a") as f:
        f.write("CODE_CHANGED = True\n")
    after = plan(work)
    assert roots(after) <= holders
    assert scheduled(after) == downstream(after, holders)


def test_a_comment_reruns_nothing(work):
    """Comments and blank lines in a module and an adapter (and a re-wrapped line) do not
    execute: nothing reruns (``provenance.code_digest``), although the files are newer than
    every result."""
    for path in ("src/maglev_bridge/pipeline/io.py", "workflow/scripts/simulate.py"):
        with open(work / path, "a") as f:
            f.write("\n# a comment only\n\n")
    assert scheduled(plan(work)) == set()


SMOKE_CASES = ("A_100", "A_100_L7.2", "B_100")
DESIGN = "identification_design[batch=0]"  # sets every unknown per sample
CHANGES = {  # an override -> the jobs that read the changed value and no changed result (spec)
    "bridge: {damping: {zeta: 0.03}}": {f"simulate[case={c}]" for c in SMOKE_CASES},
    "track: {k_support: 8.0e+7}": {"modal[model=A]"},  # then A's runs and the design
    "electromagnet: {pole_area: 0.02}": {DESIGN} | {f"simulate[case={c}]" for c in SMOKE_CASES},
    "metrics: {acc_bands: {local: [56.0, 75.0]}}": {DESIGN}
    | {f"metrics[case={c}]" for c in SMOKE_CASES},
    "modal: {fig06_f_max: 90.0}": {"fig06"},
}


def test_a_value_set_to_what_it_was_reruns_nothing(built):
    """In a file that reorders the section's keys too (a dry plan: the built run is kept)."""
    (built / "same.yaml").write_text("bridge: {damping: {zeta: 0.02, f_pair: [7.0, 70.0]}}\n")
    assert scheduled(plan(built, "same.yaml")) == set()


@pytest.mark.parametrize("override", list(CHANGES))
def test_a_config_change_reruns_exactly_the_jobs_that_read_it(built, override):
    """Each override reruns the jobs that read it (and the config record, which reads every
    value), plus what is downstream of them, and nothing else (a dry plan of the built run,
    which it leaves as it is)."""
    new = built / f"new_{list(CHANGES).index(override)}.yaml"
    new.write_text(override + "\n")
    jobs = plan(built, new.name)
    assert roots(jobs) == CHANGES[override] | {"resolved_config"}
    assert scheduled(jobs) == downstream(jobs, roots(jobs))
    assert "modal[model=B]" not in scheduled(jobs)


def test_a_failed_job_after_a_config_change_is_rerun_not_kept(work):
    """zeta 0.0 makes model A unstable: the simulation fails and is removed; the same command
    again reruns it (and fails again, naming the case) instead of keeping the metrics of zeta
    0.02 as if they were current."""
    (work / "z0.yaml").write_text("bridge: {damping: {zeta: 0.0}}\n")
    target = f"{SMOKE_RESULTS}/metrics/A_100.json"
    for _ in range(2):
        run = snakemake_in(work, target, *SMOKE, "z0.yaml")
        assert run.returncode != 0
        assert "Nothing to be done" not in run.stdout + run.stderr
        assert "case A_100: the linearised coupled system is unstable" in run.stdout + run.stderr


def test_a_killed_simulation_after_a_config_change_is_rerun_not_kept(work):
    """A new dt, and the simulate process killed (as the OOM killer would) while it runs: the
    next dry run schedules the simulation and its metrics again. The victim is a descendant of
    the snakemake process this test started (never a process found by name machine-wide)."""
    (work / "dt.yaml").write_text("simulation: {dt: 2.0e-4}\n")
    target = f"{SMOKE_RESULTS}/metrics/A_100.json"
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", target, *SMOKE, "dt.yaml"]
    proc = subprocess.Popen(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline, victim = time.monotonic() + 120, None
    while victim is None and proc.poll() is None and time.monotonic() < deadline:
        pids = [p for p, cmdline in descendants(proc.pid) if "simulate.py" in cmdline]
        victim = pids[0] if pids else None
        time.sleep(0.05)
    assert victim is not None, "the simulate job never started"
    os.kill(victim, signal.SIGKILL)
    assert proc.wait(timeout=120) != 0
    assert {"simulate[case=A_100]", "metrics[case=A_100]"} <= scheduled(plan(work, "dt.yaml"))


def test_a_truncated_basis_is_rebuilt_with_its_table_to_the_same_bytes(work):
    """A cut basis: its job (and so its sibling, the mode table, edited here too) reruns in the
    same run, and what reads it after that."""
    basis, table = (
        work / f"{SMOKE_RESULTS}/modal/A.npz",
        work / f"{SMOKE_RESULTS}/tables/modes_A.csv",
    )
    data, rows = basis.read_bytes(), table.read_text()
    basis.write_bytes(data[: len(data) // 2])
    table.write_text(rows.replace("bending", "b3nding", 1))  # same size: a digest sees it
    run = snakemake_in(work, *TARGETS, *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    assert f"{SMOKE_RESULTS}/modal/A.npz and its job's other outputs to rebuild" in run.stderr
    assert "but rule `modal` wrote" in run.stderr
    assert basis.read_bytes() == data and table.read_text() == rows
    assert scheduled(plan(work)) == set()


def test_a_final_result_edited_in_place_is_rebuilt(work):
    """A metrics file with one digit changed (same size): rebuilt, not kept as current."""
    metrics = work / f"{SMOKE_RESULTS}/metrics/B_100.json"
    text = metrics.read_text()
    digit = next(i for i, c in enumerate(text) if c.isdigit() and c != "9")
    metrics.write_text(text[:digit] + str(int(text[digit]) + 1) + text[digit + 1 :])
    assert scheduled(plan(work)) == {"metrics[case=B_100]"}
    run = snakemake_in(work, *TARGETS, *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    assert metrics.read_text() == text


def test_an_input_changed_in_place_is_refused_naming_it(work):
    """Bytes of the basis overwritten, its size kept, and the job that reads it run alone
    (``--allowed-rules``: the check before the DAG cannot rebuild the basis): the job refuses,
    naming the file and the rule that wrote it."""
    basis = work / f"{SMOKE_RESULTS}/modal/A.npz"
    data = bytearray(basis.read_bytes())
    middle = len(data) // 2
    data[middle : middle + 8] = bytes(b ^ 0xFF for b in data[middle : middle + 8])
    basis.write_bytes(bytes(data))
    run = snakemake_in(
        work, "--forcerun", "table2", "--allowed-rules", "table2",
        f"{SMOKE_RESULTS}/tables/table2.csv", *SMOKE,
    )  # fmt: skip
    assert run.returncode != 0
    assert (
        f"{SMOKE_RESULTS}/modal/A.npz: changed after rule `modal` wrote it"
        in run.stdout + run.stderr
    )


@pytest.mark.parametrize("records", ["removed", "cleaned"])
def test_without_snakemakes_records_a_config_change_still_reruns(work, records):
    """``rm -rf .snakemake`` or ``--cleanup-metadata``: a new dt reruns the runs and their
    metrics (the manifests hold each job's fingerprint), and an unstable zeta = 0 fails naming
    the case instead of "Nothing to be done"."""
    if records == "removed":
        shutil.rmtree(work / ".snakemake")
    else:
        manifests = list((work / f"{SMOKE_RESULTS}/provenance").rglob("*.json"))
        outputs = [str(m.relative_to(work)) for m in manifests]
        outputs += [o for m in manifests for o in json.loads(m.read_text())["outputs"]]
        run = snakemake_in(work, "--cleanup-metadata", *outputs, *SMOKE)
        assert run.returncode == 0, run.stderr[-3000:]
    assert scheduled(plan(work)) == set()
    (work / "dt.yaml").write_text("simulation: {dt: 2.0e-4}\n")
    runs = {f"{rule}[case={c}]" for c in SMOKE_CASES for rule in ("simulate", "metrics")}
    assert runs <= scheduled(plan(work, "dt.yaml"))
    (work / "z0.yaml").write_text("bridge: {damping: {zeta: 0.0}}\n")
    run = snakemake_in(work, f"{SMOKE_RESULTS}/metrics/A_100.json", *SMOKE, "z0.yaml")
    assert run.returncode != 0
    assert "case A_100: the linearised coupled system is unstable" in run.stdout + run.stderr


@pytest.mark.parametrize("mtimes", ["kept", "new"])
def test_finished_results_copied_to_another_clone_leave_nothing_to_do(built, tmp_path, mtimes):
    """``cp -a`` (mtimes kept) and ``cp -r`` (new mtimes) of the whole project, Snakemake's
    records left behind, to another path: nothing to do there."""
    copy = tmp_path / "clone"
    copier = shutil.copy2 if mtimes == "kept" else shutil.copy
    shutil.copytree(built, copy, symlinks=True, copy_function=copier,
                    ignore=shutil.ignore_patterns(".snakemake"))  # fmt: skip
    assert scheduled(plan(copy)) == set()


def test_jobs_run_the_workflows_own_code_not_the_installed_package(work):
    """The copy's ``src/`` edited (a 2nd-order low-pass instead of the 4th): the rerun metrics
    are those of the edited code. Every job imports the copy's package, although this test's
    interpreter has the checkout's installed (the jobs inherit the Snakefile's PYTHONPATH)."""
    metrics = work / f"{SMOKE_RESULTS}/metrics/A_100.json"
    before = json.loads(metrics.read_text())["bridge_acc20_max"]
    signals = work / "src/maglev_bridge/analysis/signals.py"
    text = signals.read_text()
    assert "\nFILTER_ORDER = 4\n" in text
    signals.write_text(text.replace("\nFILTER_ORDER = 4\n", "\nFILTER_ORDER = 2\n"))
    run = snakemake_in(work, str(metrics.relative_to(work)), *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    after = json.loads(metrics.read_text())["bridge_acc20_max"]
    assert abs(after / before - 1) > 1e-3  # 0.0346 -> 0.0328 m/s^2 on the smoke config


def test_a_job_importing_another_checkouts_package_is_refused(tmp_path):
    from maglev_bridge.pipeline.provenance import ProvenanceError, check_package

    check_package(ROOT)  # this test's own package: accepted
    with pytest.raises(ProvenanceError, match=f"{ROOT}/src/maglev_bridge.*{tmp_path}/src"):
        check_package(tmp_path)
