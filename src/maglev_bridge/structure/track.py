"""The modal track-bridge as the train sees it (eqs. 7-8a): kept modes, their damping and the
table of shapes the magnets see.

Bridge: q'' + C q' + diag(omega^2) q = -sum_j phi_bar(x_j) f_j, mass-normalised modes, with
C = diag(2 zeta_n omega_n) (Rayleigh, eq. 8a) plus the fastener dashpots projected into the
modes, Phi_f^T C_f Phi_f (full, non-proportional).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..compiled import njit
from . import residual as res
from .shapes import line_shape, loaded_line, magnet_shape, nodal_line, shape_table


def rayleigh_damping(omega: np.ndarray, zeta: float, f_pair: tuple[float, float]) -> np.ndarray:
    """Eq. (8a): zeta_n = a / (2 omega_n) + b omega_n / 2, with zeta at both anchor frequencies."""
    wi, wk = 2 * np.pi * np.asarray(f_pair, float)
    a = 2 * zeta * wi * wk / (wi + wk)
    b = 2 * zeta / (wi + wk)
    return a / (2 * omega) + b * omega / 2


@dataclass(frozen=True)
class ModalTrack:
    """The modal track-bridge as the train sees it (SI)."""

    omega: np.ndarray  # (n_modes + n_pseudo,) [rad/s]: kept modes, then the pseudo-modes
    zeta: np.ndarray  # (n_modes,) Rayleigh damping ratios
    damping: np.ndarray  # (n_modes, n_modes) modal damping matrix [1/s], Rayleigh + fasteners
    table: np.ndarray  # (n_rows, n_modes) shapes the magnets see (``shapes.shape_table``)
    x_first: float  # x of table row 0 [m]
    step: float  # table step [m]
    outputs: dict[str, np.ndarray]  # name -> (n_modes,) shape at an output point
    modes: np.ndarray  # indices into the modal basis of the kept modes (not the pseudo-modes)
    length: float  # of the structure the train crosses, from x = 0 [m]
    residual_table: np.ndarray | None = None  # (n_rows, r) residual shapes (``residual``)
    residual_outputs: dict[str, dict[str, np.ndarray]] | None = None  # name -> output row of R
    magnet: tuple[str, float, str] = ("rail", 0.0, "spread")  # loaded line, length, load model

    def __post_init__(self) -> None:
        if self.residual_table is None:
            object.__setattr__(self, "residual_table", np.zeros((len(self.table), 0)))
        if self.residual_outputs is None:
            object.__setattr__(self, "residual_outputs", {})

    def residual_output(self, name: str, x: np.ndarray) -> np.ndarray:
        """R(output ``name``, magnet at x) [m/N], at the exact magnet centres x (any shape):
        the static displacement of the output point per unit magnet force that the kept modes
        leave out (``residual``)."""
        line, length, load_model = self.magnet
        row = self.residual_outputs[name]
        x = np.asarray(x, float)
        xn, reach = row[f"x_{line}"], length / 2 if load_model == "spread" else 0.0
        on = (x > xn[0] - reach) & (x < xn[-1] + reach)  # the magnet touches the line
        out = np.zeros(x.shape)
        out[on] = magnet_shape(row, line, 0, x[on], np.array([0]), length, load_model)[:, 0]
        return out

    @property
    def n_pseudo(self) -> int:
        """Pseudo-modes (``residual``, ``augmented``) after the kept modes."""
        return len(self.omega) - len(self.modes)

    @property
    def proportional(self) -> bool:
        """True when the modal damping matrix is diagonal (no fastener dashpots)."""
        return not np.any(self.damping - np.diag(np.diag(self.damping)))

    def shapes_at(self, x: np.ndarray) -> np.ndarray:
        """Magnet-averaged shapes (len(x), n_modes) at magnet centres x (zero off the line)."""
        k, w = self.lookup(x)
        return self.table[k] * (1 - w)[..., None] + self.table[k + 1] * w[..., None]

    def lookup(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Table row below x and the linear weight of the next row (``table_lookup``)."""
        x = np.asarray(x, dtype=float)
        k, w = table_lookup(x.reshape(-1), self.x_first, self.step, len(self.table))
        return k.reshape(x.shape), w.reshape(x.shape)


