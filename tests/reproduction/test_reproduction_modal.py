"""Issue-2 targets on the default config: the paper's modal facts (Table 2, Figs. 5, 6, 13).

Each reported value is asserted within the tolerance of reported-values.yaml. Where our model
cannot meet a value for a physical reason, the test is a strict xfail whose reason says why.
"""

from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import REPORTED, reported
from maglev_bridge.structure.classify import select_by_wavelength

# the reasons are the report's (paper/differences.yaml), so test and report cannot disagree
WHY = yaml.safe_load((Path(__file__).resolve().parents[2] / "paper/differences.yaml").read_text())


def local_freqs(basis, below=np.inf):
    f = basis["freq"][basis["kind"] == "local"]
    return f[f < below]


@pytest.mark.parametrize("model", ["A", "B"])
def test_fundamental_frequency_7hz(bases, model):
    ours, paper = reported(f"f1_model_{model}", bases[model]["freq"][0])
    assert ours == paper


@pytest.mark.xfail(strict=True, reason=WHY["f1_A_ge_B"]["reason"])
def test_fundamental_a_not_below_b(bases):
    assert bases["A"]["freq"][0] >= bases["B"]["freq"][0]


@pytest.mark.parametrize("wavelength,row", [(7.2, "local_7p2"), (4.2, "local_4p2")])
def test_local_mode_by_wavelength(bases, wavelength, row):
    m = select_by_wavelength(bases["A"], [wavelength])[0]
    assert bases["A"]["wavelength"][m] == pytest.approx(wavelength, rel=0.05)
    ours, paper = reported(row, bases["A"]["freq"][m])
    assert ours == paper


@pytest.mark.xfail(strict=True, reason=WHY["local_6p0"]["reason"])
def test_local_mode_6m(bases):
    m = select_by_wavelength(bases["A"], [6.0])[0]
    ours, paper = reported("local_6p0", bases["A"]["freq"][m])
    assert ours == paper


@pytest.mark.xfail(strict=True, reason=WHY["first_local_mode"]["reason"])
def test_lowest_local_mode_58hz(bases):
    ours, paper = reported("first_local_mode", local_freqs(bases["A"]).min())
    assert ours == paper


@pytest.mark.xfail(strict=True, reason=WHY["local_band"]["reason"])
def test_all_local_modes_below_100hz_in_band(bases):
    f = local_freqs(bases["A"], below=100.0)
    lo, hi = REPORTED["local_band"]["tolerance"]["band"]
    assert f.min() >= lo and f.max() <= hi


def test_local_modes_densest_in_55_75(bases):
    """Fig. 6: the local vibration is 'more intensive and concentrated in 55-75 Hz'."""
    f = local_freqs(bases["A"], below=100.0)
    lo, hi = REPORTED["local_band"]["value"]
    in_band = np.sum((f >= lo) & (f <= hi))
    assert in_band > 0.5 * len(f)
    assert in_band / (hi - lo) > 2 * (len(f) - in_band) / (100.0 - hi)  # modes per Hz


@pytest.mark.parametrize("model", ["A", "B"])
def test_no_global_mode_in_local_band(bases, model):
    b = bases[model]
    g = b["freq"][b["kind"] == "global"]
    lo, hi = REPORTED["local_band"]["value"]
    assert not np.any((g >= lo) & (g <= hi))
