"""The field's benchmarks as contracts (tests/contracts/*.yaml): each run through the project's
FE basis and coupled loop, every reference quantity within its tolerance."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from maglev_bridge.analysis import contracts
from maglev_bridge.errors import ParameterError
from maglev_bridge.vehicle.train import G_ACC

CONTRACTS_DIR = Path(__file__).parents[1] / "contracts"
CONTRACTS = sorted(CONTRACTS_DIR.glob("*.yaml"))
YANG_YAU = CONTRACTS_DIR / "yang_yau_1997.yaml"
TWO_AXLE = CONTRACTS_DIR / "yang_yau_1997_two_axle.yaml"


@pytest.fixture(scope="module", params=CONTRACTS, ids=[p.stem for p in CONTRACTS])
def measured(request, config):
    c = contracts.load(request.param)
    return c, contracts.run(c, config)


def test_the_contract_span_is_the_euler_bernoulli_beam(measured):
    """The FE span's first mode against pi / (2 L^2) sqrt(E I / m)."""
    c, r = measured
    s = c["structure"]
    f1 = np.pi / (2 * s["span"] ** 2) * np.sqrt(s["E"] * s["I"] / s["mass"])
    assert r["f1"] == pytest.approx(f1, rel=1e-6)


def test_every_reference_quantity_within_its_tolerance(measured):
    c, r = measured
    for name, ref in c["reference"].items():
        assert r[name] == pytest.approx(ref["value"], rel=ref.get("rel"), abs=ref.get("abs")), name


def _write(tmp_path, change):
    c = yaml.safe_load(YANG_YAU.read_text())
    change(c)
    path = tmp_path / "contract.yaml"
    path.write_text(yaml.safe_dump(c))
    return path


@pytest.mark.parametrize(
    "change, match",
    [
        (lambda c: c.update(speed=1.0), r"unknown keys \['speed'\]"),
        (lambda c: c.pop("g"), r"missing \['g'\]"),
        (lambda c: c["structure"].update(E=None), r"structure.E: is null"),
        (lambda c: c["vehicle"].update(type="sprung_masses"), r"'sprung_masses' is not one of"),
        (lambda c: c["reference"].update(peak={"value": 1.0, "rel": 0.01}), r"reference.peak"),
        (lambda c: c["reference"]["mass_acc_max"].update(abs=0.1), r"needs value and one of"),
    ],
)
def test_a_bad_contract_is_refused_naming_the_key(tmp_path, change, match):
    with pytest.raises(ParameterError, match=match):
        contracts.load(_write(tmp_path, change))


@pytest.mark.parametrize("k, c, match", [(-1.0, 0.0, "stiffer than 0"), (1.0, -1.0, "negative")])
def test_a_spring_contact_refuses_a_negative_spring_or_dashpot(k, c, match):
    from maglev_bridge.vehicle.contact import SpringContact

    with pytest.raises(ParameterError, match=match):
        SpringContact(k, c, 1.0)


def test_the_spring_contact_rate_is_the_backward_difference():
    """d'_1 = (d_1 - d_0) / dt through the observer step, d_hat tracking d: exact for a ramp,
    and after a kink (d = max(0, t - t_k)) d' steps to the new slope at once, no ringing."""
    from maglev_bridge.vehicle.contact import SpringContact

    dt, t_k = 1e-3, 4.5e-3
    P, Q = SpringContact(1.0, 0.0, 1.0).observer_step(dt)
    x, y0, rates = np.zeros(2), np.zeros(2), []
    for n in range(1, 21):
        y1 = np.array([max(0.0, n * dt - t_k), 0.0])
        x = P @ x + Q @ (y0 + y1)
        y0 = y1
        rates.append(x[1])
    assert x[0] == pytest.approx(20 * dt - t_k, rel=1e-12)
    assert rates[:4] == [0.0] * 4 and rates[4] == pytest.approx(0.5, rel=1e-9)
    assert rates[5:] == pytest.approx([1.0] * 15, rel=1e-9)


