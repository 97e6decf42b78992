"""The compiled step of the coupled loop (eq. 9; see ``coupling``), with named state.

``State`` is what a step advances, ``Model`` what stays fixed through a run, ``Chunk`` the
position-dependent look-ups of a block of steps and ``History`` the histories kept every
``stride``-th step. Each step: the magnet-averaged shapes at the force points, the force-free
Newmark predictors of modes and train, the points' free motion (through the train's ``B``
transposed: the kernel knows no module layout) and the free part of the observer step, then a
fixed-point iteration of the point forces f_{n+1} (everything else is linear in them) through
the gap, the observer, the gap law (eq. 3) and the magnet law (eq. 6), or for a spring-damper
contact the gap law's force itself (``vehicle.contact``), until max |f^(k+1) - f^(k)| < tol;
then the states are corrected from the converged forces.

Speed: ``advance`` unpacks the named tuples once per chunk and hands each helper only the
arrays it uses, in few buffers: numba counts a reference (an atomic add) per array per call,
a third of the step when whole ``Model`` and ``State`` tuples were handed down.
"""

from __future__ import annotations

import numpy as np

from ..compiled import njit
from ..vehicle.contact import LINEAR
from ..vehicle.control import coil_current, observer_free, observer_update
from ..vehicle.magnet import magnet_force
from .newmark import correct_into, free_acceleration_into, predict_into
from .record import flush, row_buffers, store
from .state import GAP_OUT_OF_RANGE, NO_CONVERGENCE, OK, PointLaw

# rows of the step's buffers: ``free_q`` (modes), ``free_u`` (modules), ``w`` (force points)
PRED, PRED_RATE, FREE_ACC, FREE_DISP = 0, 1, 2, 3
GAP, ACC, INTEGRAL, CURRENT, FORCE = 0, 1, 2, 3, 4
FREE_ROWS, W_ROWS = FREE_DISP + 1, FORCE + 1


@njit(cache=True, inline="always")
def magnet_shapes(active, rows, weights, r, table, P, PT, on):
    """Rows of ``P`` at the active force points of step row ``r``, the same as the first columns
    of ``PT`` (modes x points: the modal sums run along memory), their indices in ``on``."""
    n_on = 0
    for j in range(P.shape[0]):
        if not active[r, j]:  # off the structure: a zero row, skipped in every sum
            continue
        on[n_on] = j
        n_on += 1
        k, w = rows[r, j], weights[r, j]
        for m in range(P.shape[1]):
            value = table[k, m] * (1.0 - w) + table[k + 1, m] * w
            P[j, m] = value
            PT[m, n_on - 1] = value
    return n_on


@njit(cache=True, inline="always")
def residual_rows(on, n_on, rows, weights, r, table, Pr, PrT):
    """Rows of ``Pr`` (and the first columns of ``PrT``): the residual shapes
    (``structure.residual``) at the active points of step row ``r``."""
    for i in range(n_on):
        j = on[i]
        k, w = rows[r, j], weights[r, j]
        for c in range(Pr.shape[1]):
            value = table[k, c] * (1.0 - w) + table[k + 1, c] * w
            Pr[j, c] = value
            PrT[c, i] = value


@njit(cache=True, inline="always")
def generalised_load(P, on, n_on, force, out):
    """out = P^T f over the active force points (the modal load per unit mass)."""
    out[:] = 0.0
    for i in range(n_on):
        j = on[i]
        for m in range(P.shape[1]):
            out[m] += P[j, m] * force[j]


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
def add_residual(Pr, PrT, on, n_on, force, y, w_on, res_line, line):
    """line[j] -= sum_c Pr[j, c] y_c with y = Pr^T f: the quasi-static displacement of the
    modes left out (residual flexibility, R_mag = Pr Pr^T) under the trial forces, by the
    modal sums' own loops (``generalised_load``, ``line_displacement``)."""
    if Pr.shape[1] == 0:
        return
    generalised_load(Pr, on, n_on, force, y)
    line_displacement(PrT, on, n_on, y, w_on, res_line)
    for i in range(n_on):
        line[on[i]] -= res_line[on[i]]


