"""Modal extraction of the track-bridge FE model and classification of its modes.

K phi = omega^2 M phi is solved for every mode up to ``f_max`` with ARPACK in shift-invert
mode (scipy ``eigsh``, sigma just below zero) from a fixed start vector; modes are
mass-normalised (phi^T M phi = 1, eq. 7's convention). Before the solve, the inertia of
K - sigma M (Sylvester: the signs of its LDL^T pivots) must show no negative eigenvalue, or the
model is refused (``ModalError``): a negative stiffness or a mechanism. The basis is made
canonical, so two extractions give the same bytes: the modes of a degenerate group (relative
frequency gap below ``DEGENERATE``, the twin end-diaphragm pair) are rotated to the basis
that diagonalises the mass-weighted position y + x / 10 (each mode on one track or at one end,
in ascending order of that centroid), and every mode's largest vertical component is positive
(the lowest DOF among components within 1e-6 of the largest).

A mode is *local* (F-rail) when its kinetic-energy share in the F-rail lines exceeds
``local_share`` (the rest of the energy is in the girders and diaphragms), else *global*
(bridge). The wavelength of a local mode is the one whose sinusoid best fits the rail's
displacement relative to the girder along the rail (least squares over a wavelength grid, both
tracks together).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from .fe.assembly import UZ, Mesh, assemble, expand, free_dofs, reduce

RY = 4
ORDINAL = {1: "1st", 2: "2nd", 3: "3rd"}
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


def energy_share(M: sp.spmatrix, phi: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """Share of each mode's kinetic energy carried by the DOFs of ``nodes`` (M block-diagonal
    between node groups that share no element)."""
    if len(nodes) == 0:
        return np.zeros(phi.shape[1])
    dofs = (6 * np.asarray(nodes)[:, None] + np.arange(6)).ravel()
    part = phi[dofs]
    return np.einsum("im,im->m", part, sp.csr_matrix(M)[dofs][:, dofs] @ part)


def dominant_wavelength(
    x: np.ndarray, w: np.ndarray, wavelengths: np.ndarray | None = None
) -> np.ndarray:
    """Best-fitting wavelength [m] of each column set of ``w`` (lines, n_x, n_mode).

    For every trial wavelength the least-squares fit a sin(kx) + b cos(kx) is made per line;
    the wavelength that explains the most energy, summed over lines, wins (parabolic refinement).
    """
    if wavelengths is None:
        dx = float(np.min(np.diff(x)))
        wavelengths = np.geomspace(4 * dx, 4 * (x[-1] - x[0]), 1500)
    kappa = 2 * np.pi / wavelengths
    s, c = np.sin(np.outer(kappa, x)), np.cos(np.outer(kappa, x))  # (n_k, n_x)
    ss, cc, sc = (s * s).sum(1), (c * c).sum(1), (s * c).sum(1)
    det = ss * cc - sc**2
    score = np.zeros((len(kappa), w.shape[-1]))
    for line in w:  # (n_x, n_mode)
        ps, pc = s @ line, c @ line  # projections (n_k, n_mode)
        a = (cc[:, None] * ps - sc[:, None] * pc) / det[:, None]
        b = (ss[:, None] * pc - sc[:, None] * ps) / det[:, None]
        score += a * ps + b * pc  # explained energy of the fit
    best = np.argmax(score, axis=0)
    out = wavelengths[best].astype(float)
    inner = (best > 0) & (best < len(kappa) - 1)
    for m in np.flatnonzero(inner):  # parabolic refinement in log-wavelength
        i = best[m]
        y0, y1, y2 = score[i - 1, m], score[i, m], score[i + 1, m]
        den = y0 - 2 * y1 + y2
        shift = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        step = np.log(wavelengths[1] / wavelengths[0])
        out[m] = float(np.exp(np.log(wavelengths[i]) + shift * step))
    return out


def describe_global(w_lines: np.ndarray, vertical_share: float, diaphragm_share: float) -> str:
    """Human description of a bridge mode from the girder-line shapes (2, n_x) and the
    energy shares of girder vertical translation and of the diaphragms."""
    if diaphragm_share > 0.5:
        return "diaphragm bending"
    if vertical_share < 0.3:
        return "girder torsion with diaphragm bending"
    energy = (w_lines**2).sum(axis=1)
    main = w_lines[np.argmax(energy)]
    significant = main[np.abs(main) > 0.05 * np.abs(main).max()]
    n_half = 1 + int(np.sum(np.diff(np.sign(significant)) != 0))
    ratio = energy.min() / energy.max()
    if ratio < 0.05:
        pairing = "one girder"
    elif np.dot(w_lines[0], w_lines[1]) > 0:
        pairing = "girders in phase"
    else:
        pairing = "girders in anti-phase"
    return f"{ORDINAL.get(n_half, f'{n_half}th')} vertical bending ({pairing})"


def extract(mesh: Mesh, f_max: float, local_share: float) -> dict[str, Any]:
    """Modal basis of a bridge mesh, with classification; arrays for ``io.save_npz``.

    Shapes: phi_girder_uz / _ry (2, n_x_girder, n_mode); phi_rail_uz / _ry (2, n_x_rail,
    n_mode), empty in model B; freq, modal_mass, rail_share, wavelength (n_mode,);
    spring_delta (n_spring, n_mode), the stretch of every fastener (rail minus bed uz), which
    projects discrete fastener dampers into the modes (``coupling.fastener_damping_matrix``).
    """
    K, M = assemble(mesh)
    free = free_dofs(mesh)
    freq, v = solve_modes(reduce(K, free), reduce(M, free), f_max)
    xyz = np.repeat(mesh.nodes, 6, axis=0)
    phi = canonical_rotation(expand(v, free, mesh.n_dof), freq, M, xyz[:, 1] + xyz[:, 0] / 10)
    phi = _sign_fix(phi, 6 * np.arange(len(mesh.nodes)) + UZ)
    modal_mass = np.einsum("im,im->m", phi, M @ phi)

    girders = [mesh.node_sets[f"girder_{k}"] for k in (0, 1)]
    rails = [mesh.node_sets[k] for k in ("rail_0", "rail_1") if k in mesh.node_sets]
    x_g = mesh.nodes[girders[0], 0]
    out: dict[str, Any] = {
        "freq": freq,
        "modal_mass": modal_mass,
        "x_girder": x_g,
        "y_lines": mesh.nodes[[girders[0][0], girders[1][0]], 1],
        "phi_girder_uz": np.stack([phi[6 * g + UZ] for g in girders]),
        "phi_girder_ry": np.stack([phi[6 * g + RY] for g in girders]),
    }
    rail_share = energy_share(M, phi, np.concatenate(rails)) if rails else np.zeros(len(freq))
    dia_share = energy_share(M, phi, mesh.node_sets["diaphragm"])
    girder_uz = 6 * np.concatenate(girders) + UZ
    vertical_share = np.einsum(
        "im,im->m", phi[girder_uz], M[girder_uz][:, girder_uz] @ phi[girder_uz]
    )
    kind = np.where(rail_share > local_share, "local", "global")
    wavelength = np.full(len(freq), np.nan)
    if rails:
        x_r = mesh.nodes[rails[0], 0]
        w_rail = np.stack([phi[6 * r + UZ] for r in rails])
        w_girder_at_rail = np.stack(
            [
                np.array([np.interp(x_r, x_g, g[:, m]) for m in range(len(freq))]).T
                for g in out["phi_girder_uz"]
            ]
        )
        local = kind == "local"
        wavelength[local] = dominant_wavelength(x_r, (w_rail - w_girder_at_rail)[:, :, local])
        out |= {
            "x_rail": x_r,
            "phi_rail_uz": w_rail,
            "phi_rail_ry": np.stack([phi[6 * r + RY] for r in rails]),
        }
    else:
        out |= {
            "x_rail": np.zeros(0),
            "phi_rail_uz": np.zeros((0, 0, len(freq))),
            "phi_rail_ry": np.zeros((0, 0, len(freq))),
        }
    description = [
        f"F-rail local (wavelength {wl:.1f} m)"
        if k == "local"
        else describe_global(out["phi_girder_uz"][:, :, m], vertical_share[m], dia_share[m])
        for m, (k, wl) in enumerate(zip(kind, wavelength, strict=True))
    ]
    return out | {
        "kind": kind,
        "wavelength": wavelength,
        "rail_share": rail_share,
        "diaphragm_share": dia_share,
        "description": np.array(description),
        "nodes": mesh.nodes,
        "beams": mesh.beams,
        "beam_group": np.array(mesh.group_names)[mesh.beam_group],
        "springs": mesh.springs,
        "spring_delta": phi[6 * mesh.springs[:, 0] + UZ] - phi[6 * mesh.springs[:, 1] + UZ],
    }


def relative_rail_shape(basis: dict[str, np.ndarray], mode: int) -> np.ndarray:
    """F-rail minus girder vertical displacement of one mode at the rail nodes, (2, n_x_rail)."""
    x_r, x_g = basis["x_rail"], basis["x_girder"]
    girder = basis["phi_girder_uz"][:, :, mode]
    return basis["phi_rail_uz"][:, :, mode] - np.stack([np.interp(x_r, x_g, g) for g in girder])


def select_by_wavelength(basis: dict[str, np.ndarray], targets: list[float]) -> list[int]:
    """For each target wavelength the local mode nearest to it (in log wavelength), each mode
    used once; a nearly degenerate twin of a chosen mode (up/down track) is not reused."""
    local = np.flatnonzero(basis["kind"] == "local")
    if len(local) == 0:
        raise ValueError("the modal basis has no local F-rail modes")
    chosen: list[int] = []
    for target in targets:
        dist = np.abs(np.log(basis["wavelength"][local] / target))
        for i in local[np.argsort(dist, kind="stable")]:
            twin = any(
                abs(basis["wavelength"][i] / basis["wavelength"][j] - 1) < 0.01 for j in chosen
            )
            if i not in chosen and not twin:
                chosen.append(int(i))
                break
    return chosen


def table2_rows(
    basis_a: dict[str, np.ndarray], basis_b: dict[str, np.ndarray], wavelengths: list[float]
) -> list[dict[str, Any]]:
    """Table 2 rebuilt: three lowest overall modes of A and B, then the local modes of A
    nearest to ``wavelengths`` (ascending frequency)."""
    rows = []
    for model, basis in (("A", basis_a), ("B", basis_b)):
        for m in np.flatnonzero(basis["kind"] == "global")[:3]:
            rows.append(
                {
                    "model": model,
                    "mode_type": "overall",
                    "mode": int(m) + 1,
                    "description": str(basis["description"][m]),
                    "freq_hz": float(basis["freq"][m]),
                    "wavelength_m": np.nan,
                }
            )
    for m in sorted(select_by_wavelength(basis_a, wavelengths)):
        rows.append(
            {
                "model": "A",
                "mode_type": "local F-rail",
                "mode": int(m) + 1,
                "description": str(basis_a["description"][m]),
                "freq_hz": float(basis_a["freq"][m]),
                "wavelength_m": float(basis_a["wavelength"][m]),
            }
        )
    return rows


def loaded_line(basis: dict[str, np.ndarray]) -> str:
    """The line the magnets act on: the F-rail in model A, the girder in model B (eq. 7)."""
    return "rail" if basis["phi_rail_uz"].size else "girder"


def line_shape(
    basis: dict[str, np.ndarray], line: str, track: int, x: np.ndarray, modes: np.ndarray
) -> np.ndarray:
    """Vertical mode shapes (len(x), n_mode) along a girder or rail line, by the cubic Hermite
    interpolation of the element (uz and ry = -dw/dx at the nodes); zero off the line."""
    xn = basis[f"x_{line}"]
    w = basis[f"phi_{line}_uz"][track][:, modes]
    slope = -basis[f"phi_{line}_ry"][track][:, modes]
    x = np.asarray(x, float)
    e = np.clip(np.searchsorted(xn, x, side="right") - 1, 0, len(xn) - 2)
    h = xn[e + 1] - xn[e]
    s = ((x - xn[e]) / h)[:, None]
    hh = h[:, None]
    out = (
        (1 - 3 * s**2 + 2 * s**3) * w[e]
        + hh * (s - 2 * s**2 + s**3) * slope[e]
        + (3 * s**2 - 2 * s**3) * w[e + 1]
        + hh * (s**3 - s**2) * slope[e + 1]
    )
    out[(x < xn[0] - 1e-12) | (x > xn[-1] + 1e-12)] = 0.0
    return out


def line_integral(
    basis: dict[str, np.ndarray], line: str, track: int, x: np.ndarray, modes: np.ndarray
) -> np.ndarray:
    """Exact running integral int_{x_0}^{x} phi dx (len(x), n_mode) of the Hermite shapes of
    ``line_shape`` from the line's start x_0 [m^2 per unit modal amplitude]; constant beyond
    the line's end, zero before its start (the shape is zero off the line)."""
    xn = basis[f"x_{line}"]
    w = basis[f"phi_{line}_uz"][track][:, modes]
    slope = -basis[f"phi_{line}_ry"][track][:, modes]
    h = np.diff(xn)[:, None]
    # int_0^1 of the four Hermite functions, times h: 1/2, h/12, 1/2, -h/12
    whole = h * (0.5 * (w[:-1] + w[1:]) + h * (slope[:-1] - slope[1:]) / 12)
    before = np.vstack([np.zeros(len(modes)), np.cumsum(whole, axis=0)])
    xc = np.clip(np.asarray(x, float), xn[0], xn[-1])
    e = np.clip(np.searchsorted(xn, xc, side="right") - 1, 0, len(xn) - 2)
    hh = h[e]
    s = ((xc - xn[e]) / hh[:, 0])[:, None]
    partial = hh * (
        (s - s**3 + s**4 / 2) * w[e]
        + hh * (s**2 / 2 - 2 * s**3 / 3 + s**4 / 4) * slope[e]
        + (s**3 - s**4 / 2) * w[e + 1]
        + hh * (s**4 / 4 - s**3 / 3) * slope[e + 1]
    )
    return before[e] + partial