def sine_series_reference(beam, car, speed, n_modes=20):
    """An independent solution of a two-axle car on springs and dashpots crossing a simply
    supported Euler-Bernoulli span: 20 sine modes (to 1.9 kHz), exact contact kinematics (the
    dashpot sees the convective rate v w'), scipy's adaptive DOP853 at rtol 1e-10, from the
    front axle at x = 0 to the rear axle leaving; histories against the front axle's x."""
    from scipy.integrate import solve_ivp

    L, EI, m = beam["span"], beam["E"] * beam["I"], beam["mass"]
    n = np.arange(1, n_modes + 1)
    omega = (n * np.pi / L) ** 2 * np.sqrt(EI / m)
    half, M, J = car["axle_spacing"] / 2, car["mass"], car["pitch_inertia"]
    k, c, W = car["stiffness"], car["damping"], car["mass"] * car["g"] / 2
    offsets = np.array([half, -half])  # from the centre of mass, front first

    def forces(t, y):
        q, qd, (z, th, zd, thd) = y[:n_modes], y[n_modes : 2 * n_modes], y[2 * n_modes :]
        x = speed * t - half + offsets  # the front axle at v t
        on = (x >= 0) & (x <= L)
        phi = np.where(on[:, None], np.sin(np.outer(x, n) * np.pi / L), 0.0)
        dphi = np.where(on[:, None], np.cos(np.outer(x, n) * np.pi / L) * n * np.pi / L, 0.0)
        w, wd = phi @ q, phi @ qd + speed * (dphi @ q)  # the line under each axle, upward
        d, dd = w - (z + offsets * th), wd - (zd + offsets * thd)
        return phi, W + k * d + c * dd  # upward on the car, downward on the beam

    def rhs(t, y):
        phi, f = forces(t, y)
        q, qd = y[:n_modes], y[n_modes : 2 * n_modes]
        qdd = -(omega**2) * q - (2 / (m * L)) * (phi.T @ f)
        zdd, thdd = np.sum(f - W) / M, np.sum(offsets * (f - W)) / J
        return np.concatenate([qd, qdd, y[2 * n_modes + 2 :], [zdd, thdd]])

    t_end = (L + 2 * half) / speed
    t = np.linspace(0.0, t_end, 4001)
    sol = solve_ivp(rhs, (0.0, t_end), np.zeros(2 * n_modes + 4), method="DOP853", t_eval=t,
                    rtol=1e-10, atol=1e-14)  # fmt: skip
    y = sol.y
    mid = np.sin(n * np.pi / 2)
    acc = np.array([rhs(ti, y[:, i])[2 * n_modes + 2 :] for i, ti in enumerate(t)]).T
    force = np.array([forces(ti, y[:, i])[1] for i, ti in enumerate(t)]).T
    return {"front": speed * t, "defl": -(mid @ y[:n_modes]), "heave_acc": acc[0],
            "pitch_acc": acc[1], "force": force[0]}  # fmt: skip


TWO_AXLE_TOLERANCE = {"defl": 3e-3, "heave_acc": 3e-3, "force": 3e-3, "pitch_acc": 6e-3}


