"""The three phases of a passage: the train entering, covering and leaving the structure (a
span or a viaduct of ``length`` S, from x = 0).

With the nose at x (the running direction) and a train of length L: the train enters while
0 < x <= min(S, L), is in its middle phase, *covering*, while min(S, L) < x <= max(S, L)
(a train longer than the structure covers all of it; a shorter one lies wholly on it), and
leaves while max(S, L) < x <= L + S. Masks select samples of a history; windows give the
times for shading.
"""

from __future__ import annotations

import numpy as np

PHASES = ("entering", "covering", "leaving")


def nose_windows(length: float, train_length: float) -> dict[str, tuple[float, float]]:
    """Nose positions [m] at which each phase starts and ends."""
    edges = (0.0, min(length, train_length), max(length, train_length), train_length + length)
    return {p: (edges[k], edges[k + 1]) for k, p in enumerate(PHASES)}


def phase_masks(nose: np.ndarray, length: float, train_length: float) -> dict[str, np.ndarray]:
    """Sample masks of each phase from the nose positions [m] of a history."""
    return {
        p: (nose > x0) & (nose <= x1) for p, (x0, x1) in nose_windows(length, train_length).items()
    }


def phase_times(
    t: np.ndarray, nose: np.ndarray, length: float, train_length: float
) -> dict[str, tuple[float, float]]:
    """Times [s] at which each phase starts and ends (the nose moves monotonically)."""
    return {
        p: (float(np.interp(x0, nose, t)), float(np.interp(x1, nose, t)))
        for p, (x0, x1) in nose_windows(length, train_length).items()
    }
