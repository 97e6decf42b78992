"""What a magnet sees of the modes: the shape table at and beyond the line ends, the point and
spread load models, against direct quadrature and the convolution theorem (derivations
§2 (7)).

The landed table (before issue 8) held magnet centres only from one step before the line start
to one step after its end, so a magnet overlapping a free F-rail end read zero and half its
force arrived in one step: ``test_spread_table_matches_quadrature_across_line_ends`` and
``test_generalised_load_is_continuous_sliding_off_a_free_end`` fail on that code.
"""

import numpy as np
import pytest
import scipy.linalg as sla

from beams import line_mesh, section
from maglev_bridge.structure.assembly import Mesh, assemble, expand, free_dofs, reduce
from maglev_bridge.structure.shapes import line_integral, line_shape, shape_table
from maglev_bridge.structure.track import modal_track, table_lookup

MAGNET = 0.8  # m, the default l_s
SPACING = 1.2  # m, rail-bed spacing s
GAUSS = np.polynomial.legendre.leggauss(5)  # exact for the cubic Hermite shapes


def quadrature_mean(basis, line, x_centre, modes, length):
    """(1/l) int phi over the part of [x - l/2, x + l/2] on the line, by Gauss-Legendre on
    every element piece (independent of the closed-form ``line_integral``)."""
    xn = basis[f"x_{line}"]
    out = np.zeros((len(x_centre), len(modes)))
    for i, xc in enumerate(x_centre):
        a, b = max(xc - length / 2, xn[0]), min(xc + length / 2, xn[-1])
        if b <= a:
            continue
        cuts = np.r_[a, xn[(xn > a) & (xn < b)], b]
        for lo, hi in zip(cuts[:-1], cuts[1:], strict=True):
            xg = 0.5 * (hi - lo) * GAUSS[0] + 0.5 * (hi + lo)
            out[i] += 0.5 * (hi - lo) * GAUSS[1] @ line_shape(basis, line, 0, xg, modes)
    return out / length


def ends(basis):
    x = basis["x_rail"]
    return x[0], x[-1]


@pytest.fixture(scope="module")
def rail_track(bases, config):
    """Model A's modal track with a local and a global mode, as the coupled loop sees it."""
    basis = bases["A"]
    local = int(np.flatnonzero(basis["kind"] == "local")[0])
    modes = np.array([0, local])
    return basis, modes, modal_track(basis, modes, config["bridge"]["damping"], MAGNET, 0.01)


def test_rail_has_free_ends_with_nonzero_shape(rail_track):
    """The premise: model A's F-rail ends on the span (0.6, 24.6 m) where the shapes are not 0."""
    basis, modes, _ = rail_track
    x0, x1 = ends(basis)
    assert (x0, x1) == pytest.approx((0.6, 24.6))
    w = np.abs(line_shape(basis, "rail", 0, np.array([x0, x1]), modes))
    assert np.all(w > 0.05 * np.abs(basis["phi_rail_uz"][0][:, modes]).max(axis=0))


@pytest.mark.parametrize("end", [0, 1])
def test_spread_table_matches_quadrature_across_line_ends(rail_track, end):
    """Centres from a line end - l/2 to + l/2 (and beyond): the interpolated table equals the
    quadrature of the shape over the overlapped part of the magnet to 1e-4 of its maximum."""
    basis, modes, track = rail_track
    x_end = ends(basis)[end]
    x = x_end + np.linspace(-0.6 * MAGNET, 0.6 * MAGNET, 241) + 0.00137  # off the table grid
    ours = track.shapes_at(x)
    exact = quadrature_mean(basis, "rail", x, modes, MAGNET)
    scale = np.abs(track.table).max(axis=0)
    assert np.all(np.abs(ours - exact).max(axis=0) / scale < 1e-4)
    outside = np.abs(x - x_end) > MAGNET / 2
    assert np.all(ours[outside & ((x < ends(basis)[0]) | (x > ends(basis)[1]))] == 0.0)


def test_line_integral_matches_quadrature_everywhere(rail_track):
    """The closed-form running integral of the Hermite shapes, inside, at and beyond the ends."""
    basis, modes, _ = rail_track
    x0, x1 = ends(basis)
    x = np.array([x0 - 1.0, x0, x0 + 0.0731, 7.3, 12.6, x1 - 0.01, x1, x1 + 2.0])
    ours = line_integral(basis, "rail", 0, x, modes)
    # the mean over [x0, x] times its length, by the independent quadrature
    ref = np.array(
        [
            quadrature_mean(basis, "rail", [(x0 + xi) / 2], modes, xi - x0)[0] * (xi - x0)
            if xi > x0
            else np.zeros(len(modes))
            for xi in np.clip(x, x0, x1)
        ]
    )
    assert np.abs(ours - ref).max() < 1e-12 * np.abs(basis["phi_rail_uz"]).max() * (x1 - x0)


