"""The named data of a coupled run: the state the kernel advances, the fixed model it reads,
the look-ups of a chunk of steps and the histories it fills (``kernel``, ``coupling``)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

OK, NO_CONVERGENCE, GAP_OUT_OF_RANGE = 0, 1, 2


class State(NamedTuple):
    """The coupled state at the last accepted step (SI)."""

    q: np.ndarray  # (n_q,) modal co-ordinates
    qd: np.ndarray  # (n_q,)
    qdd: np.ndarray  # (n_q,)
    u: np.ndarray  # (n_modules, module DOFs): ``Train.dofs`` (body, frame heave, frame pitch)
    ud: np.ndarray  # (n_modules, module DOFs)
    udd: np.ndarray  # (n_modules, module DOFs)
    force: np.ndarray  # (n_points,) magnet forces [N]
    force_prev: np.ndarray  # (n_points,) at the step before (extrapolation)
    gap: np.ndarray  # (n_points,) [m]
    acc: np.ndarray  # (n_points,) measured magnet acceleration [m/s^2], upward
    observer: np.ndarray  # (2, n_points) estimated gap and gap rate
    integral: np.ndarray  # (n_points,) time integral of the gap error [m s]


class Gains(NamedTuple):
    """The constants of one force point's law (eqs. 3 and 6), SI: rated current, the gap,
    velocity, acceleration and integral gains, the magnet constant k_m and the rated gap;
    ``law`` says what the law's output drives (``vehicle.contact``): ``MAGNET``, a coil current
    into eq. (6), or ``LINEAR``, the force itself (a spring-damper contact: i0 = f0, kp = k,
    kv = c)."""

    i0: float
    kp: float
    kv: float
    ka: float
    ki: float
    k_m: float
    c0: float
    law: int


class PointLaw(NamedTuple):
    """The scalars the innermost loop (``kernel.evaluate``) reads, derived from ``Model``."""

    bdt2: float  # beta dt^2 [s^2]
    half_dt: float  # dt / 2 [s]
    gains: Gains
    q_gap: float  # the observer's Q row of v_hat: gap coefficient
    q_acc: float  # and acceleration coefficient
    f0: float  # static force per point [N]


class Model(NamedTuple):
    """Everything the loop needs that does not change from step to step (SI)."""

    table: np.ndarray  # (n_rows, n_q) shapes the magnets see (``shapes.shape_table``)
    residual_table: np.ndarray  # (n_rows, r) residual shapes (``structure.residual``), r >= 0
    dt: float
    beta: float
    gamma: float
    inv_q: np.ndarray  # (n_q, n_q) modal effective-mass inverse
    damping_q: np.ndarray  # (n_q, n_q) modal damping matrix [1/s]
    stiffness_q: np.ndarray  # (n_q,) omega^2 [1/s^2]
    proportional: bool  # modal damping diagonal
    inv_q_diag: np.ndarray  # (n_q,) diagonal of inv_q, used when proportional
    damping_q_diag: np.ndarray  # (n_q,)
    inv_v: np.ndarray  # (module DOFs, module DOFs) train module effective-mass inverse
    damping_v: np.ndarray  # (module DOFs, module DOFs)
    stiffness_v: np.ndarray  # (module DOFs, module DOFs)
    acc_per_force: np.ndarray  # (module DOFs, points per module) accelerations per unit force
    contact: tuple  # rows of B^T per point of a module, tuples: their length is compiled in
    recorded: np.ndarray  # (2,) int: the DOFs kept as body_acc and frame_acc
    f0: float  # static force per point [N]
    gains: Gains
    P_obs: np.ndarray  # (2, 2) trapezoidal observer step
    Q_obs: np.ndarray  # (2, 2)
    tol: float  # force tolerance [N]
    max_iterations: int
    gap_lo: float  # [m]
    gap_hi: float  # [m]
    stride: int  # store every stride-th step


class Chunk(NamedTuple):
    """Look-ups of steps n0..n1-1 (row n - n0), built per chunk of steps."""

    rows: np.ndarray  # (n, n_points) table row below each force point
    weights: np.ndarray  # (n, n_points) linear weight of the next row
    active: np.ndarray  # (n, n_points) force point on the structure
    profile: np.ndarray  # (n, n_points) guideway irregularity, or (1, n_points) zeros
    residual: np.ndarray  # (n, n_points, n_outputs) R(output, magnet) [m/N]


class History(NamedTuple):
    """Histories of one coupled run at step 0 and every ``stride``-th step (column n // stride),
    time on the last axis, SI; the structure's motions downward positive, the train's upward
    (``directions``). The kernel fills ``q`` to
    ``iterations``; the mid-span responses follow from q and qdd (empty rail fields in model B)."""

    t: np.ndarray  # (n_out,) [s]
    x_nose: np.ndarray  # (n_out,) nose position [m]
    q: np.ndarray  # (n_q, n_out) modal co-ordinates
    qdd: np.ndarray  # (n_q, n_out) modal accelerations
    force: np.ndarray  # (n_points, n_out) magnet forces [N]
    gap: np.ndarray  # (n_points, n_out) [m]
    current: np.ndarray  # (n_points, n_out) [A]
    body_acc: np.ndarray  # (n_modules, n_out) car-body share [m/s^2], upward
    frame_acc: np.ndarray  # (n_modules, n_out) frame heave [m/s^2], upward
    iterations: np.ndarray  # (n_out,) force iterations of the step
    bridge_disp: np.ndarray  # (n_out,) mid-span of the loaded girder [m]
    bridge_acc: np.ndarray  # (n_out,) [m/s^2]
    rail_disp: np.ndarray  # (n_out,) mid-span F-rail [m], empty without a rail
    rail_acc: np.ndarray  # (n_out,) [m/s^2]
    residual_disp: np.ndarray  # (n_outputs, n_steps + 1) static correction at every step [m]

    def arrays(self) -> dict[str, np.ndarray]:
        """The non-empty histories by name (what ``io.save_npz`` writes; ``residual_disp`` is
        in the outputs' displacements)."""
        pairs = zip(self._fields, self, strict=True)
        return {k: v for k, v in pairs if v.size and k != "residual_disp"}

    def __getitem__(self, key):  # type: ignore[override]
        """``run["gap"]``: the same access as for a loaded npz (an int indexes the tuple)."""
        if isinstance(key, str):
            value = getattr(self, key)
            if not value.size:
                raise KeyError(key)
            return value
        return tuple.__getitem__(self, key)

    def __contains__(self, key: object) -> bool:  # type: ignore[override]
        return isinstance(key, str) and key in self._fields and getattr(self, key).size > 0


def units() -> dict[str, str]:
    """The SI unit of every History field, for exports and ``maglev-bridge show``."""
    return {
        "t": "s", "x_nose": "m", "q": "kg^0.5 m", "qdd": "kg^0.5 m/s^2", "force": "N",
        "gap": "m", "current": "A", "body_acc": "m/s^2", "frame_acc": "m/s^2",
        "iterations": "-", "bridge_disp": "m", "bridge_acc": "m/s^2", "rail_disp": "m",
        "rail_acc": "m/s^2", "residual_disp": "m",
    }  # fmt: skip


def directions() -> dict[str, str]:
    """The positive direction of every vertical History channel (README, exports): the
    structure's responses downward (the modal shapes' sign), the train's accelerations and
    the magnet force on the train upward (``vehicle.train``: heave up, attraction pulls the
    module to the rail)."""
    down = ("bridge_disp", "bridge_acc", "rail_disp", "rail_acc", "residual_disp")
    return dict.fromkeys(down, "down") | dict.fromkeys(("body_acc", "frame_acc", "force"), "up")


SINGLE = History._fields[2:9]  # q .. frame_acc: stored as float32 in results/sim/*.npz
