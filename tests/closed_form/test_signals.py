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


@pytest.mark.parametrize("f_max", [None, 1e9])
def test_nyquist_line_is_not_doubled(f_max):
    """The spectrum's last line: a +-0.4 alternation of even length (a sinusoid at Nyquist)
    reads 0.4 there, and a DC offset reads itself at line 0, with or without an f_max beyond
    Nyquist (a length whose last rfftfreq line rounds below 1 / (2 dt))."""
    n, dt = 29170, 1.25e-4
    x = 2.0 + 0.4 * (-1.0) ** np.arange(n)
    f, a = signals.amplitude_spectrum(x, dt, baseline=0.0, f_max=f_max)
    assert len(f) == n // 2 + 1
    assert a[-1] == pytest.approx(0.4, rel=1e-12) and a[0] == pytest.approx(2.0, rel=1e-12)


def test_zero_padding_locates_a_transient_peak_between_bins():
    t = np.arange(0, 3.0, DT)
    x = np.exp(-0.5 * t) * np.sin(2 * np.pi * 1.7 * t)  # starts at rest, decays
    f, a = signals.amplitude_spectrum(x, DT)
    fp, ap = signals.amplitude_spectrum(x, DT, resolution=0.01, baseline=0.0)
    assert abs(signals.band_peak(f, a, (0.5, 5))[0] - 1.7) > 0.01  # bins are 0.33 Hz apart
    assert signals.band_peak(fp, ap, (0.5, 5))[0] == pytest.approx(1.7, abs=0.03)


def test_zoomed_spectrum_is_the_padded_one_up_to_f_max():
    """``f_max`` keeps the padded spectrum's own lines up to f_max (a line exactly at f_max
    included) with their values to 1e-12 of the largest (the chirp-z samples the same DTFT);
    at or beyond Nyquist it is the whole spectrum; below the first line, the mean line only.
    The same without padding."""
    t = np.arange(0, 4.0, DT)
    x = 3.0 + 0.7 * np.sin(2 * np.pi * 12.5 * t) + 0.2 * np.sin(2 * np.pi * 90.3 * t)
    f, a = signals.amplitude_spectrum(x, DT, resolution=0.01, baseline=0.0)
    for f_max in (f[1000], f[1000] + 0.3 * (f[1] - f[0]), 95.0, 499.0):
        fz, az = signals.amplitude_spectrum(x, DT, resolution=0.01, baseline=0.0, f_max=f_max)
        m = np.searchsorted(f, f_max, side="right")
        assert np.array_equal(fz, f[:m]) and fz[-1] <= f_max < f[m]
        assert np.abs(az - a[:m]).max() <= 1e-12 * a.max()
    whole = signals.amplitude_spectrum(x, DT, resolution=0.01, baseline=0.0, f_max=500.0)
    assert np.array_equal(whole[0], f) and np.array_equal(whole[1], a)  # Nyquist: the padded FFT
    dc = signals.amplitude_spectrum(x, DT, resolution=0.01, baseline=0.0, f_max=1e-9)
    assert dc[0].tolist() == [0.0] and dc[1][0] == pytest.approx(a[0], rel=1e-12)
    fz, az = signals.amplitude_spectrum(x, DT, f_max=50.0)  # no padding: lines 0.25 Hz apart
    f, a = signals.amplitude_spectrum(x, DT)
    assert np.array_equal(fz, f[f <= 50.0]) and np.abs(az - a[: len(fz)]).max() <= 1e-12 * a.max()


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


def _decay(a=2.0, f=5.0, dt=1e-4, duration=1.0):
    t = np.arange(int(round(duration / dt)) + 1) * dt
    return t, np.exp(-a * t) * np.cos(2 * np.pi * f * t)


def test_end_share_of_a_decaying_cosine_is_its_envelope():
    """exp(-a t) cos(w t), peak 1 at t = 0; the window [T - P, T] starts at 8 half-periods,
    where the cosine is 1 and falling: share exp(-a (T - P)) exactly."""
    t, x = _decay()
    assert signals.end_share(x, 1e-4, 0.2) == pytest.approx(np.exp(-2.0 * 0.8), rel=1e-9)
    assert signals.end_share(x + 5e3, 1e-4, 0.2, baseline=5e3) == pytest.approx(
        np.exp(-1.6), rel=1e-9
    )  # about a baseline (the rated force)


def test_end_share_at_its_window_edges():
    t, x = _decay()
    assert signals.end_share(x, 1e-4, 0.0) == pytest.approx(np.exp(-2.0), rel=1e-9)  # last sample
    assert signals.end_share(x, 1e-4, 1e-6) == pytest.approx(np.exp(-2.0), rel=1e-9)
    assert signals.end_share(x, 1e-4, 1.0) == 1.0  # the whole record
    assert signals.end_share(x, 1e-4, 5.0) == 1.0  # longer than the record
    assert signals.end_share(np.zeros(100), 1e-4, 0.2) == 0.0  # never left its baseline