def test_generalised_load_is_continuous_sliding_off_a_free_end(rail_track):
    """A constant force sliding off the free end at 24.6 m: its generalised load F phi_bar(x)
    changes between neighbouring positions by no more than the Lipschitz bound of the
    magnet average, |phi_bar'| <= 2 max|phi| / l (the landed table jumped by ~phi(end) / 2)."""
    basis, modes, track = rail_track
    x1 = ends(basis)[1]
    dx = 1e-4
    x = np.arange(x1 - MAGNET, x1 + MAGNET, dx)
    load = 1.0e4 * track.shapes_at(x)
    bound = 2 * 1.0e4 * np.abs(basis["phi_rail_uz"][0][:, modes]).max(axis=0) / MAGNET * dx
    assert np.all(np.abs(np.diff(load, axis=0)).max(axis=0) <= 1.001 * bound)
    assert np.all(load[-1] == 0.0)
    assert np.all(np.abs(load[0]) > 0)


def test_point_table_is_the_shape_at_the_centre(rail_track, config):
    """Eq. (7) as printed: the point model reads phi at the magnet centre, 0 off the line."""
    basis, modes, _ = rail_track
    track = modal_track(basis, modes, config["bridge"]["damping"], MAGNET, 0.01, "point")
    x0, x1 = ends(basis)
    x = np.linspace(x0 + 1e-3, x1 - 1e-3, 997)
    scale = np.abs(basis["phi_rail_uz"][0][:, modes]).max(axis=0)
    exact = line_shape(basis, "rail", 0, x, modes)
    assert np.all(np.abs(track.shapes_at(x) - exact).max(axis=0) / scale < 1e-4)
    off = np.array([x0 - 0.02, x0 - 0.5, x1 + 0.02, x1 + 3.0])
    assert np.all(track.shapes_at(off) == 0.0)


@pytest.mark.parametrize("step", [0.01, 0.25])
def test_table_lookup_at_and_beyond_its_ends(step):
    """Row and weight are floor and fraction of (x - x_first) / step between rows 1 and n - 2
    (the ends of the magnet's reach); before row 1 the zero row 0 with weight 0, beyond row
    n - 2 the zero row n - 1 (row n - 2, weight 1), with no ramp into either; x exactly on a row
    reads that row with weight 0, on row n - 2 too."""
    x_first, n = -1.0, 41
    first, last = x_first + step, x_first + (n - 2) * step  # rows 1 and n - 2
    below = [x_first - 5.0, x_first - 1e-9, x_first, x_first + 0.3 * step, first - 1e-9]
    inner = [first, first + 0.3 * step, x_first + 7 * step, last - 0.5 * step, last]
    beyond = [last + 1e-9, last + 0.5 * step, x_first + (n - 1) * step, last + 9.0]
    x = np.array([*below, *inner, *beyond])
    k, w = table_lookup(x, x_first, step, n)
    nb, ni = len(below), len(inner)
    assert list(k[:nb]) == [0] * nb and list(w[:nb]) == [0.0] * nb
    pos = (x[nb : nb + ni] - x_first) / step
    rows = np.minimum(np.floor(pos).astype(int), n - 2)
    assert np.array_equal(k[nb : nb + ni], rows)
    assert np.allclose(w[nb : nb + ni], pos - rows, rtol=0, atol=1e-9)
    assert k[nb] == 1 and w[nb] == pytest.approx(0.0, abs=1e-9)
    assert k[nb + 2] == 7 and k[nb + ni - 1] == n - 2
    assert w[nb + ni - 1] == pytest.approx(0.0, abs=1e-9)
    assert list(k[nb + ni :]) == [n - 2] * len(beyond) and list(w[nb + ni :]) == [1.0] * len(beyond)


