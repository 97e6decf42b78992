"""A constant force crossing a simply supported beam: FE modes + magnet-averaged load shapes +
Newmark, against Fryba's modal series (Fryba, Vibration of Solids and Structures under Moving
Loads, 1972, eq. 1.25, undamped)."""

import numpy as np
import pytest

from beams import E, line_mesh, section
from maglev_bridge.interaction.newmark import Newmark, integrate
from maglev_bridge.structure.assembly import assemble, expand, free_dofs, reduce
from maglev_bridge.structure.modes import solve_modes
from maglev_bridge.structure.track import modal_track

L, EI, MASS, FORCE = 25.0, 4.25e10, 5270.0, 1.0e5  # m, N m^2, kg/m, N: f1 = 7.0 Hz


def beam_basis(n_el=100, n_modes=12):
    """Mass-normalised modes of an Euler-Bernoulli SS beam, in the modal-basis layout."""
    sec = section(shear=False, rotary=False)
    sec = type(sec)(**{**sec.__dict__, "Iy": EI / E, "mass": MASS})
    mesh = line_mesh(L, n_el, sec)
    mesh.fixed[[0, n_el], 2] = True
    K, M = assemble(mesh)
    free = free_dofs(mesh)
    freq, v = solve_modes(reduce(K, free), reduce(M, free), f_max=1e9, k_start=n_modes)
    phi = expand(v, free, mesh.n_dof)[:, :n_modes]
    sign = np.sign(phi[2::6][n_el // 4])  # any fixed sign convention
    phi = phi * np.where(sign == 0, 1, sign)
    return {
        "freq": freq[:n_modes],
        "x_girder": mesh.nodes[:, 0],
        "phi_girder_uz": phi[2::6][None],
        "phi_girder_ry": phi[4::6][None],
        "phi_rail_uz": np.zeros((0, 0, n_modes)),
        "output_line": np.array(0),
        "output_x": np.array(L / 2),
        "length": np.array(L),
    }


def fryba_midspan(t, speed, n_terms=60):
    """Undamped mid-span deflection (downward) under a constant force F moving at ``speed``:
    w = sum_n 2F/(m L) sin(n pi/2) [sin(n W t) - (n W / w_n) sin(w_n t)] / (w_n^2 - (n W)^2),
    W = pi v / L, w_n = (n pi / L)^2 sqrt(EI / m), while the force is on the span."""
    n = np.arange(1, n_terms + 1)[:, None]
    wn = (n * np.pi / L) ** 2 * np.sqrt(EI / MASS)
    W = np.pi * speed / L
    terms = (
        2
        * FORCE
        / (MASS * L)
        * np.sin(n * np.pi / 2)
        * (np.sin(n * W * t) - n * W / wn * np.sin(wn * t))
        / (wn**2 - (n * W) ** 2)
    )
    return terms.sum(axis=0)


@pytest.mark.parametrize("speed", [27.78, 100.0])  # speed parameter v / (2 f1 L) = 0.08, 0.29
def test_moving_force_matches_fryba_series(speed):
    basis = beam_basis()
    assert basis["freq"][0] == pytest.approx(np.pi / (2 * L**2) * np.sqrt(EI / MASS), rel=1e-4)
    track = modal_track(
        basis,
        np.arange(len(basis["freq"])),
        {"zeta": 0.0, "f_pair": [7, 70]},
        magnet_length=0.02,
        step=0.001,
    )
    dt = 2e-4
    scheme = Newmark(np.ones(len(track.omega)), np.zeros(len(track.omega)), track.omega**2, dt)
    n_steps = int(L / speed / dt)

    def load(t):  # the force acts downward on the beam: generalised load -phi F
        return -track.shapes_at(np.array([speed * t]))[0] * FORCE

    t, q, _, _ = integrate(
        scheme, load, np.zeros(len(track.omega)), np.zeros(len(track.omega)), n_steps
    )
    ours = -(track.outputs["bridge"] @ q)
    exact = fryba_midspan(t, speed)
    assert ours.max() == pytest.approx(exact.max(), rel=0.01)
    assert np.abs(ours - exact).max() < 1e-3 * exact.max()  # measured 1.6e-4
