"""Signal processing against known signals."""

import numpy as np
import pytest

from maglev_bridge.analysis import signals

DT = 1e-3


def test_spectrum_amplitude_and_frequency_of_a_sinusoid():
    t = np.arange(0, 4.0, DT)
    x = 3.0 + 0.7 * np.sin(2 * np.pi * 12.5 * t)  # an integer number of cycles
    f, a = signals.amplitude_spectrum(x, DT)
    assert signals.band_peak(f, a, (1, 100)) == pytest.approx((12.5, 0.7), rel=1e-9)
    assert a[0] == pytest.approx(0.0, abs=1e-12)  # mean removed


def test_zero_padding_locates_a_transient_peak_between_bins():
    t = np.arange(0, 3.0, DT)
    x = np.exp(-0.5 * t) * np.sin(2 * np.pi * 1.7 * t)  # starts at rest, decays
    f, a = signals.amplitude_spectrum(x, DT)
    fp, ap = signals.amplitude_spectrum(x, DT, resolution=0.01, baseline=0.0)
    assert abs(signals.band_peak(f, a, (0.5, 5))[0] - 1.7) > 0.01  # bins are 0.33 Hz apart
    assert signals.band_peak(fp, ap, (0.5, 5))[0] == pytest.approx(1.7, abs=0.03)


def test_lowpass_passes_low_and_removes_high_without_phase():
    t = np.arange(0, 4.0, DT)
    low, high = np.sin(2 * np.pi * 5 * t), 0.5 * np.sin(2 * np.pi * 150 * t)
    core = slice(500, -500)  # away from the filtfilt edges
    assert np.abs(signals.lowpass(low, DT, 80.0)[core] - low[core]).max() < 1e-4  # no lag
    # forward-backward 4th-order Butterworth, bilinear design: |H|^2 = 1 / (1 + r^8) with the
    # pre-warped ratio r = tan(pi f dt) / tan(pi fc dt)
    r = np.tan(np.pi * 150 * DT) / np.tan(np.pi * 80 * DT)
    f, a = signals.amplitude_spectrum(signals.lowpass(high, DT, 80.0)[core], DT)
    assert signals.band_peak(f, a, (140, 160))[1] == pytest.approx(0.5 / (1 + r**8), rel=0.02)


def test_lowpass_rejects_cutoff_above_nyquist():
    with pytest.raises(ValueError, match="cut-off"):
        signals.lowpass(np.zeros(10), DT, 600.0)