def test_point_load_enters_a_free_end_as_a_step():
    """Eq. (7) as printed on a free-ended line: the table reads zero up to the line's start and
    the shape at the start from there on, whatever the table step; the rows fall on both line
    ends (the step shrinks to fit)."""
    x = np.linspace(0.6, 24.6, 161)  # a free rail 0.6-24.6 m
    shape = np.cos(np.pi * (x - 0.6) / 24.0)[:, None]  # non-zero at both free ends
    basis = {"x_rail": x, "phi_rail_uz": shape[None], "phi_rail_ry": 0 * shape[None]}
    for step in (0.007, 0.01, 0.03):
        x_first, used, table = shape_table(basis, "rail", 0, np.array([0]), 0.8, step, "point")
        assert used <= step and x_first + used == pytest.approx(0.6, abs=1e-12)
        assert x_first + (len(table) - 2) * used == pytest.approx(24.6, abs=1e-9)
        at = np.array([0.6 - 1e-6, 0.6 + 1e-9, 24.6 - 1e-9, 24.6 + 1e-6])  # either side of the ends
        k, w = table_lookup(at, x_first, used, len(table))
        value = table[k, 0] * (1 - w) + table[k + 1, 0] * w
        assert value == pytest.approx([0.0, 1.0, -1.0, 0.0], abs=1e-9)


def test_unknown_load_model_is_refused(rail_track):
    basis, modes, _ = rail_track
    with pytest.raises(ValueError, match="load_model must be one of"):
        shape_table(basis, "rail", 0, modes, MAGNET, 0.01, "nodal")


# --- a rail on discrete springs: fastener passing and the sinc attenuation --------------------


def rail_on_springs(n_bays=30, per_bay=8, k=6.0e7, c=0.0):
    """Pinned-pinned F-rail line (two rails' EI, 270 kg/m) on uz springs (and dashpots) to
    rigid ground every ``SPACING``: a mesh and its beam nodes."""
    sec = section(shear=False, rotary=False)
    sec = type(sec)(**{**sec.__dict__, "Iy": 2 * 6.4e-6, "mass": 270.0, "rotary_y": 0.0})
    n_el = n_bays * per_bay
    beam = line_mesh(n_bays * SPACING, n_el, sec)
    beds = np.arange(0, n_el + 1, per_bay)
    ground = beam.nodes[beds] - [0.0, 0.0, 1.0]
    mesh = Mesh(
        nodes=np.vstack([beam.nodes, ground]),
        beams=beam.beams,
        beam_section=beam.beam_section,
        beam_up=beam.beam_up,
        beam_group=beam.beam_group,
        sections=beam.sections,
        group_names=beam.group_names,
        springs=np.column_stack([beds, n_el + 1 + np.arange(len(beds))]),
        spring_k=np.full(len(beds), k),
        spring_c=np.full(len(beds), c),
        node_sets={"beam": np.arange(n_el + 1)},
    )
    mesh.fixed[: n_el + 1] = beam.fixed[: n_el + 1]
    mesh.fixed[n_el + 1 :] = True
    mesh.fixed[[0, n_el], 2] = True  # pinned ends
    return mesh, n_el


