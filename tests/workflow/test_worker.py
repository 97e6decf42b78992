"""The fork server behind every script job (pipeline/worker.py): a job run through it has the
status, streams and bytes of one run in its own process, a dead client's job dies with it, a
changed module or variable names another worker, and an idle worker exits."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from maglev_bridge.pipeline import worker

SCRIPT = """\
import sys
from maglev_bridge.pipeline.worker import forward
forward(__file__)
import os, pathlib, time
pathlib.Path(sys.argv[1]).write_text(str(os.getpid()))
mode = sys.argv[2]
if mode == "sleep":
    time.sleep(60)
elif mode == "exit":
    sys.exit(3)
elif mode == "raise":
    raise RuntimeError("boom in the job")
print("job ran in", os.getpid(), "cwd", os.getcwd(), "flag", os.environ.get("JOB_FLAG"))
"""


@pytest.fixture
def job(tmp_path):
    """Run the test script as a Snakemake job would (``python script args``), in an
    environment of this test's own (so its worker is this test's alone), idle after 2 s."""
    script = tmp_path / "job.py"
    script.write_text(SCRIPT)
    env = os.environ | {"MAGLEV_WORKER_IDLE": "2", "MAGLEV_TEST_WORKER": str(tmp_path)}
    env.pop(worker.OFF, None)

    def start(mode: str, **extra: str) -> tuple[subprocess.Popen, Path]:
        pid_file = tmp_path / f"{mode}.pid"
        cmd = [sys.executable, str(script), str(pid_file), mode]
        proc = subprocess.Popen(
            cmd, cwd=tmp_path, env=env | extra, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            text=True,
        )  # fmt: skip
        return proc, pid_file

    return start


def _wait_for(path: Path, seconds: float = 60.0) -> int:
    deadline = time.monotonic() + seconds
    while not (path.exists() and path.read_text()):
        assert time.monotonic() < deadline, f"{path} not written in {seconds} s"
        time.sleep(0.02)
    return int(path.read_text())


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except FileNotFoundError:
        return False
    return state != "Z"


def _parent(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


def test_status_streams_directory_and_environment_are_the_jobs(job):
    """The job runs in a forked child of the worker (another PID than the client's), in the
    client's directory and environment; its stdout reaches the client's, its exit status and
    an exception's traceback are the client's."""
    ran, pid_file = job("print", JOB_FLAG="first")
    out, err = ran.communicate(timeout=120)
    assert ran.returncode == 0, err
    child = _wait_for(pid_file)
    assert child != ran.pid
    assert f"job ran in {child} cwd {pid_file.parent} flag first" in out
    exited, _ = job("exit")
    assert exited.wait(timeout=60) == 3
    raised, _ = job("raise")
    _, err = raised.communicate(timeout=60)
    assert raised.returncode == 1
    assert "RuntimeError: boom in the job" in err


def test_a_killed_client_takes_its_job_with_it(job):
    """SIGKILL of the client (Snakemake cancelling a job, or killed itself) while the job runs:
    the worker kills the job's child within a second, and exits once idle."""
    client, pid_file = job("sleep")
    child = _wait_for(pid_file)
    server = _parent(child)
    assert server != client.pid and _alive(child)
    os.kill(client.pid, signal.SIGKILL)
    client.wait(timeout=10)
    deadline = time.monotonic() + 5
    while _alive(child):
        assert time.monotonic() < deadline, "the job outlived its client by 5 s"
        time.sleep(0.02)
    deadline = time.monotonic() + 30
    while _alive(server):
        assert time.monotonic() < deadline, "the idle worker did not exit (MAGLEV_WORKER_IDLE=2)"
        time.sleep(0.1)


def test_the_worker_is_named_by_code_and_environment(tmp_path, monkeypatch):
    """One changed byte of a module, or one changed variable, gives another worker name: no
    job runs in a worker that imported other code or read another environment."""
    package = tmp_path / "maglev_bridge"
    (package / "pipeline").mkdir(parents=True)
    module = package / "pipeline" / "stage.py"
    module.write_text("X = 1\n")
    monkeypatch.setattr(worker, "package_dir", lambda: package)
    env = {"PATH": "/usr/bin"}
    key = worker.worker_key(env)
    assert worker.worker_key(env | {worker.OFF: "1"}) == key  # its own switch names nothing
    assert worker.worker_key(env | {"OMP_NUM_THREADS": "2"}) != key
    module.write_text("X = 2\n")
    assert worker.worker_key(env) != key


def test_off_and_inside_a_child_the_job_runs_in_its_own_process(job):
    """MAGLEV_WORKER=0 (and SLURM_JOB_ID, a job on a cluster node) run the job in the client."""
    for extra in ({worker.OFF: "0"}, {"SLURM_JOB_ID": "1"}):
        ran, pid_file = job("print", **extra)
        out, err = ran.communicate(timeout=120)
        assert ran.returncode == 0, err
        assert _wait_for(pid_file) == ran.pid
        pid_file.unlink()
