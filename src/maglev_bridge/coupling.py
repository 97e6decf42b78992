"""Coupled maglev train - track - bridge integration (eq. 9), incremental-iterative Newmark-beta.

Bridge (eq. 7): q'' + C q' + diag(omega^2) q = -sum_j phi_bar(x_j) f_j, with mass-normalised
modes seen by each magnet (``modal.shape_table``: averaged over the magnet, or at its centre
for the point-load model) and C = diag(2 zeta_n omega_n) (Rayleigh, eq. 8a) plus the fastener
dashpots projected into the modes, Phi_f^T C_f Phi_f (full, non-proportional). Train
(eqs. 1-2): ``train.Train``. Gap c_j = c0 + w(x_j) - z_magnet,j, where w is the rail (model A)
or girder (model B) displacement the magnet sees through the same table; force
f_j = k_m (i_j / c_j)^2 (eq. 6), current and observer per force point (eqs. 3-4).

At every step both subsystems are advanced by Newmark (average acceleration) and the observer
by the trapezoidal rule. Everything except the magnet law is linear in the forces f_{n+1}, so the
force-free part of the step is computed once and only f is iterated (fixed point, Yau 2009)
until max |f^(k+1) - f^(k)| < tol * f0. A step that does not converge, a gap outside
``gap_limits`` or a non-finite state stops the run with ``SimulationError``.
"""

from __future__ import annotations

import logging
import sys
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit
from tqdm import tqdm

from . import timestep
from .control import Controller, coil_current, observer_free, observer_update
from .magnet import magnet_force
from .modal import line_shape, loaded_line, shape_table
from .newmark import Newmark, correct, predict
from .train import Train

log = logging.getLogger("maglev_bridge")


class SimulationError(RuntimeError):
    """The coupled run failed (lost levitation, no convergence, instability)."""


def rayleigh_damping(omega: np.ndarray, zeta: float, f_pair: tuple[float, float]) -> np.ndarray:
    """Eq. (8a): zeta_n = a / (2 omega_n) + b omega_n / 2, with zeta at both anchor frequencies."""
    wi, wk = 2 * np.pi * np.asarray(f_pair, float)
    a = 2 * zeta * wi * wk / (wi + wk)
    b = 2 * zeta / (wi + wk)
    return a / (2 * omega) + b * omega / 2


