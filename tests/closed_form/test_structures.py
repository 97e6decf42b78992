"""Structures as config entries (``structure.bridge``): the single girders and the viaduct of
the default config against closed forms and against each other, at their joints and ends."""

import copy

import numpy as np
import pytest

from maglev_bridge.structure.bridge import (
    bed_pieces,
    build,
    build_mesh,
    model_basis,
    model_sections,
    span_starts,
    structure_length,
)
from maglev_bridge.structure.description import mesh as build_fe_mesh


def euler_girder(config, name):
    """The config with structure ``name``'s girders Euler-Bernoulli in shear (a huge shear
    area) and a model ``bare`` of it without the F-rail."""
    c = copy.deepcopy(config)
    c["bridge"]["girder"]["shear_area_vertical"] = 1.0e6
    c["models"]["bare"] = {"structure": name, "track": "none"}
    return c


def rayleigh_beam_hz(config, length, n=1):
    """Simply supported Rayleigh beam (rotary inertia, no shear): omega^2 = EI k^4 / (m (1 +
    r^2 k^2)), k = n pi / L, r^2 = I / A (the rotary inertia ``girder_section`` gives)."""
    g, E = config["bridge"]["girder"], config["bridge"]["E"]
    k = n * np.pi / length
    omega2 = E * g["I_vertical"] * k**4 / (g["mass"] * (1 + g["I_vertical"] / g["A"] * k**2))
    return np.sqrt(omega2) / (2 * np.pi)


@pytest.mark.parametrize("name,length", [("single_box_25", 25.0), ("single_box_30", 30.0)])
def test_single_girder_matches_the_rayleigh_beam(config, name, length):
    """One girder line, no diaphragms, torsion held at the bearings: its first two vertical
    modes are the simply supported Rayleigh beam's to the FE mesh's accuracy (0.2 m elements,
    measured 1e-8 to 9e-8), and its first torsion mode is St Venant's f = sqrt(G J / I_p) /
    (2 L) (measured +2.6e-5 on 25 m)."""
    c = euler_girder(config, name)
    basis = model_basis(c, "bare", 60.0, 0.5)
    vertical = [f for f, d in zip(basis["freq"], basis["description"], strict=True)
                if "vertical bending" in d]  # fmt: skip
    for n in (1, 2):
        assert vertical[n - 1] == pytest.approx(rayleigh_beam_hz(c, length, n), rel=1e-6)
    g, E = c["bridge"]["girder"], c["bridge"]["E"]
    torsion = np.sqrt(E / (2 * (1 + c["bridge"]["nu"])) * g["J"] / g["polar_mass"]) / (2 * length)
    twist = basis["freq"][basis["description"] == "girder torsion"]
    # linear torsion elements with consistent mass: error ~ (pi h / L)^2 / 12 = 5e-5 (h = 0.2 m)
    assert twist[0] == pytest.approx(torsion, rel=1e-4)
    assert float(basis["length"]) == length and float(basis["output_x"]) == length / 2


def test_viaduct_girders_are_three_independent_spans(config):
    """Without the F-rail nothing joins the three girders (no element crosses a joint gap):
    their fundamental is a degenerate triple equal to the single span's, to 1e-9."""
    c = euler_girder(config, "viaduct_3x25")
    c["models"]["one"] = {"structure": "single_box_25", "track": "none"}
    three = model_basis(c, "bare", 10.0, 0.5)["freq"]
    one = model_basis(c, "one", 10.0, 0.5)["freq"]
    assert len(three) == 3 and len(one) == 1
    assert three == pytest.approx(np.full(3, one[0]), rel=1e-9)


def test_continuous_rail_couples_the_spans_but_not_their_girders(config):
    """With the F-rail the girders stay apart at the joints (gap 0.1 m, no girder element
    across it) while the rail runs on over each joint in a bay of 0.4 + 0.1 + 0.6 m at the
    nearest whole number of 0.15 m elements (7); the three fundamentals split by less than
    1 % around the single span's (the rail's bending stiffness is 0.5 % of a girder's)."""
    mesh = build_mesh(config, "viaduct")
    structure = config["structures"]["viaduct_3x25"]
    starts = span_starts(structure)
    assert starts == [0.0, 25.1, 50.2] and structure_length(structure) == pytest.approx(75.2)
    beams, groups = mesh.beams, np.array(mesh.group_names)[mesh.beam_group]
    x = mesh.nodes[:, 0]
    for x_joint in (25.05, 50.15):
        across = (np.minimum(x[beams[:, 0]], x[beams[:, 1]]) < x_joint) & (
            np.maximum(x[beams[:, 0]], x[beams[:, 1]]) > x_joint
        )
        assert set(groups[across]) == {"rail"}  # only the F-rail crosses a joint
        bay = x[beams[across & (groups == "rail")]]
        assert np.allclose(np.diff(bay, axis=1), 1.1 / 7)
    counts = mesh.element_counts()
    assert counts["girder"] == 3 * 125 and counts["rail"] == 3 * 160 + 2 * 7
    assert counts["spring"] == 3 * 21  # the paper's 21 beds on every girder
    f = model_basis(config, "viaduct", 10.0, 0.5)["freq"]
    single = model_basis(config, "girder25", 10.0, 0.5)["freq"][0]
    assert len(f) == 3 and np.all(np.abs(f / single - 1) < 0.01)


def test_output_point_is_the_middle_spans_centre(config):
    """``output: {span: 1}`` records at x = 25.1 + 12.5 m, on girder line 0; the F-rail output
    lies above it."""
    s = build(model_sections(config, "viaduct"))
    assert s.output == (0, pytest.approx(37.6))
    basis = model_basis(config, "viaduct", 20.0, 0.5)
    assert float(basis["output_x"]) == pytest.approx(37.6) and int(basis["output_line"]) == 0


