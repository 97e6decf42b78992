"""Residual flexibility of the modes a run leaves out: the static correction of a truncated basis.

A load p on the loaded line's DOFs (uz and ry of its nodes, the consistent loads of the magnet
forces) displaces the structure statically by K^-1 p; the kept mass-normalised modes account
for Phi Omega^-2 Phi^T p of it. The rest,

    u_res = R p,    R = K^-1 - Phi_k Omega_k^-2 Phi_k^T    (restricted to the loaded line),

is the quasi-static response of every mode above the cut-off: the residual flexibility of the
mode-acceleration method (Cornwell, Craig & Johnston 1983), ``static``. It is added to the
displacement the magnets see (the gap) and to the output points. Exact for modes far above
the forces' frequencies; the F-rail's modes just above the cut-off are not (below).

The magnets see R through the same shape functional as the modes (``shapes.shape_table``):
R_mag(x, x') = T(x) R T(x')^T. R is positive semi-definite (a sum over the left-out modes of
phi phi^T / omega^2), so R_mag = B B^T with B = T R^(1/2) V_r, the eigenvectors of
R^(1/2) T^T T R^(1/2) whose eigenvalues exceed ``RANK_TOLERANCE`` times the largest magnet
flexibility: the columns of B are quasi-static "residual shapes", y = -B^T f their loads and
B y the line displacement (``interaction.kernel``). The output points read the exact row of R.

``augmented`` gives the residual shapes mass as well (modal-truncation augmentation, Dickens,
Nakagawa & Wittbrodt 1997): the structure's field of residual shape j is U_j = G p_j,
G = K^-1 - Phi_k Omega_k^-2 Phi_k^T, for the loads p = T^T B Lambda^-1 (Lambda = B^T B), so
that its line values are the nodal shapes V and its stiffness U^T K U = P^T R P = I; its mass
is U^T M U = P^T R2 P with the second residual flexibility

    R2 = K^-1 M K^-1 - Phi_k Omega_k^-4 Phi_k^T    (restricted to the loaded line).

The eigenpairs of that small mass matrix are the *pseudo-modes*: mass-normalised Ritz
approximations of the left-out modes the magnets load, each an upper bound of a left-out
frequency (Rayleigh-Ritz). Those below ``modal.augmented_f_max`` join the kept modes as modal
co-ordinates with their own inertia and damping; the rest stay quasi-static. The split is
exact in the static limit: the pseudo-modes' phi phi^T / omega^2 and the rest sum to B B^T.
A point load on the F-rail drives its left-out modes between 150 and 400 Hz dynamically,
which the static correction alone leaves out (README "Modal truncation").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .elements import RY, UZ

if TYPE_CHECKING:  # a coupled run imports this module: no scipy.sparse at its start-up
    from .assembly import Mesh

TRUNCATIONS = ("none", "static", "augmented")
# residual shapes kept: the magnet flexibility to 3 % of its largest (spectral norm); measured on
# the paper's runs, 1e-3 (twice the shapes) moves no 80 Hz or force row by more than 3e-5
RANK_TOLERANCE = 3e-2


def model_truncation(modal: dict[str, Any], entry: dict[str, Any] | None = None) -> str:
    """A model's truncation: its entry's own ``truncation``, else ``none`` for an imported
    basis (``basis``: it carries no static flexibility), else ``modal.truncation``."""
    entry = entry or {}
    return entry.get("truncation", "none" if "basis" in entry else modal["truncation"])


def run_modal(modal: dict[str, Any], entry: dict[str, Any] | None = None) -> dict[str, Any]:
    """What a coupled run of the model ``entry`` reads of the ``modal`` config section: its
    ``truncation`` (``model_truncation``) and, where it is ``augmented``, ``augmented_f_max``
    (the pseudo-modes' cut-off)."""
    truncation = model_truncation(modal, entry)
    out = {"truncation": truncation}
    return out | (
        {"augmented_f_max": modal["augmented_f_max"]} if truncation == "augmented" else {}
    )


@dataclass(frozen=True)
class CutOff:
    """What of its model's basis a case runs on: the runner, the config-time time-step guard
    and the convergence study read this one plan, so they cannot disagree."""

    f_max: float  # highest kept mode [Hz]: the basis' cut-off, or the case's own below it
    truncation: str  # the model's (run_modal); none for a case that selects its modes
    augmented_f_max: float  # the pseudo-modes' cut-off [Hz]; 0 without augmentation

    @property
    def f_top(self) -> float:
        """The highest frequency the run integrates [Hz]: the pseudo-modes' with augmentation."""
        return max(self.f_max, self.augmented_f_max)


def case_cut_off(
    case: dict[str, Any], modal: dict[str, Any], basis_f_max: float = math.inf
) -> CutOff:
    """The cut-off of ``case`` on a basis extracted to ``basis_f_max`` [Hz], with ``modal`` the
    run's modal section (``run_modal``): the modes up to the case's ``f_max``; the model's
    truncation, except ``none`` for a case that selects its modes (``local_wavelengths``, Fig.
    16; a case's own ``f_max`` is a cut-off, corrected as any): such a case is defined by its
    modal content, and the static correction would bring back above the cut-off the F-rail
    flexibility it leaves out below it (measured: the identified 7.2 m case's 55-75 Hz force
    peak 4.94 -> 6.69 N)."""
    truncation = "none" if case.get("local_wavelengths") else modal["truncation"]
    augmented = modal["augmented_f_max"] if truncation == "augmented" else 0.0
    return CutOff(min(basis_f_max, case.get("f_max", math.inf)), truncation, augmented)


def line_dofs(nodes: np.ndarray) -> np.ndarray:
    """Global DOFs (uz of every node, then ry of every node) of a line's nodes."""
    nodes = np.asarray(nodes, dtype=np.int64)
    return np.r_[6 * nodes + UZ, 6 * nodes + RY]


def static_flexibility(
    mesh: Mesh, load_nodes: np.ndarray, rows: dict[str, np.ndarray]
) -> dict[str, np.ndarray]:
    """K^-1 between the uz / ry DOFs of ``load_nodes`` (columns) and those of each node set of
    ``rows`` (rows), by one sparse LU of the restrained stiffness [m/N, rad/N, m/(N m), ...]:
    ``flex_{name}`` (2 len(rows[name]), 2 len(load_nodes)); restrained DOFs have none (0).
    For the augmentation: ``flex_springs`` (n_springs, 2 len(load_nodes)), the stretch of every
    spring (upper minus lower node uz) under the same unit loads, and ``flex2_loaded``, the
    mass-weighted square X^T M X of the solutions X = K^-1 L [kg m^2 / N^2 = s^4 / kg]."""
    import scipy.sparse.linalg as sla

    from .assembly import assemble, free_dofs, reduce

    K, M = assemble(mesh)
    free = free_dofs(mesh)
    where = np.full(mesh.n_dof, -1)
    where[free] = np.arange(len(free))
    loads = where[line_dofs(load_nodes)]
    unit = np.zeros((len(free), len(loads)))
    unit[loads[loads >= 0], np.flatnonzero(loads >= 0)] = 1.0  # a restrained DOF: no flexibility
    solved = sla.splu(reduce(K, free).tocsc()).solve(unit)

    def at_dofs(dofs: np.ndarray) -> np.ndarray:
        at = where[dofs]
        return np.where(at[:, None] >= 0, solved[np.maximum(at, 0)], 0.0)

    out = {f"flex_{name}": at_dofs(line_dofs(nodes)) for name, nodes in rows.items()}
    springs = mesh.springs.reshape(-1, 2)
    out["flex_springs"] = at_dofs(6 * springs[:, 0] + UZ) - at_dofs(6 * springs[:, 1] + UZ)
    out["flex2_loaded"] = solved.T @ (reduce(M, free) @ solved)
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


def residual_inertia(basis: dict[str, Any], line: str, modes: np.ndarray) -> np.ndarray:
    """R2 = K^-1 M K^-1 - Phi_k Omega_k^-4 Phi_k^T on the loaded line (module docstring)."""
    omega4 = (2 * np.pi * basis["freq"][modes]) ** 4
    Phi = line_modes(basis, line, 0, modes)
    return basis["flex2_loaded"] - (Phi / omega4) @ Phi.T


def residual_springs(basis: dict[str, Any], line: str, modes: np.ndarray) -> np.ndarray:
    """The springs' stretch per unit load on the loaded line that the kept modes leave out
    (n_springs, 2 n): ``flex_springs`` less Delta_k Omega_k^-2 Phi_k^T."""
    omega2 = (2 * np.pi * basis["freq"][modes]) ** 2
    delta = basis["spring_delta"][:, modes]
    return basis["flex_springs"] - (delta / omega2) @ line_modes(basis, line, 0, modes).T


def pseudo_modes(
    R2: np.ndarray, B: np.ndarray, T: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(omega, E, P) of the residual shapes B (n_rows, r) the magnet table T (n_rows, 2 n) reads
    (module docstring): P = T^T B Lambda^-1 the loads whose residual fields the magnets see as
    B (stiffness P^T R P = I), E the orthonormal eigenvectors of their mass P^T R2 P with
    eigenvalues 1 / omega^2, ascending omega [rad/s] (inf for a massless combination). The
    pseudo-mode j has the table column B E_j omega_j (mass-normalised) and the loads P E_j
    omega_j; its static share B E_j (B E_j)^T is the same for any omega_j."""
    lam = np.einsum("ij,ij->j", B, B)
    P = T.T @ B / lam
    mass = P.T @ R2 @ P
    mu, E = np.linalg.eigh(0.5 * (mass + mass.T))
    mu, E = mu[::-1], E[:, ::-1]
    with np.errstate(divide="ignore"):
        omega = np.where(mu > 0, 1 / np.sqrt(np.clip(mu, 1e-300, None)), np.inf)
    return omega, E, P
