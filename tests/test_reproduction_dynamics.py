"""Issue-3 targets at 100 km/h on the default config (reported-values.yaml tolerances)."""

import numpy as np
import pytest

from maglev_bridge.analysis import signals


def leading_force_spectrum(run, f0):
    dt = run["t"][1] - run["t"][0]
    return signals.amplitude_spectrum(run["force"][0], dt, resolution=0.01, baseline=f0)


@pytest.mark.parametrize("model,paper", [("A", 1.85e-3), ("B", 1.87e-3)])
def test_midspan_bridge_deflection(default_runs, model, paper):
    assert default_runs[model]["bridge_disp"].max() == pytest.approx(paper, rel=0.10)


def test_rail_deflection_and_its_local_part(default_runs):
    r = default_runs["A"]
    overall = r["rail_disp"].max()
    local = (r["rail_disp"] - r["bridge_disp"]).max()
    assert overall == pytest.approx(2.290e-3, rel=0.10)
    assert local == pytest.approx(0.467e-3, rel=0.15)
    assert 100 * local / overall == pytest.approx(20.4, abs=3.0)
    assert overall > r["bridge_disp"].max()


def test_force_and_gap_fluctuate_around_rated_values_more_in_a(default_runs, vehicle):
    train, ctrl = vehicle
    std = {m: (r["force"].std(), r["gap"].std()) for m, r in default_runs.items()}
    for r in default_runs.values():
        assert np.mean(r["force"]) == pytest.approx(train.static_force, rel=1e-3)
        assert np.mean(r["gap"]) == pytest.approx(ctrl.c0, rel=1e-2)
    assert std["A"][0] > std["B"][0]
    assert std["A"][1] > std["B"][1]


@pytest.mark.parametrize("model", ["A", "B"])
def test_force_spectrum_peaks_near_body_bounce(default_runs, vehicle, model):
    """Fig. 12: peak at 1.7 Hz (+-0.3) in the leading force point's spectrum."""
    f, a = leading_force_spectrum(default_runs[model], vehicle[0].static_force)
    assert signals.band_peak(f, a, (0.5, 20.0))[0] == pytest.approx(1.7, abs=0.3)


def test_force_low_peak_larger_in_a(default_runs, vehicle):
    peaks = {
        m: signals.band_peak(*leading_force_spectrum(r, vehicle[0].static_force), (1.4, 2.0))[1]
        for m, r in default_runs.items()
    }
    assert peaks["A"] > peaks["B"]
