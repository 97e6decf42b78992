"""Eigenvalues of the linearised coupled system with the train standing still (frozen position).

Deviation co-ordinates X = (q, u_1 .. u_n): bridge modal co-ordinates and module states.
Per force point the gap is dc = P q - E u (P: magnet-averaged mode shapes, E: frame heave and
pitch to magnet), the accelerometer reads a = -E u'', and the linearised force is
df = g_c dc + g_v v_hat + g_a a + g_i s (``Controller.force_gains``). With the force acting
downward on the track (-P^T df) and upward on the frames (B df):

    (M + g_a F E_a) X'' + C X' + (K - g_c F G) X - g_v F v_hat - g_i F s = 0,   F = [-P^T; B],
    c_hat' = v_hat + h1 (G X - c_hat),   v_hat' = -E_a X'' + h2 (G X - c_hat),   s' = G X,

G = [P, -E], E_a = [0, E]. The first-order state (X, X', c_hat, v_hat[, s]) gives the poles.
With no bridge modes this is the controller on a rigid guideway (derivations §7.4). A passive
contact (``contact.SpringContact``) has no observer: df = k dc + c dc', so
M X'' + (C - c F G) X' + (K - k F G) X = 0 and the state is (X, X').
A module whose force points are all off the structure (P rows zero) is decoupled from the
bridge and from the other modules, so its poles are those of one module on a rigid guideway:
``coupled_poles`` solves the modules on the structure together with the modes, and one module
on a rigid guideway for all the others (the same eigenvalues, each once, at a fraction of the
cost of the full matrix).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..vehicle.contact import LINEAR, SpringContact
from ..vehicle.control import Controller
from ..vehicle.train import Train

MARGINAL = 1e-12  # a real part within this share of the largest |pole| is zero (round-off)


@dataclass(frozen=True)
class Poles:
    """Poles [1/s] and the least-damped oscillatory one."""

    eigenvalues: np.ndarray
    freq: float  # natural frequency |lambda| / 2 pi of the least-damped mode [Hz]
    zeta: float  # its damping ratio [-]
    max_real: float  # largest real part [1/s]

    @property
    def stable(self) -> bool:
        """No pole grows: real parts below zero, or zero to round-off for an oscillatory pole
        (an undamped, bounded oscillation: a passive vehicle on an undamped span), and no pole
        at zero (``marginal``)."""
        return self.max_real <= MARGINAL * self._scale and not self.marginal

    @property
    def marginal(self) -> bool:
        """A pole at zero to round-off (``MARGINAL`` of the largest |lambda|) in real and
        imaginary part: a motion nothing restores, neither growing nor decaying."""
        tol = MARGINAL * self._scale
        lam = self.eigenvalues
        return bool(np.any((np.abs(lam.real) <= tol) & (np.abs(lam.imag) <= tol)))

    @property
    def _scale(self) -> float:
        return float(np.abs(self.eigenvalues).max(initial=1.0))

    def verdict(self) -> str:
        """What a refusal says: marginal, or the growing pole's frequency and growth rate."""
        right = self.eigenvalues[int(np.argmax(self.eigenvalues.real))]
        if self.marginal:
            right = self.eigenvalues[int(np.argmin(np.abs(self.eigenvalues)))]  # the zero pole
            return (
                f"the linearised coupled system is marginally stable: a pole at "
                f"{right.real:+.1e} 1/s, zero to round-off (a motion nothing restores: check the "
                "controller gains)"
            )
        which = f"a pole at {abs(right) / (2 * np.pi):.2f} Hz" if right.imag else "a real pole"
        return (
            f"the linearised coupled system is unstable: {which} grows at {right.real:+.3g} 1/s "
            f"(least-damped oscillatory pole {self.freq:.2f} Hz, damping ratio "
            f"{100 * self.zeta:.2f} %)"
        )


