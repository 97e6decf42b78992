"""The compiled step of the coupled loop (eq. 9; see ``coupling``), with named state.

``State`` is what a step advances, ``Model`` what stays fixed through a run, ``Chunk`` the
position-dependent look-ups of a block of steps and ``History`` the histories kept every
``stride``-th step. Each step: the magnet-averaged shapes at the force points, the force-free
Newmark predictors of modes and train and the free part of the observer step, then a fixed-point
iteration of the magnet forces f_{n+1} (everything else is linear in them) through the gap,
the observer, the current law (eq. 3) and the magnet law (eq. 6), until
max |f^(k+1) - f^(k)| < tol; then the states are corrected from the converged forces.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..vehicle.control import coil_current, observer_free, observer_update
from ..vehicle.magnet import magnet_force
from .newmark import correct, predict
from .state import GAP_OUT_OF_RANGE, NO_CONVERGENCE, OK


@njit(cache=True, inline="always")
def magnet_shapes(chunk, r, table, P, PT, on):
    """Rows of ``P`` at the active force points of step row ``r``, and the same shapes as the
    first columns of ``PT`` (modes x active points, so that the modal sums at the magnets run
    along contiguous memory); the points' indices go to ``on``. Returns their number."""
    active, rows, weights = chunk.active[r], chunk.rows[r], chunk.weights[r]
    n_on = 0
    for j in range(P.shape[0]):
        if not active[j]:  # off the structure: a zero row, skipped in every sum
            continue
        on[n_on] = j
        n_on += 1
        k, w = rows[j], weights[j]
        for m in range(P.shape[1]):
            value = table[k, m] * (1.0 - w) + table[k + 1, m] * w
            P[j, m] = value
            PT[m, n_on - 1] = value
    return n_on


@njit(cache=True, inline="always")
def line_displacement(PT, on, n_on, q, w_on, out):
    """out[j] = sum_m phi_m(x_j) q_m at the active points (0 elsewhere), each sum in mode
    order, as an update along the points (vectorised)."""
    for i in range(n_on):
        w_on[i] = 0.0
    for m in range(PT.shape[0]):
        qm = q[m]
        for i in range(n_on):
            w_on[i] += PT[m, i] * qm
    out[:] = 0.0
    for i in range(n_on):
        out[on[i]] = w_on[i]


@njit(cache=True, inline="always")
def free_motion(model, s):
    """The force-free part of the step: Newmark predictors, accelerations and displacements
    without the new forces, for modes and train, and the free observer step."""
    dt, beta, gamma = model.dt, model.beta, model.gamma
    bdt2 = beta * dt**2
    qp, qdp = predict(s.q, s.qd, s.qdd, dt, beta, gamma)
    if model.proportional:
        qdd_free = -model.inv_q_diag * (model.damping_q_diag * qdp + model.stiffness_q * qp)
    else:
        qdd_free = -(model.inv_q @ (model.damping_q @ qdp + model.stiffness_q * qp))
    up, udp = predict(s.u, s.ud, s.udd, dt, beta, gamma)
    udd_free = -(udp @ model.damping_v.T + up @ model.stiffness_v.T) @ model.inv_v.T
    obs_c, obs_v = observer_free(
        model.P_obs, model.Q_obs, s.observer[0], s.observer[1], s.gap, s.acc
    )
    return (
        qp,
        qdp,
        qdd_free,
        qp + bdt2 * qdd_free,
        up,
        udp,
        udd_free,
        up + bdt2 * udd_free,
        obs_c,
        obs_v,
    )


@njit(cache=True, inline="always")
def generalised_load(P, on, n_on, force, out):
    """out = P^T f over the active force points (the modal load per unit mass)."""
    out[:] = 0.0
    for i in range(n_on):
        j = on[i]
        for m in range(P.shape[1]):
            out[m] += P[j, m] * force[j]


@njit(cache=True, inline="always")
def module_force_acc(model, guess, acc_f):
    """Accelerations of every module (body, frame heave, pitch) from the force changes."""
    f0, force_to_acc = model.f0, model.force_to_acc
    for mod in range(acc_f.shape[0]):
        for d in range(3):
            acc_d = 0.0
            for p in range(4):
                acc_d += (guess[4 * mod + p] - f0) * force_to_acc[p, d]
            acc_f[mod, d] = acc_d


@njit(cache=True, inline="always")
def point_constants(model):
    """The scalars of the force-point law packed in one array for the innermost loop (numba
    reads a flat array there faster than the fields of ``Model``): beta dt^2, dt / 2, the gains
    i0, kp, kv, ka, ki, k_m, c0, the observer's Q row of v_hat, the four point offsets."""
    out = np.empty(15)
    out[0], out[1] = model.beta * model.dt**2, 0.5 * model.dt
    out[2:9] = model.gains
    out[9:11] = model.Q_obs[1]
    out[11:15] = model.offsets
    return out


