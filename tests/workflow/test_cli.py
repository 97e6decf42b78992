"""The command line (``maglev-bridge``, ``pipeline.cli``): every command run as a user runs it,
through the console script's module (``python -m maglev_bridge``), against the DAG's own
results; and the histories export read back by the same UFF library."""

import json
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import cli
from maglev_bridge.pipeline import io

ROOT = Path(__file__).resolve().parents[2]


def test_run_makes_the_dag_s_histories_and_metrics(tmp_path, comparison):
    """`run A_100` in this process gives the bytes of the DAG's results/sim/A_100.npz arrays
    and exactly its results/metrics/A_100.json (the same code: modal, simulate, metrics)."""
    out = tmp_path / "A_100.npz"
    done = cli("run", "A_100", "--out", str(out))
    assert done.returncode == 0, done.stderr[-2000:]
    ours, meta = io.load_npz(out)
    dag, _ = io.load_npz(ROOT / "results/sim/A_100.npz")
    assert sorted(ours) == sorted(dag)
    for key in dag:
        assert np.array_equal(ours[key], dag[key]), key
    assert json.loads(out.with_suffix(".json").read_text()) == json.loads(
        (ROOT / "results/metrics/A_100.json").read_text()
    )
    assert "bridge_acc80_max" in done.stdout and "m/s^2" in done.stdout
    assert meta["case"] == "A_100"