@njit(cache=True)
def table_lookup(x: np.ndarray, x_first: float, step: float, n_rows: int):
    """(k, w): the row of a table of ``n_rows`` rows from ``x_first`` every ``step`` below each
    x, and the linear weight of row k + 1. The first and last rows are the zero rows beyond
    the line (``shapes.shape_table``): before row 1 the table reads row 0 (weight 0), from
    beyond row n_rows - 2 the last row (weight 1), with no ramp between, so a load that is
    non-zero at a line end switches on and off there, not over one table step."""
    k, w = np.empty(len(x), dtype=np.int64), np.empty(len(x))
    for i in range(len(x)):
        pos = (x[i] - x_first) / step
        row = np.int64(np.floor(pos))
        if row < 1:
            k[i], w[i] = 0, 0.0
        elif row >= n_rows - 2 and pos > n_rows - 2:
            k[i], w[i] = n_rows - 2, 1.0
        else:
            k[i], w[i] = min(row, n_rows - 2), pos - min(row, n_rows - 2)
    return k, w


def fastener_damping_matrix(delta: np.ndarray, c: float) -> np.ndarray:
    """Delta^T C_f Delta [1/s]: a dashpot c [N s/m] across every fastener (rail pad) projected
    into mass-normalised modes with the fasteners' stretch shapes ``delta`` (n_springs, n)."""
    return c * delta.T @ delta


@dataclass(frozen=True)
class Residual:
    """What the modes left out add (``residual``): the quasi-static residual shapes on the
    table's rows and the output rows of R; with ``augmented``, the pseudo-modes that join the
    kept modes (their omega [rad/s], table columns, output values and fastener stretches)."""

    table: np.ndarray  # (n_rows, r_static) quasi-static residual shapes
    outputs: dict[str, dict[str, np.ndarray]]  # name -> output row of R, less the pseudo-modes'
    omega: np.ndarray  # (r_dyn,) pseudo-mode frequencies [rad/s]
    shapes: np.ndarray  # (n_rows, r_dyn) pseudo-mode table columns
    mode_outputs: dict[str, np.ndarray]  # name -> (r_dyn,) pseudo-mode values at the output
    spring_delta: np.ndarray  # (n_springs, r_dyn) pseudo-mode fastener stretches


def residual_part(
    basis: dict[str, np.ndarray],
    modes: np.ndarray,
    magnet_length: float,
    step: float,
    load_model: str,
    augmented_f_max: float = 0.0,
) -> Residual:
    """The correction of the modes left out (``residual``): the residual shapes the magnets
    see, on the rows of ``shape_table``, and per output point the row of R to the loaded line
    as a one-column nodal line (``ModalTrack.residual_output``); the pseudo-modes below
    ``augmented_f_max`` [Hz] (0: none, the static correction) move into modal co-ordinates,
    and their static share leaves the quasi-static shapes and output rows."""
    line = loaded_line(basis)
    xn = basis[f"x_{line}"]

    def table_of(V: np.ndarray) -> np.ndarray:
        nodal, cols = nodal_line(line, xn, V), np.arange(V.shape[1])
        return shape_table(nodal, line, 0, cols, magnet_length, step, load_model)[2]

    B, V = res.residual_shapes(res.residual(basis, "loaded", line, modes), table_of)
    at = np.array([float(basis["output_x"])])
    rows = {}
    for name in ("girder", "rail") if line == "rail" else ("girder",):
        R_rows = res.residual(basis, name, line, modes)  # (2 n_out_line, 2 n_load)
        all_dofs = np.arange(R_rows.shape[1])
        row = line_shape(nodal_line(name, basis[f"x_{name}"], R_rows), name, 0, at, all_dofs)[0]
        rows["bridge" if name == "girder" else "rail"] = row
    r = B.shape[1]  # without pseudo-modes every residual shape stays quasi-static
    omega, E, P = np.full(r, np.inf), np.eye(r), np.zeros((len(V), r))
    if augmented_f_max > 0 and r:
        T = table_of(np.eye(len(V)))
        omega, E, P = res.pseudo_modes(res.residual_inertia(basis, line, modes), B, T)
    dyn = omega < 2 * np.pi * augmented_f_max
    Ed = E[:, dyn]
    loads = P @ (Ed * omega[dyn])  # (2 n, r_dyn): loads of the mass-normalised pseudo-modes
    outputs = {  # the exact row of R less the pseudo-modes' static share, row P E_d E_d^T V^T
        k: nodal_line(line, xn, (row - (row @ P @ Ed) @ (V @ Ed).T)[:, None])
        for k, row in rows.items()
    }
    return Residual(
        table=np.ascontiguousarray(B @ E[:, ~dyn]),
        outputs=outputs,
        omega=omega[dyn],
        shapes=np.ascontiguousarray(B @ Ed * omega[dyn]),
        mode_outputs={k: row @ loads for k, row in rows.items()},
        spring_delta=res.residual_springs(basis, line, modes) @ loads
        if dyn.any()
        else np.zeros((len(basis.get("spring_delta", ())), 0)),
    )


