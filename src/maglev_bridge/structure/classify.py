"""Classification of the modes of a track-bridge (local F-rail or global bridge) and queries.

A mode is *local* (F-rail) when its kinetic-energy share in the rail lines exceeds
``local_share`` (the rest of the energy is in the girders and diaphragms), else *global*
(bridge). The wavelength of a local mode is the one whose sinusoid best fits the rail's
displacement relative to the girder along the rail (least squares over a wavelength grid, both
tracks together). Twins (the same local mode on the other track) are found by ``mode_pair``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .elements import UX, UZ

if TYPE_CHECKING:  # a coupled run imports this module: no scipy.sparse at start-up
    import scipy.sparse as sp

    from .assembly import Mesh

ORDINAL = {1: "1st", 2: "2nd", 3: "3rd"}


def energy_share(M: sp.spmatrix, phi: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """Share of each mode's kinetic energy carried by the DOFs of ``nodes`` (M block-diagonal
    between node groups that share no element)."""
    if len(nodes) == 0:
        return np.zeros(phi.shape[1])
    dofs = (6 * np.asarray(nodes)[:, None] + np.arange(6)).ravel()
    part = phi[dofs]
    import scipy.sparse as sp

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


SPAN_SHARE = 0.1  # a span takes part in a mode when its line carries this share of the
# largest span's energy; a segment between bearings shorter than this share of the longest is
# a joint (two girder ends and the gap), not a span


def span_segments(x: np.ndarray, bearing: np.ndarray) -> list[slice]:
    """The spans of a girder line: node ranges between consecutive bearings (``bearing``:
    the nodes whose uz is restrained), joints left out; one span without two bearings."""
    at = np.flatnonzero(bearing)
    pieces = [(a, b) for a, b in zip(at[:-1], at[1:], strict=True)]
    if not pieces:
        return [slice(0, len(x))]
    longest = max(x[b] - x[a] for a, b in pieces)
    return [slice(a, b + 1) for a, b in pieces if x[b] - x[a] >= SPAN_SHARE * longest]


def _half_waves(w: np.ndarray) -> int:
    significant = w[np.abs(w) > 0.05 * np.abs(w).max()]
    return 1 + int(np.sum(np.diff(np.sign(significant)) != 0))


def _ordinal(n: int) -> str:
    return ORDINAL.get(n, f"{n}th")


def _bending(main: np.ndarray, spans: list[slice]) -> str:
    """The bending of the main girder line, counted span by span: one span, or the spans that
    move (``SPAN_SHARE``) with their half-waves and the sign pattern of their largest lobes."""
    if len(spans) < 2:
        return f"{_ordinal(_half_waves(main))} vertical bending"
    energy = np.array([(main[s] ** 2).sum() for s in spans])
    moving = [k for k in range(len(spans)) if energy[k] >= SPAN_SHARE * energy.max()]
    waves = [_half_waves(main[spans[k]]) for k in moving]
    if len(moving) == 1:
        return f"span {moving[0] + 1}, {_ordinal(waves[0])} vertical bending"
    signs = " ".join("+" if main[spans[k]][np.argmax(np.abs(main[spans[k]]))] > 0 else "-"
                     for k in moving)  # fmt: skip
    names = ", ".join(str(k + 1) for k in moving)
    if len(set(waves)) == 1:
        return f"{_ordinal(waves[0])} vertical bending of spans {names} (phases {signs})"
    return f"coupled spans {names} (half-waves {'/'.join(map(str, waves))}, phases {signs})"


def describe_global(
    w_lines: np.ndarray,
    vertical_share: float,
    diaphragm_share: float,
    spans: list[slice] | None = None,
) -> str:
    """Human description of a bridge mode from the girder-line shapes (2, n_x), the energy
    shares of girder vertical translation and of the diaphragms, and the girder line's spans
    (``span_segments``; None: one span): the half-waves are counted per span."""
    if diaphragm_share > 0.5:
        return "diaphragm bending"
    if vertical_share < 0.3:  # diaphragms share the twist of a grillage; a lone girder's is pure
        return "girder torsion" + (" with diaphragm bending" if diaphragm_share > 0 else "")
    energy = (w_lines**2).sum(axis=1)
    main = w_lines[np.argmax(energy)]
    bending = _bending(main, spans or [slice(0, len(main))])
    ratio = energy.min() / energy.max()
    if len(w_lines) == 1:
        pairing = "single girder"
    elif ratio < 0.05:
        pairing = "one girder"
    elif np.dot(w_lines[0], w_lines[1]) > 0:
        pairing = "girders in phase"
    else:
        pairing = "girders in anti-phase"
    return f"{bending} ({pairing})"


def classify(
    mesh: Mesh, phi: np.ndarray, M: sp.spmatrix, lines: dict[str, np.ndarray], local_share: float
) -> dict[str, np.ndarray]:
    """kind, wavelength, rail_share, diaphragm_share, axial_share and description of every
    mode, from the full shapes ``phi``, the node sets of the mesh and the line shapes of
    ``modes.line_shapes``. A mode is ``axial`` when most of its kinetic energy is along x (only
    with composite beds), else ``local`` when most of it is in the rail lines, else ``global``."""
    n = phi.shape[1]
    rails = mesh.nodes_of("rail")
    rail_share = energy_share(M, phi, rails) if len(rails) else np.zeros(n)
    dia_share = energy_share(M, phi, mesh.nodes_of("diaphragm"))
    girder_uz = 6 * mesh.nodes_of("girder") + UZ
    vertical_share = np.einsum(
        "im,im->m", phi[girder_uz], M[girder_uz][:, girder_uz] @ phi[girder_uz]
    )
    ux = 6 * np.arange(len(mesh.nodes)) + UX  # axial motion: only with composite beds
    axial_share = np.einsum("im,im->m", phi[ux], M[ux][:, ux] @ phi[ux])
    kind = np.where(rail_share > local_share, "local", "global")
    kind = np.where(axial_share > local_share, "axial", kind)
    wavelength = np.full(n, np.nan)
    if len(rails):
        local = kind == "local"
        relative = lines["phi_rail_uz"] - girder_at_rail(lines)
        wavelength[local] = dominant_wavelength(lines["x_rail"], relative[:, :, local])
    girder = mesh.lines("girder")[0]
    bearing = mesh.fixed[girder, UZ] if mesh.fixed is not None else np.zeros(len(girder), bool)
    spans = span_segments(mesh.nodes[girder, 0], bearing)
    description = [
        f"F-rail local (wavelength {wl:.1f} m)"
        if k == "local"
        else f"axial ({rail_share[m]:.0%} in the F-rail)"
        if k == "axial"
        else describe_global(
            lines["phi_girder_uz"][:, :, m], vertical_share[m], dia_share[m], spans
        )
        for m, (k, wl) in enumerate(zip(kind, wavelength, strict=True))
    ]
    return {
        "kind": kind,
        "wavelength": wavelength,
        "rail_share": rail_share,
        "diaphragm_share": dia_share,
        "axial_share": axial_share,
        "description": np.array(description),
    }


def girder_at_rail(basis: dict[str, np.ndarray], modes: np.ndarray | None = None) -> np.ndarray:
    """Girder vertical shapes of ``modes`` (all by default) interpolated to the rail nodes,
    (n_rails, n_x_rail, n_mode); rail line k rides on girder line k."""
    x_r, x_g = basis["x_rail"], basis["x_girder"]
    girders = basis["phi_girder_uz"][: len(basis["phi_rail_uz"])]
    modes = np.arange(girders.shape[2]) if modes is None else modes
    return np.stack([np.stack([np.interp(x_r, x_g, g[:, m]) for m in modes], 1) for g in girders])


def relative_rail_shape(basis: dict[str, np.ndarray], mode: int) -> np.ndarray:
    """F-rail minus girder vertical displacement of one mode at the rail nodes, (2, n_x_rail)."""
    return basis["phi_rail_uz"][:, :, mode] - girder_at_rail(basis, np.array([mode]))[:, :, 0]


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
