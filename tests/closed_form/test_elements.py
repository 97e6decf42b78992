"""Element matrices: symmetry, rigid-body modes of a free 3-D frame, total mass."""

import numpy as np
import pytest

from beams import section
from maglev_bridge.structure.assembly import Mesh, assemble
from maglev_bridge.structure.elements import beam_global, beam_local, spring_uz


@pytest.mark.parametrize("shear", [True, False])
def test_local_matrices_symmetric_positive(shear):
    k, m = beam_local(section(shear=shear), 0.5)
    assert np.allclose(k, k.T, atol=1e-6 * np.abs(k).max())
    assert np.allclose(m, m.T, atol=1e-12 * np.abs(m).max())
    assert np.linalg.eigvalsh(m).min() > 0  # consistent mass is positive definite
    assert np.sum(np.linalg.eigvalsh(k) < 1e-6 * np.abs(k).max()) == 6  # free element: 6 RBMs


def test_global_matrices_symmetric_for_skew_element():
    p1, p2 = np.array([0.3, -1.0, 2.0]), np.array([1.7, 0.4, 2.9])
    k, m = beam_global(section(), p1, p2, up=np.array([0.0, 0.0, 1.0]))
    assert np.allclose(k, k.T, rtol=0, atol=1e-6 * np.abs(k).max())
    assert np.allclose(m, m.T, rtol=0, atol=1e-12 * np.abs(m).max())


def space_frame() -> Mesh:
    """Four beams along x, y, z and a skew diagonal; every DOF free."""
    nodes = np.array([[0, 0, 0], [2, 0, 0], [2, 1.5, 0], [2, 1.5, 1.2], [0, 0, 0.8]], float)
    beams = np.array([[0, 1], [1, 2], [2, 3], [3, 4]])
    up = np.array([[0, 0, 1], [0, 0, 1], [1, 0, 0], [0, 0, 1]], float)
    return Mesh(
        nodes=nodes,
        beams=beams,
        beam_section=np.zeros(4, dtype=int),
        beam_up=up,
        beam_group=np.zeros(4, dtype=int),
        sections=[section()],
        group_names=["b"],
    )


def rigid_body_vectors(nodes: np.ndarray) -> np.ndarray:
    """Six rigid-body displacement fields: 3 translations, 3 rotations about the origin."""
    out = np.zeros((6 * len(nodes), 6))
    for d in range(3):
        out[d::6, d] = 1.0
        omega = np.eye(3)[d]
        out[0::6, 3 + d], out[1::6, 3 + d], out[2::6, 3 + d] = np.cross(omega, nodes).T
        out[3 + d :: 6, 3 + d] = 1.0
    return out


def test_free_frame_has_exactly_six_rigid_body_modes():
    mesh = space_frame()
    K, _ = assemble(mesh)
    K = K.toarray()
    R = rigid_body_vectors(mesh.nodes)
    assert np.abs(K @ R).max() < 1e-8 * np.abs(K).max()  # rigid motions strain nothing
    eig = np.linalg.eigvalsh(K)
    assert np.sum(eig < 1e-8 * eig.max()) == 6


def test_translational_mass_equals_total_mass():
    mesh = space_frame()
    _, M = assemble(mesh)
    lengths = np.linalg.norm(np.diff(mesh.nodes[mesh.beams], axis=1)[:, 0], axis=1)
    total = section().mass * lengths.sum()
    R = rigid_body_vectors(mesh.nodes)
    for d in range(3):
        assert R[:, d] @ M @ R[:, d] == pytest.approx(total, rel=1e-12)


def test_spring_acts_on_relative_uz_only():
    k = spring_uz(3.0e7)
    assert k @ np.array([1.0, 1.0]) == pytest.approx([0.0, 0.0])
    assert k @ np.array([1e-3, 0.0]) == pytest.approx([3.0e4, -3.0e4])


def test_timoshenko_mass_is_the_integral_of_its_shape_functions():
    """Consistent mass = integral of N^T N (translation) and Psi^T Psi (rotation) over the
    interdependent shape functions (Friedman & Kosmatka 1993, eqs. 21-22), by Gauss quadrature."""
    from maglev_bridge.structure.elements import bending_matrices

    L, phi, EI, m, r = 0.37, 0.8, 1.0, 2.0, 0.3
    xi, w = np.polynomial.legendre.leggauss(8)
    xi, w = (xi + 1) / 2, w / 2 * L
    c = 1 / (1 + phi)
    N = np.array(
        [
            c * (2 * xi**3 - 3 * xi**2 - phi * xi + 1 + phi),
            c * L * (xi**3 - (2 + phi / 2) * xi**2 + (1 + phi / 2) * xi),
            -c * (2 * xi**3 - 3 * xi**2 - phi * xi),
            c * L * (xi**3 - (1 - phi / 2) * xi**2 - (phi / 2) * xi),
        ]
    )
    Psi = np.array(
        [
            6 * c / L * (xi**2 - xi),
            c * (3 * xi**2 - (4 + phi) * xi + 1 + phi),
            -6 * c / L * (xi**2 - xi),
            c * (3 * xi**2 - (2 - phi) * xi),
        ]
    )
    GAs = 12 * EI / (phi * L**2)
    _, m_t = bending_matrices(EI, GAs, m, 0.0, L)
    _, m_r = bending_matrices(EI, GAs, 0.0, r, L)
    assert m_t == pytest.approx(m * (N * w) @ N.T, rel=1e-12)
    assert m_r == pytest.approx(r * (Psi * w) @ Psi.T, rel=1e-12)
