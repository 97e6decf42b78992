"""Outputs a newcomer can read: every key of results/metrics/*.json and every column of the
result tables is documented with its unit (maglev_bridge.quantities and
workflow/schemas/outputs.yaml -> results/README.md)."""

from pathlib import Path

import yaml

from conftest import REPORTED
from maglev_bridge.pipeline.outputs import readme, undocumented

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = yaml.safe_load((ROOT / "workflow/schemas/outputs.yaml").read_text())


def test_every_result_key_and_column_is_documented(comparison, config):
    """The default DAG's results (brought up to date by the ``comparison`` fixture)."""
    assert undocumented(SCHEMA, ROOT, set(REPORTED), config["metrics"]) == []
    assert (ROOT / "results/README.md").read_text() == readme(SCHEMA, config["metrics"])


def test_an_undocumented_column_is_found(tmp_path, config):
    """A column no row declares, and one of a cut-off the config does not run."""
    table = tmp_path / "results/studies/speed_sweep.csv"
    table.parent.mkdir(parents=True)
    table.write_text("case,model,speed_kmh,new_column,bridge_acc50_max\nA_100,A,100,1,2\n")
    assert undocumented(SCHEMA, tmp_path, set(REPORTED), config["metrics"]) == [
        f"{table}: new_column",
        f"{table}: bridge_acc50_max",
    ]
    fifty = config["metrics"] | {"lowpass": [20.0, 50.0, 80.0]}
    assert undocumented(SCHEMA, tmp_path, set(REPORTED), fifty) == [f"{table}: new_column"]


def test_the_results_diff_finds_a_relative_change_above_its_tolerance(tmp_path):
    """``pipeline.diff`` (how a restructure is shown to leave every result unchanged): equal
    trees and changes below rtol pass; a change above it, a missing key or file is named."""
    import json

    import numpy as np

    from maglev_bridge.pipeline import diff, io

    def tree(root, scale=1.0, extra=False):
        (root / "metrics").mkdir(parents=True)
        metrics = {"case": "A_100", "bridge_defl_max": 1.861e-3 * scale}
        (root / "metrics/A_100.json").write_text(json.dumps(metrics | ({"x": 1} if extra else {})))
        (root / "metrics/t.csv").write_text(f"case,v\nA,{0.4174 * scale!r}\nB,nan\n")
        io.save_npz(root / "sim/A.npz", {"q": np.linspace(0, 1, 5) * scale}, {"case": "A"})
        return root

    old = tree(tmp_path / "old")
    assert diff.compare(old, tree(tmp_path / "same", 1 + 1e-12)) == (3, [])
    n, problems = diff.compare(old, tree(tmp_path / "moved", 1 + 1e-8))
    assert n == 3 and len(problems) == 3
    assert diff.compare(old, tree(tmp_path / "more", extra=True))[1] == [
        f"{tmp_path / 'more/metrics/A_100.json'}: keys ['x']"
    ]
    (tmp_path / "same/sim/A.npz").unlink()
    assert diff.compare(old, tmp_path / "same")[1] == [f"{tmp_path / 'same/sim/A.npz'}: missing"]


def test_the_results_readme_gives_each_vertical_channel_its_direction(config):
    """The structure's motions downward positive, the train's accelerations and force upward
    (they were all said to be downward)."""
    text = readme(SCHEMA, config["metrics"])
    assert "`bridge_disp`, `bridge_acc`, `rail_disp`, `rail_acc`, `residual_disp` downward" in text
    assert "`body_acc`, `frame_acc`, `force` upward (on the train)" in text
    assert "accelerations are downward positive" not in text
