"""Gap control of one force point (eqs. 3-5): PID-type feedback with a state observer.

    i = i0 + k_p (c - c0) + k_v v_hat + k_a a + k_i s,    s' = c - c0           (3)
    c_hat' = v_hat + h1 (c - c_hat),   v_hat' = a + h2 (c - c_hat)               (4)

with c the measured gap, a ~ -z_magnet'' the magnet accelerometer, h1 = 2 zeta_o omega_o,
h2 = omega_o^2: a second-order complementary observer, V_hat(s) = [h2 s C + (s + h1) A] /
(s^2 + h1 s + h2) (5), which gives the gap velocity below omega_o and the inertial (sky-hook)
velocity above it. The coil is current-driven (ideal amplifier): eq. (6) uses i(t) directly.
The compiled laws ``coil_current`` (eq. 3) and ``observer_free`` / ``observer_update`` (the
trapezoidal step of eq. 4, the first-order twin of Newmark's average-acceleration rule: A-stable,
second order) are what the coupled time loop (``coupling``) calls per force point; the gains and
the operating point are held in ``Controller``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..compiled import njit
from ..errors import ParameterError
from .contact import MAGNET
from .magnet import force_constant, linear_coefficients, rated_current


@njit(cache=True)
def coil_current(gap, v_hat, acc, integral, i0, kp, kv, ka, ki, c0):
    """Eq. (3): i = i0 + kp (c - c0) + kv v_hat + ka a + ki s [A]."""
    return i0 + kp * (gap - c0) + kv * v_hat + ka * acc + ki * integral


@njit(cache=True)
def observer_free(P, Q, c_hat, v_hat, gap, acc):
    """The part of the trapezoidal observer step x1 = P x0 + Q (y0 + y1) known before the new
    measurement: (P x0 + Q y0) for x = (c_hat, v_hat), y = (gap, acc)."""
    c_free = P[0, 0] * c_hat + P[0, 1] * v_hat + Q[0, 0] * gap + Q[0, 1] * acc
    v_free = P[1, 0] * c_hat + P[1, 1] * v_hat + Q[1, 0] * gap + Q[1, 1] * acc
    return c_free, v_free


@njit(cache=True)
def observer_update(q_row, free, gap, acc):
    """One state of the observer step completed with the new measurement: free + q_row . y1,
    with ``q_row`` the row of Q and ``free`` the part from ``observer_free`` (row 0 c_hat,
    row 1 v_hat)."""
    return free + q_row[0] * gap + q_row[1] * acc


@dataclass(frozen=True)
class Controller:
    """Gains, observer and operating point of every force point (SI)."""

    kp: float  # A/m
    kv: float  # A s/m
    ka: float  # A s^2/m
    ki: float  # A/(m s)
    h1: float  # 1/s
    h2: float  # 1/s^2
    c0: float  # rated gap [m]
    i0: float  # rated current [A]
    k_m: float  # force constant of a force point [N m^2/A^2]
    f0: float  # static force of a force point [N]
    law = MAGNET  # the gap law's output is a coil current, into eq. (6)

    @property
    def rest_current(self) -> float:
        """The coil current at rest [A]."""
        return self.i0

    def gap_range(self, limits: tuple[float, float]) -> tuple[float, float]:
        """The gaps the run accepts: ``simulation.gap_limits``."""
        return limits[0], limits[1]

    def observer_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """x' = A x + B y with x = (c_hat, v_hat), y = (c, a)."""
        A = np.array([[-self.h1, 1.0], [-self.h2, 0.0]])
        B = np.array([[self.h1, 0.0], [self.h2, 1.0]])
        return A, B

    def observer_step(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Trapezoidal step x1 = P x0 + Q (y0 + y1)."""
        A, B = self.observer_matrices()
        L = np.linalg.inv(np.eye(2) - 0.5 * dt * A)
        return L @ (np.eye(2) + 0.5 * dt * A), 0.5 * dt * L @ B

    def force_gains(self) -> dict[str, float]:
        """Linearised force per unit of gap, observer velocity, acceleration and integral:
        df = g_c dc + g_v v_hat + g_a a + g_i s [N/m, N s/m, N s^2/m, N/(m s)]."""
        df_di, df_dc = linear_coefficients(self.f0, self.i0, self.c0)
        return {
            "gap": df_di * self.kp + df_dc,
            "v_hat": df_di * self.kv,
            "acc": df_di * self.ka,
            "integral": df_di * self.ki,
        }

    @property
    def levitation_stiffness(self) -> float:
        """k_lev = (2 F0 / c0)(k_p c0 / i0 - 1) [N/m]; positive means a stable spring."""
        return self.force_gains()["gap"]

    def kp_range(self, gap_min: float) -> tuple[float, float]:
        """(lowest, highest) gap gain [A/m]: above i0/c0 the levitation stiffness is positive;
        up to i0/(c0 - gap_min) eq. (3)'s gap term, i = i0 - kp (c0 - c), keeps the current
        positive down to ``gap_min``. Below the reversal gap c0 - i0/kp it would command a
        negative current, which the magnet law (eq. 6, f ~ i^2) turns into a pull that grows as
        the gap closes: the feedback changes sign. The rigid-guideway poles give no upper bound
        (they stay stable as kp grows, ever less damped)."""
        room = self.c0 - gap_min  # a rated gap at or below gap_min is refused on its own key
        return self.i0 / self.c0, self.i0 / room if room > 0 else float("inf")


def check_authority(ctrl: Controller, gap_min: float) -> None:
    """Refuse a gap gain that reverses the coil current at a gap the run still accepts
    (``gap_min``, the lower of ``simulation.gap_limits``): ``Controller.kp_range``."""
    if gap_min <= 0:  # kp_range is empty: i0 / (c0 - gap_min) <= i0 / c0
        raise ParameterError(
            "simulation.gap_limits",
            f"a lowest accepted gap of {gap_min:g} m leaves no gap gain: every kp above "
            "i0/c0 (a positive levitation stiffness) reverses the coil current before the gap "
            "closes (allowed range: above 0 m)",
        )
    high = ctrl.kp_range(gap_min)[1]
    if ctrl.kp > high:
        reversal = ctrl.c0 - ctrl.i0 / ctrl.kp
        raise ParameterError(
            "controller.kp",
            f"{ctrl.kp:g} A/m reverses the coil current at a gap of {reversal * 1e3:.3g} mm, "
            f"inside simulation.gap_limits (from {gap_min * 1e3:g} mm): eq. (3) commands "
            f"i = i0 - kp (c0 - c) < 0 there and the magnet law (f ~ i^2) then pulls harder as "
            f"the gap closes (allowed range ({ctrl.i0 / ctrl.c0:.0f}, {high:.0f}] A/m with "
            f"i0 = {ctrl.i0:.2f} A, or raise simulation.gap_limits[0] to {reversal:.3g} m)",
        )


def build_controller(
    electromagnet: dict[str, Any], controller: dict[str, Any], static_force: float
) -> Controller:
    """Controller of one force point from config; i0 holds ``static_force`` at c0."""
    k_m = force_constant(
        electromagnet["turns"], electromagnet["pole_area"], electromagnet["magnets_per_point"]
    )
    c0 = electromagnet["c0"]
    i0 = rated_current(static_force, c0, k_m)
    obs = controller["observer"]
    ctrl = Controller(
        kp=controller["kp"],
        kv=controller["kv"],
        ka=controller["ka"],
        ki=controller["ki"],
        h1=2 * obs["zeta"] * obs["omega"],
        h2=obs["omega"] ** 2,
        c0=c0,
        i0=i0,
        k_m=k_m,
        f0=static_force,
    )
    if ctrl.levitation_stiffness <= 0:
        raise ParameterError(
            "controller.kp",
            f"{ctrl.kp} A/m must exceed i0/c0 = {i0 / c0:.0f} A/m for a positive levitation "
            "stiffness",
        )
    return ctrl