LOAD_MODELS = ("point", "spread")


def shape_table(
    basis: dict[str, np.ndarray],
    line: str,
    track: int,
    modes: np.ndarray,
    length: float,
    step: float,
    load_model: str = "spread",
) -> tuple[float, float, np.ndarray]:
    """The mode shapes a magnet of ``length`` centred at x sees, tabulated every ``step`` for
    linear interpolation; returns (x_first, step, table (n_rows, n_mode)).

    ``spread``: the force is uniform over the magnet and the gap is the magnet's mean,
    phi_bar(x) = (1/l) int_{x-l/2}^{x+l/2} phi dx, integrated exactly over the part of the
    magnet that overlaps the line (``line_integral``), so a magnet half off a free end carries
    half its overlap, continuously. ``point`` (eq. 7 as printed): phi(x) at the magnet centre.
    The table spans every centre at which the magnet touches the line, plus one zero row at
    each end, so positions beyond it read zero (rigid guideway). The same table gives the gap
    and the generalised load, so the coupling is reciprocal."""
    if load_model not in LOAD_MODELS:
        raise ValueError(f"load_model must be one of {LOAD_MODELS}, got {load_model!r}")
    xn = basis[f"x_{line}"]
    reach = length / 2 if load_model == "spread" else 0.0
    n = int(np.ceil((xn[-1] - xn[0] + 2 * reach) / step - 1e-9))
    x = xn[0] - reach + step * np.arange(-1, n + 2)
    if load_model == "spread":
        table = (
            line_integral(basis, line, track, x + length / 2, modes)
            - line_integral(basis, line, track, x - length / 2, modes)
        ) / length
    else:
        table = line_shape(basis, line, track, x, modes)
    return float(x[0]), step, table


