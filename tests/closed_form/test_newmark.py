"""Newmark average acceleration on an SDOF: harmonic forcing vs the closed form, exact energy
conservation when undamped, second-order convergence."""

import numpy as np
import pytest

from maglev_bridge.interaction.newmark import (
    Newmark,
    correct_into,
    free_acceleration_into,
    integrate,
    predict_into,
)

M, K = 2.0, 800.0  # kg, N/m: omega = 20 rad/s
OMEGA = np.sqrt(K / M)


def sdof(zeta, dt):
    c = 2 * zeta * OMEGA * M
    return Newmark(np.array([M]), np.array([c]), np.array([K]), dt)


def harmonic_response(t, zeta, F0, W):
    """Exact u(t) of m u'' + c u' + k u = F0 sin(W t) from rest (Chopra, Dynamics of
    Structures, eq. 3.2.1-3.2.4)."""
    wd = OMEGA * np.sqrt(1 - zeta**2)
    r = W / OMEGA
    ust = F0 / K
    den = (1 - r**2) ** 2 + (2 * zeta * r) ** 2
    C = ust * (1 - r**2) / den
    D = ust * (-2 * zeta * r) / den
    A = -D  # u(0) = 0
    B = (zeta * OMEGA * A - C * W) / wd  # u'(0) = 0
    return (
        np.exp(-zeta * OMEGA * t) * (A * np.cos(wd * t) + B * np.sin(wd * t))
        + C * np.sin(W * t)
        + D * np.cos(W * t)
    )


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_harmonic_forcing_matches_closed_form(zeta):
    F0, W, dt = 10.0, 13.0, 1e-3
    t, u, _, _ = integrate(
        sdof(zeta, dt), lambda s: np.array([F0 * np.sin(W * s)]), np.zeros(1), np.zeros(1), 4000
    )
    exact = harmonic_response(t, zeta, F0, W)
    # Newmark's relative period error is (omega dt)^2 / 12: after omega t = 80 rad the phase
    # lags by 80 * 3.3e-5 = 2.7e-3 rad, so the error stays below 3e-3 of the amplitude
    phase = OMEGA * t[-1] * (OMEGA * 1e-3) ** 2 / 12
    assert np.abs(u[0] - exact).max() < 1.1 * phase * np.abs(exact).max()


def test_undamped_free_vibration_conserves_energy():
    """Average acceleration has no numerical damping: E = (m v^2 + k u^2)/2 is exact."""
    t, u, v, _ = integrate(
        sdof(0.0, 0.02), lambda s: np.zeros(1), np.array([0.01]), np.array([0.3]), 5000
    )  # 0.4 steps per rad: coarse on purpose
    energy = 0.5 * M * v[0] ** 2 + 0.5 * K * u[0] ** 2
    assert energy == pytest.approx(energy[0], rel=1e-10)


def test_second_order_convergence():
    F0, W = 10.0, 13.0
    errors = []
    dts = np.array([4e-3, 2e-3, 1e-3])
    for dt in dts:
        n = round(2.0 / dt)
        t, u, _, _ = integrate(
            sdof(0.02, dt), lambda s: np.array([F0 * np.sin(W * s)]), np.zeros(1), np.zeros(1), n
        )
        errors.append(np.abs(u[0] - harmonic_response(t, 0.02, F0, W)).max())
    slope = np.polyfit(np.log(dts), np.log(errors), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.15)


def test_in_place_steps_are_the_solve_they_replace():
    """What the coupled loop calls: ``predict_into`` / ``correct_into`` give ``Newmark``'s
    predict / correct bit for bit (1-D modal and batched 3-DOF arrays); the force-free batched
    solve ``free_acceleration_into`` gives the BLAS products it replaced in the loop,
    -(v C^T + u K^T) inv^T, bit for bit (same products, same order, fused as BLAS fuses them),
    and ``Newmark.solve(0, ...)`` row by row to rounding."""
    rng = np.random.default_rng(3)
    M, C, K = np.diag([2.0, 1.0, 0.5]), rng.random((3, 3)), rng.random((3, 3)) + 3 * np.eye(3)
    scheme = Newmark(M, C, K, dt=1e-3)
    for shape in [(66,), (15, 3)]:
        u, v, a = (rng.standard_normal(shape) for _ in range(3))
        up, vp = np.empty(shape), np.empty(shape)
        predict_into(u, v, a, scheme.dt, scheme.beta, scheme.gamma, up, vp)
        ref = scheme.predict(u, v, a)
        assert np.array_equal(up, ref[0]) and np.array_equal(vp, ref[1])
        correct_into(up, vp, a, scheme.dt, scheme.beta, scheme.gamma, u, v)
        ref = (ref[0] + scheme.beta * scheme.dt**2 * a, ref[1] + scheme.gamma * scheme.dt * a)
        assert np.array_equal(u, ref[0]) and np.array_equal(v, ref[1])
    up, vp = rng.standard_normal((15, 3)), rng.standard_normal((15, 3))
    out = np.empty((15, 3))
    free_acceleration_into(C, K, scheme.inverse, up, vp, out)
    assert np.array_equal(out, -(vp @ C.T + up @ K.T) @ scheme.inverse.T)
    solved = np.vstack([scheme.solve(np.zeros(3), x, y) for x, y in zip(up, vp, strict=True)])
    assert np.abs(out - solved).max() <= 4 * np.finfo(float).eps * np.abs(solved).max()
