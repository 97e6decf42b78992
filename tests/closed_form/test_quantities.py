"""The table of quantities (``maglev_bridge.quantities``): a run's metrics are exactly the keys it
declares for the configured cut-offs and bands, every concrete key has one row, and the labels,
units and scales that figures, tables and results/README.md show come from that row."""

import ast
from pathlib import Path

import numpy as np
import pytest

from maglev_bridge import quantities as qty
from maglev_bridge.analysis.metrics import run_metrics


def _run(lines: list[str], n_points: int = 4, seconds: float = 2.0, dt: float = 1e-3):
    """A synthetic run: decaying tones on the structure, a fluctuating force and gap."""
    t = np.arange(0.0, seconds, dt)
    tone = np.exp(-t) * np.sin(2 * np.pi * 7.0 * t) + 0.1 * np.sin(2 * np.pi * 60.0 * t)
    run = {"t": t}
    for k, line in enumerate(lines):
        run[f"{line}_disp"] = 1e-3 * (1 + k) * tone
        run[f"{line}_acc"] = (1 + k) * tone
    offsets = np.arange(n_points, dtype=float)
    run["force"] = 3e4 + 1e2 * np.outer(1 + offsets, np.sin(2 * np.pi * 1.7 * t))
    run["gap"] = 8e-3 + 1e-4 * np.outer(1 + offsets, np.cos(2 * np.pi * 1.7 * t))
    meta = {"case": "A_100", "model": "A", "speed": 27.78, "static_force": 3e4, "c0": 8e-3,
            "point_offsets": offsets}  # fmt: skip
    return run, meta


@pytest.mark.parametrize("lowpass", [[20.0, 80.0], [20.0, 50.0, 80.0], [12.5]])
@pytest.mark.parametrize("lines", [["bridge", "rail"], ["bridge"]])
def test_a_runs_metrics_are_exactly_the_declared_keys(config, lowpass, lines):
    """For any cut-offs (a fractional one too) and with or without the F-rail."""
    cfg = config["metrics"] | {"lowpass": lowpass}
    out = run_metrics(*_run(lines), cfg)
    declared = qty.run_keys(lines, cfg)
    assert len(declared) == len(set(declared))
    assert sorted(out) == sorted(declared)
    for fc in lowpass:
        assert f"bridge_acc{fc:g}_max" in out
        assert (f"rail_acc{fc:g}_max" in out) == ("rail" in lines)
    assert ("rail_local_share" in out) == ("rail" in lines)


def test_a_metric_without_a_row_is_refused(config, monkeypatch):
    """A key a run makes that the table does not declare (here: its row taken out, in a copy
    of the table: deleting and restoring the row would move it to the end, and every later
    reader, results/README.md's check among them, would see another order)."""
    monkeypatch.setattr(qty, "RUN", {k: v for k, v in qty.RUN.items() if k != "gap_range_front"})
    with pytest.raises(ValueError, match=r"not declared in .*RUN: \['gap_range_front'\]"):
        run_metrics(*_run(["bridge"]), config["metrics"])


def test_every_key_has_exactly_one_row(config):
    """A run's key is its own row or instantiates one template, never two: over the run keys
    of both line sets at three cut-offs and the study columns. A plain row a template could
    also make (the local study's ``rail_acc_peak_freq``, band ``peak``) is its own row, and
    ``clashes`` names such a band (the config guard refuses it)."""
    cfg = config["metrics"] | {"lowpass": [20.0, 50.0, 80.0]}
    for key in [*qty.run_keys(list(qty.LINES), cfg), *qty.study_columns(cfg["lowpass"])]:
        templates = [t for t, p in qty._TEMPLATES.items() if p.match(key)]
        assert len(templates) + (key in qty.QUANTITIES) == 1, (key, templates)
    assert qty.match("rail_acc_peak_freq") == ("rail_acc_peak_freq", {})
    assert qty.clashes(config["metrics"]) == {}
    peak = config["metrics"] | {"acc_bands": {"peak": [2.0, 20.0]}}
    assert qty.clashes(peak) == {"peak": ["rail_acc_peak_freq", "rail_acc_peak_amp"]}


def test_a_template_is_filled_in_words():
    """Fields in words (the F-rail, not 'rail'), a band's range from the config section, a
    number's key text; an undeclared key is refused naming it."""
    metrics = {"force_bands": {"low": [0.5, 5.0]}}
    assert qty.describe("rail_acc50_max").label == "F-rail acc., 50 Hz"
    assert "after the 50 Hz" in qty.describe("rail_acc50_max").meaning
    assert "low band (0.5-5 Hz)" in qty.describe("force_low_amp", metrics).meaning
    assert "low band:" not in qty.describe("force_low_amp").meaning
    assert qty.describe("force_low_amp").meaning.endswith("in the low band")
    assert qty.expand("{line}_acc{cutoff}_max", {"line": ["bridge"], "cutoff": [12.5, 80.0]}) == [
        "bridge_acc12.5_max",
        "bridge_acc80_max",
    ]
    assert qty.expand("force_std", {}) == ["force_std"]
    assert qty.cutoffs(["bridge_acc20_max", "rail_acc20_max", "bridge_acc12.5_max", "dt"]) == [
        "20",
        "12.5",
    ]
    assert qty.cutoffs(["dt", "case"]) == []
    with pytest.raises(KeyError, match="'bridge_jerk_max' is not declared"):
        qty.describe("bridge_jerk_max")


def test_labels_show_the_display_unit_and_scale():
    """Deflections and gaps in mm (scale 1e3), accelerations in m/s², a key without a
    display unit in SI."""
    assert qty.axis_label("bridge_defl_max") == "bridge deflection [mm]"
    assert qty.shown("bridge_defl_max") == (1e3, "mm") and qty.shown("gap_std") == (1e3, "mm")
    assert qty.axis_label("rail_acc80_max", "acc.") == "acc. [m/s²]"
    assert qty.shown("force_std") == (1.0, "N")
    assert qty.study_columns(["20", "50"])[:5] == [
        "bridge_defl_max",
        "bridge_acc20_max",
        "bridge_acc50_max",
        "rail_acc20_max",
        "rail_acc50_max",
    ]


def test_the_table_imports_nothing_of_the_project():
    """Every floor reads it: it imports only the standard library's re and dataclasses."""
    tree = ast.parse(Path(qty.__file__).read_text())
    names = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import)
             for a in n.names}  # fmt: skip
    names |= {n.module.split(".")[0] for n in ast.walk(tree)
              if isinstance(n, ast.ImportFrom) and n.module}  # fmt: skip
    assert names <= {"__future__", "re", "dataclasses"}
    assert not any(isinstance(n, ast.ImportFrom) and n.level for n in ast.walk(tree))
