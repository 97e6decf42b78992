"""Discrete fastener (rail-pad) dashpots: projected into the modes as a full, non-proportional
damping matrix Phi_f^T C_f Phi_f, checked against a direct (non-modal) FE integration of a rail
on damped springs, and through the coupled loop's non-proportional branch."""

import dataclasses

import numpy as np
import pytest
from test_load_model import rail_basis, rail_on_springs

from maglev_bridge.interaction.coupling import simulate
from maglev_bridge.interaction.newmark import Newmark, integrate
from maglev_bridge.structure.assembly import assemble, free_dofs, reduce, spring_damping
from maglev_bridge.structure.track import fastener_damping_matrix

C_PAD = 3.0e4  # N s/m per bed: the order of a rubber rail pad
DT, N_STEPS = 1.0e-4, 1500
NODE = 15 * 8 + 4  # mid-bay, mid-rail


def direct_response(mesh, n_el, load):
    """Mid-bay rail displacement from Newmark on the full FE matrices (M, C_f, K)."""
    K, M = assemble(mesh)
    free = free_dofs(mesh)
    C = reduce(spring_damping(mesh), free).toarray()
    scheme = Newmark(reduce(M, free).toarray(), C, reduce(K, free).toarray(), DT)
    dof = int(np.flatnonzero(free == 6 * NODE + 2)[0])

    def force(t):
        f = np.zeros(len(free))
        f[dof] = load(t)
        return f

    _, u, _, _ = integrate(scheme, force, np.zeros(len(free)), np.zeros(len(free)), N_STEPS)
    return u[dof]


def modal_response(basis, load, c, f_max=np.inf):
    """The same from modal superposition with the projected fastener dashpots."""
    modes = np.flatnonzero(basis["freq"] <= f_max)
    omega = 2 * np.pi * basis["freq"][modes]
    C = fastener_damping_matrix(basis["spring_delta"][:, modes], c)
    scheme = Newmark(np.eye(len(modes)), C, np.diag(omega**2), DT)
    phi = basis["phi_rail_uz"][0][NODE, modes]
    z = np.zeros(len(modes))
    _, q, _, _ = integrate(scheme, lambda t: phi * load(t), z, z, N_STEPS)
    return phi @ q


def load(t):
    """A 1 kN, 70 Hz burst of 3 cycles (the F-rail local band), then free vibration."""
    return 1.0e3 * np.sin(2 * np.pi * 70 * t) * (t < 3 / 70)


@pytest.fixture(scope="module")
def damped_rail():
    mesh, n_el = rail_on_springs(c=C_PAD)
    basis, _ = rail_basis(mesh, n_el)
    return mesh, n_el, basis, direct_response(mesh, n_el, load)


def test_complete_modal_basis_reproduces_direct_integration(damped_rail):
    """Newmark is invariant under the modal transformation: with every mode, the modal run with
    Phi^T C_f Phi equals the direct FE run to round-off."""
    mesh, n_el, basis, direct = damped_rail
    modal = modal_response(basis, load, C_PAD)
    assert np.abs(modal - direct).max() < 1e-9 * np.abs(direct).max()


def test_truncated_basis_with_projected_dashpots_matches_direct(damped_rail):
    """Modes to 1 kHz (the displacement under a point load converges slowly): within 1 %
    of the direct peak; leaving the dashpots out is off by far more (they matter)."""
    mesh, n_el, basis, direct = damped_rail
    peak = np.abs(direct).max()
    truncated = modal_response(basis, load, C_PAD, f_max=1000.0)
    assert np.abs(truncated - direct).max() < 0.01 * peak
    undamped = modal_response(basis, load, 0.0, f_max=1000.0)
    late = slice(N_STEPS // 2, None)  # free vibration: the dashpots' work shows
    assert np.abs(undamped[late]).max() > 2 * np.abs(direct[late]).max()


def test_dashpots_damp_the_rail_mode_as_a_single_oscillator(damped_rail):
    """One bay's rail mass on a spring and dashpot: zeta = c / (2 sqrt(k m)); the projected
    matrix's diagonal, on the rail-on-springs mode near sqrt(k / (m s)), is of that order."""
    _, _, basis, _ = damped_rail
    k, m = 6.0e7, 270.0 * 1.2
    f_bed = np.sqrt(k / m) / (2 * np.pi)
    n = int(np.argmin(np.abs(basis["freq"] - f_bed)))
    C = fastener_damping_matrix(basis["spring_delta"][:, [n]], C_PAD)
    zeta = C[0, 0] / (2 * 2 * np.pi * basis["freq"][n])
    assert zeta == pytest.approx(C_PAD / (2 * np.sqrt(k * m)), rel=0.5)


def test_coupled_loop_non_proportional_branch_equals_proportional(tracks, vehicle, config):
    """The loop's full-matrix branch (used with fastener dashpots) gives the diagonal branch's
    history when fed the same diagonal matrix as a full one."""
    train, ctrl = vehicle
    track = tracks["A"]
    assert track.proportional
    C = track.damping.copy()
    C[0, 1] = C[1, 0] = 1e-300  # numerically nothing, but not diagonal
    full = dataclasses.replace(track, damping=C)
    assert not full.proportional
    sim = dict(config["simulation"], dt=5e-4, free_vibration=0.2)
    a = simulate(track, train, ctrl, 100 / 3.6, sim, "diag")
    b = simulate(full, train, ctrl, 100 / 3.6, sim, "full")
    for key in ("force", "gap", "q"):
        assert np.abs(a[key] - b[key]).max() <= 1e-9 * np.abs(a[key]).max(), key
