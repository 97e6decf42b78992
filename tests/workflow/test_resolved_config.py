"""The config that ran (``pipeline.tables.resolved_config``) and Table 1 from it: overrides
listed at the leaf that changed, a new key (a user's case) listed whole, a value set to its
default not listed, and Table 1 showing the value that ran with its default kept."""

import copy

import pandas as pd
import yaml

from conftest import CONFIG
from maglev_bridge.pipeline.tables import resolved_config, table1


def test_overrides_and_table1(tmp_path):
    config = yaml.safe_load(CONFIG.read_text())
    ran = copy.deepcopy(config)
    ran["bridge"]["damping"]["zeta"] = 0.03  # an override
    ran["bridge"]["damping"]["f_pair"] = [7.0, 70.0]  # set to its default
    ran["cases"]["A_130"] = {"model": "A", "speed_kmh": 130.0}  # a key the default lacks
    ran["cases"]["B_100"]["speed_kmh"] = 90.0  # inside a row written as one flow mapping
    resolved, csv = tmp_path / "resolved.yaml", tmp_path / "table1.csv"
    resolved_config(ran, CONFIG, resolved)
    overrides = yaml.safe_load(resolved.read_text())["overrides"]
    assert overrides == {
        "bridge.damping.zeta": {"default": 0.02, "value": 0.03},
        "cases.A_130": {"default": None, "value": {"model": "A", "speed_kmh": 130.0}},
        "cases.B_100.speed_kmh": {"default": 100.0, "value": 90.0},
    }
    table1(resolved, CONFIG, csv)
    rows = pd.read_csv(csv).set_index("parameter")
    assert rows.loc["bridge.damping.zeta", "value"] == "0.03"
    assert rows.loc["bridge.damping.zeta", "source"] == "override"
    assert rows.loc["bridge.damping.zeta", "reason"].startswith("default 0.02: assumed: ")
    assert rows.loc["bridge.damping.f_pair", "source"] == "assumed"  # not an override
    # the row that holds a changed sub-key shows the whole entry as it ran
    assert rows.loc["cases.B_100", "value"] == "{model: B, speed_kmh: 90.0}"
    assert rows.loc["cases.B_100", "source"] == "override"
    # a new entry gets a row of its own
    assert rows.loc["cases.A_130", "value"] == "{model: A, speed_kmh: 130.0}"
    assert rows.loc["cases.A_130", "source"] == "override"
    assert rows.loc["cases.A_130", "reason"] == "a new entry, not in the default config"


def test_no_override_leaves_table1_as_the_config_file(tmp_path):
    config = yaml.safe_load(CONFIG.read_text())
    resolved_config(config, CONFIG, tmp_path / "resolved.yaml")
    assert yaml.safe_load((tmp_path / "resolved.yaml").read_text())["overrides"] == {}
    table1(tmp_path / "resolved.yaml", CONFIG, tmp_path / "table1.csv")
    assert "override" not in set(pd.read_csv(tmp_path / "table1.csv")["source"])
