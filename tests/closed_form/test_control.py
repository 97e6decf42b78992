"""Gap control on a rigid guideway: closed-loop poles against derivations §7.4 and
hand formulas, and settling back to the rated gap after a disturbance."""

import numpy as np
import pytest

from maglev_bridge.interaction.stability import modal_frequencies, poles, state_matrix
from maglev_bridge.vehicle.magnet import force_constant, magnet_force, rated_current
from maglev_bridge.vehicle.train import build_train


def one_module(config, **changes):
    """One levitation module on a rigid guideway."""
    from maglev_bridge.vehicle.control import build_controller

    train = build_train(dict(config["train"], n_vehicles=1, modules_per_vehicle=1, **changes))
    return train, build_controller(
        config["electromagnet"], config["controller"], train.static_force
    )


@pytest.fixture(scope="module")
def module(config):
    return one_module(config)


def test_rated_current_holds_the_static_force(config, module):
    train, ctrl = module
    em = config["electromagnet"]
    k_m = force_constant(em["turns"], em["pole_area"], em["magnets_per_point"])
    assert magnet_force(ctrl.i0, em["c0"], k_m) == pytest.approx(train.static_force, rel=1e-12)
    assert rated_current(8093.25, 0.008, force_constant(360, 0.0196)) == pytest.approx(
        25.48, abs=0.01
    )  # per physical magnet, derivations §5


def test_closed_loop_poles_on_rigid_guideway(config):
    """With 0.70 m magnets (l_s of derivations §5's pole length): all poles in the left half
    plane; body bounce 1.69 Hz (zeta 0.15), frame bounce and pitch 9.24 / 9.67 Hz (zeta ~0.56),
    observer 50 Hz (zeta 0.7), the natural frequencies derivations §7.4 derives."""
    train, ctrl = one_module(config, l_s=0.7)
    A = state_matrix(train, ctrl)
    assert poles(A).max_real < 0
    f, zeta = modal_frequencies(A)
    assert f[:3] == pytest.approx([1.69, 9.24, 9.67], rel=0.01)
    assert zeta[:3] == pytest.approx([0.15, 0.555, 0.567], abs=0.01)
    assert f[3:] == pytest.approx(50.0, rel=1e-3)
    assert zeta[3:] == pytest.approx(0.7, rel=1e-3)


def test_body_bounce_is_air_spring_in_series_with_levitation(config, module):
    """Hand formula: car body on 2 K_b in series with 4 k_lev (derivations §5), frame mass
    neglected."""
    train, ctrl = module
    k = 1 / (1 / (2 * config["train"]["K_b"]) + 1 / (4 * ctrl.levitation_stiffness))
    hand = np.sqrt(k / config["train"]["M_cb"]) / (2 * np.pi)
    f, _ = modal_frequencies(state_matrix(train, ctrl))
    assert f[0] == pytest.approx(hand, rel=0.01)


def test_frame_modes_of_the_default_set_near_10hz(config, module):
    """Default l_s = 0.8 m: frame bounce ~ sqrt((4 k_lev + 2 K_b) / M_sb), frame pitch
    ~ sqrt((k_lev sum x_j^2 + 2 K_b d_s^2) / J_sb); both near 10 Hz (Fig. 16's low peak)."""
    train, ctrl = module
    t = config["train"]
    k = ctrl.levitation_stiffness
    bounce = np.sqrt((4 * k + 2 * t["K_b"]) / t["M_sb"]) / (2 * np.pi)
    pitch = np.sqrt(
        (k * np.sum(train.point_offsets**2) + 2 * t["K_b"] * t["d_s"] ** 2) / t["J_sb"]
    ) / (2 * np.pi)
    f, _ = modal_frequencies(state_matrix(train, ctrl))
    # the hand formulas hold the body still and drop the observer: within 5 %
    assert f[1] == pytest.approx(bounce, rel=0.05)
    assert f[2] == pytest.approx(pitch, rel=0.05)
    assert 8.0 < f[1] < f[2] < 12.0


def test_levitation_stiffness(module):
    """k_lev = (2 F0 / c0)(k_p c0 / i0 - 1) per force point = 1.21e6 N/m (derivations §7.4)."""
    _, ctrl = module
    assert ctrl.levitation_stiffness == pytest.approx(1.21e6, rel=0.01)


def test_train_settles_to_rated_gap_after_leaving(config, vehicle, tracks):
    """After the bridge, on the rigid guideway, every magnet returns to c0 and f0."""
    from maglev_bridge.interaction.coupling import simulate

    train, ctrl = vehicle
    sim = dict(config["simulation"], dt=5e-4, free_vibration=5.0)  # slowest pole: -1.6 1/s
    r = simulate(tracks["B"], train, ctrl, 100 / 3.6, sim, "settle")
    assert np.abs(r["gap"][:, -1] - ctrl.c0).max() < 1e-3 * np.abs(r["gap"] - ctrl.c0).max()
    assert r["force"][:, -1] == pytest.approx(train.static_force, rel=1e-6)
    assert r["current"][:, -1] == pytest.approx(ctrl.i0, rel=1e-5)