@njit(cache=True, inline="always")
def evaluate(c, line, udd_free, uz_free, obs_v, irr_n, gap_old, integral_old, acc_f, guess, w):
    """One fixed-point evaluation: gaps from the line displacement at the points (``line``,
    from the trial modal displacements) and the module motions, then per force point the
    observer, the current (eq. 3) and the force (eq. 6); fills w = (gap, acc, integral,
    current, force). Returns max |df|. ``c``: ``point_constants``."""
    gap, acc, integral, current, force = w[0], w[1], w[2], w[3], w[4]
    bdt2, half_dt, i0, kp, kv, ka, ki, km, c0 = c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]
    q_obs = c[9:11]
    xo = c[11:15]
    err = 0.0
    for j in range(len(guess)):
        mod, p = j // 4, j % 4
        wr = line[j]
        am_f = acc_f[mod, 1] + acc_f[mod, 2] * xo[p]
        am = udd_free[mod, 1] + udd_free[mod, 2] * xo[p] + am_f
        zm = uz_free[mod, 1] + uz_free[mod, 2] * xo[p] + bdt2 * am_f
        gap[j] = c0 + wr + irr_n[j] - zm
        acc[j] = -am
        v_hat = observer_update(q_obs, obs_v[j], gap[j], acc[j])
        integral[j] = integral_old[j] + half_dt * (gap_old[j] - c0 + gap[j] - c0)
        current[j] = coil_current(gap[j], v_hat, acc[j], integral[j], i0, kp, kv, ka, ki, c0)
        force[j] = magnet_force(current[j], gap[j], km)
        err = max(err, abs(force[j] - guess[j]))
    return err


@njit(cache=True, inline="always")
def iterate_forces(model, s, chunk, r, P, PT, on, n_on, free, guess, Pf, acc_f, w, work, consts):
    """Fixed-point iteration of the step's forces from the extrapolated ``guess`` (converged
    forces left in ``guess``, their modal load in ``Pf``, the trial modal displacements in
    ``work[0]``). Returns (status, iterations, err)."""
    q_new, w_on, line = work
    bdt2 = consts[0]
    q_free = free[3]
    irr_n = chunk.profile[r if chunk.profile.shape[0] > 1 else 0]
    inv_d, inv_q, proportional, tol = model.inv_q_diag, model.inv_q, model.proportional, model.tol
    err = 0.0
    for it in range(1, model.max_iterations + 1):
        generalised_load(P, on, n_on, guess, Pf)
        if proportional:
            for m in range(len(q_new)):
                q_new[m] = q_free[m] - bdt2 * inv_d[m] * Pf[m]
        else:
            q_new[:] = q_free - bdt2 * (inv_q @ Pf)
        module_force_acc(model, guess, acc_f)
        line_displacement(PT, on, n_on, q_new, w_on, line)
        err = evaluate(
            consts, line, free[6], free[7], free[9], irr_n, s.gap, s.integral, acc_f, guess, w
        )
        if err < tol:
            return OK, it, err
        guess[:] = w[4]
    return NO_CONVERGENCE, model.max_iterations, err


@njit(cache=True, inline="always")
def accept(model, s, free, guess, Pf, acc_f, w):
    """Advance the state to the converged forces ``guess`` (their modal load ``Pf``)."""
    qp, qdp, qdd_free, _, up, udp, udd_free, _, obs_c, obs_v = free
    dt, beta, gamma = model.dt, model.beta, model.gamma
    s.force_prev[:] = s.force
    s.force[:] = guess
    if model.proportional:
        s.qdd[:] = qdd_free - model.inv_q_diag * Pf
    else:
        s.qdd[:] = qdd_free - model.inv_q @ Pf
    s.q[:], s.qd[:] = correct(qp, qdp, s.qdd, dt, beta, gamma)
    s.udd[:] = udd_free + acc_f
    s.u[:], s.ud[:] = correct(up, udp, s.udd, dt, beta, gamma)
    gap, acc, integral = w[0], w[1], w[2]
    s.observer[0] = observer_update(model.Q_obs[0], obs_c, gap, acc)
    s.observer[1] = observer_update(model.Q_obs[1], obs_v, gap, acc)
    s.gap[:], s.acc[:], s.integral[:] = gap, acc, integral


@njit(cache=True, inline="always")
def store(h, n, s, current, iterations):
    """Column n of the histories."""
    h.q[:, n], h.qdd[:, n] = s.q, s.qdd
    h.force[:, n], h.gap[:, n], h.current[:, n] = s.force, s.gap, current
    h.body_acc[:, n], h.frame_acc[:, n] = s.udd[:, 0], s.udd[:, 1]
    h.iterations[n] = iterations


@njit(cache=True)
def advance(n0, n1, chunk, model, s, h):
    """Steps n0..n1-1 in place on the state ``s`` and histories ``h``.
    Returns (status, step, max |df|): ``OK``, ``NO_CONVERGENCE`` or ``GAP_OUT_OF_RANGE``."""
    n_pts, n_q = len(s.force), len(s.q)
    P = np.empty((n_pts, n_q))
    PT = np.empty((n_q, n_pts))
    Pf = np.empty(n_q)
    on = np.empty(n_pts, dtype=np.int64)
    guess = np.empty(n_pts)
    acc_f = np.empty((n_pts // 4, 3))
    work = (np.empty(n_q), np.empty(n_pts), np.empty(n_pts))  # q_new, w_on, line
    force, force_prev, table, stride = s.force, s.force_prev, model.table, model.stride
    # gap, acc, integral, current, force of the last evaluation
    w = (np.empty(n_pts), np.empty(n_pts), np.empty(n_pts), np.empty(n_pts), np.empty(n_pts))
    consts = point_constants(model)
    for n in range(n0, n1):
        r = n - n0
        n_on = magnet_shapes(chunk, r, table, P, PT, on)
        free = free_motion(model, s)
        for j in range(n_pts):
            guess[j] = 2.0 * force[j] - force_prev[j]  # linear extrapolation
        status, it, err = iterate_forces(
            model, s, chunk, r, P, PT, on, n_on, free, guess, Pf, acc_f, w, work, consts
        )
        if status != OK:
            return status, n, err
        if not (w[0].min() >= model.gap_lo and w[0].max() <= model.gap_hi):
            return GAP_OUT_OF_RANGE, n, err
        accept(model, s, free, guess, Pf, acc_f, w)
        if n % stride == 0:
            store(h, n // stride, s, w[3], it)
    return OK, n1, 0.0