@njit(cache=True, inline="always")
def free_motion(newmark, proportional, lin, vehicle, q, qd, qdd, u, ud, udd, free_q, free_u):
    """The force-free part of the step into ``free_q`` / ``free_u`` (rows ``PRED`` ..
    ``FREE_DISP``): Newmark predictors, accelerations and displacements without the new
    forces, for modes and modules. ``lin``: the modal effective-mass inverse and damping as
    diagonals, omega^2, the full inverse and damping; ``vehicle``: a module's damping,
    stiffness and effective-mass inverse."""
    dt, beta, gamma = newmark
    inv_d, damping_d, stiffness, inv_q, damping_q = lin
    bdt2 = beta * dt**2
    qp, qdp, qdd_free = free_q[PRED], free_q[PRED_RATE], free_q[FREE_ACC]
    predict_into(q, qd, qdd, dt, beta, gamma, qp, qdp)
    if proportional:
        for m in range(len(qp)):
            qdd_free[m] = -inv_d[m] * (damping_d[m] * qdp[m] + stiffness[m] * qp[m])
    else:
        qdd_free[:] = -(inv_q @ (damping_q @ qdp + stiffness * qp))
    for m in range(len(qp)):
        free_q[FREE_DISP, m] = qp[m] + bdt2 * qdd_free[m]
    up, udp, udd_free = free_u[PRED], free_u[PRED_RATE], free_u[FREE_ACC]
    predict_into(u, ud, udd, dt, beta, gamma, up, udp)
    free_acceleration_into(vehicle[0], vehicle[1], vehicle[2], up, udp, udd_free)
    for mod in range(up.shape[0]):
        for d in range(up.shape[1]):
            free_u[FREE_DISP, mod, d] = up[mod, d] + bdt2 * udd_free[mod, d]


@njit(cache=True, inline="always")
def point_law(model):
    """The scalars of the force-point law for the innermost loop (``state.PointLaw``)."""
    return PointLaw(
        model.beta * model.dt**2,
        0.5 * model.dt,
        model.gains,
        model.Q_obs[1, 0],
        model.Q_obs[1, 1],
        model.f0,
    )


@njit(cache=True, inline="always")
def free_contact_motion(contact, free_u, out):
    """out[0, j], out[1, j]: the free acceleration and displacement of every contact point
    j (module-major), sum_d contact[p, d] x[mod, d] over the module's DOFs (``contact``:
    ``Train.B`` transposed); once per step, the iterations add the trial forces' part."""
    per_module = len(contact)
    for j in range(out.shape[1]):
        mod, p = j // per_module, j % per_module
        row, acc, disp = contact[p], 0.0, 0.0
        for d in range(len(row)):
            acc += row[d] * free_u[FREE_ACC, mod, d]
            disp += row[d] * free_u[FREE_DISP, mod, d]
        out[0, j], out[1, j] = acc, disp


@njit(cache=True, inline="always")
def evaluate(law, contact, line, free_pt, obs_v, irr_n, gap_old, integral_old, acc_f, guess, w):
    """One fixed-point evaluation: gaps from the line displacement at the points (``line``,
    from the trial modal displacements) and the points' motions (their free part ``free_pt``
    plus, through ``contact``, the module accelerations of the trial forces ``acc_f``), then
    per force point the observer, the current (eq. 3) and the force (eq. 6); fills the rows
    of ``w``. Returns max |df|."""
    bdt2, half_dt, g = law.bdt2, law.half_dt, law.gains
    q_obs, c0 = (law.q_gap, law.q_acc), g.c0
    per_module = len(contact)
    err = 0.0
    for j in range(len(guess)):
        mod, p = j // per_module, j % per_module
        row, am_f = contact[p], 0.0
        for d in range(len(row)):  # a tuple's length: known when compiled, the loop unrolled
            am_f += row[d] * acc_f[mod, d]
        am = free_pt[0, j] + am_f
        zm = free_pt[1, j] + bdt2 * am_f
        gap = c0 + line[j] + irr_n[j] - zm
        w[GAP, j], w[ACC, j] = gap, -am
        v_hat = observer_update(q_obs, obs_v[j], gap, -am)
        integral = integral_old[j] + half_dt * (gap_old[j] - c0 + gap - c0)
        out = coil_current(gap, v_hat, -am, integral, g.i0, g.kp, g.kv, g.ka, g.ki, c0)
        w[INTEGRAL, j] = integral
        if g.law == LINEAR:  # a spring-damper contact: the law gives the force
            w[CURRENT, j], w[FORCE, j] = 0.0, out
        else:  # a magnet: the law gives the coil current, eq. (6) the force
            w[CURRENT, j], w[FORCE, j] = out, magnet_force(out, gap, g.k_m)
        err = max(err, abs(w[FORCE, j] - guess[j]))
    return err