def test_compiled_current_and_force_laws_give_the_linearised_gains(module):
    """The laws the coupled loop calls (control.coil_current, magnet.magnet_force), differenced
    at the operating point, give the hand linearisation df/dc = (2 F0 / i0) kp - 2 F0 / c0 and
    df/dv_hat = (2 F0 / i0) kv (Controller.force_gains)."""
    from maglev_bridge.vehicle.control import coil_current

    _, ctrl = module
    c = ctrl

    def force(gap, v_hat):
        i = coil_current(gap, v_hat, 0.0, 0.0, c.i0, c.kp, c.kv, c.ka, c.ki, c.c0)
        return magnet_force(i, gap, c.k_m)

    assert force(c.c0, 0.0) == pytest.approx(c.f0, rel=1e-12)
    h = 1e-7
    gains = c.force_gains()
    assert (force(c.c0 + h, 0.0) - force(c.c0 - h, 0.0)) / (2 * h) == pytest.approx(
        gains["gap"], rel=1e-6
    )
    assert (force(c.c0, h) - force(c.c0, -h)) / (2 * h) == pytest.approx(gains["v_hat"], rel=1e-6)


@pytest.mark.parametrize("f", [5.0, 50.0])
def test_compiled_observer_step_follows_eq5(module, f):
    """The trapezoidal observer step the loop calls (observer_free / observer_update), driven by
    a gap c = sin(w t) with no acceleration, settles to the closed form of eq. (5):
    V_hat / C = h2 i w / (h2 - w^2 + i h1 w), to the bilinear map's (w dt)^2 / 12."""
    from maglev_bridge.vehicle.control import observer_free, observer_update

    _, ctrl = module
    dt, w = 1.25e-4, 2 * np.pi * f
    P, Q = ctrl.observer_step(dt)
    t = np.arange(int(2.0 / dt)) * dt
    gap = np.sin(w * t)
    c_hat, v_hat = 0.0, 0.0
    v = np.empty_like(t)
    for n in range(1, len(t)):
        c_free, v_free = observer_free(P, Q, c_hat, v_hat, gap[n - 1], 0.0)
        c_hat = observer_update(Q[0], c_free, gap[n], 0.0)
        v_hat = observer_update(Q[1], v_free, gap[n], 0.0)
        v[n] = v_hat
    exact = ctrl.h2 * 1j * w / (ctrl.h2 - w**2 + 1j * ctrl.h1 * w)
    late = t > 1.0  # the observer's transient (50 Hz, zeta 0.7) has died out
    fitted = np.linalg.lstsq(
        np.column_stack([np.sin(w * t[late]), np.cos(w * t[late])]), v[late], rcond=None
    )[0]
    assert complex(fitted[0], fitted[1]) == pytest.approx(exact, rel=(w * dt) ** 2 / 12 + 1e-4)


def test_the_gap_gain_keeps_a_positive_current_over_the_gap_limits(config, module):
    """kp's upper bound i0 / (c0 - gap_min) is where eq. (3)'s gap term reaches zero current at
    the lowest gap a run accepts; refused just above it, accepted at it, with the reversal gap."""
    from dataclasses import replace

    from maglev_bridge.errors import ParameterError
    from maglev_bridge.vehicle.control import check_authority, coil_current

    _, ctrl = module
    gap_min = config["simulation"]["gap_limits"][0]
    low, high = ctrl.kp_range(gap_min)
    assert low == pytest.approx(ctrl.i0 / ctrl.c0, rel=1e-12)
    at = replace(ctrl, kp=high)
    assert coil_current(gap_min, 0.0, 0.0, 0.0, at.i0, at.kp, 0.0, 0.0, 0.0, at.c0) == (
        pytest.approx(0.0, abs=1e-12 * at.i0)
    )
    check_authority(at, gap_min)  # zero current at the lowest accepted gap: allowed
    check_authority(ctrl, gap_min)  # the default gains
    over = replace(ctrl, kp=high * (1 + 1e-9))
    with pytest.raises(ParameterError, match=r"reverses the coil current at a gap of 2 mm"):
        check_authority(over, gap_min)
    stiff = replace(ctrl, kp=1.0e6)
    reversal = ctrl.c0 - ctrl.i0 / 1.0e6
    with pytest.raises(ParameterError, match=rf"gap of {reversal * 1e3:.3g} mm") as e:
        check_authority(stiff, gap_min)
    assert e.value.key == "controller.kp"
    assert ctrl.kp_range(ctrl.c0)[1] == float("inf")  # c0 at gap_min: refused on its own key
    with pytest.raises(ParameterError, match=r"leaves no gap gain") as e:  # an empty range
        check_authority(ctrl, 0.0)
    assert e.value.key == "simulation.gap_limits"


def test_the_linear_poles_give_no_upper_bound_on_the_gap_gain(config, module):
    """derivations §7.4: on a rigid guideway the poles stay stable as kp grows (here 240x the
    default, 1e6 A/m), only less damped: the upper bound is the magnet law's, not the poles'."""
    from dataclasses import replace

    from maglev_bridge.interaction.stability import coupled_poles

    train, ctrl = module
    default = coupled_poles(train, ctrl)
    stiff = coupled_poles(train, replace(ctrl, kp=1.0e6))
    assert default.stable and stiff.stable
    assert stiff.zeta < default.zeta