def state_matrix(
    train: Train,
    ctrl: Controller | SpringContact,
    P: np.ndarray | None = None,
    omega: np.ndarray | None = None,
    damping: np.ndarray | None = None,
) -> np.ndarray:
    """First-order state matrix; P (n_points, n_modes) at the frozen position, omega [rad/s] and
    the modal damping matrix [1/s] of the modes (``ModalTrack.damping``: Rayleigh and fastener
    dashpots; None with P None: rigid guideway)."""
    n_mod, n_pts = train.n_modules, train.n_points
    n_q = 0 if P is None else P.shape[1]
    P = np.zeros((n_pts, 0)) if P is None else P
    Em = train.B.T  # (points per module, module DOFs): where a point moves with the module
    E = np.kron(np.eye(n_mod), Em)
    G = np.hstack([P, -E])
    Ea = np.hstack([np.zeros((n_pts, n_q)), E])
    F = np.vstack([-P.T, np.kron(np.eye(n_mod), train.B)])
    M = block_diag(np.eye(n_q), np.kron(np.eye(n_mod), train.M))
    C = block_diag(damping if n_q else np.zeros((0, 0)), np.kron(np.eye(n_mod), train.C))
    K = block_diag(np.diag(omega**2) if n_q else np.zeros((0, 0)), np.kron(np.eye(n_mod), train.K))
    if ctrl.law == LINEAR:
        return _passive(M, C - ctrl.c * F @ G, K - ctrl.k * F @ G)
    g = ctrl.force_gains()
    Mt_inv = np.linalg.inv(M + g["acc"] * F @ Ea)
    n_x = n_q + train.M.shape[0] * n_mod
    with_integral = ctrl.ki != 0.0
    n_o = n_pts * (3 if with_integral else 2)
    # X'' = Rx X + Rv X' + Rw v_hat + Rs s
    Rx = -Mt_inv @ (K - g["gap"] * F @ G)
    Rv = -Mt_inv @ C
    Rw = Mt_inv @ (g["v_hat"] * F)
    Rs = Mt_inv @ (g["integral"] * F)
    A = np.zeros((2 * n_x + n_o, 2 * n_x + n_o))
    ix, iv = slice(0, n_x), slice(n_x, 2 * n_x)
    ic = slice(2 * n_x, 2 * n_x + n_pts)
    iw = slice(2 * n_x + n_pts, 2 * n_x + 2 * n_pts)
    A[ix, iv] = np.eye(n_x)
    A[iv, ix], A[iv, iv], A[iv, iw] = Rx, Rv, Rw
    A[ic, ix], A[ic, iw], A[ic, ic] = ctrl.h1 * G, np.eye(n_pts), -ctrl.h1 * np.eye(n_pts)
    A[iw, ix] = -Ea @ Rx + ctrl.h2 * G
    A[iw, iv] = -Ea @ Rv
    A[iw, iw] = -Ea @ Rw
    A[iw, ic] = -ctrl.h2 * np.eye(n_pts)
    if with_integral:
        i_s = slice(2 * n_x + 2 * n_pts, 2 * n_x + 3 * n_pts)
        A[iv, i_s] = Rs
        A[iw, i_s] = -Ea @ Rs
        A[i_s, ix] = G
    return A


def _passive(M: np.ndarray, C: np.ndarray, K: np.ndarray) -> np.ndarray:
    """[[0, I], [-M^-1 K, -M^-1 C]]: the state matrix of M X'' + C X' + K X = 0."""
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])


def block_diag(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """[[a, 0], [0, b]] (scipy.linalg.block_diag of two blocks, without importing scipy)."""
    out = np.zeros((a.shape[0] + b.shape[0], a.shape[1] + b.shape[1]))
    out[: a.shape[0], : a.shape[1]], out[a.shape[0] :, a.shape[1] :] = a, b
    return out


def coupled_poles(
    train: Train,
    ctrl: Controller | SpringContact,
    P: np.ndarray | None = None,
    omega: np.ndarray | None = None,
    damping: np.ndarray | None = None,
) -> Poles:
    """``poles`` of the system of ``state_matrix``, the decoupled modules off the structure
    (all of them with P None: a rigid guideway) solved once, as one module on a rigid
    guideway."""
    if P is None:
        on = np.zeros(train.n_modules, dtype=bool)
    else:
        on = np.any(P.reshape(train.n_modules, -1) != 0.0, axis=1)
    lam = []
    if P is not None:  # the modes with the modules on the structure (perhaps none)
        on_structure = replace(train, module_offsets=train.module_offsets[on])
        rows = np.repeat(on, len(train.point_offsets))  # the points of those modules
        A = state_matrix(on_structure, ctrl, P[rows], omega, damping)
        lam.append(np.linalg.eigvals(A))
    if not on.all():  # every module off the structure has the poles of this one
        one = replace(train, module_offsets=train.module_offsets[:1])
        lam.append(np.linalg.eigvals(state_matrix(one, ctrl)))
    return poles_of(np.concatenate(lam))


def poles(A: np.ndarray, min_freq: float = 0.05) -> Poles:
    """Eigenvalues and the least-damped oscillatory pole above ``min_freq`` [Hz]."""
    return poles_of(np.linalg.eigvals(A), min_freq)


def poles_of(lam: np.ndarray, min_freq: float = 0.05) -> Poles:
    """The least-damped oscillatory pole above ``min_freq`` [Hz] among eigenvalues ``lam``;
    with none (an overdamped vehicle on a rigid guideway), frequency 0 and damping ratio 1."""
    osc = lam[lam.imag > 2 * np.pi * min_freq]
    if not len(osc):
        return Poles(eigenvalues=lam, freq=0.0, zeta=1.0, max_real=float(lam.real.max()))
    zeta = -osc.real / np.abs(osc)
    k = int(np.argmin(zeta))
    return Poles(
        eigenvalues=lam,
        freq=float(np.abs(osc[k]) / (2 * np.pi)),
        zeta=float(zeta[k]),
        max_real=float(lam.real.max()),
    )


def modal_frequencies(A: np.ndarray) -> np.ndarray:
    """Natural frequencies |lambda| / 2 pi [Hz] and damping ratios of the oscillatory poles,
    (2, n), ascending."""
    lam = np.linalg.eigvals(A)
    osc = lam[lam.imag > 1e-6]
    osc = osc[np.argsort(np.abs(osc))]
    return np.vstack([np.abs(osc) / (2 * np.pi), -osc.real / np.abs(osc)])
