"""Residual flexibility of the modes a run leaves out: the static correction of a truncated basis.

A load p on the loaded line's DOFs (uz and ry of its nodes, the consistent loads of the magnet
forces) displaces the structure statically by K^-1 p; the kept mass-normalised modes account
for Phi Omega^-2 Phi^T p of it. The rest,

    u_res = R p,    R = K^-1 - Phi_k Omega_k^-2 Phi_k^T    (restricted to the loaded line),

is the quasi-static response of every mode above the cut-off: the residual flexibility of the
mode-acceleration method (Cornwell, Craig & Johnston 1983). It is added to the displacement
the magnets see (the gap) and to the output points, not given mass or a frequency of its own
(as modal-truncation-augmentation vectors would, Dickens, Nakagawa & Wittbrodt 1997): the
left-out modes lie above 150 Hz and the forces below 100 Hz, so they respond quasi-statically,
and a Ritz vector with its own frequency above the cut-off would need a smaller dt.

The magnets see R through the same shape functional as the modes (``shapes.shape_table``):
R_mag(x, x') = T(x) R T(x')^T. R is positive semi-definite (a sum over the left-out modes of
phi phi^T / omega^2), so R_mag = B B^T with B = T R^(1/2) V_r, the eigenvectors of
R^(1/2) T^T T R^(1/2) whose eigenvalues exceed ``RANK_TOLERANCE`` times the largest magnet
flexibility: the columns of B are quasi-static "residual shapes", y = -B^T f their loads and
B y the line displacement (``interaction.kernel``). The output points read the exact row of R.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse.linalg as sla

from .assembly import Mesh, assemble, free_dofs, reduce
from .elements import RY, UZ

TRUNCATIONS = ("none", "static")
# residual shapes kept: the magnet flexibility to 3 % of its largest (spectral norm); measured on
# the paper's runs, 1e-3 (twice the shapes) moves no 80 Hz or force row by more than 3e-5
RANK_TOLERANCE = 3e-2


def line_dofs(nodes: np.ndarray) -> np.ndarray:
    """Global DOFs (uz of every node, then ry of every node) of a line's nodes."""
    nodes = np.asarray(nodes, dtype=np.int64)
    return np.r_[6 * nodes + UZ, 6 * nodes + RY]


def static_flexibility(
    mesh: Mesh, load_nodes: np.ndarray, rows: dict[str, np.ndarray]
) -> dict[str, np.ndarray]:
    """K^-1 between the uz / ry DOFs of ``load_nodes`` (columns) and those of each node set of
    ``rows`` (rows), by one sparse LU of the restrained stiffness [m/N, rad/N, m/(N m), ...]:
    ``flex_{name}`` (2 len(rows[name]), 2 len(load_nodes)); restrained DOFs have none (0)."""
    K, _ = assemble(mesh)
    free = free_dofs(mesh)
    where = np.full(mesh.n_dof, -1)
    where[free] = np.arange(len(free))
    loads = where[line_dofs(load_nodes)]
    unit = np.zeros((len(free), len(loads)))
    unit[loads[loads >= 0], np.flatnonzero(loads >= 0)] = 1.0  # a restrained DOF: no flexibility
    solved = sla.splu(reduce(K, free).tocsc()).solve(unit)
    out = {}
    for name, nodes in rows.items():
        at = where[line_dofs(nodes)]
        out[f"flex_{name}"] = np.where(at[:, None] >= 0, solved[np.maximum(at, 0)], 0.0)
    return out


def line_modes(basis: dict[str, Any], line: str, track: int, modes: np.ndarray) -> np.ndarray:
    """Kept mode shapes (2 n_nodes, n_kept) of a line in ``line_dofs`` order."""
    uz, ry = basis[f"phi_{line}_uz"][track], basis[f"phi_{line}_ry"][track]
    return np.vstack([uz[:, modes], ry[:, modes]])


def residual(basis: dict[str, Any], name: str, line: str, modes: np.ndarray) -> np.ndarray:
    """R between the rows ``flex_{name}`` were taken at and the loaded line 0, for the kept
    ``modes`` (the static flexibility less the kept modes' share)."""
    omega2 = (2 * np.pi * basis["freq"][modes]) ** 2
    rows = basis[f"flex_{name}"]
    row_line, track = (line, 0) if name == "loaded" else (name, int(basis["output_line"]))
    Phi_rows = line_modes(basis, row_line, track, modes)
    Phi_load = line_modes(basis, line, 0, modes)
    return rows - (Phi_rows / omega2) @ Phi_load.T


def residual_shapes(
    R: np.ndarray, table_of: Any, tolerance: float = RANK_TOLERANCE
) -> tuple[np.ndarray, np.ndarray]:
    """(B, V): the residual shapes B (n_rows, r) the magnets see, B B^T = T R T^T to
    ``tolerance`` of its largest diagonal (spectral norm), and the nodal shapes V (2 n, r),
    B = T V. ``table_of(V)``: T V, the magnet table of nodal shapes V."""
    R = 0.5 * (R + R.T)
    w, U = np.linalg.eigh(R)
    root = (U * np.sqrt(np.clip(w, 0.0, None))) @ U.T  # R^(1/2), PSD
    T_root = table_of(root)
    lam, W = np.linalg.eigh(T_root.T @ T_root)
    lam, W = lam[::-1], W[:, ::-1]
    largest = float(np.max(np.einsum("ij,ij->i", T_root, T_root)))
    if largest <= 0.0:
        return np.zeros((len(T_root), 0)), np.zeros((len(R), 0))
    r = int(np.sum(lam > tolerance * largest))
    V = root @ W[:, :r]
    return T_root @ W[:, :r], V
