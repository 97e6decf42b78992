"""Mode shapes along a girder or rail line, and the table of shapes a magnet sees (eq. 7).

Between nodes the shapes are the cubic Hermite interpolation of the beam element (uz and
ry = -dw/dx at the nodes); their running integral is exact, so the shape averaged over a magnet
(the uniform load model) is exact for any overlap of magnet and line.
"""

from __future__ import annotations

import numpy as np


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


def magnet_shape(
    basis: dict[str, np.ndarray],
    line: str,
    track: int,
    x: np.ndarray,
    modes: np.ndarray,
    length: float,
    load_model: str = "spread",
) -> np.ndarray:
    """The mode shapes (len(x), n_mode) a magnet of ``length`` centred at each x sees.

    ``spread``: the force is uniform over the magnet and the gap is the magnet's mean,
    phi_bar(x) = (1/l) int_{x-l/2}^{x+l/2} phi dx, integrated exactly over the part of the
    magnet that overlaps the line (``line_integral``), so a magnet half off a free end carries
    half its overlap, continuously. ``point`` (eq. 7 as printed): phi(x) at the magnet centre."""
    if load_model not in LOAD_MODELS:
        raise ValueError(f"load_model must be one of {LOAD_MODELS}, got {load_model!r}")
    x = np.asarray(x, float)
    if load_model == "point":
        return line_shape(basis, line, track, x, modes)
    return (
        line_integral(basis, line, track, x + length / 2, modes)
        - line_integral(basis, line, track, x - length / 2, modes)
    ) / length


def shape_table(
    basis: dict[str, np.ndarray],
    line: str,
    track: int,
    modes: np.ndarray,
    length: float,
    step: float,
    load_model: str = "spread",
) -> tuple[float, float, np.ndarray]:
    """``magnet_shape`` tabulated for linear interpolation every ``step`` or the nearest
    shorter step that puts a row on each end of the magnet's reach (where it first and last
    touches the line); returns (x_first, step, table (n_rows, n_mode)). One zero row lies
    beyond each end, so positions beyond read zero (rigid guideway); ``table_lookup`` does not
    interpolate into it, so a point load reaching a free line end enters as a step at the end,
    however fine the table (a magnet's spread load is zero there anyway). The same table gives
    the gap and the generalised load, so the coupling is reciprocal."""
    if load_model not in LOAD_MODELS:
        raise ValueError(f"load_model must be one of {LOAD_MODELS}, got {load_model!r}")
    xn = basis[f"x_{line}"]
    reach = length / 2 if load_model == "spread" else 0.0
    span = xn[-1] - xn[0] + 2 * reach
    n = max(1, int(np.ceil(span / step - 1e-9)))
    step = span / n
    x = xn[0] - reach + step * np.arange(-1, n + 2)
    x[-2] = xn[-1] + reach  # the reach's end, exactly
    return float(x[0]), step, magnet_shape(basis, line, track, x, modes, length, load_model)


def nodal_line(line: str, x: np.ndarray, shapes: np.ndarray) -> dict[str, np.ndarray]:
    """A one-line basis of nodal ``shapes`` (2 len(x), n): uz of every node, then ry (the
    order of ``residual.line_dofs``), for the functions above (track 0, modes ``arange(n)``)."""
    n = len(x)
    return {f"x_{line}": x, f"phi_{line}_uz": shapes[None, :n], f"phi_{line}_ry": shapes[None, n:]}
