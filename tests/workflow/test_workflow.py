"""The Snakemake DAG: dry run, a smoke run of the modal rules, and config errors at parse time.

Each run happens in a scratch copy of the workflow (Snakefile, workflow/, paper/, src/ linked),
so results/ of the checkout is never touched.
"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import SMOKE_RESULTS

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


@pytest.fixture
def workdir(tmp_path):
    shutil.copy(ROOT / "Snakefile", tmp_path / "Snakefile")
    for name in ("workflow", "paper", "src"):
        (tmp_path / name).symlink_to(ROOT / name)
    return tmp_path


def snakemake(workdir, *args):
    return subprocess.run(
        [*SNAKEMAKE, "--cores", "1", *args],
        cwd=workdir,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_dry_run_lists_every_rule(workdir):
    run = snakemake(workdir, "-n")
    assert run.returncode == 0, run.stderr
    for rule in ("modal", "table2", "fig05", "fig06", "fig13", "simulate", "all"):
        assert rule in run.stdout


def test_smoke_run_of_modal_rules(smoke_run):
    workdir = smoke_run
    modes = (workdir / SMOKE_RESULTS / "tables/modes_A.csv").read_text().splitlines()
    assert modes[0].startswith("mode,freq_hz,kind,wavelength_m")
    assert any(",local," in line for line in modes)
    table = (workdir / SMOKE_RESULTS / "tables/table2.csv").read_text().splitlines()
    assert table[0] == "model,mode_type,mode,description,freq_hz,wavelength_m"
    assert len(table) == 1 + 3 + 3 + 6
    assert (workdir / SMOKE_RESULTS / "benchmarks/modal/A.tsv").exists()


def test_smoke_run_of_simulate(smoke_run):
    import numpy as np

    from maglev_bridge.pipeline.io import load_npz

    workdir = smoke_run
    r, meta = load_npz(workdir / SMOKE_RESULTS / "sim/A_100.npz")
    n_t = len(r["t"])
    for key in ("bridge_disp", "bridge_acc", "rail_disp", "rail_acc"):
        assert r[key].shape == (n_t,)
    for key, rows in (
        ("force", 60),
        ("gap", 60),
        ("current", 60),
        ("body_acc", 15),
        ("frame_acc", 15),
        ("q", meta["n_modes"] + meta["pseudo_modes"]),  # the pseudo-modes after the modes
    ):
        assert r[key].shape == (rows, n_t), key
    assert meta["case"] == "A_100" and meta["model"] == "A" and meta["speed_kmh"] == 100.0
    assert meta["stability"]["stable"] is True
    assert 1.7e-3 < r["bridge_disp"].max() < 2.1e-3  # downward positive, ~1.86 mm
    assert np.abs(r["force"][:, 0] - meta["static_force"]).max() < 1e-6 * meta["static_force"]
    assert (workdir / SMOKE_RESULTS / "benchmarks/simulate/A_100.tsv").exists()
    _, truncated = load_npz(workdir / SMOKE_RESULTS / "sim/A_100_L7.2.npz")
    basis, _ = load_npz(workdir / SMOKE_RESULTS / "modal/A.npz")
    kept = np.array(truncated["modes"])
    local = kept[basis["kind"][kept] == "local"]
    assert len(local) == 2  # the up/down-track pair of the 7.2 m mode, nothing else local
    assert basis["wavelength"][local] == pytest.approx(7.2, rel=0.02)
    assert set(np.flatnonzero(basis["kind"] == "global")) <= set(kept)


def test_bad_config_stops_the_run_naming_the_key(workdir):
    bad = workdir / "bad.yaml"
    bad.write_text("bridge:\n  girder:\n    mass: -5.0\n")
    run = snakemake(workdir, "-n", "--configfile", str(bad))
    assert run.returncode != 0
    assert "config key 'bridge.girder.mass'" in run.stderr + run.stdout
    assert "allowed range [500, 50000]" in run.stderr + run.stdout


@pytest.mark.parametrize(
    "text,key",
    [
        (
            "identification:\n  unknowns:\n    zeta: {key: bridge.damping.zeta, range: [0.03, 0.01]"
            ", source: x y z}\n",
            "config key 'identification.unknowns.zeta.range': min 0.03 is not below max 0.01",
        ),
        ("electromagnet:\n  load_model: nodal\n", "config key 'electromagnet.load_model'"),
        ("track:\n  fastener_damping: -1.0\n", "config key 'track.fastener_damping'"),
    ],
)
def test_bad_identification_input_is_refused_before_any_job(workdir, text, key):
    bad = workdir / "bad.yaml"
    bad.write_text(text)
    run = snakemake(workdir, "-n", "--configfile", str(bad))
    assert run.returncode != 0
    assert key in run.stderr + run.stdout
    assert not (workdir / "results").exists()


def readme_walkthrough() -> list[tuple[str, str]]:
    """(language, code) of the fenced blocks of the README's study walk-through."""
    text = (ROOT / "README.md").read_text()
    start = text.index("## Adding a study")
    section = text[start : text.index("\n## ", start + 3)]
    return re.findall(r"```(\w+)\n(.*?)```", section, flags=re.S)


