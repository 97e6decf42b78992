"""Coupled maglev train - track - bridge integration (eq. 9), incremental-iterative Newmark-beta.

Bridge (eq. 7): q'' + C q' + diag(omega^2) q = -sum_j phi_bar(x_j) f_j, with mass-normalised
modes seen by each magnet (``shapes.shape_table``: averaged over the magnet, or at its centre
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

import contextlib
import logging
import sys
import time
from types import SimpleNamespace
from typing import Any

import numpy as np

from ..structure.track import ModalTrack
from ..vehicle.contact import LINEAR
from ..vehicle.control import Controller
from ..vehicle.train import Train
from . import timestep
from .kernel import advance
from .newmark import Newmark
from .state import NO_CONVERGENCE, OK, Chunk, Gains, History, Model, State

log = logging.getLogger("maglev_bridge")


class SimulationError(RuntimeError):
    """The coupled run failed (lost levitation, no convergence, instability)."""


def kernel_model(track: ModalTrack, train: Train, ctrl: Controller, sim: dict[str, Any]) -> Model:
    """The loop's fixed matrices: Newmark effective-mass inverses of modes and modules, the
    observer step and the control gains."""
    dt, beta, gamma = sim["dt"], sim["newmark"]["beta"], sim["newmark"]["gamma"]
    bridge = Newmark(
        np.eye(len(track.omega)), track.damping, np.diag(track.omega**2), dt, beta, gamma
    )
    vehicle = Newmark(train.M, train.C, train.K, dt, beta, gamma)
    P_obs, Q_obs = ctrl.observer_step(dt)
    inv_q = np.ascontiguousarray(bridge.inverse)
    return Model(
        table=np.ascontiguousarray(track.table),
        residual_table=np.ascontiguousarray(track.residual_table),
        dt=dt,
        beta=beta,
        gamma=gamma,
        inv_q=inv_q,
        damping_q=np.ascontiguousarray(track.damping),
        stiffness_q=track.omega**2,
        proportional=track.proportional,
        inv_q_diag=np.diag(inv_q).copy(),
        damping_q_diag=np.diag(track.damping).copy(),
        inv_v=vehicle.inverse,
        damping_v=train.C,
        stiffness_v=train.K,
        acc_per_force=np.ascontiguousarray(vehicle.inverse @ train.B),
        contact=tuple(tuple(float(e) for e in row) for row in train.B.T),
        recorded=np.array([train.dofs.index(d) for d in train.recorded], dtype=np.int64),
        f0=train.static_force,
        gains=Gains(ctrl.i0, ctrl.kp, ctrl.kv, ctrl.ka, ctrl.ki, ctrl.k_m, ctrl.c0, ctrl.law),
        P_obs=P_obs,
        Q_obs=Q_obs,
        tol=sim["tolerance"] * train.static_force,
        max_iterations=sim["max_iterations"],
        gap_lo=ctrl.gap_range(sim["gap_limits"])[0],
        gap_hi=ctrl.gap_range(sim["gap_limits"])[1],
        stride=int(sim.get("output_stride", 1)),
    )


def rest_state(n_q: int, train: Train, ctrl: Controller) -> State:
    """Levitating at rest at the rated gap on a rigid guideway, the bridge at rest."""
    n_mod, n_pts, f0 = train.n_modules, train.n_points, train.static_force
    module = (n_mod, train.K.shape[0])  # the module DOFs (bounce, frame bounce, pitch)
    return State(
        q=np.zeros(n_q),
        qd=np.zeros(n_q),
        qdd=np.zeros(n_q),
        u=np.zeros(module),
        ud=np.zeros(module),
        udd=np.zeros(module),
        force=np.full(n_pts, f0),
        force_prev=np.full(n_pts, f0),
        gap=np.full(n_pts, ctrl.c0),
        acc=np.zeros(n_pts),
        observer=np.vstack([np.full(n_pts, ctrl.c0), np.zeros(n_pts)]),
        integral=np.zeros(n_pts),
    )


def empty_history(t: np.ndarray, nose: np.ndarray, n_q: int, train: Train, ctrl: Controller):
    """Histories to fill, step 0 at rest (rated force, gap and current)."""
    n_out, n_pts, n_mod = len(t), train.n_points, train.n_modules
    h = History(
        t=t,
        x_nose=nose,
        q=np.zeros((n_q, n_out)),
        qdd=np.zeros((n_q, n_out)),
        force=np.zeros((n_pts, n_out)),
        gap=np.zeros((n_pts, n_out)),
        current=np.zeros((n_pts, n_out)),
        body_acc=np.zeros((n_mod, n_out)),
        frame_acc=np.zeros((n_mod, n_out)),
        iterations=np.zeros(n_out, dtype=np.int64),
        bridge_disp=np.zeros(0),
        bridge_acc=np.zeros(0),
        rail_disp=np.zeros(0),
        rail_acc=np.zeros(0),
        residual_disp=np.zeros((0, 0)),
    )
    h.force[:, 0], h.gap[:, 0] = train.static_force, ctrl.c0
    h.current[:, 0] = ctrl.rest_current
    return h


def _failure(status: int, name: str, t: float, err: float, state: State, sim, ctrl) -> str:
    """The message of a run the kernel stopped, naming the keys a user changes."""
    if status == NO_CONVERGENCE:
        return (
            f"case {name}: force iteration did not converge in {sim['max_iterations']} "
            f"iterations at t = {t:.4f} s (max |df| = {err:.3g} N): the magnet law (force ~ "
            f"(i / c)^2) left its operating point; with controller.kp = {ctrl.kp:g} A/m "
            f"(kp c0 / i0 = {ctrl.kp * ctrl.c0 / ctrl.i0:.3g}), kv = {ctrl.kv:g} A s/m and ka = "
            f"{ctrl.ka:g} A s^2/m the current follows a gap step that hard: lower the gains, "
            f"or simulation.dt, or raise simulation.max_iterations"
        )
    g, (lo, hi) = state.gap, ctrl.gap_range(sim["gap_limits"])
    if ctrl.law == LINEAR:
        return (
            f"case {name}: a contact spring unloaded near t = {t:.4f} s (relative "
            f"displacement below {lo * 1e3:.3f} mm; last accepted {g.min() * 1e3:.3f} mm): "
            "the vehicle lost contact, which a spring-damper contact cannot model"
        )
    return (
        f"case {name}: gap left [{lo * 1e3:.1f}, {hi * 1e3:.1f}] mm near t = {t:.4f} s "
        f"(last accepted gaps {g.min() * 1e3:.3f}-{g.max() * 1e3:.3f} mm): levitation lost"
    )


def _progress_bar(total: int, name: str):
    """A tqdm bar on a terminal (imported only then: 12 ms of a job's start-up), else a stub."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(total=total, desc=name, unit="step", leave=False)
    return contextlib.nullcontext(SimpleNamespace(update=lambda n: None))


def progress_line(
    name: str, done: float, seconds: float, steps: int, t: float, t_end: float, nose: float
) -> str:
    """'A_100: 30 % (t = 1.09 / 3.65 s, nose at 29.8 m), 31200 steps/s, ETA 1.9 s'."""
    rate = steps / seconds if seconds > 0 else float("inf")
    eta = seconds * (1 - done) / done if done > 0 else float("nan")
    return (f"{name}: {100 * done:.0f} % (t = {t:.2f} / {t_end:.2f} s, nose at {nose:.1f} m), "
            f"{rate:.0f} steps/s, ETA {eta:.1f} s")  # fmt: skip


def simulate(
    track: ModalTrack,
    train: Train,
    ctrl: Controller,
    speed: float,
    sim: dict[str, Any],
    name: str = "case",
    irregularity: tuple[np.ndarray, np.ndarray] | None = None,
) -> History:
    """Run the train over the structure at ``speed`` [m/s]; histories with time on the last axis.
    ``irregularity``: (x, r) table of the magnet-averaged guideway profile [m], upward positive,
    added to every gap (c = c0 + w + r - z_magnet)."""
    model = kernel_model(track, train, ctrl, sim)
    n_steps = timestep.n_steps(track.length, train.length, speed, sim)
    t_all = np.arange(n_steps + 1) * sim["dt"]
    nose_all = -sim["approach"] + speed * t_all
    nonzero = np.abs(track.table).max(axis=1) > 0
    offsets = train.point_x(0.0)[None, :]

    def chunk_tables(n0: int, n1: int) -> Chunk:
        """Look-ups of steps n0..n1-1 (built per chunk, so a run's memory is its histories)."""
        positions = offsets + nose_all[n0:n1, None]
        rows, weights = track.lookup(positions)
        active = nonzero[rows] | nonzero[np.minimum(rows + 1, len(track.table) - 1)]
        irr = (
            np.zeros((1, train.n_points))
            if irregularity is None
            else np.interp(positions, *irregularity)
        )
        residual = np.stack(
            [track.residual_output(key, positions) for key in track.residual_outputs], axis=-1
        ) if track.residual_outputs else np.zeros((1, train.n_points, 0))  # fmt: skip
        return Chunk(rows, weights, active, irr, residual)

    n_out = n_steps // model.stride + 1
    t, nose = t_all[:: model.stride][:n_out], nose_all[:: model.stride][:n_out]
    state = rest_state(len(track.omega), train, ctrl)
    h = empty_history(t, nose, len(track.omega), train, ctrl)
    n_res = len(track.residual_outputs)
    h = h._replace(residual_disp=np.zeros((n_res, n_steps + 1)))
    if n_res:  # step 0: at rest, the rated forces
        at_rest = [
            track.residual_output(k, offsets[0] + nose_all[0]) for k in track.residual_outputs
        ]
        h.residual_disp[:, 0] = np.array(at_rest) @ h.force[:, 0]
    chunk = max(1, -(-n_steps // 40))  # 40 chunks at most: every 10 % ends on one
    progress = _progress_bar(n_steps, name)
    started, next_report = time.perf_counter(), 0.1
    with progress as bar:
        for n0 in range(1, n_steps + 1, chunk):
            n1 = min(n0 + chunk, n_steps + 1)
            status, n, err = advance(n0, n1, chunk_tables(n0, n1), model, state, h)
            if status != OK:
                raise SimulationError(_failure(status, name, t_all[n], err, state, sim, ctrl))
            bar.update(n1 - n0)
            done = (n1 - 1) / n_steps
            if done >= next_report - 1e-12:  # a plain line per 10 % (logs have no bar)
                next_report = np.floor(done * 10 + 1e-9) / 10 + 0.1
                log.info(progress_line(name, done, time.perf_counter() - started, n1 - 1,
                                       t_all[n1 - 1], t_all[-1], nose_all[n1 - 1]))  # fmt: skip
    return h._replace(**output_histories(track, h, model.dt, model.stride))


def output_histories(track: ModalTrack, h: History, dt: float, stride: int) -> dict:
    """``{name}_disp`` / ``{name}_acc`` at the output points, downward positive: the kept modes'
    part, plus with the static correction the residual displacement sum_j R(out, x_j) f_j of the
    modes left out (``h.residual_disp``, every step, from the exact magnet centres) and its
    second central difference in time (the mode-acceleration method: the left-out modes follow
    the forces quasi-statically), both at the stored steps; ``residual_disp`` is emptied."""
    out = {}
    for key, shape in track.outputs.items():
        disp, acc = -(shape @ h.q), -(shape @ h.qdd)
        if key in track.residual_outputs:
            static = h.residual_disp[list(track.residual_outputs).index(key)]
            n = len(disp)
            disp = disp + static[::stride][:n]
            acc = acc + second_difference(static, dt)[::stride][:n]
        out[f"{key}_disp"], out[f"{key}_acc"] = disp, acc
    return out | {"residual_disp": np.zeros((0, 0))}


def second_difference(u: np.ndarray, spacing: float) -> np.ndarray:
    """d^2u/dt^2 by central differences, zero at the first and last sample (the record starts
    and ends with the train off the structure, where a residual displacement is zero)."""
    out = np.zeros_like(u)
    out[1:-1] = (u[2:] - 2 * u[1:-1] + u[:-2]) / spacing**2
    return out


def warm_up(train: Train, ctrl: Controller, sim: dict[str, Any]) -> History:
    """A short run over a one-mode, 10 m simply supported beam of 5 t/m at 20 Hz (its first sine,
    mass-normalised), which compiles the kernel (or loads it from numba's cache) with the
    argument types of every real run."""
    x = np.arange(-1.0, 12.0)
    omega = np.array([2 * np.pi * 20.0])
    amplitude = np.sqrt(2 / (5000.0 * 10.0))
    track = ModalTrack(
        omega=omega,
        zeta=np.array([0.02]),
        damping=np.diag(2 * 0.02 * omega),
        table=amplitude * np.sin(np.pi * np.clip(x, 0.0, 10.0) / 10.0)[:, None],
        x_first=float(x[0]),
        step=1.0,
        outputs={"bridge": np.array([amplitude])},
        modes=np.array([0]),
        length=10.0,
    )
    return simulate(track, train, ctrl, 50.0, sim, "warm-up")