def test_a_damped_two_axle_car_against_an_independent_sine_series(config):
    """The Yang & Yau span under the two-axle car of ``yang_yau_1997_two_axle.yaml`` (4 m axles,
    radius of gyration 1.5 m, dashpots of 5e4 N s/m: the heave mode 12 % damped), its whole
    histories (the contract checks extremes on the default basis): the coupled loop on the FE
    basis to 500 Hz (with the static correction) against ``sine_series_reference``, which shares
    no code with it. Each history's largest and smallest value within ``TWO_AXLE_TOLERANCE`` of
    the reference history's largest magnitude. The pitch acceleration steps where an axle's
    dashpot meets the slope of the loaded span (c v w'(0)); its extremes converge with the basis
    and dt: measured 0.96 % of its scale on the 150 Hz basis at dt = 1e-4 s, 0.44 % to 500 Hz,
    0.36 % to 500 Hz at 5e-5 s; the other histories agree to 0.12 %."""
    c = contracts.load(TWO_AXLE)
    car = c["vehicle"]
    h = contracts.run(c, config, f_max=500.0)["history"]
    speed = c["speed_kmh"] / 3.6
    ref = sine_series_reference(c["structure"], car | {"g": c["g"]}, speed)
    on = (h.x_nose >= 0.0) & (h.x_nose <= ref["front"][-1])
    pairs = {
        "defl": (h.bridge_disp[on], ref["defl"]),
        "heave_acc": (h.body_acc[0, on], ref["heave_acc"]),
        "pitch_acc": (h.frame_acc[0, on], ref["pitch_acc"]),
        "force": (h.force[0, on] - h.force[0, 0], ref["force"] - ref["force"][0]),
    }
    for name, (a, b) in pairs.items():
        scale = np.abs(b).max()  # an extreme near zero is judged against the history's size
        for extreme in (np.max, np.min):
            error = abs(extreme(a) - extreme(b)) / scale
            assert error <= TWO_AXLE_TOLERANCE[name], (name, extreme.__name__, error)


def test_the_two_axle_contracts_reference_is_the_sine_series():
    """``yang_yau_1997_two_axle.yaml``'s reference values are ``sine_series_reference``'s
    (its source), re-derived here to the file's 6 digits (rel 5e-6: half a unit of the sixth
    digit; the forces to their 0.1 N): a contract value cannot drift from what made it."""
    c = contracts.load(TWO_AXLE)
    car, L = c["vehicle"] | {"g": c["g"]}, c["structure"]["span"]
    ref = sine_series_reference(c["structure"], car, c["speed_kmh"] / 3.6)
    x, defl = ref["front"], ref["defl"]
    derived = {
        "midspan_defl_max": defl.max(),
        "midspan_defl_mass_at_midspan": np.interp(L / 2, x, defl),
        "midspan_defl_mass_leaving": np.interp(L, x, defl),
        "mass_acc_max": np.abs(ref["heave_acc"]).max(),
        "contact_force_max": ref["force"].max(),
        "contact_force_min": ref["force"].min(),
    }
    assert set(derived) == set(c["reference"])
    for name, value in derived.items():
        given = c["reference"][name]["value"]
        assert given == pytest.approx(value, rel=5e-6, abs=0.05 if "force" in name else 0), name


def test_the_configs_sprung_mass_is_the_contracts_through_the_pipeline(config):
    """The config's vehicle entry ``yang_yau`` (type sprung_mass), run as a case on the
    contract's span by the pipeline's own path (``case_sections``, ``run_case``: its
    stability check, time-step guard and the config's modal truncation): every reference
    quantity of the contract within its tolerance, and the run's record names the vehicle.
    The run's g is the code's 9.81 m/s^2, the reference's 9.80665: the system is linear and
    driven by the weight alone from static equilibrium, so every response scales with g."""
    from maglev_bridge.interaction.runner import run_case
    from maglev_bridge.pipeline.cases import case_sections, expand
    from maglev_bridge.structure.bridge import model_basis

    c = contracts.load(YANG_YAU)
    vehicle = config["vehicles"]["yang_yau"]
    assert {k: vehicle[k] for k in ("mass", "stiffness", "damping")} == {
        k: c["vehicle"][k] for k in ("mass", "stiffness", "damping")
    }
    span = contracts.span_config(config, c["structure"])
    span["bridge"]["damping"]["zeta"] = 0.0
    case = {"model": "contract", "speed_kmh": c["speed_kmh"], "vehicle": "yang_yau"}
    variants, _ = expand(span | {"studies": {}, "cases": {"contract_100": case}})
    sections = case_sections(span, variants, case)
    assert sections["vehicle"] == vehicle and "controller" not in sections
    sections["simulation"] = sections["simulation"] | {"dt": 1e-4}
    basis = model_basis(span, "contract", span["modal"]["f_max"], 1.0)
    h, meta = run_case(basis, case, sections, "contract_100")
    L, x, g = c["structure"]["span"], h.x_nose, c["g"] / G_ACC
    on = (x >= 0.0) & (x <= L)
    measured = {
        "midspan_defl_max": h.bridge_disp.max(),
        "midspan_defl_mass_at_midspan": np.interp(L / 2, x, h.bridge_disp),
        "midspan_defl_mass_leaving": np.interp(L, x, h.bridge_disp),
        "mass_acc_max": np.abs(h.body_acc[0, on]).max(),
        "contact_force_max": h.force[0, on].max(),
        "contact_force_min": h.force[0, on].min(),
    }
    for name, ref in c["reference"].items():
        assert g * measured[name] == pytest.approx(
            ref["value"], rel=ref.get("rel"), abs=ref.get("abs")
        ), name
    assert meta["config"]["vehicle"] == vehicle and meta["load_model"] == "point"
    assert meta["stability"]["stable"]


