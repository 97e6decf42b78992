"""Recording a chunk of steps into the histories (``kernel.advance``): a stored step writes
contiguous rows of time-major buffers, and ``flush`` copies whole blocks into the time-last
``History`` columns, instead of touching one cache line (and page) per value and step."""

from __future__ import annotations

import numpy as np

from ..compiled import njit


@njit(cache=True, inline="always")
def row_buffers(n_rows, n_q, n_pts, n_mod):
    """Buffers of ``n_rows`` stored steps: q, qdd (modes), force, gap, current (force points),
    body and frame accelerations (modules), iterations."""
    b = (np.empty((n_rows, n_q)), np.empty((n_rows, n_q)), np.empty((n_rows, n_pts)))
    b = b + (np.empty((n_rows, n_pts)), np.empty((n_rows, n_pts)), np.empty((n_rows, n_mod)))
    return b + (np.empty((n_rows, n_mod)), np.empty(n_rows, dtype=np.int64))


@njit(cache=True, inline="always")
def store(b, k, q, qdd, force, gap, current, udd, recorded, iterations):
    """Row k of the buffers: one stored step (``udd``: the modules' accelerations, whose
    columns ``recorded`` (body, frame heave) are kept)."""
    b[0][k], b[1][k], b[2][k], b[3][k], b[4][k] = q, qdd, force, gap, current
    b[5][k], b[6][k], b[7][k] = udd[:, recorded[0]], udd[:, recorded[1]], iterations


@njit(cache=True, inline="always")
def flush(h, b, first, n_rows):
    """History columns first..first+n_rows-1 from the buffers' first ``n_rows`` rows."""
    end = first + n_rows
    h.q[:, first:end], h.qdd[:, first:end] = b[0][:n_rows].T, b[1][:n_rows].T
    h.force[:, first:end], h.gap[:, first:end] = b[2][:n_rows].T, b[3][:n_rows].T
    h.current[:, first:end], h.body_acc[:, first:end] = b[4][:n_rows].T, b[5][:n_rows].T
    h.frame_acc[:, first:end], h.iterations[first:end] = b[6][:n_rows].T, b[7][:n_rows]
