"""The maglev train: n_vehicles x modules_per_vehicle levitation modules (eqs. 1-2).

Module DOFs u = (Z_c, Z_s, theta_s): car-body share (vertical), frame pair (vertical, pitch),
z up, theta nose-up, about static equilibrium. Air springs at x_i = +-d_s, force points at
x_j = (j - 2.5) l_s, j = 1..4 (each a left + right magnet pair). With the spring deflection
Delta_i = Z_c - Z_s - x_i theta_s = a_i . u, a_i = (1, -1, -x_i):

    M_v u'' + C_v u' + K_v u = B (f - f0),   K_v = K_b sum_i a_i a_i^T,  C_v = C_b sum_i a_i a_i^T,
    B = [[0 0 0 0], [1 1 1 1], [x_1 .. x_4]],   f0 = (M_cb + M_sb) g / 4.

The modules are uncoupled (the paper's "uniform load model", paper §LMS maglev train model:
the car body is five discrete masses), so the train's matrices are block-diagonal copies of
one module's; the code keeps them as one 3x3 block applied to a (n_module, 3) state.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ParameterError

G_ACC = 9.81  # m/s^2
MODULE_DOFS = ("Z_c", "Z_s", "theta_s")  # car-body share, frame pair bounce, frame pair pitch
N_DOF = len(MODULE_DOFS)
POINTS_PER_MODULE = 4  # published: "four pairs of electromagnets per frame pair"


@dataclass(frozen=True)
class Train:
    """Module matrices and geometry (SI)."""

    M: np.ndarray  # (n_dof, n_dof) module mass
    C: np.ndarray  # (n_dof, n_dof) module damping
    K: np.ndarray  # (n_dof, n_dof) module stiffness
    B: np.ndarray  # (n_dof, points) force points -> generalised module forces; B^T: DOFs ->
    #                the points' vertical motion (the kernel's contact kinematics)
    point_offsets: np.ndarray  # (points,) force-point x from the module centre [m]
    module_offsets: np.ndarray  # (n_module,) module centre x behind the train's nose [m]
    module_pitch: float  # [m]
    magnet_length: float  # [m]
    static_force: float  # f0 per force point [N]
    dofs: tuple[str, ...] = MODULE_DOFS  # names of the module DOFs, in the matrices' order
    recorded: tuple[str, str] = ("Z_c", "Z_s")  # the DOFs kept as History body_acc, frame_acc

    @property
    def n_modules(self) -> int:
        return len(self.module_offsets)

    @property
    def n_points(self) -> int:
        return len(self.point_offsets) * self.n_modules

    @property
    def length(self) -> float:
        """Nose to tail [m]: contiguous modules, one pitch each."""
        return self.n_modules * self.module_pitch

    def point_x(self, nose_x: float) -> np.ndarray:
        """x of every force point, module-major (n_points,), for the nose at ``nose_x``."""
        return (nose_x + self.module_offsets[:, None] + self.point_offsets[None, :]).ravel()


def point_names(point_offsets: np.ndarray, n_modules: int) -> list[str]:
    """Names of the force points in row order (module-major, as ``Train.point_x``): ``M01P1``
    is the leading module's front magnet pair, modules counted from the nose and pairs from
    the front of their module."""
    rank = np.argsort(np.argsort(-np.asarray(point_offsets))) + 1  # 1 = the largest offset
    return [f"M{m + 1:02d}P{r}" for m in range(n_modules) for r in rank]


def build_train(train: dict[str, Any]) -> Train:
    """Train from the config section ``train``."""
    d, ls, pitch = train["d_s"], train["l_s"], train["module_pitch"]
    x_springs = np.array([-d, d])
    n = POINTS_PER_MODULE
    x_points = (np.arange(1, n + 1) - (n + 1) / 2) * ls
    a = np.column_stack([np.ones(2), -np.ones(2), -x_springs])  # (2 springs, N_DOF)
    n_modules = train["n_vehicles"] * train["modules_per_vehicle"]
    if n * ls > pitch + 1e-12:
        reason = f"{n} magnets of {ls} m exceed the module pitch {pitch} m"
        raise ParameterError("train.l_s", reason)
    return Train(
        M=np.diag([train["M_cb"], train["M_sb"], train["J_sb"]]),
        C=train["C_b"] * a.T @ a,
        K=train["K_b"] * a.T @ a,
        B=np.vstack([np.zeros(n), np.ones(n), x_points]),
        point_offsets=x_points,
        module_offsets=-(np.arange(n_modules) + 0.5) * pitch,
        module_pitch=pitch,
        magnet_length=ls,
        static_force=(train["M_cb"] + train["M_sb"]) * G_ACC / n,
    )
