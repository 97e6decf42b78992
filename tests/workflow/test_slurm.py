"""Scale-out: a small speed sweep through a real one-node SLURM cluster (snakemake's slurm
executor, workflow/profiles/slurm) gives the same results as the local run.

Opt-in (it installs Debian's slurm and munge and starts daemons, as root): set MAGLEV_SLURM=1;
.ci/run does. "Same" means every number agrees to 1e-10 relative: two local runs give the same
bytes (tests/workflow/test_faults.py), but a SLURM job may see another CPU set, so OpenBLAS may
split ARPACK's reductions over another number of threads.
"""

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
SWEEP = "studies:\n  speed_sweep: {models: [B], speeds_kmh: [90.0, 100.0]}\n"
RESULTS = "results/runs/smoke"  # the smoke config's folder (sweep.yaml names none)
TARGET = f"{RESULTS}/studies/speed_sweep.csv"
pytestmark = [
    pytest.mark.skipif(
        os.environ.get("MAGLEV_SLURM") != "1", reason="set MAGLEV_SLURM=1 (CI does) to run SLURM"
    ),
]


def scratch(path: Path) -> Path:
    path.mkdir(parents=True)
    shutil.copy(ROOT / "Snakefile", path / "Snakefile")
    for name in ("workflow", "paper", "src"):
        (path / name).symlink_to(ROOT / name)
    (path / "sweep.yaml").write_text(SWEEP)
    return path


def run(path: Path, profile: str, timeout: int = 900) -> str:
    cmd = [
        "timeout",
        "-k",
        "10",
        str(timeout),
        sys.executable,
        "-m",
        "snakemake",
        "--profile",
        f"workflow/profiles/{profile}",
        TARGET,
        "--configfile",
        "workflow/config/smoke.yaml",
        "sweep.yaml",
    ]
    done = subprocess.run(cmd, cwd=path, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-4000:]
    return done.stdout + done.stderr


def numbers(path: Path) -> dict[str, float]:
    """Every number of the sweep table and of the metrics files, by a flat key."""
    out = {}
    table = pd.read_csv(path / TARGET)
    for _, row in table.iterrows():
        for col, value in row.items():
            if isinstance(value, float | int):
                out[f"{row['case']}.{col}"] = float(value)
    for js in sorted((path / RESULTS / "metrics").glob("*.json")):
        flat = pd.json_normalize(json.loads(js.read_text())).iloc[0]
        for key, value in flat.items():
            if isinstance(value, float | int) and not isinstance(value, bool):
                out[f"{js.stem}.{key}"] = float(value)
    return out


def assert_same(a: dict[str, float], b: dict[str, float]) -> None:
    assert a.keys() == b.keys()
    bad = {
        k: (a[k], b[k])
        for k in a
        if not (math.isnan(a[k]) and math.isnan(b[k]))
        and not math.isclose(a[k], b[k], rel_tol=1e-10, abs_tol=1e-18)
    }
    assert not bad, bad


@pytest.fixture(scope="module")
def local_results(tmp_path_factory):
    path = scratch(tmp_path_factory.mktemp("runs") / "local")
    run(path, "local")
    return numbers(path)


def test_sweep_through_slurm_matches_local(slurm_cluster, tmp_path, local_results):
    path = scratch(tmp_path / "slurm")
    output = run(path, "slurm")
    # modal A, B, the kernel's compilation, one grouped job for both simulations,
    # modal_summary, 2 metrics, the sweep
    assert output.count("has been submitted with SLURM jobid") == 8, output[-3000:]
    assert "Group job sims" in output  # short simulations share one SLURM job
    assert_same(local_results, numbers(path))