def select_modes(basis: dict[str, np.ndarray], local_wavelengths: list[float] | None) -> np.ndarray:
    """Mode indices of a truncated basis: every mode when ``local_wavelengths`` is None, else
    the global modes plus, per wavelength, the nearest local mode and its up/down-track twin."""
    if local_wavelengths is None:
        return np.arange(len(basis["freq"]))
    keep = set(np.flatnonzero(basis["kind"] == "global").tolist())
    for m in select_by_wavelength(basis, local_wavelengths):
        keep |= set(mode_pair(basis, m).tolist())
    return np.array(sorted(keep))


def mode_pair(basis: dict[str, np.ndarray], m: int) -> np.ndarray:
    """Local mode ``m`` first, then its up/down-track twins (local, within 1 % in frequency and
    5 % in wavelength)."""
    f, wl = basis["freq"], basis["wavelength"]
    twin = (
        (basis["kind"] == "local") & (np.abs(f / f[m] - 1) < 0.01) & (np.abs(wl / wl[m] - 1) < 0.05)
    )
    return np.r_[m, np.flatnonzero(twin & (np.arange(len(f)) != m))]


def summary(
    basis_a: dict[str, np.ndarray],
    basis_b: dict[str, np.ndarray],
    counts: dict[str, int],
    wavelengths: list[float],
    band_below: float = 100.0,
) -> dict[str, Any]:
    """Scalar modal facts the paper reports (Table 2, Fig. 6), for the comparison."""
    local = basis_a["kind"] == "local"
    f_local = basis_a["freq"][local & (basis_a["freq"] < band_below)]
    globals_a = basis_a["freq"][basis_a["kind"] == "global"]
    return {
        "f1_A": float(basis_a["freq"][0]),
        "f1_B": float(basis_b["freq"][0]),
        "elements_A": counts["A"],
        "elements_B": counts["B"],
        "first_local": float(f_local.min()),
        "local_band": [float(f_local.min()), float(f_local.max())],
        "n_local_below": int(len(f_local)),
        "band_below": band_below,
        "global_in_55_75": [float(f) for f in globals_a if 55.0 <= f <= 75.0],
        "local": {
            f"{wl:g}": {
                "freq": float(basis_a["freq"][m]),
                "wavelength": float(basis_a["wavelength"][m]),
            }
            for wl, m in zip(wavelengths, select_by_wavelength(basis_a, wavelengths), strict=True)
        },
    }