@dataclass(frozen=True)
class ModalTrack:
    """The modal track-bridge as the train sees it (SI)."""

    omega: np.ndarray  # (n_modes,) [rad/s]
    zeta: np.ndarray  # (n_modes,) Rayleigh damping ratios
    damping: np.ndarray  # (n_modes, n_modes) modal damping matrix [1/s], Rayleigh + fasteners
    table: np.ndarray  # (n_rows, n_modes) shapes the magnets see (``modal.shape_table``)
    x_first: float  # x of table row 0 [m]
    step: float  # table step [m]
    outputs: dict[str, np.ndarray]  # name -> (n_modes,) shape at an output point
    modes: np.ndarray  # indices into the modal basis
    span: float  # [m]

    @property
    def proportional(self) -> bool:
        """True when the modal damping matrix is diagonal (no fastener dashpots)."""
        return not np.any(self.damping - np.diag(np.diag(self.damping)))

    def shapes_at(self, x: np.ndarray) -> np.ndarray:
        """Magnet-averaged shapes (len(x), n_modes) at magnet centres x (zero off the line)."""
        k, w = self.lookup(x)
        return self.table[k] * (1 - w)[..., None] + self.table[k + 1] * w[..., None]

    def lookup(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Table row below x and the linear weight of the next row; outside reads zero rows."""
        pos = (np.asarray(x) - self.x_first) / self.step
        k = np.floor(pos).astype(np.int64)
        w = pos - k
        below, above = k < 0, k >= len(self.table) - 1
        k = np.where(below, 0, np.where(above, len(self.table) - 2, k))
        w = np.where(below, 0.0, np.where(above, 1.0, w))
        return k, w


def fastener_damping_matrix(
    basis: dict[str, np.ndarray], modes: np.ndarray, c: float
) -> np.ndarray:
    """Phi_f^T C_f Phi_f [1/s]: a dashpot c [N s/m] across every fastener (rail pad) projected
    into the kept mass-normalised modes with the fasteners' stretch shapes ``spring_delta``."""
    delta = basis["spring_delta"][:, modes]
    return c * delta.T @ delta


def modal_track(
    basis: dict[str, np.ndarray],
    modes: np.ndarray,
    damping: dict[str, Any],
    magnet_length: float,
    step: float,
    span: float,
    load_model: str = "spread",
    fastener_damping: float = 0.0,
) -> ModalTrack:
    """Assemble the modal track-bridge for the coupling from a modal basis (track 0 loaded);
    ``fastener_damping`` [N s/m per fastener] adds discrete rail-pad dashpots."""
    line = loaded_line(basis)
    omega = 2 * np.pi * basis["freq"][modes]
    x_first, step, table = shape_table(basis, line, 0, modes, magnet_length, step, load_model)
    mid = np.array([span / 2])
    outputs = {"bridge": line_shape(basis, "girder", 0, mid, modes)[0]}
    if line == "rail":
        outputs["rail"] = line_shape(basis, "rail", 0, mid, modes)[0]
    zeta = rayleigh_damping(omega, damping["zeta"], tuple(damping["f_pair"]))
    C = np.diag(2 * zeta * omega)
    if fastener_damping:
        C = C + fastener_damping_matrix(basis, modes, fastener_damping)
    return ModalTrack(
        omega=omega,
        zeta=zeta,
        damping=C,
        table=table,
        x_first=x_first,
        step=step,
        outputs=outputs,
        modes=modes,
        span=span,
    )


@njit(cache=True)
def _advance(
    n0,
    n1,
    rows,
    weights,
    active,
    irr,
    table,
    dt,
    beta,
    gamma,
    inv_q,
    C_q,
    k_q,
    proportional,
    inv_v,
    C_v,
    K_v,
    force_to_acc,
    xo,
    f0,
    ctrl,
    P_obs,
    Q_obs,
    tol,
    max_it,
    gap_lo,
    gap_hi,
    state,
    hist,
    stride,
):
    """Steps n0..n1-1 of the coupled loop (see the module docstring), in place on ``state``
    (q, qd, qdd, u, ud, udd, f, f_prev, gap, acc, obs, integral) and ``hist`` (every
    ``stride``-th step, column n // stride). ``rows``, ``weights``, ``active`` and ``irr`` hold
    the chunk's steps only (row n - n0).
    Returns (status, step, max |df|): status 0 ok, 1 no convergence, 2 gap out of range."""
    q, qd, qdd, u, ud, udd, f, f_prev, gap, acc, obs, integral = state
    inv_d, c_d = np.diag(inv_q).copy(), np.diag(C_q).copy()  # the proportional case
    h_q, h_qdd, h_f, h_gap, h_i, h_body, h_frame, h_it = hist
    i0, kp, kv, ka, ki, km, c0 = ctrl
    n_pts, n_q = len(f), len(q)
    n_mod = n_pts // 4
    bdt2 = beta * dt**2
    P = np.empty((n_pts, n_q))
    Pf = np.empty(n_q)
    tmp = np.empty(n_q)
    w_rail = np.empty(n_pts)
    c = np.empty(n_pts)
    a_meas = np.empty(n_pts)
    v_hat = np.empty(n_pts)
    s = np.empty(n_pts)
    cur = np.empty(n_pts)
    f_new = np.empty(n_pts)
    guess = np.empty(n_pts)
    acc_f = np.empty((n_mod, 3))
    am_f = np.empty(n_pts)
    on = np.empty(n_pts, dtype=np.int64)
    for n in range(n0, n1):
        r = n - n0
        irr_n = irr[r if irr.shape[0] > 1 else 0]  # guideway profile at the magnets (or zeros)
        n_on = 0
        for j in range(n_pts):  # magnet-averaged shapes at the magnets' positions
            if not active[r, j]:  # off the structure: a zero row, skipped in every sum
                continue
            on[n_on] = j
            n_on += 1
            k, w = rows[r, j], weights[r, j]
            for m in range(n_q):
                P[j, m] = table[k, m] * (1.0 - w) + table[k + 1, m] * w
        # force-free part of the step: Newmark predictors and accelerations without f
        qp, qdp = predict(q, qd, qdd, dt, beta, gamma)
        if proportional:
            qdd_free = -inv_d * (c_d * qdp + k_q * qp)
        else:
            qdd_free = -(inv_q @ (C_q @ qdp + k_q * qp))
        q_free = qp + bdt2 * qdd_free
        up, udp = predict(u, ud, udd, dt, beta, gamma)
        udd_free = -(udp @ C_v.T + up @ K_v.T) @ inv_v.T
        uz_free = up + bdt2 * udd_free
        obs_c, obs_v = observer_free(P_obs, Q_obs, obs[0], obs[1], gap, acc)
        for j in range(n_pts):
            guess[j] = 2.0 * f[j] - f_prev[j]  # linear extrapolation
        status, err, it = 1, 0.0, 0
        for it in range(1, max_it + 1):  # noqa: B007 (it is recorded after the loop)
            for m in range(n_q):
                acc_m = 0.0
                for i in range(n_on):
                    acc_m += P[on[i], m] * guess[on[i]]
                Pf[m] = acc_m
            if proportional:
                for m in range(n_q):
                    tmp[m] = q_free[m] - bdt2 * inv_d[m] * Pf[m]  # q_{n+1}
            else:
                tmp[:] = q_free - bdt2 * (inv_q @ Pf)
            for mod in range(n_mod):
                for d in range(3):
                    acc_d = 0.0
                    for p in range(4):
                        acc_d += (guess[4 * mod + p] - f0) * force_to_acc[p, d]
                    acc_f[mod, d] = acc_d
            err = 0.0
            for j in range(n_pts):
                mod, p = j // 4, j % 4
                wr = 0.0
                if active[r, j]:
                    for m in range(n_q):
                        wr += P[j, m] * tmp[m]
                w_rail[j] = wr
                am_f[j] = acc_f[mod, 1] + acc_f[mod, 2] * xo[p]
                am = udd_free[mod, 1] + udd_free[mod, 2] * xo[p] + am_f[j]
                zm = uz_free[mod, 1] + uz_free[mod, 2] * xo[p] + bdt2 * am_f[j]
                c[j] = c0 + wr + irr_n[j] - zm
                a_meas[j] = -am
                v_hat[j] = observer_update(Q_obs[1], obs_v[j], c[j], a_meas[j])
                s[j] = integral[j] + 0.5 * dt * (gap[j] - c0 + c[j] - c0)
                cur[j] = coil_current(c[j], v_hat[j], a_meas[j], s[j], i0, kp, kv, ka, ki, c0)
                f_new[j] = magnet_force(cur[j], c[j], km)
                err = max(err, abs(f_new[j] - guess[j]))
            if err < tol:
                status = 0
                break
            guess[:] = f_new
        if status != 0:
            return 1, n, err
        if not (c.min() >= gap_lo and c.max() <= gap_hi):
            return 2, n, err
        # accept: f_{n+1} = the converged forces, states from them
        f_prev[:] = f
        f[:] = guess
        qdd[:] = qdd_free - (inv_d * Pf if proportional else inv_q @ Pf)
        q[:], qd[:] = correct(qp, qdp, qdd, dt, beta, gamma)
        udd[:] = udd_free + acc_f
        u[:], ud[:] = correct(up, udp, udd, dt, beta, gamma)
        obs[0] = observer_update(Q_obs[0], obs_c, c, a_meas)
        obs[1] = observer_update(Q_obs[1], obs_v, c, a_meas)
        gap[:], acc[:], integral[:] = c, a_meas, s
        if n % stride == 0:
            h = n // stride
            h_q[:, h], h_qdd[:, h] = q, qdd
            h_f[:, h], h_gap[:, h], h_i[:, h] = f, c, cur
            h_body[:, h], h_frame[:, h] = udd[:, 0], udd[:, 1]
            h_it[h] = it
    return 0, n1, 0.0


def simulate(
    track: ModalTrack,
    train: Train,
    ctrl: Controller,
    speed: float,
    sim: dict[str, Any],
    name: str = "case",
    irregularity: tuple[np.ndarray, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """Run the train over the span at ``speed`` [m/s]; histories with time on the last axis.
    ``irregularity``: (x, r) table of the magnet-averaged guideway profile [m], upward positive,
    added to every gap (c = c0 + w + r - z_magnet)."""
    dt, beta, gamma = sim["dt"], sim["newmark"]["beta"], sim["newmark"]["gamma"]
    stride = int(sim.get("output_stride", 1))
    n_steps = timestep.n_steps(track.span, train.length, speed, sim)
    t_all = np.arange(n_steps + 1) * dt
    nose_all = -sim["approach"] + speed * t_all
    n_q, n_mod, n_pts = len(track.omega), train.n_modules, train.n_points
    bridge = Newmark(np.eye(n_q), track.damping, np.diag(track.omega**2), dt, beta, gamma)
    vehicle = Newmark(train.M, train.C, train.K, dt, beta, gamma)
    P_obs, Q_obs = ctrl.observer_step(dt)
    nonzero = np.abs(track.table).max(axis=1) > 0
    offsets = train.point_x(0.0)[None, :]

    def chunk_tables(n0: int, n1: int):
        """Table rows, weights, active mask and profile of steps n0..n1-1 (built per chunk,
        so the memory of a run is its stored histories)."""
        positions = offsets + nose_all[n0:n1, None]
        rows, weights = track.lookup(positions)
        active = nonzero[rows] | nonzero[np.minimum(rows + 1, len(track.table) - 1)]
        irr = np.zeros((1, n_pts)) if irregularity is None else np.interp(positions, *irregularity)
        return rows, weights, active, irr

    n_out = n_steps // stride + 1
    t, nose = t_all[::stride][:n_out], nose_all[::stride][:n_out]

    f0 = train.static_force
    state = (
        np.zeros(n_q),
        np.zeros(n_q),
        np.zeros(n_q),
        np.zeros((n_mod, 3)),
        np.zeros((n_mod, 3)),
        np.zeros((n_mod, 3)),
        np.full(n_pts, f0),
        np.full(n_pts, f0),
        np.full(n_pts, ctrl.c0),
        np.zeros(n_pts),
        np.vstack([np.full(n_pts, ctrl.c0), np.zeros(n_pts)]),
        np.zeros(n_pts),
    )
    names = ("q", "qdd", "force", "gap", "current", "body_acc", "frame_acc")
    sizes = (n_q, n_q, n_pts, n_pts, n_pts, n_mod, n_mod)
    hist = tuple(np.zeros((k, n_out)) for k in sizes) + (np.zeros(n_out, dtype=np.int64),)
    hist[2][:, 0], hist[3][:, 0], hist[4][:, 0] = f0, ctrl.c0, ctrl.i0
    ctrl_args = np.array([ctrl.i0, ctrl.kp, ctrl.kv, ctrl.ka, ctrl.ki, ctrl.k_m, ctrl.c0])
    args = (
        np.ascontiguousarray(track.table),
        dt,
        beta,
        gamma,
        np.ascontiguousarray(bridge.inverse),
        np.ascontiguousarray(track.damping),
        track.omega**2,
        track.proportional,
        vehicle.inverse,
        train.C,
        train.K,
        np.ascontiguousarray(train.B.T @ vehicle.inverse.T),
        train.point_offsets,
        f0,
        ctrl_args,
        P_obs,
        Q_obs,
        sim["tolerance"] * f0,
        sim["max_iterations"],
        sim["gap_limits"][0],
        sim["gap_limits"][1],
        state,
        hist,
        stride,
    )
    chunk = max(1, n_steps // 40)
    with tqdm(
        total=n_steps, desc=name, unit="step", disable=not sys.stderr.isatty(), leave=False
    ) as bar:
        for n0 in range(1, n_steps + 1, chunk):
            n1 = min(n0 + chunk, n_steps + 1)
            status, n, err = _advance(n0, n1, *chunk_tables(n0, n1), *args)
            if status == 1:
                raise SimulationError(
                    f"case {name}: force iteration did not converge in {sim['max_iterations']} "
                    f"iterations at t = {t_all[n]:.4f} s (max |df| = {err:.3g} N)"
                )
            if status == 2:
                g = state[8]
                raise SimulationError(
                    f"case {name}: gap left [{sim['gap_limits'][0] * 1e3:.1f}, "
                    f"{sim['gap_limits'][1] * 1e3:.1f}] mm near t = {t_all[n]:.4f} s "
                    f"(last accepted gaps {g.min() * 1e3:.3f}-{g.max() * 1e3:.3f} mm): "
                    "levitation lost"
                )
            bar.update(n1 - n0)
            if (n1 - 1) % (10 * chunk) < chunk:
                log.info(
                    "%s: t = %.2f / %.2f s, nose at %.1f m",
                    name,
                    t_all[n1 - 1],
                    t_all[-1],
                    nose_all[n1 - 1],
                )
    out = {
        "t": t,
        "x_nose": nose,
        **dict(zip(names, hist[:-1], strict=True)),
        "iterations": hist[-1],
    }
    for key, shape in track.outputs.items():  # downward positive
        out[f"{key}_disp"] = -(shape @ out["q"])
        out[f"{key}_acc"] = -(shape @ out["qdd"])
    return out
