"""The general structure description against closed forms: a single simply supported girder
(f_n = (n pi / L)^2 sqrt(EI / m) / 2 pi) and a two-span continuous girder (its modes are the
single span's pinned-pinned modes and its pinned-clamped modes, lambda L = 3.9266, 7.0686),
each built from ``description.Structure`` and classified from its own node sets."""

import numpy as np
import pytest

from maglev_bridge.structure.description import Beds, Line, Structure, Support, mesh
from maglev_bridge.structure.elements import Section
from maglev_bridge.structure.modes import extract

E, INERTIA, MASS = 3.45e10, 1.3, 5000.0  # Pa, m^4, kg/m
EULER = Section(  # huge shear areas and no rotary inertia: the Euler-Bernoulli beam
    E=E, G=E / 2.4, A=2.0, Iy=INERTIA, Iz=2.0, J=1.0, As_y=1e6, As_z=1e6,
    mass=MASS, rotary_y=0.0, rotary_z=0.0, polar=1e-3,
)  # fmt: skip


def bending_freq(lambda_l: float, span: float) -> float:
    """Euler-Bernoulli natural frequency [Hz] of eigenvalue lambda L on ``span`` [m]."""
    return (lambda_l / span) ** 2 * np.sqrt(E * INERTIA / MASS) / (2 * np.pi)


def girder(x: np.ndarray, *bearings: float) -> Structure:
    held = ("uy", "uz", "rx")
    supports = [Support(0, b, (("ux",) if k == 0 else ()) + held) for k, b in enumerate(bearings)]
    return Structure([Line("girder", x, 0.0, 0.0, EULER)], supports)


def bending(basis: dict, n: int) -> np.ndarray:
    """The first n vertical bending frequencies (torsion sits far above with this section)."""
    return basis["freq"][basis["kind"] == "global"][:n]


def test_single_girder_matches_the_simply_supported_beam():
    span = 20.0
    basis = extract(mesh(girder(np.linspace(0, span, 101), 0.0, span)), 120.0, 0.5)
    expected = [bending_freq(n * np.pi, span) for n in (1, 2, 3)]
    assert bending(basis, 3) == pytest.approx(expected, rel=1e-5)
    assert basis["phi_girder_uz"].shape[0] == 1  # one girder line
    assert "single girder" in basis["description"][0]


def test_two_span_continuous_girder_matches_closed_forms():
    span = 15.0
    x = np.linspace(0, 2 * span, 121)
    basis = extract(mesh(girder(x, 0.0, span, 2 * span)), 120.0, 0.5)
    roots = sorted([np.pi, 3.92660231, 2 * np.pi, 7.06858275])  # pinned-pinned, pinned-clamped
    assert bending(basis, 4) == pytest.approx([bending_freq(r, span) for r in roots], rel=1e-5)
    w = basis["phi_girder_uz"][0, :, 0]  # the first mode: antisymmetric, zero at mid-support
    assert abs(w[60]) < 1e-9 * np.abs(w).max()
    assert w[30] * w[90] < 0


def test_a_rail_on_beds_of_one_girder_is_classified_from_the_description():
    """A stiff girder with a light rail on soft beds: the rail's modes are local, the girder's
    global, because the node sets of the description say which nodes are rail."""
    span = 12.0
    x = np.linspace(0, span, 61)
    rail = Section(E=2.1e11, G=8e10, A=0.01, Iy=1e-5, Iz=1e-5, J=1e-5, As_y=1e6, As_z=1e6,
                   mass=100.0, rotary_y=0.0, rotary_z=0.0, polar=1e-3)  # fmt: skip
    s = girder(x, 0.0, span)
    s = Structure(
        [*s.lines, Line("rail", x, 0.0, 0.5, rail)],
        s.supports,
        beds=[Beds(0, 0, x[::5], 2e7)],
    )
    m = mesh(s)
    assert set(m.node_sets) >= {"girder_0", "rail_0", "ground", "diaphragm"}
    assert len(m.springs) == 13 and len(m.node_sets["ground"]) == 0
    basis = extract(m, 120.0, 0.5)
    assert basis["kind"][0] == "global" and "local" in set(basis["kind"])
    assert np.all(basis["rail_share"][basis["kind"] == "local"] > 0.5)


def test_config_bearings_make_a_continuous_bridge(config):
    """A structure's ``bearings_x`` puts bearings anywhere on the girder nodes: a middle
    bearing halves the span, and the fundamental rises towards that of a 12.6 m span; a bearing
    off the mesh is refused with its key."""
    import copy

    from maglev_bridge.structure.bridge import build_mesh, geometry_problems

    two_spans = copy.deepcopy(config)
    box = two_spans["structures"]["twin_box_25"]
    box["bearings_x"] = [0.0, 12.4, 25.0]
    box["diaphragm_x"] = [0.0, 5.0, 10.0, 12.4, 15.0, 20.0, 25.0]
    one = extract(build_mesh(config, "B"), 40.0, 0.5)["freq"][0]
    two = extract(build_mesh(two_spans, "B"), 40.0, 0.5)["freq"][0]
    assert 3.0 < two / one < 4.0  # Euler: 4; shear and diaphragms make the short spans softer
    off = box | {"bearings_x": [0.0, 12.3, 25.0]}
    assert [p[0] for p in geometry_problems(off, None)] == ["diaphragm_x", "bearings_x"]


def test_rail_beds_beyond_the_girder_stand_on_shared_rigid_ground():
    """A rail that runs on past the girder's ends (a continuous rail): its beds there go to
    ground nodes, one per x shared by every rail, fixed in all DOFs; the beds over the girder
    go to the girder node at that x, the first and the last girder node included."""
    span = 10.0
    x_g = np.linspace(0, span, 51)
    x_r = np.linspace(-2.0, span + 2.0, 71)
    beds = np.arange(-2.0, span + 2.0 + 1e-9, 1.0)
    rail = Section(E=2.1e11, G=8e10, A=0.01, Iy=1e-5, Iz=1e-5, J=1e-5, As_y=1e6, As_z=1e6,
                   mass=100.0, rotary_y=0.0, rotary_z=0.0, polar=1e-3)  # fmt: skip
    lines = [Line("girder", x_g, y, 0.0, EULER) for y in (-1.0, 1.0)]
    lines += [Line("rail", x_r, y, 0.5, rail) for y in (-1.0, 1.0)]
    supports = [Support(k, x, ("uy", "uz", "rx")) for k in (0, 1) for x in (0.0, span)]
    m = mesh(Structure(lines, supports, beds=[Beds(k, k, beds, 2e7) for k in (0, 1)]))
    ground = m.node_sets["ground"]
    assert np.allclose(m.nodes[ground, 0], [-2.0, -1.0, span + 1.0, span + 2.0])
    assert m.fixed[ground].all()
    lower = m.springs[:, 1].reshape(2, -1)  # per rail, in bed order
    assert np.array_equal(lower[0, [0, 1, -2, -1]], ground)
    assert np.array_equal(lower[1, [0, 1, -2, -1]], ground)  # shared by both rails
    for k in (0, 1):
        girder = m.node_sets[f"girder_{k}"]
        assert lower[k, 2] == girder[0] and lower[k, -3] == girder[-1]  # beds at 0 and span
    upper = m.nodes[m.springs[:, 0], 0]
    assert np.allclose(upper.reshape(2, -1), beds)