def test_readme_study_walkthrough(tmp_path):
    """README 'Adding a study', block by block: the config file and the command as written
    (on the default config, a scratch workdir); the table has one row per swept value with the
    value as a column, the run the config already makes is shared (``A_100``), the damping
    really reaches the runs, and the figure is drawn against the swept key."""
    (config_yaml, sweep), (sh, command) = readme_walkthrough()
    assert config_yaml == "yaml" and sh == "sh" and command.startswith("snakemake ")
    shutil.copy(ROOT / "Snakefile", tmp_path / "Snakefile")
    for name in ("paper", "src", "workflow"):
        (tmp_path / name).symlink_to(ROOT / name)
    (tmp_path / "damping.yaml").write_text(sweep)
    bin_dir = str(Path(sys.executable).parent)
    run = subprocess.run(
        command.strip(), shell=True, cwd=tmp_path, capture_output=True, text=True, timeout=900,
        env={**os.environ, "PATH": f"{bin_dir}:{os.environ['PATH']}"},
    )  # fmt: skip
    assert run.returncode == 0, run.stderr[-3000:]
    import pandas as pd

    from maglev_bridge.report.study_figures import sweep

    out = tmp_path / "results/runs/damping"
    table = pd.read_csv(out / "studies/damping.csv").set_index("case")
    assert list(table.index) == ["A_100", "A_zeta0.03_100", "A_zeta0.04_100"]
    assert list(table["bridge.damping.zeta"]) == [0.02, 0.03, 0.04]
    assert set(table["model"]) == {"A"}
    acc = table["rail_acc80_max"]
    assert acc["A_100"] > acc["A_zeta0.03_100"] > acc["A_zeta0.04_100"]  # more damping, less
    assert (out / "figures/study_damping.png").stat().st_size > 10_000
    assert sweep(table.reset_index(), ["bridge.damping.zeta"])["xlabel"] == "bridge.damping.zeta"
    assert not (out / "modal/A_zeta0.03.npz").exists()  # damping shapes no mode: A's basis


def test_a_third_low_pass_cut_off_runs_to_the_sweep_and_the_readme(smoke_run, tmp_path):
    """The smoke config's ``metrics.lowpass: [20, 50, 80]`` (one cut-off beyond the paper's):
    every run's metrics, the speed-sweep table and figure and results/README.md carry the
    50 Hz rows, and the table's 50 Hz value is the stored record low-passed at 50 Hz (not a
    neighbour's column)."""
    import json

    import numpy as np
    import pandas as pd

    from conftest import SMOKE, snakemake_in
    from maglev_bridge.analysis.signals import lowpass
    from maglev_bridge.pipeline.io import load_npz
    from maglev_bridge.report.study_figures import speed_sweep

    work = tmp_path / "w"
    shutil.copytree(smoke_run, work, symlinks=True)
    out = work / SMOKE_RESULTS
    targets = [f"{SMOKE_RESULTS}/{p}" for p in (
        "studies/speed_sweep.csv", "figures/study_speed_sweep.png", "README.md")]  # fmt: skip
    run = snakemake_in(work, *targets, *SMOKE)
    assert run.returncode == 0, run.stderr[-3000:]
    metrics = json.loads((out / "metrics/A_100.json").read_text())
    assert [k for k in metrics if k.startswith("rail_acc") and k.endswith("0_max")] == [
        "rail_acc20_max", "rail_acc50_max", "rail_acc80_max"]  # fmt: skip
    table = pd.read_csv(out / "studies/speed_sweep.csv")
    assert list(table["speed_kmh"]) == [90, 100, 90, 100]
    row = table.set_index("case").loc["A_90"]
    sim, _ = load_npz(out / "sim/A_90.npz")
    dt = float(sim["t"][1] - sim["t"][0])
    for line in ("bridge", "rail"):
        direct = np.abs(lowpass(sim[f"{line}_acc"].astype(float), dt, 50.0)).max()
        assert row[f"{line}_acc50_max"] == pytest.approx(direct, rel=1e-5)  # csv: 6 digits
        assert row[f"{line}_acc50_max"] not in (row[f"{line}_acc20_max"], row[f"{line}_acc80_max"])
    titles = [r.get("title") for r in speed_sweep(table, [])["rows"]]
    assert "max acceleration, 50 Hz low-pass" in titles
    readme = (out / "README.md").read_text()
    assert "| `bridge_acc50_max` | m/s^2 |" in readme and "after the 50 Hz" in readme
