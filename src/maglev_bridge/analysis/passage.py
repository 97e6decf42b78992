"""The three phases of a passage: the train entering, covering and leaving the span.

With the nose at x (the running direction) and a train of length L: the train enters while
0 < x <= min(span, L), is in its middle phase, *covering*, while min(span, L) < x <= max(span, L)
(a train longer than the span covers all of it; a shorter one lies wholly on the span), and
leaves while max(span, L) < x <= L + span. Masks select samples of a history; windows give the
times for shading.
"""

from __future__ import annotations

import numpy as np

PHASES = ("entering", "covering", "leaving")


def nose_windows(span: float, train_length: float) -> dict[str, tuple[float, float]]:
    """Nose positions [m] at which each phase starts and ends."""
    edges = (0.0, min(span, train_length), max(span, train_length), train_length + span)
    return {p: (edges[k], edges[k + 1]) for k, p in enumerate(PHASES)}


def phase_masks(nose: np.ndarray, span: float, train_length: float) -> dict[str, np.ndarray]:
    """Sample masks of each phase from the nose positions [m] of a history."""
    return {
        p: (nose > x0) & (nose <= x1) for p, (x0, x1) in nose_windows(span, train_length).items()
    }


def phase_times(
    t: np.ndarray, nose: np.ndarray, span: float, train_length: float
) -> dict[str, tuple[float, float]]:
    """Times [s] at which each phase starts and ends (the nose moves monotonically)."""
    return {
        p: (float(np.interp(x0, nose, t)), float(np.interp(x1, nose, t)))
        for p, (x0, x1) in nose_windows(span, train_length).items()
    }