@pytest.mark.parametrize("a", [12.4, 7.13, 0.0, 25.0])
def test_point_loads_on_the_contract_span_are_the_beam_formula(config, a):
    """``static.point_loads`` (consistent Hermite nodal loads) on the contract's simple span:
    the deflection at the node x = 12.4 m under P at a is P b x (L^2 - b^2 - x^2) / (6 L E I)
    (b = L - a, for x <= a, mirrored otherwise), for a load at a node, between nodes and on
    either bearing (no deflection)."""
    from maglev_bridge.structure.bridge import build_mesh
    from maglev_bridge.structure.static import point_loads

    s = contracts.load(YANG_YAU)["structure"]
    mesh = build_mesh(contracts.span_config(config, s), "contract")
    L, x, P = s["span"], 12.4, 1e5
    near, far = (x, L - a) if x <= a else (L - x, a)  # the output's and the load's distances
    exact = P * far * near * (L**2 - far**2 - near**2) / (6 * L * s["E"] * s["I"])
    got = point_loads(mesh, "girder_0", np.array([a]), np.array([P]), x)["girder_0"]
    assert got == pytest.approx(exact, rel=1e-9, abs=1e-15)


def crawl(config, name, vehicle, model, basis):
    """The config's vehicle entry ``name`` = ``vehicle`` crawling at 2 m/s over ``model`` by
    the pipeline's path (``case_sections``, ``run_case``), quasi-static: dt = 2 ms (the
    period-error guard opened, as for the train's crawl), no free vibration, the static
    correction of the modes left out. Returns (history, meta)."""
    from maglev_bridge.interaction.runner import run_case
    from maglev_bridge.pipeline.cases import case_sections, expand

    cfg = config | {"vehicles": config["vehicles"] | {name: vehicle}}
    case = {"model": model, "speed_kmh": 7.2, "vehicle": name}
    variants, _ = expand(cfg | {"studies": {}, "sweeps": {}, "cases": {"crawl": case}})
    sections = case_sections(cfg, variants, case)
    guard = sections["simulation"]["dt_guard"] | {"period_error": 1.0}
    sections["simulation"] = sections["simulation"] | {
        "dt": 2e-3, "free_vibration": 0.0, "dt_guard": guard,
    }  # fmt: skip
    sections["modal"] = {"truncation": "static"}
    return run_case(basis, case, sections, f"{model}_{name}_crawl")


def test_a_two_axle_car_crawling_over_model_a_gives_the_static_fe_deflection(config, bases):
    """A damped two-axle sprung car (config entry type ``sprung_mass``, 4 m axles) at 2 m/s
    over model A, run by the pipeline's path: when its centre is over mid-span, the girder
    and F-rail deflections there equal the static FE solution of the full mesh (every DOF, no
    modal truncation) under its two axle loads on the rail (``static.point_loads``). The
    quasi-static run takes dt = 2 ms (the period-error guard opened, as for the train's crawl)
    and the static correction."""
    from maglev_bridge.structure.bridge import build_mesh
    from maglev_bridge.structure.static import point_loads

    car = {"type": "sprung_mass", "mass": 5750.0, "stiffness": 1.595e6, "damping": 5.0e4,
           "axle_spacing": 4.0, "pitch_inertia": 5750.0 * 1.5**2}  # fmt: skip
    h, _ = crawl(config, "car", car, "A", bases["A"])
    centre = 12.5 + 2.0  # the nose (the front axle) 2 m past mid-span
    weight = np.full(2, 5750.0 * G_ACC / 2)
    static = point_loads(build_mesh(config, "A"), "rail_0", np.array([14.5, 10.5]), weight, 12.5)
    assert np.interp(centre, h.x_nose, h.bridge_disp) == pytest.approx(static["girder_0"], rel=2e-3)
    assert np.interp(centre, h.x_nose, h.rail_disp) == pytest.approx(static["rail_0"], rel=2e-3)