def rail_basis(mesh, n_el, f_max=np.inf):
    """Every mode below ``f_max`` (dense solve: a complete basis), in the modal-basis layout."""
    K, M = assemble(mesh)
    free = free_dofs(mesh)
    w2, v = sla.eigh(reduce(K, free).toarray(), reduce(M, free).toarray())
    freq = np.sqrt(w2) / (2 * np.pi)
    keep = freq <= f_max
    freq, phi = freq[keep], expand(v[:, keep], free, mesh.n_dof)
    beam = np.arange(n_el + 1)
    return {
        "freq": freq,
        "x_rail": mesh.nodes[beam, 0],
        "phi_rail_uz": phi[6 * beam + 2][None],
        "phi_rail_ry": phi[6 * beam + 4][None],
        "phi_girder_uz": np.zeros((1, n_el + 1, len(freq))),
        "phi_girder_ry": np.zeros((1, n_el + 1, len(freq))),
        "x_girder": mesh.nodes[beam, 0],
        "output_line": np.array(0),
        "output_x": np.array(mesh.nodes[n_el // 2, 0]),
        "length": np.array(mesh.nodes[n_el, 0]),
        "springs": mesh.springs,
        "spring_delta": phi[6 * mesh.springs[:, 0] + 2] - phi[6 * mesh.springs[:, 1] + 2],
    }, (K, M, free)


@pytest.fixture(scope="module")
def springs_basis():
    mesh, n_el = rail_on_springs()
    basis, _ = rail_basis(mesh, n_el)
    return basis


def test_point_force_shows_fastener_passing(springs_basis):
    """A point force on a rail over discrete springs: the deflection under the force (its
    quasi-static receptance sum_n phi_n(x)^2 / omega_n^2) is periodic in the bed spacing, so a
    force moving at v sees fastener passing at v/s and its harmonics (derivations §2 (7)).
    The modal sum is checked against a direct static FE solve at two positions."""
    basis = springs_basis
    omega2 = (2 * np.pi * basis["freq"]) ** 2
    x = np.arange(10 * SPACING, 20 * SPACING, SPACING / 64)  # ten interior bays
    phi = line_shape(basis, "rail", 0, x, np.arange(len(omega2)))
    receptance = (phi**2 / omega2).sum(axis=1)  # m/N
    mesh, n_el = rail_on_springs()
    K, _ = assemble(mesh)
    free = free_dofs(mesh)
    for i_node in (10 * 8, 10 * 8 + 4):  # over a bed and at mid-bay
        f = np.zeros(mesh.n_dof)
        f[6 * i_node + 2] = 1.0
        u = expand(np.linalg.solve(reduce(K, free).toarray(), f[free]), free, mesh.n_dof)
        i = int(np.argmin(np.abs(x - mesh.nodes[i_node, 0])))
        assert receptance[i] == pytest.approx(u[6 * i_node + 2], rel=1e-9)
    spectrum = np.abs(np.fft.rfft(receptance - receptance.mean())) / len(x)
    per_bay = 10  # cycles of the record per bay: line k/s sits at bin 10 k
    lines = spectrum[[per_bay, 2 * per_bay, 3 * per_bay]]
    floor = np.delete(spectrum[1 : 4 * per_bay], np.array([1, 2, 3]) * per_bay - 1).max()
    assert np.all(lines > 100 * floor)  # a pure line spectrum at k v / s
    assert receptance.max() / receptance.min() > 1.05  # softer between beds than over them


@pytest.mark.parametrize("length", [0.8, 0.7, 0.5])
def test_spread_force_attenuates_harmonic_k_by_sinc(springs_basis, length):
    """Spreading the force over l is a convolution with a box: every spatial frequency kappa of
    the generalised load is multiplied by sinc(pi kappa l), so fastener-passing harmonic k
    (kappa = k/s) by sinc(pi k l / s); k = 3 vanishes for l = 0.8 m, s = 1.2 m."""
    basis = springs_basis
    modes = np.arange(min(12, len(basis["freq"])))
    undamped = {"zeta": 0.0, "f_pair": [7, 70]}
    point = modal_track(basis, modes, undamped, length, 0.002, "point")
    spread = modal_track(basis, modes, undamped, length, 0.002)
    dx = 0.0005
    x = np.arange(-1.0, 37.0, dx)
    tp, ts = point.shapes_at(x), spread.shapes_at(x)
    for k in (1, 2, 3, 4):
        kernel = np.exp(-2j * np.pi * (k / SPACING) * x) * dx
        fp, fs = kernel @ tp, kernel @ ts
        expected = np.sinc(k * length / SPACING) * fp  # np.sinc(u) = sin(pi u) / (pi u)
        scale = np.abs(kernel @ np.abs(tp)).max()
        assert np.abs(fs - expected).max() < 2e-4 * scale, k


def test_continuous_rail_run_starts_at_rest_before_the_rail(config, vehicle):
    """Entry edge of a continuous F-rail: the run starts with the nose before the rail's start
    (not on the approach rail, which would begin with an unloaded rail under the magnets), so
    the first steps stay at the rated force; the magnet-seen shapes are zero there."""
    from maglev_bridge.interaction.runner import run_case, run_sections
    from maglev_bridge.structure.bridge import model_basis

    track = config["track"] | {"rail_ends": "continuous"}
    basis = model_basis(config | {"track": track}, "A", 110.0, 0.5)
    x0 = basis["x_rail"][0]
    sections = run_sections(config) | {
        "track": track,
        "simulation": config["simulation"] | {"dt": 5e-4, "free_vibration": 0.1},
        "modal": {"truncation": "static"},  # dt = 5e-4 s resolves no pseudo-mode to 400 Hz
    }
    run, meta = run_case(basis, {"model": "A", "speed_kmh": 100.0}, sections, "A_cont")
    train = vehicle[0]
    front = run["x_nose"][0] + train.point_x(0.0).max() + MAGNET / 2  # first magnet's front edge
    assert front <= x0 + 1e-9
    assert meta["config"]["simulation"]["approach"] == pytest.approx(
        config["simulation"]["approach"] - x0
    )
    f0 = meta["static_force"]
    assert np.abs(run["force"][:, :3] - f0).max() < 1e-6 * f0  # at rest until the rail is reached
