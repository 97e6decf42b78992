"""The aggregates the reasons quote (pipeline.paper_values): each against a table whose answer
is known by construction, at the edges of its selection."""

import json

import numpy as np
import pandas as pd
import pytest

from maglev_bridge.pipeline import paper_values as pv


def test_the_dispersion_curve_through_the_end_wavelengths_is_exact(tmp_path):
    """Modes placed on f^2 = a + b kappa^4: the curve returns them (offset 0) and the value at
    the target wavelength; a mode off the curve by 1 % reads +1 %."""
    a, b = 58.0**2, 2.5e3

    def f(wl):
        return np.sqrt(a + b * (2 * np.pi / wl) ** 4)

    local = {"7.2": {"freq": f(7.22), "wavelength": 7.22},
             "6": {"freq": 1.01 * f(6.28), "wavelength": 6.28},
             "4.2": {"freq": f(4.15), "wavelength": 4.15}}  # fmt: skip
    (tmp_path / "modal.json").write_text(json.dumps({"local": local}))
    out = pv.dispersion(tmp_path / "modal.json")
    assert list(out) == ["6"]  # the ends define the curve; only the one between is judged
    assert out["6"]["at_target_hz"] == pytest.approx(f(6.0), rel=1e-12)
    assert out["6"]["at_mode_hz"] == pytest.approx(f(6.28), rel=1e-12)
    assert out["6"]["mode_offset_pct"] == pytest.approx(1.0, rel=1e-9)


def test_the_composite_ranges_keep_the_physical_stiffnesses_ends_included(tmp_path):
    k = [0.0, 3e6, 1.2e7, 5e7, 1.44e8, 1e9]
    table = pd.DataFrame({
        "bed_longitudinal_stiffness": k,
        "f1": [7.00, 7.01, 7.07, 7.15, 7.25, 7.33],
        "f1_diff": [-0.002, 0.001, 0.063, 0.15, 0.248, 0.334],
        **{f"{c}_rel": [0.0, -0.001, -0.016, -0.03, -0.06, -0.09]
           for c in ("bridge_defl_max", "bridge_acc80_max", "rail_acc80_max")},
    })  # fmt: skip
    table.to_csv(tmp_path / "c.csv", index=False)
    out = pv.composite_ranges(tmp_path / "c.csv", [1.2e7, 1.44e8])
    assert out["f1"] == {"min": 7.07, "max": 7.25}  # both ends in, 3e6 and 1e9 out
    assert out["f1_diff"] == {"min": 0.063, "max": 0.248}
    assert out["drop_pct"]["bridge_defl_max"] == pytest.approx({"min": 1.6, "max": 6.0})
    assert out["a_ge_b_from"] == 3e6  # the first stiffness where f1_diff >= 0, in or out
    table["f1_diff"] = -1.0
    table.to_csv(tmp_path / "c.csv", index=False)
    assert pv.composite_ranges(tmp_path / "c.csv", [1.2e7, 1.44e8])["a_ge_b_from"] is None


def test_the_design_ranges_count_stable_samples_per_choice(tmp_path):
    pd.DataFrame({
        "load_model": ["point", "point", "spread", "spread"],
        "stable": [1, 0, 1, 1],
        "bridge_acc80_A": [0.13, 9.9, 0.02, 0.037],  # the unstable sample's value is ignored
    }).to_csv(tmp_path / "d.csv", index=False)  # fmt: skip
    out = pv.design_ranges(tmp_path / "d.csv", "load_model")
    assert out["point"] == {"n": 1, "stable": {"min": 1.0, "max": 1.0},
                            "bridge_acc80_A": {"min": 0.13, "max": 0.13}}  # fmt: skip
    assert out["spread"]["n"] == 2 and out["spread"]["bridge_acc80_A"] == {
        "min": 0.02,
        "max": 0.037,
    }


def test_the_rail_coupled_pair_is_the_two_global_modes_richest_in_rail_energy(tmp_path):
    pd.DataFrame({
        "mode": [1, 7, 8, 9, 12],
        "freq_hz": [7.0, 50.9, 51.8, 60.0, 64.2],
        "kind": ["global", "global", "global", "global", "local"],
        "rail_energy_share": [0.001, 0.25, 0.22, 0.05, 0.9],  # the local mode is not a candidate
        "description": ["1st", "3rd in phase", "3rd anti-phase", "torsion", "local"],
    }).to_csv(tmp_path / "m.csv", index=False)  # fmt: skip
    out = pv.rail_coupled_pair(tmp_path / "m.csv")
    assert out["modes"] == [7, 8] and out["freq_hz"] == [50.9, 51.8]
    assert out["rail_share_pct"] == pytest.approx({"min": 22.0, "max": 25.0})
