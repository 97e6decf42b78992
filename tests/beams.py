"""Test helpers: straight beams along x built from the project's own FE engine, and the
closed-form answers they are checked against.

Glossary (SI): L span [m], E [Pa], G [Pa], A [m^2], I [m^4], kappa shear coefficient [-],
rho [kg/m^3], m = rho A [kg/m], P point load [N], k_s spring stiffness [N/m].
"""

from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as sla

from maglev_bridge.structure.assembly import Mesh, assemble, expand, free_dofs, reduce
from maglev_bridge.structure.elements import Section
from maglev_bridge.structure.modes import solve_modes

# A steel-like rectangular beam 0.2 m wide x 0.4 m deep (Timoshenko effects visible at L/h ~ 10).
E, NU, RHO = 2.1e11, 0.3, 7850.0
G = E / (2 * (1 + NU))
B, H = 0.2, 0.4
A = B * H
I_Y = B * H**3 / 12  # vertical bending
I_Z = H * B**3 / 12
KAPPA = 5 / 6


def section(shear: bool = True, rotary: bool = True, extra_mass: float = 0.0) -> Section:
    """The test beam; ``shear=False`` is Euler-Bernoulli, ``rotary=False`` drops rotary inertia."""
    As = KAPPA * A if shear else np.inf
    return Section(
        E=E,
        G=G,
        A=A,
        Iy=I_Y,
        Iz=I_Z,
        J=I_Y + I_Z,
        As_y=As,
        As_z=As,
        mass=RHO * A + extra_mass,
        rotary_y=RHO * I_Y if rotary else 0.0,
        rotary_z=RHO * I_Z if rotary else 0.0,
        polar=RHO * (I_Y + I_Z),
    )


def line_mesh(length: float, n_el: int, sec: Section) -> Mesh:
    """n_el elements along x; only the vertical-plane DOFs (uz, ry) are kept free."""
    x = np.linspace(0.0, length, n_el + 1)
    nodes = np.column_stack([x, 0 * x, 0 * x])
    beams = np.column_stack([np.arange(n_el), np.arange(1, n_el + 1)])
    mesh = Mesh(
        nodes=nodes,
        beams=beams,
        beam_section=np.zeros(n_el, dtype=int),
        beam_up=np.tile([0.0, 0.0, 1.0], (n_el, 1)),
        beam_group=np.zeros(n_el, dtype=int),
        sections=[sec],
        group_names=["beam"],
        node_sets={"beam": np.arange(n_el + 1)},
    )
    mesh.fixed[:, [0, 1, 3, 5]] = True
    return mesh


def frequencies(mesh: Mesh, n: int) -> np.ndarray:
    K, M = assemble(mesh)
    free = free_dofs(mesh)
    f, _ = solve_modes(reduce(K, free), reduce(M, free), f_max=1e9, k_start=n + 2)
    return f[:n]


def static_uz(mesh: Mesh, loads: dict[int, float]) -> np.ndarray:
    """Vertical displacement of every node under nodal uz loads {node: force [N]}."""
    K, _ = assemble(mesh)
    free = free_dofs(mesh)
    F = np.zeros(mesh.n_dof)
    for node, p in loads.items():
        F[6 * node + 2] = p
    u = expand(sla.spsolve(reduce(K, free).tocsc(), F[free]), free, mesh.n_dof)
    return u[2::6]


def timoshenko_ss_frequency(
    n: int, length: float, shear: bool = True, rotary: bool = True
) -> float:
    """Exact n-th frequency [Hz] of a simply supported Timoshenko beam. With w = W sin kx,
    psi = Psi cos kx (k = n pi / L) in rho A w'' = kGA (w'' - psi'), rho I psi'' = EI psi'' +
    kGA (w' - psi), the determinant is a w^4 - b w^2 + c = 0 with a = m r c_s,
    b = m + r k^2 + m EI k^2 c_s, c = EI k^4 (m = rho A, r = rho I, c_s = 1 / kGA); the lower
    root is the bending branch. ``shear``/``rotary`` False set c_s/r to zero."""
    k = n * np.pi / length
    m, r = RHO * A, (RHO * I_Y if rotary else 0.0)
    c_s = 1.0 / (KAPPA * G * A) if shear else 0.0
    a, b, c = m * r * c_s, m + r * k**2 + m * E * I_Y * k**2 * c_s, E * I_Y * k**4
    w2 = c / b if a == 0 else (b - np.sqrt(b**2 - 4 * a * c)) / (2 * a)
    return float(np.sqrt(w2) / (2 * np.pi))


CANTILEVER_BETA_L = np.array([1.875104069, 4.694091133, 7.854757438, 10.99554073, 14.13716839])
"""Roots of cos(bL) cosh(bL) + 1 = 0 (Euler-Bernoulli cantilever)."""


def euler_cantilever_frequency(n: int, length: float) -> float:
    return float(
        (CANTILEVER_BETA_L[n - 1] / length) ** 2 * np.sqrt(E * I_Y / (RHO * A)) / (2 * np.pi)
    )
