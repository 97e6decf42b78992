"""The static correction of a truncated modal basis (``structure.residual``): the static
flexibility against the beam's closed form, the modal part plus the residual against K^-1, and a
force crossing a beam against a direct FE integration of every DOF (Newmark on the full M, K)."""

import numpy as np
import pytest

from beams import E, line_mesh, section
from maglev_bridge.analysis.signals import lowpass
from maglev_bridge.interaction.coupling import output_histories
from maglev_bridge.interaction.kernel import add_residual
from maglev_bridge.interaction.newmark import Newmark, integrate
from maglev_bridge.interaction.state import History
from maglev_bridge.structure import residual as res
from maglev_bridge.structure.assembly import assemble, expand, free_dofs, reduce
from maglev_bridge.structure.modes import solve_modes
from maglev_bridge.structure.shapes import line_shape, nodal_line, shape_table
from maglev_bridge.structure.track import modal_track

L, EI, MASS, FORCE, N_EL = 25.0, 4.25e10, 5270.0, 1.0e5, 50  # m, N m^2, kg/m, N: f1 = 7.0 Hz


def beam(n_modes):
    """An Euler-Bernoulli simply supported beam: its mesh, full (K, M) on the free DOFs and a
    modal basis of its first ``n_modes`` modes with the static flexibility of its line."""
    sec = section(shear=False, rotary=False)
    sec = type(sec)(**{**sec.__dict__, "Iy": EI / E, "mass": MASS, "rotary_y": 0.0})
    mesh = line_mesh(L, N_EL, sec)
    mesh.fixed[[0, N_EL], 2] = True
    K, M = assemble(mesh)
    free = free_dofs(mesh)
    freq, v = solve_modes(reduce(K, free), reduce(M, free), f_max=1e9, k_start=2 * N_EL - 2)
    phi = expand(v, free, mesh.n_dof)
    nodes = np.arange(N_EL + 1)
    basis = {
        "freq": freq,
        "x_girder": mesh.nodes[:, 0],
        "phi_girder_uz": phi[2::6][None],
        "phi_girder_ry": phi[4::6][None],
        "phi_rail_uz": np.zeros((0, 0, len(freq))),
        "output_line": np.array(0),
        "output_x": np.array(L / 2),
        "length": np.array(L),
        "spring_delta": np.zeros((0, len(freq))),
    } | res.static_flexibility(mesh, nodes, {"loaded": nodes, "girder": nodes})
    return mesh, reduce(K, free), reduce(M, free), free, basis, np.arange(n_modes)


def test_static_flexibility_is_the_beam_closed_form():
    """K^-1 between the line's uz DOFs equals the simply supported Euler beam's influence
    function w(x; a) = b x (L^2 - b^2 - x^2) / (6 EI L) for x <= a, b = L - a (1e-9)."""
    mesh, *_, basis, _ = beam(1)
    x = mesh.nodes[:, 0]
    a, xx = np.meshgrid(x, x)
    lo, hi = np.minimum(a, xx), np.maximum(a, xx)
    exact = lo * (L - hi) * (L**2 - (L - hi) ** 2 - lo**2) / (6 * EI * L)
    uz = slice(0, N_EL + 1)
    ours = basis["flex_loaded"][uz, uz]
    assert np.abs(ours - exact).max() < 1e-9 * exact.max()


@pytest.mark.parametrize("load_model", ["point", "spread"])
def test_kept_modes_plus_residual_are_the_static_solution(load_model):
    """With 1 of 100 modes, the static displacement the magnets and the output see, modal part
    plus residual, equals K^-1 under the same loads: at the output exactly (1e-9), between
    magnets to the residual shapes' rank tolerance (0.1 % of the largest magnet flexibility).
    Without the residual the output is off by more than 1 %."""
    _, K, _, free, basis, modes = beam(1)
    track = modal_track(
        basis, modes, {"zeta": 0.0, "f_pair": [7, 70]}, 0.8, 0.01, load_model, truncation="static"
    )
    n = N_EL + 1
    x = np.array([3.3, 11.9, 12.5, 12.9, 13.3, 24.9])  # magnet centres [m], one half off
    f = np.array([1.0, 2.0, 1.5, 0.5, 1.2, 0.8]) * 1e4  # [N], downward on the beam
    identity = nodal_line("girder", basis["x_girder"], np.eye(2 * n))
    _, _, T = shape_table(identity, "girder", 0, np.arange(2 * n), 0.8, 0.01, load_model)
    N_mag = _rows(T, track, x)  # (6, 2n): the magnets' shape functional on the line DOFs
    where = np.searchsorted(free, res.line_dofs(np.arange(n)))
    ok = free[np.minimum(where, len(free) - 1)] == res.line_dofs(np.arange(n))
    K_line = np.zeros((2 * n, 2 * n))  # K^-1 on the line DOFs, from a dense inverse
    K_inv = np.linalg.inv(K.toarray())
    K_line[np.ix_(ok, ok)] = K_inv[np.ix_(where[ok], where[ok])]
    N_out = line_shape(identity, "girder", 0, np.array([L / 2]), np.arange(2 * n))[0]
    exact_out = N_out @ K_line @ N_mag.T @ f  # downward displacement at mid-span
    P, omega2 = track.shapes_at(x), track.omega**2
    modal_out = track.outputs["bridge"] @ ((P.T @ f) / omega2)
    corrected = modal_out + track.residual_output("bridge", x) @ f
    assert corrected == pytest.approx(exact_out, rel=1e-9)
    assert abs(modal_out / exact_out - 1) > 0.01
    exact_mag = N_mag @ K_line @ N_mag.T
    Pr = _rows(track.residual_table, track, x)
    ours_mag = (P / omega2) @ P.T + Pr @ Pr.T
    assert np.abs(ours_mag - exact_mag).max() < 1.5 * res.RANK_TOLERANCE * exact_mag.max()
    line = np.zeros(len(x))  # the kernel's residual displacement at the magnets (upward)
    on = np.arange(len(x))
    Pr, PrT = np.ascontiguousarray(Pr), np.ascontiguousarray(Pr.T)
    buffers = np.empty(Pr.shape[1]), np.empty(len(x)), np.empty(len(x))
    add_residual(Pr, PrT, on, len(x), f, *buffers, line)
    assert line == pytest.approx(-(Pr @ (Pr.T @ f)), rel=1e-12)


