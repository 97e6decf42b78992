"""A passive contact: a suspension spring and dashpot between a vehicle mass and a point that
follows the structure (the sprung mass of Yang & Yau 1997, a two-axle car on its springs).

With the contact point riding on the structure's line (w, upward, plus the profile r) and the
mass point above it (z, upward, from the vehicle's DOFs through ``B``), the relative
displacement is d = w + r - z and the force on both, upward on the mass and downward on the
structure, is

    f = f0 + k d + c d',    f0 = the static load of the point.

It is the gap law of eq. (3) with a force for its output: f0 + kp d + kv v (kp = k, kv = c,
rated gap 0). The rate d' is the backward difference d'_1 = (d_1 - d_0) / dt: first order
(a phase lag of dt / 2, 0.04 % of the damping force of a 2.65 Hz mode at dt = 1e-4 s), but
it settles at once after the kink in d where a contact enters or leaves a span (d' jumps by
v w'); the trapezoidal derivative 2 (d_1 - d_0) / dt - d'_0 would ring there at the Nyquist
frequency, undamped. It is written as the observer step x_1 = P x_0 + Q (y_0 + y_1) of
``control`` with x = (d_hat, d'), so that the coupled loop (``kernel``) runs magnets and
springs alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

MAGNET, LINEAR = 0, 1  # what the gap law drives: a coil current into eq. (6), or a force


def backward_difference(dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The rate of d as the observer step x_1 = P x_0 + Q (y_0 + y_1), x = (d_hat, d'),
    y = (d, a): d_hat_1 = -d_hat_0 + d_0 + d_1 = d_1, d'_1 = (d_0 + d_1) / dt - (2 / dt) d_hat_0
    = (d_1 - d_0) / dt."""
    P = np.array([[-1.0, 0.0], [-2.0 / dt, 0.0]])
    Q = np.array([[1.0, 0.0], [1.0 / dt, 0.0]])
    return P, Q


@dataclass(frozen=True)
class SpringContact:
    """Spring k [N/m] and dashpot c [N s/m] of each contact point, static load f0 [N]."""

    k: float
    c: float
    f0: float
    law = LINEAR
    c0 = 0.0  # the relative displacement at rest [m]
    ka = 0.0
    ki = 0.0
    k_m = 0.0  # no magnet
    rest_current = 0.0  # no coil

    def __post_init__(self):
        if not self.k > 0:
            raise ParameterError("k", f"{self.k} N/m: a contact spring must be stiffer than 0")
        if not self.c >= 0:
            raise ParameterError("c", f"{self.c} N s/m: a dashpot cannot be negative")

    @property
    def i0(self) -> float:  # the law's output at rest: the static load
        return self.f0

    @property
    def kp(self) -> float:
        return self.k

    @property
    def kv(self) -> float:
        return self.c

    def gap_range(self, limits: tuple[float, float]) -> tuple[float, float]:
        """The relative displacements the run accepts: down to an unloaded spring, d = -f0 / k
        (below it the contact would pull: the vehicle has lifted off); ``limits``, the magnets'
        ``simulation.gap_limits``, do not apply."""
        del limits
        return -self.f0 / self.k, float("inf")

    def observer_step(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        return backward_difference(dt)


@dataclass(frozen=True)
class ConstantForce:
    """A point load of constant magnitude f0 [N] (Fryba's moving force): the gap law's output
    with no gain, f = f0 whatever the structure does (no contact can be lost)."""

    f0: float
    law = LINEAR
    c0 = 0.0
    k = c = kp = kv = ka = ki = k_m = rest_current = 0.0

    @property
    def i0(self) -> float:  # the law's output: the load itself
        return self.f0

    def gap_range(self, limits: tuple[float, float]) -> tuple[float, float]:
        """Every relative displacement: a moving force never leaves the structure."""
        del limits
        return -float("inf"), float("inf")

    def observer_step(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        return backward_difference(dt)  # its rate multiplies no gain
