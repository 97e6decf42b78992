"""Modal extraction of the track-bridge FE model (the eigen-solve and a canonical basis).

K phi = omega^2 M phi is solved for every mode up to ``f_max`` with ARPACK in shift-invert
mode (scipy ``eigsh``, sigma just below zero) from a fixed start vector; modes are
mass-normalised (phi^T M phi = 1, eq. 7's convention). Before the solve, the inertia of
K - sigma M (Sylvester: the signs of its LDL^T pivots) must show no negative eigenvalue, or the
model is refused (``ModalError``): a negative stiffness or a mechanism. The basis is made
canonical, so two extractions give the same bytes: the modes of a degenerate group (relative
frequency gap below ``DEGENERATE``, the twin end-diaphragm pair) are rotated to the basis
that diagonalises the mass-weighted position y + x / 10 (each mode on one track or at one end,
in ascending order of that centroid), and every mode's largest vertical component is positive
(the lowest DOF among components within 1e-6 of the largest). The modes are then classified
(``classify``) from the node sets of the structure description.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from .assembly import Mesh, assemble, expand, free_dofs, reduce
from .classify import classify
from .elements import RY, UZ
from .residual import static_flexibility

DEGENERATE = 1e-9  # relative gap below which modes form a degenerate group (measured: 4e-16)
START_SEED = 2019  # seed of the fixed ARPACK start vector


class ModalError(ValueError):
    """The stiffness of a model is not positive definite (negative stiffness, mechanism)."""


def _factor(A: sp.spmatrix) -> sla.SuperLU:
    """LU of a symmetric matrix with symmetric (diagonal) pivoting: U's diagonal holds the
    pivots of A = L D L^T, whose signs give A's inertia (Sylvester's law)."""
    options = {"SymmetricMode": True}
    return sla.splu(A.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options=options)


def negative_pivots(A: sp.spmatrix) -> int:
    """Number of negative eigenvalues of the symmetric matrix A (inertia of its LDL^T)."""
    lu = _factor(A)
    if not np.array_equal(lu.perm_r, lu.perm_c):
        raise ModalError("the factorisation pivoted off the diagonal: inertia unknown")
    return int(np.sum(lu.U.diagonal() <= 0))


def solve_modes(
    K: sp.spmatrix, M: sp.spmatrix, f_max: float, k_start: int = 40
) -> tuple[np.ndarray, np.ndarray]:
    """All eigenpairs with f <= f_max [Hz], ascending, mass-normalised columns."""
    n = K.shape[0]
    k = min(k_start, n - 2)
    sigma = -((2 * np.pi * 0.1) ** 2)  # below the lowest eigenvalue: K - sigma M is SPD
    shifted = (K - sigma * M).tocsc()
    negative = negative_pivots(shifted)
    if negative:
        raise ModalError(
            f"the stiffness matrix is not positive definite: {negative} eigenvalue(s) of "
            f"K - sigma M at or below zero (sigma = {sigma:.3g} rad^2/s^2); a negative "
            "stiffness or an unrestrained mechanism"
        )
    lu = _factor(shifted)
    op_inv = sla.LinearOperator(shifted.shape, matvec=lu.solve, dtype=float)
    v0 = np.random.default_rng(START_SEED).standard_normal(n)
    while True:
        w2, v = sla.eigsh(K.tocsc(), k=k, M=M.tocsc(), sigma=sigma, which="LM", OPinv=op_inv, v0=v0)
        if np.any(w2 < 0):
            raise ModalError(f"negative eigenvalue {w2.min():.4g} rad^2/s^2")
        order = np.argsort(w2)
        w2, v = w2[order], v[:, order]
        freq = np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)
        if freq[-1] > f_max or k >= n - 2:
            break
        k = min(2 * k, n - 2)
    keep = freq <= f_max
    v = v[:, keep]
    v = v / np.sqrt(np.einsum("im,im->m", v, M @ v))
    return freq[keep], v


def _sign_fix(phi: np.ndarray, uz_dofs: np.ndarray) -> np.ndarray:
    """Make the largest vertical component of every mode positive; among components within
    1e-6 of the largest (a symmetric mode's twin peaks), the lowest DOF decides."""
    a = np.abs(phi[uz_dofs])
    peak = uz_dofs[np.argmax(a >= (1 - 1e-6) * a.max(axis=0), axis=0)]
    return phi * np.sign(phi[peak, np.arange(phi.shape[1])])


def degenerate_groups(freq: np.ndarray, gap: float = DEGENERATE) -> list[np.ndarray]:
    """Runs of consecutive modes whose relative frequency gap is below ``gap`` (size >= 2)."""
    split = np.flatnonzero(np.diff(freq) > gap * np.maximum(freq[1:], 1e-300)) + 1
    return [g for g in np.split(np.arange(len(freq)), split) if len(g) > 1]


def canonical_rotation(
    phi: np.ndarray, freq: np.ndarray, M: sp.spmatrix, position: np.ndarray
) -> np.ndarray:
    """``phi`` with every degenerate group rotated to the mass-orthonormal basis that
    diagonalises the mass-weighted ``position`` (per DOF), columns in ascending centroid."""
    out = phi.copy()
    for g in degenerate_groups(freq):
        block = phi[:, g]
        weighted = M @ (position[:, None] * block)
        S = block.T @ weighted
        _, R = np.linalg.eigh(0.5 * (S + S.T))
        out[:, g] = block @ R
    return out


def canonical_modes(mesh: Mesh, f_max: float) -> tuple[np.ndarray, np.ndarray, sp.spmatrix]:
    """(freq, phi, M): the canonical mass-normalised modes up to ``f_max`` with full-length
    shapes (n_dof, n_mode) and the mass matrix."""
    K, M = assemble(mesh)
    free = free_dofs(mesh)
    freq, v = solve_modes(reduce(K, free), reduce(M, free), f_max)
    xyz = np.repeat(mesh.nodes, 6, axis=0)
    phi = canonical_rotation(expand(v, free, mesh.n_dof), freq, M, xyz[:, 1] + xyz[:, 0] / 10)
    return freq, _sign_fix(phi, 6 * np.arange(len(mesh.nodes)) + UZ), M


def line_shapes(mesh: Mesh, phi: np.ndarray, kind: str) -> dict[str, np.ndarray]:
    """x_{kind}, phi_{kind}_uz / _ry (n_lines, n_x, n_mode) of the girder or rail lines and
    their node indices ``nodes_{kind}`` (n_lines, n_x) (empty arrays when the model has none);
    lines of one kind share their x grid."""
    lines = mesh.lines(kind)
    if not lines:
        return {
            f"x_{kind}": np.zeros(0),
            f"nodes_{kind}": np.zeros((0, 0), dtype=np.int64),
            **{f"phi_{kind}_{d}": np.zeros((0, 0, phi.shape[1])) for d in ("uz", "ry")},
        }
    return {
        f"x_{kind}": mesh.nodes[lines[0], 0],
        f"nodes_{kind}": np.stack(lines).astype(np.int64),
        f"phi_{kind}_uz": np.stack([phi[6 * n + UZ] for n in lines]),
        f"phi_{kind}_ry": np.stack([phi[6 * n + RY] for n in lines]),
    }


def extract(
    mesh: Mesh, f_max: float, local_share: float, output: tuple[int, float] | None = None
) -> dict[str, Any]:
    """Modal basis of a structure mesh, with classification; arrays for ``io.save_npz``.

    Shapes: phi_girder_uz / _ry (n_girders, n_x_girder, n_mode); phi_rail_uz / _ry (n_rails,
    n_x_rail, n_mode), empty without a rail; freq, modal_mass, rail_share, wavelength (n_mode,);
    spring_delta (n_spring, n_mode), the stretch of every spring (upper minus lower node uz),
    which projects discrete fastener dampers into the modes (``track.fastener_damping_matrix``);
    ``output_line``, ``output_x``: the structure's output point (``description.Structure``;
    default: the centre of girder line 0);
    ``length``: x of the last girder node, the length a train crosses from x = 0;
    ``flex_loaded``, ``flex_girder`` and (with a rail) ``flex_rail``: the static flexibility
    from the loaded line 0 (the rail, or the girder without one) to itself and to the output
    point's girder and rail lines (``residual.static_flexibility``), for the static correction
    of a truncated basis; ``flex2_loaded`` and ``flex_springs``, the loaded line's second
    flexibility and the springs' stretch per unit load, for its augmentation (pseudo-modes).
    """
    freq, phi, M = canonical_modes(mesh, f_max)
    girders = mesh.lines("girder")
    if output is None:
        x0 = mesh.nodes[girders[0], 0]
        output = (0, 0.5 * (x0.min() + x0.max()))
    out: dict[str, Any] = {
        "freq": freq,
        "modal_mass": np.einsum("im,im->m", phi, M @ phi),
        "x_girder": mesh.nodes[girders[0], 0],
        "y_lines": mesh.nodes[[g[0] for g in girders], 1],
        "output_line": np.array(output[0]),
        "output_x": np.array(float(output[1])),
        "length": np.array(float(mesh.nodes[girders[0], 0].max())),
    }
    out |= line_shapes(mesh, phi, "girder") | line_shapes(mesh, phi, "rail")
    rails = mesh.lines("rail")
    k = int(output[0])
    rows = {"loaded": (rails or girders)[0], "girder": girders[k]}
    if rails:
        rows["rail"] = rails[k]
    out |= static_flexibility(mesh, rows["loaded"], rows)
    return (
        out
        | classify(mesh, phi, M, out, local_share)
        | {
            "nodes": mesh.nodes,
            "beams": mesh.beams,
            "beam_group": np.array(mesh.group_names)[mesh.beam_group],
            "springs": mesh.springs,
            "spring_delta": phi[6 * mesh.springs[:, 0] + UZ] - phi[6 * mesh.springs[:, 1] + UZ],
        }
    )