def fryba_series(structure, forces, speed, t, n_terms=60):
    """Undamped mid-span deflection (downward) of a simple span under constant downward forces
    F_j entering at t_j, each on the span during [t_j, t_j + L / v]: Fryba (1972), eq. 1.25,
    superposed (the free vibration after a force leaves: the same series continued with its
    state at L / v, here as the exact homogeneous solution)."""
    L, EI, m = structure["span"], structure["E"] * structure["I"], structure["mass"]
    n = np.arange(1, n_terms + 1)[:, None]
    wn = (n * np.pi / L) ** 2 * np.sqrt(EI / m)
    W = np.pi * speed / L
    out = np.zeros_like(t)
    for F, t0 in forces:
        s = t - t0
        on = (s >= 0) & (s <= L / speed)
        amp = 2 * F / (m * L) * np.sin(n * np.pi / 2) / (wn**2 - (n * W) ** 2)
        q = amp * (np.sin(n * W * s) - n * W / wn * np.sin(wn * s))  # modal deflection
        T = L / speed  # after leaving: free vibration from the state at T
        qT = amp * (np.sin(n * W * T) - n * W / wn * np.sin(wn * T))
        qdT = amp * (n * W * np.cos(n * W * T) - n * W * np.cos(wn * T))
        free = qT * np.cos(wn * (s - T)) + qdT / wn * np.sin(wn * (s - T))
        out += np.where(on, q.sum(axis=0), 0.0) + np.where(s > T, free.sum(axis=0), 0.0)
    return out


LONG_ROW = {"type": "moving_force", "force": 1.0e5, "count": 6, "spacing": 8.0}  # 40 m > 25 m


@pytest.mark.parametrize(
    "entry, approach",
    [(None, None), (LONG_ROW, 0.0)],
    ids=["two_forces", "a row longer than the span with no approach"],
)
def test_moving_forces_through_the_pipeline_are_frybas_series(config, entry, approach):
    """The config entry ``two_forces`` (type moving_force: two 100 kN forces 4 m apart) on
    the contract's undamped simple span at 100 km/h, the pipeline's path, against Fryba's
    series for each force superposed (60 exact terms; the free vibration after each leaves):
    measured on the FE basis to 150 Hz with the config's truncation at dt = 1e-4 s, the peak
    -1.1e-6 off and the whole history within 2.5e-5 of the peak; asserted at 1e-4 and 3e-4
    (the dt error of the basis' top modes). The carrier body never moves and the contact
    forces stay the loads. The edge: six forces over 40 m, longer than the span, the nose
    starting at the span's end (``simulation.approach`` 0), forces entering while others
    leave: measured +5.3e-6 on the peak and 1.8e-5 over the history, the same tolerances."""
    from maglev_bridge.interaction.runner import run_case
    from maglev_bridge.pipeline.cases import case_sections, expand
    from maglev_bridge.structure.bridge import model_basis

    c = contracts.load(YANG_YAU)
    span = contracts.span_config(config, c["structure"])
    span["bridge"]["damping"]["zeta"] = 0.0
    if entry is not None:
        span["vehicles"] = span["vehicles"] | {"two_forces": entry}
        span["simulation"] = span["simulation"] | {"approach": approach}
    case = {"model": "contract", "speed_kmh": 100.0, "vehicle": "two_forces"}
    variants, _ = expand(span | {"studies": {}, "cases": {"contract_100": case}})
    sections = case_sections(span, variants, case)
    sections["simulation"] = sections["simulation"] | {"dt": 1e-4}
    basis = model_basis(span, "contract", span["modal"]["f_max"], 1.0)
    h, _ = run_case(basis, case, sections, "contract_100")
    entry, v = span["vehicles"]["two_forces"], 100.0 / 3.6
    forces = [(entry["force"], j * entry["spacing"] / v) for j in range(entry["count"])]
    t = h.x_nose / v  # the first force at x = 0 at t = 0
    exact = fryba_series(c["structure"], forces, v, t)
    peak_error = h.bridge_disp.max() / exact.max() - 1
    history_error = np.abs(h.bridge_disp - exact).max() / exact.max()
    assert abs(peak_error) < 1e-4 and history_error < 3e-4, (peak_error, history_error)
    assert np.abs(h.body_acc).max() == 0.0 and np.all(h.force == entry["force"])