def test_run_takes_a_config_file_and_set_values(tmp_path):
    """--config merges a file over the default, --set a dotted key (value as YAML); both
    reach the run (the smoke config's dt, the set magnet length)."""
    out = tmp_path / "B.npz"
    done = cli(
        "run", "B_100", "--config", "workflow/config/smoke.yaml", "--set", "train.l_s=0.75",
        "--out", str(out),
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    _, meta = io.load_npz(out)
    assert meta["dt"] == 2.5e-4 and meta["magnet_length"] == 0.75


@pytest.mark.parametrize(
    "args, says",
    [
        (["run", "B_100", "--set", "trains.l_s=1"], "the config has no key 'trains'"),
        (["run", "B_100", "--set", "train.l_s=9"], "config key 'train.l_s'"),
        (["run", "B_100", "--set", "train.l_ss=1"], "'l_ss' was unexpected"),
        (["run", "B_100", "--set", "train.l_s"], "expected key=value"),
        (["run", "B_1000"], "case 'B_1000' is not a case of this config"),
        (["run", "B_100", "--config", "nowhere.yaml"], "config file 'nowhere.yaml' does not exist"),
        (["show", "nowhere.npz"], "file 'nowhere.npz' does not exist"),
        (["export", "A_999"], "no run of case 'A_999'"),
        (["export", "A_100", "--modules", "0"], "the train has modules 1-15"),
    ],
)
def test_bad_input_is_refused_in_one_line_naming_it(args, says, capsys, monkeypatch):
    """In this process (``cli.main``, the console script's entry; the other tests run the
    script itself): exit status 2 and the message, and no exception escapes (a traceback)."""
    from maglev_bridge.pipeline.cli import main

    monkeypatch.chdir(ROOT)
    try:
        status = main(list(args))
    except SystemExit as e:  # argparse's own refusals
        status = e.code
    err = capsys.readouterr().err
    assert status == 2, err
    assert says in err


BAD_FILES = {  # name -> bytes: files a user may hand the commands by mistake
    "cut.npz": (ROOT / "workflow/config/config.yaml").read_bytes()[:100],
    "bad.json": b'{"case": ',
    "bad.csv": b"\xff\xfe,1\n",
    "plain.csv": b"a,b\n1,2\n",
    "bad.yaml": b"train: {l_s: [\n",
}


@pytest.mark.parametrize(
    "args, says",
    [
        (["show", "cut.npz"], "cut.npz: truncated or not a valid npz file"),
        (["show", "bad.json"], "file 'bad.json' is not JSON"),
        (["show", "bad.csv"], "file 'bad.csv' is not a CSV table"),
        (["compare", "--file", "bad.csv"], "file 'bad.csv' is not a CSV table"),
        (["compare", "--file", "plain.csv"], "plain.csv: not a comparison table"),
        (["export", "cut.npz"], "cut.npz: truncated or not a valid npz file"),
        (["export-basis", "cut.npz"], "cut.npz: truncated or not a valid npz file"),
        (["list", "--config", "bad.yaml"], "config file 'bad.yaml' is not YAML"),
        (["list", "--set", "train.l_s=[0.8,"], "--set train.l_s: '[0.8,' is not a YAML value"),
    ],
)
def test_a_damaged_file_or_value_is_refused_in_one_line_naming_it(
    args, says, tmp_path, capsys, monkeypatch
):
    from maglev_bridge.pipeline.cli import main

    for name, data in BAD_FILES.items():
        (tmp_path / name).write_bytes(data)
    monkeypatch.chdir(tmp_path)
    status = main(list(args))
    err = capsys.readouterr().err
    assert status == 2, err
    assert says in err and len(err.strip().splitlines()) == 1, err


def test_the_command_runs_the_code_of_the_project_it_is_run_in(tmp_path):
    """A copy of the project used with this checkout's venv: run inside the copy, the command
    runs the copy's package (it re-executes itself with the copy's src/ first), not the
    installed one."""
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(ROOT / "src", copy / "src", ignore=shutil.ignore_patterns("*.egg-info"))
    shutil.copy(ROOT / "Snakefile", copy / "Snakefile")
    cli_py = copy / "src/maglev_bridge/pipeline/cli.py"
    text = cli_py.read_text()
    cli_py.write_text(text.replace('"""The command line', '"""COPY: the command line', 1))
    assert "COPY" in cli("--help", cwd=copy).stdout
    assert "COPY" not in cli("--help", cwd=ROOT).stdout


def test_list_names_every_case_vehicle_study_and_figure(config):
    from maglev_bridge.pipeline.cases import expand
    from maglev_bridge.report.registry import FIGURES

    done = cli("list")
    assert done.returncode == 0, done.stderr[-2000:]
    _, cases = expand(config)
    words = set(done.stdout.split())
    missing = [c for c in [*cases, *config["vehicles"], *config["studies"], *config["sweeps"],
                           *FIGURES]
               if c not in words]  # fmt: skip
    assert missing == []


def test_show_gives_every_channel_with_its_unit_and_every_metric():
    from maglev_bridge.interaction.state import units

    done = cli("show", "results/sim/A_100.npz")
    assert done.returncode == 0, done.stderr[-2000:]
    arrays, _ = io.load_npz(ROOT / "results/sim/A_100.npz")
    lines = {ln.split()[0]: ln for ln in done.stdout.splitlines() if ln.startswith("  ")}
    assert all(k in lines and units()[k] in lines[k] for k in arrays)
    done = cli("show", "results/metrics/A_100.json")
    metrics = json.loads((ROOT / "results/metrics/A_100.json").read_text())
    shown = {ln.split()[0] for ln in done.stdout.splitlines()}
    assert set(metrics) <= shown and " ? " not in done.stdout  # every key has a unit


def test_compare_prints_the_paper_table_and_its_counts(comparison):
    done = cli("compare")
    assert done.returncode == 0, done.stderr[-2000:]
    table = pd.read_csv(ROOT / "results/paper/comparison.csv")
    n = int((table["status"] == "match").sum())
    assert f"default set: {n} of {len(table)} rows match" in done.stdout
    assert all(row in done.stdout for row in table["id"])


def test_reproduce_runs_the_dag(comparison):
    """The DAG is up to date after ``comparison``: a dry run of rule all plans no job."""
    done = cli("reproduce", "--dry-run")
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Nothing to be done" in done.stdout + done.stderr


@pytest.mark.parametrize("fmt", ["uff58", "csv"])
def test_export_is_read_back_with_units_and_point_names(tmp_path, fmt):
    """UFF 58 read back by pyuff, CSV by pandas: every channel's samples equal the run's
    (float32 histories exactly; the ASCII format's 12 digits for float64), its unit and its
    point name; the abscissa is the run's time step."""
    import pyuff

    from maglev_bridge.pipeline.export import channels

    out = tmp_path / f"A_100.{fmt}"
    done = cli("export", "A_100", "--format", fmt, "--modules", "1,15", "--out", str(out))
    assert done.returncode == 0, done.stderr[-2000:]
    run, meta = io.load_npz(ROOT / "results/sim/A_100.npz")
    expected = channels(run, meta, [1, 15])
    assert len(expected) == 4 + 2 * (4 * 3 + 2)
    dt = float(run["t"][1] - run["t"][0])
    if fmt == "csv":
        table = pd.read_csv(out)
        assert np.allclose(table["t [s]"], run["t"], rtol=1e-9, atol=0)
        ways = {"force": ", up+", "body_acc": ", up+", "frame_acc": ", up+", "gap": "",
                "current": ""}  # fmt: skip
        for c in expected:
            way = ways.get(c.name.split()[0], ", down+")  # the structure's channels
            got = table[f"{c.name} [{c.unit}{way}]"].to_numpy()
            assert np.allclose(got, c.data, rtol=1e-8, atol=0), c.name
        assert "bridge_acc [m/s^2, down+]" in table and "body_acc M01 [m/s^2, up+]" in table
        return
    sets = pyuff.UFF(str(out)).read_sets()
    assert [s["id1"].strip() for s in sets] == [c.name for c in expected]
    for s, c in zip(sets, expected, strict=True):
        assert s["type"] == 58 and s["func_type"] == 1
        assert s["rsp_ent_name"].strip() == c.entity and s["rsp_node"] == c.node
        assert s["ordinate_axis_units_lab"].strip() == c.unit
        assert s["rsp_dir"] == (-3 if c.name.split()[0] in ("bridge_disp", "bridge_acc",
                                "rail_disp", "rail_acc") else 3)  # fmt: skip
        assert s["abscissa_inc"] == pytest.approx(dt, rel=1e-5)  # written as %13.5e
        assert np.allclose(s["data"], c.data, rtol=1e-10, atol=1e-300), c.name
    names = [c.entity for c in expected if c.name.startswith("force")]
    assert names == ["M01P1", "M01P2", "M01P3", "M01P4", "M15P1", "M15P2", "M15P3", "M15P4"]


def test_point_names_count_modules_from_the_nose_and_pairs_from_the_front():
    """Row 0 is the leading module's rear pair (the smallest offset); P1 is its front pair."""
    from maglev_bridge.vehicle.train import point_names

    assert point_names(np.array([-1.2, -0.4, 0.4, 1.2]), 2) == [
        "M01P4", "M01P3", "M01P2", "M01P1", "M02P4", "M02P3", "M02P2", "M02P1",
    ]  # fmt: skip


def test_make_help_lists_every_target_with_its_purpose():
    done = subprocess.run(["make", "help"], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0
    targets = {ln.split()[0] for ln in done.stdout.splitlines() if ln.strip()}
    assert {"help", "setup", "reproduce", "test", "report", "dry", "clean", "bench"} <= targets
