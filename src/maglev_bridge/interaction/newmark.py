"""Newmark-beta time integration, knowing only M, C, K and forces (eq. 9's integrator).

    u_{n+1} = u_n + dt v_n + dt^2 [(1/2 - beta) a_n + beta a_{n+1}]
    v_{n+1} = v_n + dt [(1 - gamma) a_n + gamma a_{n+1}]
    M a_{n+1} + C v_{n+1} + K u_{n+1} = f_{n+1}

(Newmark 1959). beta = 1/4, gamma = 1/2 is the average-acceleration rule: unconditionally
stable, second-order accurate, no numerical damping. The step is split into ``predict`` (the
known part), ``solve`` (the effective-mass solve for a_{n+1}) and ``correct``, so a coupled
solver can iterate on f_{n+1} between them. Matrices may be 1-D (diagonal, e.g. modal
co-ordinates) or 2-D; with a leading batch axis a 2-D block is shared by every row.
``predict`` and ``correct`` are compiled (numba) pure functions, so the coupled time loop
(``coupling``) calls the very same update as this module's ``Newmark`` and ``integrate``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..compiled import njit


@njit(cache=True, inline="always")
def predict_into(u, v, a, dt: float, beta: float, gamma: float, u_pred, v_pred) -> None:
    """Displacement and velocity at t_{n+1} without the a_{n+1} terms, written into ``u_pred``
    and ``v_pred`` (C-contiguous arrays of one shape; what the coupled loop calls)."""
    cu, cv = (0.5 - beta) * dt**2, (1.0 - gamma) * dt
    u, v, a = u.reshape(-1), v.reshape(-1), a.reshape(-1)
    up, vp = u_pred.reshape(-1), v_pred.reshape(-1)
    for i in range(len(up)):
        up[i] = u[i] + dt * v[i] + cu * a[i]
        vp[i] = v[i] + cv * a[i]


@njit(cache=True, inline="always")
def correct_into(u_pred, v_pred, a, dt: float, beta: float, gamma: float, u, v) -> None:
    """Displacement and velocity at t_{n+1} from the solved acceleration a_{n+1}, written into
    ``u`` and ``v`` (C-contiguous arrays of one shape)."""
    cu, cv = beta * dt**2, gamma * dt
    up, vp, a = u_pred.reshape(-1), v_pred.reshape(-1), a.reshape(-1)
    u, v = u.reshape(-1), v.reshape(-1)
    for i in range(len(u)):
        u[i] = up[i] + cu * a[i]
        v[i] = vp[i] + cv * a[i]


@njit(cache=True, fastmath={"contract"})
def free_acceleration_into(C, K, inv, u_pred, v_pred, out) -> None:
    """``solve`` without force for every row of a batch sharing n x n blocks (n DOFs a row):
    out[r] = -inv (C v_pred[r] + K u_pred[r]). Each product is summed in index order with fused
    multiply-adds, which is the rounding of the BLAS products ``solve`` makes (numba and numpy
    call BLAS for ``@``), so the coupled loop gets ``solve``'s numbers without a BLAS call."""
    n = C.shape[0]
    rhs = np.empty(n)
    for r in range(u_pred.shape[0]):
        for d in range(n):
            damping, stiffness = 0.0, 0.0
            for k in range(n):
                damping += v_pred[r, k] * C[d, k]
            for k in range(n):
                stiffness += u_pred[r, k] * K[d, k]
            rhs[d] = damping + stiffness
        for d in range(n):
            acc = 0.0
            for k in range(n):
                acc += rhs[k] * inv[d, k]
            out[r, d] = -acc


@njit(cache=True)
def predict(
    u: np.ndarray, v: np.ndarray, a: np.ndarray, dt: float, beta: float, gamma: float
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement and velocity at t_{n+1} without the a_{n+1} terms (``predict_into``)."""
    u, v, a = np.ascontiguousarray(u), np.ascontiguousarray(v), np.ascontiguousarray(a)
    u_pred, v_pred = np.empty_like(u), np.empty_like(u)
    predict_into(u, v, a, dt, beta, gamma, u_pred, v_pred)
    return u_pred, v_pred


@njit(cache=True)
def correct(
    u_pred: np.ndarray, v_pred: np.ndarray, a: np.ndarray, dt: float, beta: float, gamma: float
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement and velocity at t_{n+1} from the solved acceleration (``correct_into``)."""
    u_pred, v_pred = np.ascontiguousarray(u_pred), np.ascontiguousarray(v_pred)
    a = np.ascontiguousarray(a)
    u, v = np.empty_like(u_pred), np.empty_like(u_pred)
    correct_into(u_pred, v_pred, a, dt, beta, gamma, u, v)
    return u, v


@dataclass(frozen=True)
class Newmark:
    """Effective-mass factor of one linear system for a fixed time step."""

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    dt: float
    beta: float = 0.25
    gamma: float = 0.5

    def __post_init__(self) -> None:
        S = self.M + self.gamma * self.dt * self.C + self.beta * self.dt**2 * self.K
        inv = 1.0 / S if S.ndim == 1 else np.linalg.inv(S)
        object.__setattr__(self, "_inv", inv)

    def predict(self, u: np.ndarray, v: np.ndarray, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Displacement and velocity at t_{n+1} without the a_{n+1} terms."""
        return predict(u, v, a, self.dt, self.beta, self.gamma)

    def _apply(self, A: np.ndarray, x: np.ndarray) -> np.ndarray:
        return A * x if A.ndim == 1 else x @ A.T

    def solve(self, f: np.ndarray, u_pred: np.ndarray, v_pred: np.ndarray) -> np.ndarray:
        """a_{n+1} from (M + gamma dt C + beta dt^2 K) a = f - C v_pred - K u_pred."""
        rhs = f - self._apply(self.C, v_pred) - self._apply(self.K, u_pred)
        return self._apply(self._inv, rhs)

    def correct(
        self, u_pred: np.ndarray, v_pred: np.ndarray, a: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Displacement and velocity at t_{n+1} from the solved acceleration."""
        return correct(u_pred, v_pred, a, self.dt, self.beta, self.gamma)

    @property
    def inverse(self) -> np.ndarray:
        """(M + gamma dt C + beta dt^2 K)^-1: 1-D for diagonal systems."""
        return self._inv


def integrate(
    scheme: Newmark,
    force: Callable[[float], np.ndarray],
    u0: np.ndarray,
    v0: np.ndarray,
    n_steps: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Linear response to f(t) from rest state (u0, v0): t, u, v, a with time on the last axis."""
    t = np.arange(n_steps + 1) * scheme.dt
    u, v = np.asarray(u0, float), np.asarray(v0, float)
    a = scheme._apply(
        1.0 / scheme.M if scheme.M.ndim == 1 else np.linalg.inv(scheme.M),
        force(0.0) - scheme._apply(scheme.C, v) - scheme._apply(scheme.K, u),
    )
    out = np.zeros((3, *u.shape, n_steps + 1))
    out[..., 0] = u, v, a
    for n in range(1, n_steps + 1):
        up, vp = scheme.predict(u, v, a)
        a = scheme.solve(force(t[n]), up, vp)
        u, v = scheme.correct(up, vp, a)
        out[..., n] = u, v, a
    return t, out[0], out[1], out[2]
