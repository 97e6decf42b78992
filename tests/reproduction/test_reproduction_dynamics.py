"""Issue-3 targets at 100 km/h on the default config: the paper's values and tolerances from
paper/reported.yaml, ours from the in-process runs (``runner.run_case``)."""

import numpy as np
import pytest

from conftest import reported
from maglev_bridge.analysis import signals


def leading_force_spectrum(run, f0):
    dt = run["t"][1] - run["t"][0]
    return signals.amplitude_spectrum(run["force"][0], dt, resolution=0.01, baseline=f0)


@pytest.mark.parametrize("model", ["A", "B"])
def test_midspan_bridge_deflection(default_runs, model):
    ours, paper = reported(f"bridge_defl_{model}", default_runs[model]["bridge_disp"].max())
    assert ours == paper


def test_rail_deflection_and_its_local_part(default_runs):
    r = default_runs["A"]
    overall = r["rail_disp"].max()
    local = (r["rail_disp"] - r["bridge_disp"]).max()
    for row_id, value in (
        ("rail_defl_A", overall),
        ("rail_local_defl_A", local),
        ("rail_local_share", local / overall),
    ):
        ours, paper = reported(row_id, value)
        assert ours == paper, row_id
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
    """Fig. 12: the low peak of the leading force point's spectrum (row force_peak_1p7)."""
    f, a = leading_force_spectrum(default_runs[model], vehicle[0].static_force)
    ours, paper = reported("force_peak_1p7", signals.band_peak(f, a, (0.5, 20.0))[0])
    assert ours == paper


def test_force_low_peak_larger_in_a(default_runs, vehicle):
    peaks = {
        m: signals.band_peak(*leading_force_spectrum(r, vehicle[0].static_force), (1.4, 2.0))[1]
        for m, r in default_runs.items()
    }
    assert peaks["A"] > peaks["B"]
