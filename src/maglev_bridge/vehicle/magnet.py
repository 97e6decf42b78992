"""EMS electromagnet force (eq. 6) and its linearisation.

Per physical U-magnet with N turns and pole-face area A (one face; the flux crosses two faces,
an air path of 2c): f = (mu0 N^2 A / 4) (i / c)^2. A force point of the model is a left + right
pair, so its force is ``magnets`` times that. Linearised about (i0, c0, F0):
df = (2 F0 / i0) di - (2 F0 / c0) dc.
"""

from __future__ import annotations

import numpy as np

from ..compiled import njit

MU0 = 4e-7 * np.pi  # H/m


def force_constant(turns: float, pole_area: float, magnets: int = 1) -> float:
    """k_m in f = k_m (i / c)^2 [N m^2 / A^2] for ``magnets`` magnets acting together."""
    return magnets * MU0 * turns**2 * pole_area / 4.0


@njit(cache=True)
def magnet_force(current, gap, k_m):
    """Attractive force [N] at coil current [A] and air gap [m] (eq. 6); compiled, called by the
    coupled loop (``coupling``) per force point."""
    return k_m * (current / gap) ** 2


def rated_current(force: float, gap: float, k_m: float) -> float:
    """Current [A] that holds ``force`` [N] at ``gap`` [m]."""
    return gap * np.sqrt(force / k_m)


def linear_coefficients(force: float, current: float, gap: float) -> tuple[float, float]:
    """(df/di [N/A], df/dc [N/m]) at the operating point; df/dc < 0 (open-loop unstable)."""
    return 2.0 * force / current, -2.0 * force / gap