def test_the_schema_knows_exactly_the_registrys_vehicle_types():
    """The config schema's ``vehicles.*.type`` enum and its per-type branches are the types
    ``vehicle.registry`` builds (named in both: this keeps them one list)."""
    from maglev_bridge.pipeline.config import load_schema
    from maglev_bridge.vehicle.registry import TYPES

    entry = load_schema()["properties"]["vehicles"]["additionalProperties"]
    assert tuple(entry["properties"]["type"]["enum"]) == TYPES
    branches = [b["if"]["properties"]["type"]["const"] for b in entry["allOf"]]
    assert tuple(branches) == TYPES


def test_vehicle_layouts_at_their_edges(config):
    """One moving force (``count`` left at 1) is a single point at the nose, of zero length;
    two contacts exactly ``simulation.shape_step`` apart are accepted (the refusal starts
    below the step, ``test_guards``)."""
    from maglev_bridge.pipeline import validate as validation
    from maglev_bridge.vehicle.registry import moving_force

    train, law = moving_force({"force": 1e5})
    assert train.point_x(3.0).tolist() == [3.0] and train.length == 0.0 and law.f0 == 1e5
    step = config["simulation"]["shape_step"]
    car = {"type": "sprung_mass", "mass": 5750.0, "stiffness": 1.0e6, "damping": 0.0,
           "axle_spacing": step, "pitch_inertia": 1000.0}  # fmt: skip
    validation.validate(config | {"vehicles": config["vehicles"] | {"car": car}})


