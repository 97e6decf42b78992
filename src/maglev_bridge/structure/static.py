"""Static solutions of an FE mesh (the reference for crawl-speed checks and the DAF)."""

from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as sla

from .assembly import Mesh, assemble, expand, free_dofs, reduce
from .elements import UZ

RY = 4


def uniform_line_load(mesh: Mesh, line: str, q: float, x_out: float) -> dict[str, float]:
    """Downward uniform load q [N/m] over the whole node line ``line`` (consistent nodal loads of
    a UDL on each element: q h / 2 per node and -+ q h^2 / 12 moments); returns the downward
    deflection [m] at ``x_out`` of every girder and rail line (linear interpolation)."""
    nodes = mesh.node_sets[line]
    h = np.diff(mesh.nodes[nodes, 0])
    F = np.zeros(mesh.n_dof)
    np.add.at(F, 6 * nodes[:-1] + UZ, -q * h / 2)
    np.add.at(F, 6 * nodes[1:] + UZ, -q * h / 2)
    np.add.at(F, 6 * nodes[:-1] + RY, q * h**2 / 12)  # ry = -dw/dx
    np.add.at(F, 6 * nodes[1:] + RY, -q * h**2 / 12)
    return _deflections(mesh, F, x_out)


def point_loads(
    mesh: Mesh, line: str, x_loads: np.ndarray, loads: np.ndarray, x_out: float
) -> dict[str, float]:
    """Downward point loads ``loads`` [N] at ``x_loads`` on the node line ``line`` (consistent
    nodal loads: the cubic Hermite functions of the element, ``shapes.line_shape``); returns
    the downward deflection [m] at ``x_out`` of every girder and rail line."""
    nodes = mesh.node_sets[line]
    xn = mesh.nodes[nodes, 0]
    x = np.asarray(x_loads, float)
    e = np.clip(np.searchsorted(xn, x, side="right") - 1, 0, len(xn) - 2)
    h = xn[e + 1] - xn[e]
    s = (x - xn[e]) / h
    F = np.zeros(mesh.n_dof)
    p = np.asarray(loads, float)
    np.add.at(F, 6 * nodes[e] + UZ, -p * (1 - 3 * s**2 + 2 * s**3))
    np.add.at(F, 6 * nodes[e + 1] + UZ, -p * (3 * s**2 - 2 * s**3))
    np.add.at(F, 6 * nodes[e] + RY, p * h * (s - 2 * s**2 + s**3))  # ry = -dw/dx
    np.add.at(F, 6 * nodes[e + 1] + RY, p * h * (s**3 - s**2))
    return _deflections(mesh, F, x_out)


def _deflections(mesh: Mesh, F: np.ndarray, x_out: float) -> dict[str, float]:
    """The static solution K u = F; the downward deflection [m] at ``x_out`` of every girder
    and rail line (linear interpolation)."""
    K, _ = assemble(mesh)
    free = free_dofs(mesh)
    u = expand(sla.spsolve(reduce(K, free).tocsc(), F[free]), free, mesh.n_dof)
    return {
        name: float(-np.interp(x_out, mesh.nodes[idx, 0], u[6 * idx + UZ]))
        for name, idx in mesh.node_sets.items()
        if name.startswith(("girder", "rail"))
    }