@njit(cache=True, inline="always")
def iterate_forces(lin, limits, acc_per_force, shapes, n_on, free_q, obs, irr, s, bufs):
    """Fixed-point iteration of the step's forces from the extrapolated guess in ``bufs``
    (guess, Pf, inv_pf, q_new, w_on, line, acc_f, w, law, contact, free_pt): each round the
    modal load Pf = P^T f, the trial modal displacements, the module accelerations and the line
    displacement at the active points, then ``evaluate``. The converged forces stay in the
    guess, their Pf (and inv_q Pf in inv_pf when the damping is full) in the buffers.
    ``shapes``: P, PT, the active points, the residual shapes there and their load buffer;
    ``s``: the state's gap and gap integral.
    Returns (status, iterations, err)."""
    guess, Pf, inv_pf, q_new, w_on, line, acc_f, w, law, contact, free_pt = bufs
    (P, PT, on, Pr, PrT, y, res_line), (s_gap, s_int) = shapes, s
    bdt2, f0, inv_d, inv_q = law.bdt2, law.f0, lin[0], lin[3]
    proportional, tol, max_iterations = limits
    err = 0.0
    for it in range(1, max_iterations + 1):
        generalised_load(P, on, n_on, guess, Pf)
        if proportional:
            for m in range(len(q_new)):
                q_new[m] = free_q[FREE_DISP, m] - bdt2 * inv_d[m] * Pf[m]
        else:
            np.dot(inv_q, Pf, inv_pf)  # kept for ``accept``
            q_new[:] = free_q[FREE_DISP] - bdt2 * inv_pf
        n_dof, per_module = acc_per_force.shape
        for mod in range(acc_f.shape[0]):
            first = per_module * mod
            for d in range(n_dof):
                acc_d = 0.0
                for p in range(per_module):
                    acc_d += (guess[first + p] - f0) * acc_per_force[d, p]
                acc_f[mod, d] = acc_d
        line_displacement(PT, on, n_on, q_new, w_on, line)
        add_residual(Pr, PrT, on, n_on, guess, y, w_on, res_line, line)
        err = evaluate(law, contact, line, free_pt, obs, irr, s_gap, s_int, acc_f, guess, w)
        if err < tol:
            return OK, it, err
        guess[:] = w[FORCE]
    return NO_CONVERGENCE, max_iterations, err


@njit(cache=True, inline="always")
def accept(newmark, proportional, lin, Q_obs, s, free_q, free_u, obs_free, guess, load, acc_f, w):
    """Advance the state ``s`` (its arrays, in ``State`` order) to the converged forces
    ``guess`` and the last evaluation ``w``; ``load``: their modal load P^T f, or inv_q P^T f
    when the damping is full (``iterate_forces`` leaves both)."""
    q, qd, qdd, u, ud, udd, force, force_prev, gap, acc, observer, integral = s
    dt, beta, gamma = newmark
    force_prev[:] = force
    force[:] = guess
    inv_d = lin[0]
    if proportional:
        for m in range(len(load)):
            qdd[m] = free_q[FREE_ACC, m] - inv_d[m] * load[m]
    else:
        qdd[:] = free_q[FREE_ACC] - load
    correct_into(free_q[PRED], free_q[PRED_RATE], qdd, dt, beta, gamma, q, qd)
    for mod in range(acc_f.shape[0]):
        for d in range(acc_f.shape[1]):
            udd[mod, d] = free_u[FREE_ACC, mod, d] + acc_f[mod, d]
    correct_into(free_u[PRED], free_u[PRED_RATE], udd, dt, beta, gamma, u, ud)
    q_c, q_v = Q_obs[0], Q_obs[1]
    for j in range(len(gap)):
        gap[j], acc[j], integral[j] = w[GAP, j], w[ACC, j], w[INTEGRAL, j]
        observer[0, j] = observer_update(q_c, obs_free[0, j], gap[j], acc[j])
        observer[1, j] = observer_update(q_v, obs_free[1, j], gap[j], acc[j])