def direct_fe_sprung_mass(mesh, damping, vehicle, x_of_t, dt, n_steps, line="rail_0"):
    """An independent reference: a single-contact sprung mass (``vehicle``: mass m, spring k,
    no dashpot) riding the node line ``line`` of the full FE mesh (every free DOF, no modal
    truncation), Rayleigh damping C = a M + b K at ``damping``'s ratio and anchors (eq. 8a),
    both integrated by Newmark's average acceleration and the contact force iterated to
    convergence each step. The contact sees the line's cubic Hermite deflection and loads it
    with the consistent nodal forces; off the line it rides rigid ground. The mass starts at
    rest in static equilibrium, the structure undeflected. Returns (mid-span girder deflection
    downward [m], the mass's acceleration upward [m/s^2], contact force [N]) per step."""
    import scipy.sparse.linalg as sla

    from maglev_bridge.structure.assembly import assemble, free_dofs, reduce
    from maglev_bridge.structure.elements import UZ

    K, M = assemble(mesh)
    free = free_dofs(mesh)
    K, M = reduce(K, free).tocsc(), reduce(M, free).tocsc()
    wi, wk = 2 * np.pi * np.asarray(damping["f_pair"], float)
    a_m, b_k = 2 * damping["zeta"] * wi * wk / (wi + wk), 2 * damping["zeta"] / (wi + wk)
    C = (a_m * M + b_k * K).tocsc()
    solve = sla.splu((K + 2 / dt * C + 4 / dt**2 * M).tocsc()).solve
    where = np.full(mesh.n_dof, -1)
    where[free] = np.arange(len(free))
    nodes = mesh.node_sets[line]
    xn = mesh.nodes[nodes, 0]
    girder = mesh.node_sets["girder_0"]
    mid = where[6 * girder[np.argmin(np.abs(mesh.nodes[girder, 0] - 12.5))] + UZ]

    def hermite(x):
        """(free-DOF indices, weights) of the upward deflection at x (the load's transpose)."""
        if not xn[0] <= x <= xn[-1]:
            return np.zeros(0, int), np.zeros(0)
        e = min(np.searchsorted(xn, x, side="right") - 1, len(xn) - 2)
        h = xn[e + 1] - xn[e]
        s = (x - xn[e]) / h
        dofs = where[
            [6 * nodes[e] + UZ, 6 * nodes[e + 1] + UZ, 6 * nodes[e] + 4, 6 * nodes[e + 1] + 4]
        ]
        w = np.array([1 - 3 * s**2 + 2 * s**3, 3 * s**2 - 2 * s**3,
                      -h * (s - 2 * s**2 + s**3), -h * (s**3 - s**2)])  # fmt: skip
        keep = dofs >= 0
        return dofs[keep], w[keep]

    m, k = vehicle["mass"], vehicle["stiffness"]
    f0 = m * G_ACC
    u, v, a = (np.zeros(len(free)) for _ in range(3))
    z = zd = zdd = 0.0
    f = f0
    out = np.zeros((3, n_steps))
    for n in range(n_steps):
        dofs, w = hermite(x_of_t((n + 1) * dt))
        rhs_hist = M @ (4 / dt**2 * u + 4 / dt * v + a) + C @ (2 / dt * u + v)
        z_pred = z + dt * zd + dt**2 / 4 * zdd
        for _ in range(50):
            F = np.zeros(len(free))
            F[dofs] -= f * w  # downward on the structure (uz up)
            u1 = solve(F + rhs_hist)
            w_up = float(w @ u1[dofs]) if len(dofs) else 0.0
            zdd1 = k / m * (w_up - z_pred) / (1 + k * dt**2 / (4 * m))
            z1 = z_pred + dt**2 / 4 * zdd1
            f_new = f0 + k * (w_up - z1)
            if abs(f_new - f) < 1e-10 * f0:
                f = f_new
                break
            f = f_new
        a1 = 4 / dt**2 * (u1 - u) - 4 / dt * v - a
        v, u, a = v + dt / 2 * (a + a1), u1, a1
        zd, z, zdd = zd + dt / 2 * (zdd + zdd1), z1, zdd1
        out[:, n] = -u[mid], zdd, f
    return out


def test_a_sprung_mass_on_model_a_is_the_direct_fe_integration(config, bases):
    """The config's ``yang_yau`` sprung mass at 100 km/h over model A with the config's
    damping, run by the pipeline's path (the 150 Hz basis with the configured pseudo-modes,
    the shape table, the kernel's iterated Newmark), against ``direct_fe_sprung_mass`` on
    every free DOF of the same mesh at the same dt: the peak mid-span girder deflection, the
    mass's peak acceleration and the contact-force range on the structure. Measured -1.1e-3,
    -3.0e-4 and -2.8e-4 (the modes above the basis); asserted at 3e-3 (the issue's target:
    1 %)."""
    from maglev_bridge.interaction.runner import run_case
    from maglev_bridge.pipeline.cases import case_sections, expand
    from maglev_bridge.structure.bridge import build_mesh

    vehicle = config["vehicles"]["yang_yau"]
    case = {"model": "A", "speed_kmh": 100.0, "vehicle": "yang_yau"}
    variants, _ = expand(config | {"studies": {}, "sweeps": {}, "cases": {"A_yy": case}})
    sections = case_sections(config, variants, case)
    sections["simulation"] = sections["simulation"] | {"free_vibration": 0.2, "output_stride": 1}
    h, _ = run_case(bases["A"], case, sections, "A_yy")
    dt, v = float(h.t[1] - h.t[0]), 100.0 / 3.6
    x0 = float(h.x_nose[0])
    ref = direct_fe_sprung_mass(build_mesh(config, "A"), config["bridge"]["damping"], vehicle,
                                lambda t: x0 + v * t, dt, len(h.t) - 1)  # fmt: skip
    on = (h.x_nose[1:] >= 0.6) & (h.x_nose[1:] <= 24.6)
    ours = {"defl": h.bridge_disp[1:].max(), "acc": np.abs(h.body_acc[0, 1:][on]).max(),
            "force": np.ptp(h.force[0, 1:][on])}  # fmt: skip
    fe = {"defl": ref[0].max(), "acc": np.abs(ref[1][on]).max(), "force": np.ptp(ref[2][on])}
    for key in ours:
        assert ours[key] == pytest.approx(fe[key], rel=3e-3), key