def _rows(table, track, x):
    """Rows of a table on the track's grid at x, linearly interpolated (as the kernel reads)."""
    k, w = track.lookup(x)
    return table[k] * (1 - w)[:, None] + table[k + 1] * w[:, None]


def crossing(force, truncations, dt=2e-4, speed=27.78, augmented_f_max=0.0):
    """A force ``force(t)`` [N] crossing the beam at ``speed``: the mid-span deflection and
    acceleration of a direct FE integration (Newmark on every DOF) and, per truncation, the
    outputs of three kept modes (7, 28, 63 Hz) integrated as the kernel does."""
    _, K, M, free, basis, modes = beam(3)
    n_steps = int(L / speed / dt)
    n = N_EL + 1
    mid = np.flatnonzero(free == 6 * (N_EL // 2) + 2)[0]
    identity = nodal_line("girder", basis["x_girder"], np.eye(2 * n))
    where = np.searchsorted(free, res.line_dofs(np.arange(n)))
    ok = free[np.minimum(where, len(free) - 1)] == res.line_dofs(np.arange(n))

    def nodal_load(t):  # consistent nodal loads of the downward force, upward positive DOFs
        N = line_shape(identity, "girder", 0, np.array([speed * t]), np.arange(2 * n))[0]
        p = np.zeros(len(free))
        p[where[ok]] = -force(t) * N[ok]
        return p

    direct = Newmark(M.toarray(), np.zeros(M.shape), K.toarray(), dt)
    t, u, _, a = integrate(direct, nodal_load, np.zeros(len(free)), np.zeros(len(free)), n_steps)
    out = {}
    for truncation in truncations:
        track = modal_track(
            basis, modes, {"zeta": 0.0, "f_pair": [7, 70]}, 0.8, 0.01, "point",
            truncation=truncation, augmented_f_max=augmented_f_max,
        )  # fmt: skip
        m = len(track.omega)
        scheme = Newmark(np.ones(m), np.zeros(m), track.omega**2, dt)

        def load(t, track=track):
            return -track.shapes_at(np.array([speed * t]))[0] * force(t)

        t, q, _, qdd = integrate(scheme, load, np.zeros(m), np.zeros(m), n_steps)
        forces = np.array([force(ti) for ti in t])[None]
        h = History(t, speed * t, q, qdd, forces, *[np.zeros(0)] * 9,
                    residual_disp=np.zeros((0, len(t))))  # fmt: skip
        if truncation != "none":  # what the kernel accumulates: R(out, x(t)) F
            h = h._replace(residual_disp=track.residual_output("bridge", speed * t)[None] * forces)
        out[truncation] = output_histories(track, h, dt, 1)
    return -u[mid], -a[mid], out


def test_moving_force_static_correction_against_direct_fe():
    """A constant force crossing the beam at 27.8 m/s. Three modes (7, 28, 63 Hz) with the
    static correction: the mid-span deflection and its 20 Hz low-passed acceleration (the
    mode-acceleration method) within 1e-4 of the direct solution's peak (measured 2.9e-5 and
    3.2e-5); without the correction 2.2e-3 and 7.7e-3. The acceleration is compared clear of
    the filter's first and last 0.1 s (its edge transients are the same for every model and
    not the physics tested)."""
    dt = 2e-4
    exact_disp, exact_acc, out = crossing(lambda t: FORCE, ("none", "static"), dt)
    peak = exact_disp.max()
    err = {k: np.abs(v["bridge_disp"] - exact_disp).max() / peak for k, v in out.items()}
    assert err["static"] < 1e-4 < 1e-3 < err["none"]
    inner = slice(int(0.1 / dt), -int(0.1 / dt))  # clear of the filter's start and end
    ref = lowpass(exact_acc, dt, 20.0)[inner]
    acc_err = {
        k: np.abs(lowpass(v["bridge_acc"], dt, 20.0)[inner] - ref).max() / np.abs(ref).max()
        for k, v in out.items()
    }
    assert acc_err["static"] < 1e-4 < 1e-3 < acc_err["none"]


def test_moving_harmonic_force_augmented_against_direct_fe():
    """A force pulsating at 90 Hz crossing the beam: the left-out modes that move the mid-span
    (n = 5, 7: 178 and 350 Hz) respond at 1.34 and 1.07 times their static share, which the
    static correction cannot supply (3.7e-2 of the direct FE peak deflection; no correction
    0.17). With the pseudo-modes below a cut-off as modal co-ordinates (modal-truncation
    augmentation) the error falls as the cut-off rises: measured 2.1e-3 (250 Hz), 3.1e-4
    (400 Hz), 3.2e-6 (2 kHz, nearly every left-out mode the point load reaches)."""
    errors = {}
    for f_cut in (250.0, 400.0, 2000.0):
        exact_disp, _, out = crossing(
            lambda t: FORCE * np.sin(2 * np.pi * 90.0 * t), ("none", "static", "augmented"),
            augmented_f_max=f_cut,
        )  # fmt: skip
        peak = np.abs(exact_disp).max()
        err = {k: np.abs(v["bridge_disp"] - exact_disp).max() / peak for k, v in out.items()}
        assert 1e-2 < err["static"] < err["none"]
        errors[f_cut] = err["augmented"]
    assert 1e-3 < errors[250.0] < 1e-2 and errors[400.0] < 1e-3 and errors[2000.0] < 1e-5


def test_pseudo_modes_bound_the_left_out_modes_and_sum_to_the_static_correction():
    """Three of 100 modes kept (7, 28, 63 Hz). The pseudo-modes are Rayleigh-Ritz
    approximations of the left-out modes, so the j-th lies at or above the j-th left-out mode
    (Poincare separation; checked below 1 kHz); a point load along the whole beam makes the
    first ones close (measured: 114.196 Hz against 114.196). Their stiffness is I by construction
    (1e-9), and however many move into modal co-ordinates, their static share plus the
    quasi-static rest is the static correction B B^T (1e-9)."""
    _, _, _, _, basis, modes = beam(3)
    damping = {"zeta": 0.0, "f_pair": [7, 70]}
    static = modal_track(basis, modes, damping, 0.8, 0.01, "point", truncation="static")
    left_out = basis["freq"][3:]
    B = static.residual_table
    table_of = _table_of(basis)
    R = res.residual(basis, "loaded", "girder", modes)
    omega, E, P = res.pseudo_modes(res.residual_inertia(basis, "girder", modes), B,
                                   table_of(np.eye(len(R))))  # fmt: skip
    freq = omega / (2 * np.pi)
    low = freq < 1000.0  # above, K^-1 M K^-1 holds them to ~1e-5 (it is ~omega^-4 small)
    assert low.sum() >= 5
    assert np.all(freq[low] >= left_out[: low.sum()] * (1 - 1e-9))
    assert freq[0] == pytest.approx(left_out[0], rel=1e-3)
    assert np.abs(P.T @ R @ P - np.eye(len(omega))).max() < 1e-9
    full = B @ B.T
    for f_cut in (150.0, 400.0, 2000.0):
        track = modal_track(basis, modes, damping, 0.8, 0.01, "point", truncation="augmented",
                            augmented_f_max=f_cut)  # fmt: skip
        assert track.n_pseudo == int(np.sum(freq < f_cut)) > 0
        pseudo = track.table[:, 3:] / track.omega[3:]
        ours = pseudo @ pseudo.T + track.residual_table @ track.residual_table.T
        assert np.abs(ours - full).max() < 1e-9 * np.abs(full).max()


def _table_of(basis):
    """The magnet table T V of nodal line shapes V (point loads, 0.01 m step)."""

    def table_of(V):
        nodal = nodal_line("girder", basis["x_girder"], V)
        return shape_table(nodal, "girder", 0, np.arange(V.shape[1]), 0.8, 0.01, "point")[2]

    return table_of


def test_the_augmentation_without_its_cut_off_is_refused():
    """``augmented`` with no pseudo-mode cut-off would silently be the static correction."""
    _, _, _, _, basis, modes = beam(3)
    with pytest.raises(ValueError, match="modal.augmented_f_max must be above 0 Hz"):
        modal_track(basis, modes, {"zeta": 0.0, "f_pair": [7, 70]}, 0.8, 0.01, "point",
                    truncation="augmented")  # fmt: skip
