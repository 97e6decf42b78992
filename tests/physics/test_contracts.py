"""The field's benchmarks as contracts (tests/contracts/*.yaml): each run through the project's
FE basis and coupled loop, every reference quantity within its tolerance."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from maglev_bridge.analysis import contracts
from maglev_bridge.errors import ParameterError

CONTRACTS = sorted((Path(__file__).parents[1] / "contracts").glob("*.yaml"))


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
    c = yaml.safe_load(CONTRACTS[0].read_text())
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
    """The Yang & Yau span under a two-axle car (4 m axles, radius of gyration 1.5 m, dashpots
    of 5e4 N s/m: the heave mode 12 % damped): the coupled loop on the FE basis to 500 Hz
    (with the static correction) against ``sine_series_reference``, which shares no code with
    it. Each history's largest and smallest value within ``TWO_AXLE_TOLERANCE`` of the
    reference history's largest magnitude. The pitch acceleration steps where an axle's
    dashpot meets the slope of the loaded span (c v w'(0)); its extremes converge with the
    basis and dt: measured 0.96 % of its scale on the 150 Hz basis at dt = 1e-4 s, 0.44 % to
    500 Hz, 0.36 % to 500 Hz at 5e-5 s; the other histories agree to 0.12 %."""
    c = contracts.load(CONTRACTS[0])
    car = c["vehicle"] | {"axle_spacing": 4.0, "pitch_inertia": 5750.0 * 1.5**2,
                          "damping": 5.0e4}  # fmt: skip
    h = contracts.run(c | {"vehicle": car}, config, f_max=500.0)["history"]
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