def test_an_unsprung_mass_gives_the_two_degree_of_freedom_frequencies(config):
    """A sprung mass m_s on its suspension k_s over an unsprung mass m_u on a contact spring
    k_c, on a rigid guideway: the coupled system's undamped frequencies are the roots of
    m_s m_u w^4 - (m_s (k_s + k_c) + m_u k_s) w^2 + k_s k_c = 0 (to round-off), the recorded
    DOFs are the body's and the first unsprung mass's, and each contact carries the whole
    weight of its share."""
    from maglev_bridge.interaction.stability import state_matrix
    from maglev_bridge.vehicle.registry import sprung_mass

    ms, ks, mu, kc = 5750.0, 1.595e6, 600.0, 2.0e8
    train, law = sprung_mass({"mass": ms, "stiffness": ks, "damping": 0.0,
                              "unsprung_mass": mu, "contact_stiffness": kc})  # fmt: skip
    lam = np.linalg.eigvals(state_matrix(train, law))
    found = np.sort(np.abs(lam[lam.imag > 0]))
    b, c = ms * (ks + kc) + mu * ks, ks * kc
    roots = np.sort(
        np.sqrt((b + np.array([-1, 1]) * np.sqrt(b**2 - 4 * ms * mu * c)) / (2 * ms * mu))
    )
    assert found == pytest.approx(roots, rel=1e-9)
    assert train.dofs == ("z", "z_u1") and train.recorded == ("z", "z_u1")
    assert law.f0 == pytest.approx((ms + mu) * G_ACC)


def test_a_row_of_two_axle_bodies_crawling_over_model_b_gives_the_static_fe(config, bases):
    """Three two-axle sprung bodies (``count`` 3, 7 m apart, 4 m axles) each axle through an
    unsprung mass on a contact spring, at 2 m/s over model B by the pipeline's path: when the
    middle body's centre is over mid-span the girder deflection there is the static FE
    solution of the full mesh under the six axle loads (body share plus unsprung mass each),
    to 2e-3 as the single car's crawl over model A."""
    from maglev_bridge.structure.bridge import build_mesh
    from maglev_bridge.structure.static import point_loads

    row = {"type": "sprung_mass", "mass": 5750.0, "stiffness": 1.595e6, "damping": 5.0e4,
           "axle_spacing": 4.0, "pitch_inertia": 5750.0 * 1.5**2, "count": 3, "spacing": 7.0,
           "unsprung_mass": 600.0, "contact_stiffness": 2.0e8,
           "contact_damping": 1.0e4}  # fmt: skip
    h, meta = crawl(config, "row", row, "B", bases["B"])
    assert meta["stability"]["stable"]
    nose = 12.5 + 2.0 + 7.0  # the middle body's centre over mid-span
    axles = nose - np.array([0.0, 4.0, 7.0, 11.0, 14.0, 18.0])
    loads = np.full(6, (5750.0 / 2 + 600.0) * G_ACC)
    static = point_loads(build_mesh(config, "B"), "girder_0", axles, loads, 12.5)
    assert np.interp(nose, h.x_nose, h.bridge_disp) == pytest.approx(static["girder_0"], rel=2e-3)