def test_beds_on_every_span_and_the_rail_ends(config):
    """Each 25 m span carries beds 0.6 m from its start every 1.2 m (21 beds, the last 0.4 m
    from its end, as the paper's model); the free F-rail ends at the first and the last bed;
    a joint gap of 0.3 m moves the second and third spans' beds with their girders."""
    pieces = bed_pieces(config["structures"]["viaduct_3x25"], config["track"])
    assert pieces == [(0.6, 24.6), (25.7, 49.7), (50.8, 74.8)]
    wide = config["structures"]["viaduct_3x25"] | {"joint_gap": 0.3}
    assert bed_pieces(wide, config["track"])[1] == (25.9, 49.9)
    x_rail = build_fe_mesh(build(model_sections(config, "viaduct"))).node_sets["rail_0"]
    ends = build_fe_mesh(build(model_sections(config, "viaduct"))).nodes[x_rail[[0, -1]], 0]
    assert ends == pytest.approx([0.6, 74.8])


def test_the_paper_structure_is_one_entry_with_the_papers_counts(config):
    """Models A and B are two entries on one structure: 744 and 382 elements (Fig. 5), and
    model B's girders carry the F-rail's 270 kg/m as dead load."""
    assert config["models"]["A"]["structure"] == config["models"]["B"]["structure"]
    assert build_mesh(config, "A").element_counts()["total"] == 744
    assert build_mesh(config, "B").element_counts()["total"] == 382
    b = build(model_sections(config, "B"))
    a = build(model_sections(config, "A"))
    girder_b, girder_a = b.of_kind("girder")[0].section, a.of_kind("girder")[0].section
    assert girder_b.mass - girder_a.mass == config["models"]["B"]["extra_dead_load"]


def test_an_unknown_model_is_refused_naming_the_known(config):
    with pytest.raises(ValueError, match=r"model 'C' is not an entry of models \(known: \["):
        model_sections(config, "C")


def test_the_readme_example_is_a_two_span_continuous_girder(config):
    """``workflow/config/examples/continuous_girder.yaml`` (shown verbatim in the README): one
    girder on three bearings. Its antisymmetric mode has no moment over the middle bearing, so
    it is a 30 m simple span's first mode (to 1e-9, same mesh); the symmetric one is a
    propped cantilever's, (3.9266 / pi)^2 = 1.5622 times higher for Euler-Bernoulli girders
    (with rotary inertia, to 2e-3)."""
    import yaml

    from conftest import ROOT
    from maglev_bridge.pipeline.cases import merge
    from maglev_bridge.pipeline.validate import validate

    path = ROOT / "workflow/config/examples/continuous_girder.yaml"
    assert path.read_text() in (ROOT / "README.md").read_text()
    c = euler_girder(validate(merge(config, yaml.safe_load(path.read_text()))), "continuous_2x30")
    c["models"]["span30"] = {"structure": "single_box_30", "track": "none"}
    two = model_basis(c, "bare", 12.0, 0.5)["freq"]
    one = model_basis(c, "span30", 12.0, 0.5)["freq"]
    assert two[0] == pytest.approx(one[0], rel=1e-9)
    assert two[1] / two[0] == pytest.approx((3.9266 / np.pi) ** 2, rel=2e-3)


SPANWISE = {  # structures whose lowest modes bend span by span
    "via4x20": {"girder_lines_y": [0.0], "spans": [20.0] * 4, "joint_gap": 0.1,
                "girder_dx": 0.2, "bearings_x": [0.0, 20.0],
                "output": {"span": 1, "line": 0, "x": 10.0}},
    "cont2x32": {"girder_lines_y": [0.0], "spans": [64.0], "bearings_x": [0.0, 32.0, 64.0],
                 "girder_dx": 0.2, "output": {"span": 0, "line": 0, "x": 16.0}},
}  # fmt: skip


def test_modes_are_described_span_by_span(config):
    """4 x 20 m simple spans: the four lowest modes are the spans' first bendings in phase
    patterns (they read "4th, 3rd, 2nd, 1st vertical bending" when half-waves were
    counted over the whole line); 2 x 32 m continuous: the lowest is first bending of both
    spans in opposite phase (antisymmetric; it read "2nd"), the next in phase; one span (model
    A) is described as before."""
    from maglev_bridge.pipeline.cases import merge
    from maglev_bridge.structure.bridge import model_basis

    models = {"v4": {"structure": "via4x20", "track": "f_rail"},
              "c2": {"structure": "cont2x32", "track": "f_rail"}}  # fmt: skip
    c = merge(config, {"structures": SPANWISE, "models": models})

    def lowest(model, n):
        b = model_basis(c, model, 30.0, 0.5)
        return [str(d) for d, k in zip(b["description"], b["kind"], strict=True)
                if k == "global"][:n]  # fmt: skip

    four = lowest("v4", 4)  # a degenerate quadruplet: any mix of the spans' first modes
    assert all(d.startswith("1st vertical bending of spans ") for d in four), four
    first, second = lowest("c2", 2)
    assert first in {f"1st vertical bending of spans 1, 2 (phases {p}) (single girder)"
                     for p in ("+ -", "- +")}  # fmt: skip
    assert second in {f"1st vertical bending of spans 1, 2 (phases {p}) (single girder)"
                      for p in ("+ +", "- -")}  # fmt: skip
    assert lowest("A", 2) == ["1st vertical bending (girders in phase)",
                              "1st vertical bending (girders in anti-phase)"]  # fmt: skip