def modal_track(
    basis: dict[str, np.ndarray],
    modes: np.ndarray,
    damping: dict[str, Any],
    magnet_length: float,
    step: float,
    load_model: str = "spread",
    fastener_damping: float = 0.0,
    truncation: str = "none",
    augmented_f_max: float = 0.0,
) -> ModalTrack:
    """Assemble the modal track-bridge for the coupling from a modal basis (track 0 loaded),
    its outputs at the basis' output point (``output_line``, ``output_x``; the F-rail above
    it when there is one); ``fastener_damping`` [N s/m per fastener] adds rail-pad dashpots;
    ``truncation`` ``static`` adds the residual flexibility of the basis modes not in
    ``modes`` (``residual``), ``augmented`` moreover the pseudo-modes below
    ``augmented_f_max`` [Hz] as modal co-ordinates after the kept modes, ``none`` neither."""
    if truncation not in res.TRUNCATIONS:
        raise ValueError(f"modal.truncation must be one of {res.TRUNCATIONS}, got {truncation!r}")
    if truncation == "augmented" and not augmented_f_max > 0:
        raise ValueError(f"modal.augmented_f_max must be above 0 Hz, got {augmented_f_max!r}")
    needs = {"static": "flex_loaded", "augmented": "flex2_loaded"}.get(truncation)
    if needs and needs not in basis:
        raise ValueError(
            f"modal.truncation: {truncation} needs the basis' static flexibility ({needs}), "
            "which an imported basis does not carry (it needs the stiffness and mass "
            "matrices): run it with truncation none (its default: residual.model_truncation)"
        )
    line = loaded_line(basis)
    x_first, step, table = shape_table(basis, line, 0, modes, magnet_length, step, load_model)
    k, at = int(basis["output_line"]), np.array([float(basis["output_x"])])
    outputs = {"bridge": line_shape(basis, "girder", k, at, modes)[0]}
    if line == "rail":
        outputs["rail"] = line_shape(basis, "rail", k, at, modes)[0]
    omega = 2 * np.pi * basis["freq"][modes]
    delta = basis.get("spring_delta", np.zeros((0, len(basis["freq"]))))[:, modes]  # no springs
    extra = None
    if truncation != "none":
        extra = residual_part(
            basis, modes, magnet_length, step, load_model,
            augmented_f_max if truncation == "augmented" else 0.0,
        )  # fmt: skip
        omega, delta = np.r_[omega, extra.omega], np.hstack([delta, extra.spring_delta])
        table = np.hstack([table, extra.shapes])
        outputs = {name: np.r_[v, extra.mode_outputs[name]] for name, v in outputs.items()}
    zeta = rayleigh_damping(omega, damping["zeta"], tuple(damping["f_pair"]))
    C = np.diag(2 * zeta * omega)
    if fastener_damping:
        C = C + fastener_damping_matrix(delta, fastener_damping)
    return ModalTrack(
        omega=omega,
        zeta=zeta,
        damping=C,
        table=np.ascontiguousarray(table),
        x_first=x_first,
        step=step,
        outputs=outputs,
        modes=modes,
        length=float(basis["length"]),
        residual_table=extra.table if extra else None,
        residual_outputs=extra.outputs if extra else None,
        magnet=(line, magnet_length, load_model),
    )