@njit(cache=True)
def advance(n0, n1, chunk, model, s, h):
    """Steps n0..n1-1 in place on the state ``s`` and histories ``h``.
    Returns (status, step, max |df|): ``OK``, ``NO_CONVERGENCE`` or ``GAP_OUT_OF_RANGE``."""
    q, qd, qdd, u, ud, udd, force, force_prev, gap, acc, observer, integral = s
    active, rows, weights, profile = chunk.active, chunk.rows, chunk.weights, chunk.profile
    residual, residual_disp = chunk.residual, h.residual_disp
    n_pts, n_q, table, stride = len(force), len(q), model.table, model.stride
    n_mod, n_dof = u.shape
    P, PT, on = np.empty((n_pts, n_q)), np.empty((n_q, n_pts)), np.empty(n_pts, dtype=np.int64)
    rtable = model.residual_table
    Pr, PrT = np.empty((n_pts, rtable.shape[1])), np.empty((rtable.shape[1], n_pts))
    y, res_line = np.empty(rtable.shape[1]), np.empty(n_pts)
    free_q, free_u = np.empty((FREE_ROWS, n_q)), np.empty((FREE_ROWS, n_mod, n_dof))
    guess, Pf, w = np.empty(n_pts), np.empty(n_q), np.empty((W_ROWS, n_pts))
    acc_f = np.empty((n_mod, n_dof))
    inv_pf, trial, line = np.empty(n_q), np.empty(n_q), (np.empty(n_pts), np.empty(n_pts))
    obs = np.empty((2, n_pts))  # the observer's free part: gap estimate, v_hat
    free_pt = np.empty((2, n_pts))  # the points' free acceleration and displacement
    bufs = (guess, Pf, inv_pf, trial, *line, acc_f, w, point_law(model), model.contact, free_pt)
    newmark, proportional = (model.dt, model.beta, model.gamma), model.proportional
    lin = (model.inv_q_diag, model.damping_q_diag, model.stiffness_q, model.inv_q, model.damping_q)
    vehicle = (model.damping_v, model.stiffness_v, model.inv_v)
    limits = (proportional, model.tol, model.max_iterations)
    P_obs, Q_obs, acc_per_force = model.P_obs, model.Q_obs, model.acc_per_force
    shapes = (P, PT, on, Pr, PrT, y, res_line)  # what the force iteration reads
    gap_state = (gap, integral)
    first = (n0 + stride - 1) // stride  # the first history column of this chunk
    out = row_buffers((n1 - 1) // stride + 1 - first, n_q, n_pts, n_mod)
    for n in range(n0, n1):
        r = n - n0
        n_on = magnet_shapes(active, rows, weights, r, table, P, PT, on)
        residual_rows(on, n_on, rows, weights, r, rtable, Pr, PrT)
        free_motion(newmark, proportional, lin, vehicle, q, qd, qdd, u, ud, udd, free_q, free_u)
        free_contact_motion(model.contact, free_u, free_pt)
        for j in range(n_pts):
            obs[0, j], obs[1, j] = observer_free(
                P_obs, Q_obs, observer[0, j], observer[1, j], gap[j], acc[j]
            )
            guess[j] = 2.0 * force[j] - force_prev[j]  # linear extrapolation
        irr_n = profile[r if profile.shape[0] > 1 else 0]
        status, it, err = iterate_forces(
            lin, limits, acc_per_force, shapes, n_on, free_q, obs[1], irr_n, gap_state, bufs
        )
        if status == OK and not (w[GAP].min() >= model.gap_lo and w[GAP].max() <= model.gap_hi):
            status = GAP_OUT_OF_RANGE
        if status != OK:
            flush(h, out, first, (n - 1) // stride + 1 - first)
            return status, n, err
        load = Pf if proportional else inv_pf
        accept(newmark, proportional, lin, Q_obs, s, free_q, free_u, obs, guess, load, acc_f, w)
        for o in range(residual.shape[2]):  # the outputs' static correction, every step
            value = 0.0
            for j in range(n_pts):
                value += residual[r, j, o] * force[j]
            residual_disp[o, n] = value
        if n % stride == 0:
            store(out, n // stride - first, q, qdd, force, gap, w[CURRENT], udd, model.recorded, it)
    flush(h, out, first, len(out[7]))
    return OK, n1, 0.0
