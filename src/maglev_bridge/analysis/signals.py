"""Signal processing of response histories (time on the last axis, uniform step dt).

* ``lowpass``: zero-phase Butterworth low-pass, 4th order designed, applied forward and backward
  (scipy ``sosfiltfilt``, so the magnitude response is that of an 8th-order filter, |H|^2 of
  the 4th-order design, and there is no phase shift; the paper's filter type is lost).
* ``amplitude_spectrum``: single-sided FFT amplitude with a rectangular window, scaled so that a
  sinusoid of amplitude A lasting the record shows a peak of A (2 |X_k| / N, N the record length;
  DC and Nyquist not doubled). The baseline removed is the mean, or a given value (the rated
  force or gap). With ``resolution`` the record is zero-padded to that line spacing: a response
  that starts and ends at rest (the train arrives from and leaves to a rigid guideway) is zero
  outside the record, so the padded FFT samples its exact (DTFT) spectrum; the resolving power is
  still 1 / T. With ``f_max`` only the lines up to it are computed, by a zoom FFT (chirp-z).
* ``band_peak``: where a spectrum peaks in a band, and how high.
* ``end_share``: how far a record is from that assumption of ending at rest: its largest
  deviation over a final window, over its largest deviation.
"""

from __future__ import annotations

import numpy as np
from scipy import signal

FILTER_ORDER = 4


def lowpass(x: np.ndarray, dt: float, cutoff: float, order: int = FILTER_ORDER) -> np.ndarray:
    """Zero-phase Butterworth low-pass at ``cutoff`` [Hz] along the last axis."""
    nyquist = 0.5 / dt
    if not 0 < cutoff < nyquist:
        raise ValueError(f"cut-off {cutoff} Hz must lie in (0, {nyquist:.1f}) Hz")
    sos = signal.butter(order, cutoff, btype="low", fs=1.0 / dt, output="sos")
    return signal.sosfiltfilt(sos, x, axis=-1)


def amplitude_spectrum(
    x: np.ndarray,
    dt: float,
    resolution: float | None = None,
    baseline: float | None = None,
    f_max: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies [Hz] and single-sided amplitude spectrum (units of x) along the last axis;
    ``resolution`` [Hz] zero-pads to at most that line spacing, ``baseline`` replaces the mean.
    ``f_max`` [Hz] keeps the lines up to it only, computed by a zoom FFT (chirp-z) of the
    record, which samples the same DTFT at the same lines (to ~1e-13 of the largest) at a
    fraction of the cost of the padded FFT."""
    x = np.asarray(x, float)
    n = x.shape[-1]
    n_fft = n if resolution is None else max(n, int(2 ** np.ceil(np.log2(1 / (resolution * dt)))))
    base = x.mean(axis=-1, keepdims=True) if baseline is None else baseline
    freq = np.fft.rfftfreq(n_fft, dt)
    if f_max is None or f_max >= freq[-1]:
        X = np.fft.rfft(x - base, n=n_fft, axis=-1)
    else:
        m = int(np.searchsorted(freq, f_max, side="right"))  # lines 0 .. m-1 are <= f_max
        freq = freq[:m]
        if m > 1:
            zoom = signal.ZoomFFT(n, [0.0, freq[-1]], m=m, fs=1.0 / dt, endpoint=True)
            X = zoom(x - base, axis=-1)
        else:  # the mean line alone
            X = np.sum(x - base, axis=-1, keepdims=True)
    amp = 2.0 * np.abs(X) / n
    amp[..., 0] /= 2.0
    if n_fft % 2 == 0 and len(freq) == n_fft // 2 + 1:  # the Nyquist line is not doubled either
        amp[..., -1] /= 2.0
    return freq, amp


def band_peak(freq: np.ndarray, amp: np.ndarray, band: tuple[float, float]) -> tuple[float, float]:
    """(frequency [Hz], amplitude) of the largest spectral line in ``band`` (1-D spectrum)."""
    sel = (freq >= band[0]) & (freq <= band[1])
    if not np.any(sel):
        raise ValueError(f"no spectral line in {band} Hz")
    k = np.flatnonzero(sel)[np.argmax(amp[sel])]
    return float(freq[k]), float(amp[k])


def end_share(x: np.ndarray, dt: float, window: float, baseline: float = 0.0) -> float:
    """max |x - baseline| over the last ``window`` [s] (at least the last sample) over
    max |x - baseline| over the record; 0 for a record that never leaves the baseline. For
    x = exp(-a t) cos(w t) from its peak at t = 0, with the window starting at a multiple of
    pi / w, this is exp(-a (T - window)) (tests/closed_form/test_signals.py)."""
    dev = np.abs(np.asarray(x, dtype=float) - baseline)
    peak = float(dev.max())
    if peak == 0.0:
        return 0.0
    n = max(1, int(round(window / dt)) + 1)
    return float(dev[-n:].max()) / peak
