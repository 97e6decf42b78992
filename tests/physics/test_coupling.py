"""The coupled solver: crawl speed against the static FE solution, failures that stop a run,
and the time-step / mode-count convergence that fixes the default dt and cut-off."""

import copy

import numpy as np
import pytest

from maglev_bridge.analysis import signals
from maglev_bridge.interaction.coupling import SimulationError
from maglev_bridge.interaction.runner import run_case, run_sections
from maglev_bridge.structure.bridge import build_mesh, model_basis, model_sections
from maglev_bridge.structure.static import uniform_line_load


def uniform_load_deflection(config, model, line_load):
    """Static FE (full stiffness, no modal truncation) mid-span deflections under a uniform
    line load on track 0 over the loaded line's length."""
    mesh = build_mesh(config, model)
    line = "rail_0" if model == "A" else "girder_0"
    out = uniform_line_load(mesh, line, line_load, 12.5)  # the 25 m span's centre
    return {"girder": out["girder_0"], "rail": out.get("rail_0")}


def with_simulation(sections, **overrides):
    """The run's config sections with simulation keys overridden."""
    return sections | {"simulation": sections["simulation"] | overrides}


@pytest.mark.parametrize("model", ["A", "B"])
def test_crawl_speed_gives_the_static_deflection(config, bases, sections, vehicle, model):
    """At 2 m/s the 48 m train covering the span is a uniform load 4 f0 / pitch; the coupled
    mid-span deflections equal the static FE ones. Measured with the static correction: girder
    -0.005 to -0.009 %, rail -0.06 % (a trace of dynamics at 2 m/s). The quasi-static run takes
    dt = 2 ms, which the period-error guard (written for the dynamics) would refuse, so the
    guard is opened for it, and the static correction (the pseudo-modes' dynamics, to 400 Hz,
    is what 2 ms cannot resolve and a crawl does not excite)."""
    train, _ = vehicle
    guard = sections["simulation"]["dt_guard"] | {"period_error": 1.0}
    crawl = with_simulation(sections, dt=2e-3, free_vibration=0.0, dt_guard=guard)
    crawl = crawl | {"modal": {"truncation": "static"}}
    r, _ = run_case(bases[model], {"model": model, "speed_kmh": 7.2}, crawl, f"crawl_{model}")
    static = uniform_load_deflection(config, model, 4 * train.static_force / train.module_pitch)
    assert r["bridge_disp"].max() == pytest.approx(static["girder"], rel=3e-3)
    if model == "A":
        assert r["rail_disp"].max() == pytest.approx(static["rail"], rel=3e-3)


def test_another_ems_train_entry_crawls_to_its_own_static_deflection(config, bases):
    """The config entry ``beijing_s1`` (type ems_modules: 6 cars, 3.0 m modules, 0.75 m
    magnets; no line of code of its own) through the pipeline's path on model B at 2 m/s: 30
    modules, a 90 m train, and the mid-span deflection of the uniform load 4 f0 / 3.0 m
    (static FE), 3.2 / 3.0 of the paper's train's."""
    from maglev_bridge.pipeline.cases import case_sections, expand
    from maglev_bridge.vehicle import registry

    case = {"model": "B", "speed_kmh": 7.2, "vehicle": "beijing_s1"}
    variants, _ = expand(config | {"studies": {}, "cases": {"B_7.2": case}})
    s1 = case_sections(config, variants, case)
    train, _ = registry.build(s1)
    assert (train.n_modules, train.length, train.n_points) == (30, pytest.approx(90.0), 120)
    guard = s1["simulation"]["dt_guard"] | {"period_error": 1.0}
    crawl = with_simulation(s1, dt=2e-3, free_vibration=0.0, dt_guard=guard)
    r, meta = run_case(bases["B"], case, crawl | {"modal": {"truncation": "static"}}, "B_s1")
    static = uniform_load_deflection(config, "B", 4 * train.static_force / 3.0)
    assert r["bridge_disp"].max() == pytest.approx(static["girder"], rel=3e-3)
    assert meta["train_length"] == pytest.approx(90.0) and meta["config"]["train"]["l_s"] == 0.75


def test_a_sprung_mass_on_model_b_runs_and_gives_the_same_metric_keys(config, bases, sections):
    """The config entry ``yang_yau`` (type sprung_mass) at 100 km/h on model B, the
    pipeline's path: its metrics are the EMS train's keys; its 'gap' is the spring's
    deflection d about 0 and its force f = W + k d at every step (no dashpot); undamped, it
    bounces on after leaving, and the metrics flag the force spectrum's cut record; its peak
    mid-span deflection is above the static one under its weight at mid-span (static FE)."""
    from maglev_bridge.analysis.metrics import run_metrics
    from maglev_bridge.pipeline.cases import case_sections, expand
    from maglev_bridge.structure.bridge import build_mesh
    from maglev_bridge.structure.static import point_loads
    from maglev_bridge.vehicle.train import G_ACC

    case = {"model": "B", "speed_kmh": 100.0, "vehicle": "yang_yau"}
    variants, _ = expand(config | {"studies": {}, "cases": {"B_100_yy": case}})
    h, meta = run_case(bases["B"], case, case_sections(config, variants, case), "B_100_yy")
    train, _ = run_case(bases["B"], {"model": "B", "speed_kmh": 100.0}, sections, "B_100")
    m = run_metrics(h.arrays(), meta, config["metrics"])
    ems = run_metrics(train.arrays(), _, config["metrics"])
    assert set(m) == set(ems)
    weight = config["vehicles"]["yang_yau"]["mass"] * G_ACC
    assert m["force_rated"] == pytest.approx(weight) and m["gap_rated"] == 0.0
    k = config["vehicles"]["yang_yau"]["stiffness"]  # undamped: f = W + k d at every step
    assert np.abs(h.force[0] - weight - k * h.gap[0]).max() < 1e-6 * weight
    assert "force_end_share" in m["end_share_warnings"]  # it bounces on after leaving
    static = point_loads(build_mesh(config, "B"), "girder_0", np.array([12.5]), [weight], 12.5)
    assert static["girder_0"] < m["bridge_defl_max"] < 1.5 * static["girder_0"]


def test_iteration_limit_stops_the_run_naming_the_case(bases, sections):
    one = with_simulation(sections, max_iterations=1)
    with pytest.raises(SimulationError, match=r"case A_test: force iteration did not converge"):
        run_case(bases["A"], {"model": "A", "speed_kmh": 100.0}, one, "A_test")


def test_a_gap_gain_that_reverses_the_current_is_refused_before_the_run(bases, sections):
    """kp = 1e6 A/m: stable rigid-guideway poles, but eq. (3) reverses the current 0.03 mm
    below c0; the run is refused naming controller.kp before any step (without the check it
    stops where the first module meets the structure, force iteration diverging)."""
    from maglev_bridge.errors import ParameterError

    stiff = copy.deepcopy(sections)
    stiff["controller"]["kp"] = 1.0e6
    with pytest.raises(ParameterError, match=r"1e\+06 A/m reverses the coil current") as e:
        run_case(bases["B"], {"model": "B", "speed_kmh": 100.0}, stiff, "B_stiff")
    assert e.value.key == "controller.kp"
    with pytest.MonkeyPatch.context() as mp:  # the run the check refuses does fail
        mp.setattr("maglev_bridge.interaction.runner.check_authority", lambda *a: None)
        with pytest.raises(SimulationError, match=r"force iteration did not converge"):
            run_case(bases["B"], {"model": "B", "speed_kmh": 100.0}, stiff, "B_stiff")


def test_gap_leaving_its_limits_stops_the_run(bases, sections):
    narrow = with_simulation(sections, gap_limits=[0.00799, 0.00801])
    with pytest.raises(SimulationError, match=r"case B_test: gap left \[8.0, 8.0\] mm"):
        run_case(bases["B"], {"model": "B", "speed_kmh": 100.0}, narrow, "B_test")


def test_unstable_coupled_system_is_refused(tmp_path, config):
    """Rayleigh 0.5 % lets the observer's phase lag above 50 Hz undamp the F-rail/magnet mode
    near 70 Hz (derivations §10): the stage says so and writes nothing."""
    from maglev_bridge.pipeline.modal import modal_stage
    from maglev_bridge.pipeline.simulate import simulate_stage

    bridge = copy.deepcopy(config["bridge"])
    bridge["damping"]["zeta"] = 0.005
    out = tmp_path / "A_unstable.npz"
    modal_npz = tmp_path / "A.npz"
    sections = model_sections(config | {"bridge": bridge}, "A")
    modal_stage(sections, config["modal"], "A", modal_npz, tmp_path / "modes.csv")
    with pytest.raises(
        SimulationError, match="case A_unstable: the linearised coupled system is unstable"
    ):
        simulate_stage(
            "A_unstable",
            {"model": "A", "speed_kmh": 100.0},
            modal_npz,
            run_sections(config) | {"bridge": bridge},
            out,
        )
    assert not out.exists()


def peak_80hz(r):
    dt = r["t"][1] - r["t"][0]
    return {
        k: np.abs(signals.lowpass(r[k], dt, 80.0)).max()
        for k in ("bridge_acc", "rail_acc")
        if k in r
    }


@pytest.fixture(scope="module")
def reference_runs(default_runs):
    return {m: peak_80hz(r) for m, r in default_runs.items()}


@pytest.mark.parametrize("model", ["A", "B"])
def test_default_time_step_is_converged(config, bases, sections, reference_runs, model):
    """Halving dt moves the peak 80 Hz-filtered mid-span accelerations by < 2 %."""
    half = with_simulation(sections, dt=config["simulation"]["dt"] / 2)
    fine = peak_80hz(run_case(bases[model], config["cases"][f"{model}_100"], half, model)[0])
    for key, value in fine.items():
        assert reference_runs[model][key] == pytest.approx(value, rel=0.02), key


REFERENCE_F_MAX = 500.0  # Hz: the reference basis of the cut-off tests
CUTOFF_ROWS = (
    "bridge_acc80_max", "rail_acc80_max", "force_std", "force_low_amp", "force_local_amp"
)  # fmt: skip


def cutoff_values(basis, case, sections, truncation, name, metrics_cfg):
    """The 80 Hz peaks and the force rows' metrics of a run with ``truncation``; the dt guard's
    period error is opened to 5 % for a 500 Hz basis (its modes above ~300 Hz are not resolved
    by dt = 1.25e-4 s to 1 %, but they follow the < 100 Hz forces quasi-statically: with and
    without the static correction the 500 Hz runs agree to 0.1 % on the default set)."""
    from maglev_bridge.analysis.metrics import run_metrics

    sim = sections["simulation"]
    if basis["freq"].max() > 300.0:
        sim = sim | {"dt_guard": sim["dt_guard"] | {"period_error": 0.05}}
    modal = {"truncation": truncation}
    if truncation == "augmented":
        modal["augmented_f_max"] = sections["modal"]["augmented_f_max"]
    run_with = sections | {"modal": modal, "simulation": sim}
    run, meta = run_case(basis, case, run_with, name)
    m = run_metrics(run, meta, metrics_cfg)
    return {k: m[k] for k in CUTOFF_ROWS if k in m and np.isfinite(m[k])}


@pytest.fixture(scope="module")
def wide_bases(config):
    """The default models' bases to the reference cut-off."""
    share = config["modal"]["local_energy_share"]
    return {m: model_basis(config, m, REFERENCE_F_MAX, share) for m in "AB"}


IDENTIFIED_A_STATIC = pytest.mark.xfail(
    strict=True,
    reason="the identified set's point loads (eq. 7 as printed) on the F-rail drive its modes "
    "between 150 and 400 Hz dynamically, which no static correction supplies: 150 Hz + static "
    "against 500 Hz + static, rail 80 Hz +1.9 % (1.227 vs 1.204 m/s^2), force std -2.1 % "
    "(123.1 vs 125.7 N), bridge 80 Hz +1.2 % (0.1315 vs 0.1300); the augmentation (the test's "
    "'augmented' cases) supplies them (README 'Modal truncation').",
)


@pytest.mark.parametrize(
    "which, model, truncation",
    [("default", "A", "static"), ("default", "B", "static"),
     pytest.param("identified", "A", "static", marks=IDENTIFIED_A_STATIC),
     ("identified", "B", "static"),
     ("default", "A", "augmented"), ("default", "B", "augmented"),
     ("identified", "A", "augmented"), ("identified", "B", "augmented")],
)  # fmt: skip
def test_truncation_correction_converges_the_cut_off(config, bases, wide_bases, identified_bases,
                                                     which, model, truncation):  # fmt: skip
    """A 150 Hz basis with the correction of the modes left out, static (residual flexibility)
    or augmented (and pseudo-modes below ``modal.augmented_f_max`` with their own inertia), is
    within 1 % of the 500 Hz basis with the static correction, on the 80 Hz peaks and on the
    force metrics the force rows read (std, the 1.7 Hz and 55-75 Hz peak amplitudes); measured
    with the augmentation on the identified model A: bridge +0.8 %, rail +0.3 %, force std
    +0.05 %. The reference keeps the correction because a point load on the Timoshenko girder
    (identified B) has a local shear deflection that moves with it, which modes to 500 Hz
    alone miss: without the correction the 500 Hz run is 2.0 % lower there (0.0293 vs 0.0299
    m/s^2), with it 150, 250 and 500 Hz agree to 0.1 %."""
    sections, case = identified_case(config, model) if which == "identified" else (
        run_sections(config), {"model": model, "speed_kmh": 100.0})  # fmt: skip
    low, high = (identified_bases[config["modal"]["f_max"]], identified_bases[REFERENCE_F_MAX]) \
        if which == "identified" else (bases, wide_bases)  # fmt: skip
    metrics_cfg = config["metrics"]
    ours = cutoff_values(low[model], case, sections, truncation, f"150 Hz {truncation}",
                         metrics_cfg)  # fmt: skip
    ref = cutoff_values(high[model], case, sections, "static", "500 Hz static", metrics_cfg)
    for key, value in ref.items():
        assert ours[key] == pytest.approx(value, rel=0.01), key


@pytest.mark.parametrize("model", ["A", "B"])
def test_reference_basis_needs_no_correction_for_spread_loads(config, wide_bases, model):
    """With the default (spread) loads the 500 Hz reference is converged on its own: with and
    without the static correction it agrees within the same 1 % on every row above (measured:
    80 Hz peaks 0.1 %, the small 55-75 Hz force peak of model B 0.5 %)."""
    case, sections = {"model": model, "speed_kmh": 100.0}, run_sections(config)
    metrics_cfg = config["metrics"]
    with_it = cutoff_values(wide_bases[model], case, sections, "static", "static", metrics_cfg)
    without = cutoff_values(wide_bases[model], case, sections, "none", "none", metrics_cfg)
    for key, value in with_it.items():
        assert without[key] == pytest.approx(value, rel=0.01), key


def test_without_the_correction_the_cut_off_is_not_converged(config, bases, wide_bases):
    """The test above can fail: without the correction the default rail 80 Hz peak at 150 Hz is
    4 % below the 500 Hz one (measured 0.417 vs 0.435 m/s^2)."""
    case = {"model": "A", "speed_kmh": 100.0}
    sections = run_sections(config)
    ours = cutoff_values(bases["A"], case, sections, "none", "150", config["metrics"])
    ref = cutoff_values(wide_bases["A"], case, sections, "none", "500", config["metrics"])
    assert ours["rail_acc80_max"] / ref["rail_acc80_max"] - 1 == pytest.approx(-0.040, abs=0.005)


def identified_config(config):
    """The config with the identified set applied (its section properties included)."""
    from maglev_bridge.analysis import identification as ident

    spec = ident.unknowns(config["identification"]["unknowns"])
    return ident.apply(config, config["identification"]["identified"], spec)


def identified_case(config, model):
    """(sections, case) of the paper's run of ``model`` on the identified set."""
    return run_sections(identified_config(config)), {"model": model, "speed_kmh": 100.0}


@pytest.fixture(scope="module")
def identified_bases(config):
    """The identified models' bases (variants A_id / B_id) at the config's and the reference
    cut-off: the identified set includes section properties (the Timoshenko shares)."""
    cfg, share = identified_config(config), config["modal"]["local_energy_share"]
    return {
        f_max: {m: model_basis(cfg, m, f_max, share) for m in "AB"}
        for f_max in (config["modal"]["f_max"], REFERENCE_F_MAX)
    }


@pytest.fixture(scope="module")
def identified_reference(config, identified_bases):
    from maglev_bridge.interaction.runner import run_case

    basis = identified_bases[config["modal"]["f_max"]]
    return {
        m: peak_80hz(run_case(basis[m], *identified_case(config, m)[::-1], "ref")[0]) for m in "AB"
    }


@pytest.mark.parametrize("model", ["A", "B"])
def test_identified_set_time_step_is_converged(config, identified_bases, identified_reference,
                                               model):  # fmt: skip
    """The identified set (point loads, fastener dashpots): halving dt moves the 80 Hz peaks
    by < 2 %."""
    from maglev_bridge.interaction.runner import run_case

    sections, case = identified_case(config, model)
    fine = dict(
        sections, simulation=dict(sections["simulation"], dt=sections["simulation"]["dt"] / 2)
    )
    basis = identified_bases[config["modal"]["f_max"]][model]
    halved = peak_80hz(run_case(basis, case, fine, "half dt")[0])
    for key, value in identified_reference[model].items():
        assert value == pytest.approx(halved[key], rel=0.02), key


@pytest.mark.parametrize("model", ["A", "B"])
def test_stability_of_the_modules_on_the_structure_is_that_of_the_whole_train(
    tracks, vehicle, model
):
    """Modules off the structure are decoupled (their shape rows are zero): solving the modules
    on it with the modes, and one module on a rigid guideway for the rest, gives the same
    least-damped pole and largest real part as the full state matrix, and every eigenvalue of
    the full matrix is one of the two sets'."""
    from maglev_bridge.interaction.stability import coupled_poles, poles, state_matrix

    train, ctrl = vehicle
    track = tracks[model]
    P = track.shapes_at(train.point_x(track.length / 2 + train.length / 2))
    assert np.any(~np.any(P.reshape(train.n_modules, -1) != 0, axis=1))  # some modules are off
    full = poles(state_matrix(train, ctrl, P, track.omega, track.damping))
    split = coupled_poles(train, ctrl, P, track.omega, track.damping)
    assert split.freq == pytest.approx(full.freq, rel=1e-10)
    assert split.zeta == pytest.approx(full.zeta, rel=1e-10)
    assert split.max_real == pytest.approx(full.max_real, rel=1e-10)
    gap = np.abs(full.eigenvalues[:, None] - split.eigenvalues[None, :]).min(axis=1)
    assert gap.max() < 1e-8 * np.abs(full.eigenvalues).max()


@pytest.mark.parametrize("where", ["rigid guideway", "train before the span", "train on it"])
def test_coupled_poles_at_the_ends(tracks, vehicle, where):
    """At the ends of the split: no shapes (a rigid guideway), every module off the structure
    (the train before the span: modes and modules decouple), every module on it (a train
    shortened to the modules that fit on the span); against the full state matrix."""
    from dataclasses import replace

    from maglev_bridge.interaction.stability import coupled_poles, poles, state_matrix

    train, ctrl = vehicle
    track = tracks["A"]
    if where == "rigid guideway":
        full, split = poles(state_matrix(train, ctrl)), coupled_poles(train, ctrl)
    else:
        if where == "train on it":
            train = replace(train, module_offsets=train.module_offsets[:6])  # 19.2 m of 25 m
        nose = -1.0 if where == "train before the span" else track.length - 2.0
        P = track.shapes_at(train.point_x(nose))
        on = np.any(P.reshape(train.n_modules, -1) != 0, axis=1)
        assert on.all() if where == "train on it" else not on.any()
        full = poles(state_matrix(train, ctrl, P, track.omega, track.damping))
        split = coupled_poles(train, ctrl, P, track.omega, track.damping)
    assert split.freq == pytest.approx(full.freq, rel=1e-10)
    assert split.zeta == pytest.approx(full.zeta, rel=1e-10)
    assert split.max_real == pytest.approx(full.max_real, rel=1e-10)


def test_a_case_that_selects_its_modes_runs_without_the_correction(config, bases, sections):
    """Fig. 16's cases keep the global modes and one local mode: a modal decomposition, which
    the static correction would undo above the cut-off (relative to the kept modes it would
    bring back the F-rail's local flexibility several-fold; relative to all modes below the
    cut-off it would still add the rail's local modes above it), so such a case runs with
    ``truncation: none`` and says so in its meta; the full case keeps the correction."""
    from maglev_bridge.interaction.runner import case_modes
    from maglev_bridge.structure.track import modal_track

    basis = bases["A"]
    case = {"model": "A", "speed_kmh": 100.0, "local_wavelengths": [7.2]}
    short = with_simulation(sections, free_vibration=0.0, approach=0.5)
    _, meta = run_case(basis, case, short, "A_100_L7.2")
    assert meta["truncation"] == "none" and meta["residual_shapes"] == meta["pseudo_modes"] == 0
    assert sections["modal"]["truncation"] == config["modal"]["truncation"] != "none"
    kept, below = case_modes(basis, case), np.arange(len(basis["freq"]))
    assert len(kept) < len(below)
    args = (config["bridge"]["damping"], config["train"]["l_s"], 0.01, "spread")
    full = modal_track(basis, below, *args, truncation="static")
    wrong = modal_track(basis, kept, *args, truncation="static")
    x = np.linspace(1.0, 24.0, 47)
    assert wrong.residual_output("rail", x).max() > 3 * full.residual_output("rail", x).max()


def test_a_run_logs_its_progress_every_10_percent_with_rate_and_eta(caplog, bases, sections):
    """Logs have no progress bar: one line per 10 % of the steps, with the rate and the time
    left (0 s at 100 %)."""
    import logging
    import re

    from maglev_bridge.interaction.runner import run_case

    with caplog.at_level(logging.INFO, logger="maglev_bridge"):
        run_case(bases["B"], {"model": "B", "speed_kmh": 100.0}, sections, "B_progress")
    lines = [r.getMessage() for r in caplog.records if " steps/s, ETA " in r.getMessage()]
    shares = [int(re.search(r": (\d+) % ", line).group(1)) for line in lines]
    assert shares == list(range(10, 101, 10))
    assert lines[-1].endswith("ETA 0.0 s") and lines[0].startswith("B_progress: 10 % (t = ")


def test_a_system_without_an_oscillatory_pole_has_no_least_damped_oscillation():
    """An overdamped sprung mass on a rigid guideway (5750 kg, 1e3 N/m, 1e6 N s/m: two real
    poles near -k/c = -1e-3 and -c/m = -174 1/s): stable, frequency 0 and damping ratio 1
    (the guard crashed on it)."""
    from maglev_bridge.interaction.stability import coupled_poles
    from maglev_bridge.vehicle.registry import sprung_mass

    body = {"mass": 5750.0, "stiffness": 1e3, "damping": 1e6}
    p = coupled_poles(*sprung_mass(body))
    assert p.stable and (p.freq, p.zeta) == (0.0, 1.0)
    assert sorted(p.eigenvalues.real) == pytest.approx([-1e6 / 5750.0, -1e-3], rel=1e-3)


@pytest.mark.parametrize(
    "extra, says",
    [
        ([2e-14], "marginally stable: a pole at +2.0e-14 1/s, zero to round-off"),
        ([-3e-13], "marginally stable: a pole at -3.0e-13 1/s"),
        ([-1e-6], None),
        ([1e-13 + 2j * np.pi * 5.0, 1e-13 - 2j * np.pi * 5.0], None),
        ([7.1 + 2j * np.pi * 76.9, 7.1 - 2j * np.pi * 76.9],
         "unstable: a pole at 76.91 Hz grows at +7.1 1/s (least-damped oscillatory pole 76.91 Hz"),
        ([1e-3], "unstable: a real pole grows at +0.001 1/s"),
    ],
)  # fmt: skip
def test_a_refused_system_says_which_pole_and_whether_it_grows(extra, says):
    """A damped spectrum (two pairs, up to |lambda| = 630 1/s) plus one more pole: a real part
    within 1e-12 of the largest |lambda| is zero to round-off (the zero eigenvalue of a motion
    nothing restores), refused as "marginally stable" on either side of zero; -1e-6 1/s is
    stable; a growing
    pair is named by its frequency and growth rate (the undamped F-rail/magnet mode of
    ``bridge.damping.zeta: 0``, 76.9 Hz at +7.1 1/s); a slow real growth of 1e-3 1/s is
    unstable, not marginal."""
    from maglev_bridge.interaction.stability import poles_of

    pairs = [-2.0 + 2j * np.pi * 10.0, -5.0 + 2j * np.pi * 100.0]
    lam = np.array(pairs + [z.conjugate() for z in pairs] + extra, dtype=complex)
    p = poles_of(lam)
    if says is None:
        assert p.stable and not p.marginal
    else:
        assert not p.stable and says in p.verdict()


def test_a_record_cut_while_the_bridge_rings_is_flagged(config, bases, sections):
    """The spectra assume a record that ends at rest (``signals.end_share``). Model B at
    100 km/h: with no free vibration the bridge's share at the end is above the limit and
    flagged; it falls as the record grows (the 7.0 and 9.5 Hz modes beat, so not as one
    exp(-zeta omega t)); the flags list exactly the shares above metrics.ringing_limit."""
    from maglev_bridge.analysis.metrics import run_metrics

    limit = config["metrics"]["ringing_limit"]
    shares, flags = [], []
    for fv in (0.0, 1.0, 2.0):
        run, meta = run_case(
            bases["B"], {"model": "B", "speed_kmh": 100.0},
            with_simulation(sections, free_vibration=fv), f"B_fv{fv:g}",
        )  # fmt: skip
        m = run_metrics(run.arrays(), meta, config["metrics"])
        shares.append(m["bridge_acc_end_share"])
        flags.append(m["end_share_warnings"])
        assert flags[-1] == [k for k in ("bridge_acc_end_share", "force_end_share") if m[k] > limit]
    assert shares[0] > shares[1] > shares[2] > 0
    assert "bridge_acc_end_share" in flags[0]


def test_the_kernel_reads_the_module_layout_from_the_train_matrices(config, bases, vehicle):
    """Modules of two 1.6 m magnet pairs instead of four 0.8 m ones (twice the force each,
    twice the magnets per point, so the same rated current): the same contiguous magnets,
    the same uniform load. At crawl speed both trains give the static FE deflection of
    model B, and on a rigid guideway the same body bounce: the kernel and the poles take the
    points per module and their kinematics from the train's ``B`` (the kernel had 4 points
    and the frame's heave + pitch compiled in)."""
    from dataclasses import replace

    from maglev_bridge.interaction.coupling import simulate
    from maglev_bridge.structure.track import modal_track
    from maglev_bridge.vehicle.control import build_controller

    train, ctrl = vehicle
    x = np.array([-0.8, 0.8])
    two = replace(
        train, B=np.vstack([np.zeros(2), np.ones(2), x]), point_offsets=x, magnet_length=1.6,
        static_force=2 * train.static_force,
    )  # fmt: skip
    em = config["electromagnet"]
    em2 = em | {"magnets_per_point": 2 * em["magnets_per_point"]}
    ctrl2 = build_controller(em2, config["controller"], two.static_force)
    assert ctrl2.i0 == pytest.approx(ctrl.i0, rel=1e-12)
    from maglev_bridge.interaction.stability import coupled_poles

    heave = [coupled_poles(t, c) for t, c in ((train, ctrl), (two, ctrl2))]
    assert heave[1].stable  # the same heave stiffness and damping per module: the same bounce
    assert heave[1].freq == pytest.approx(heave[0].freq, rel=1e-9)
    guard = config["simulation"]["dt_guard"] | {"period_error": 1.0}
    sim = config["simulation"] | {"dt": 2e-3, "free_vibration": 0.0, "dt_guard": guard}
    peaks = []
    for t, c in ((train, ctrl), (two, ctrl2)):
        b = bases["B"]
        track = modal_track(
            b, np.arange(len(b["freq"])), config["bridge"]["damping"], t.magnet_length,
            config["simulation"]["shape_step"], "spread", truncation="static",
        )  # fmt: skip
        r = simulate(track, t, c, 2.0, sim, f"crawl_{len(t.point_offsets)}_points")
        assert r["force"].shape[0] == t.n_points
        peaks.append(r["bridge_disp"].max())
    static = uniform_load_deflection(config, "B", 4 * train.static_force / train.module_pitch)
    assert peaks[0] == pytest.approx(static["girder"], rel=3e-3)
    assert peaks[1] == pytest.approx(peaks[0], rel=1e-4)


def test_the_passive_levitation_is_the_closed_loop_linearised(config):
    """``levitation: passive`` (entry ``changsha_passive``): each force point a spring and a
    dashpot equal to the controller's linearised force gains at rest, carrying the same
    static force, no observer. On a rigid guideway its poles are the active train's where the
    observer does not act: the body bounce to 1e-3 (measured 1.5e-4), the two frame modes to
    5 % (measured 3.5 and 4.0 %: the observer's lag at 10 Hz and the dropped acceleration
    feedback stiffen the active loop's damping), and the observer's 50 Hz poles are gone."""
    from dataclasses import replace

    from maglev_bridge.interaction.stability import state_matrix
    from maglev_bridge.pipeline.cases import vehicle_sections
    from maglev_bridge.vehicle import registry
    from maglev_bridge.vehicle.contact import SpringContact

    def modes(name):
        sections = vehicle_sections(config, name)
        train, law = registry.build(sections)
        one = replace(train, module_offsets=train.module_offsets[:1])
        lam = np.linalg.eigvals(state_matrix(one, law))
        return sections, law, np.sort(np.abs(lam[lam.imag > 0]) / (2 * np.pi))

    active_sections, ctrl, active = modes("changsha")
    passive_sections, law, passive = modes("changsha_passive")
    assert registry.is_magnet(active_sections) and not registry.is_magnet(passive_sections)
    gains = ctrl.force_gains()
    assert isinstance(law, SpringContact)
    assert (law.k, law.c, law.f0) == (gains["gap"], gains["v_hat"], ctrl.f0)
    assert law.k == pytest.approx(2 * ctrl.f0 / ctrl.c0 * (ctrl.kp * ctrl.c0 / ctrl.i0 - 1))
    assert len(passive) == 3 and len(active) == 3 + 4  # + the observers' poles
    assert passive[0] == pytest.approx(active[0], rel=1e-3)
    assert np.all(np.abs(passive[1:3] / active[1:3] - 1) < 0.05)
    assert np.all(
        np.abs(active[3:] / (config["controller"]["observer"]["omega"] / (2 * np.pi)) - 1) < 1e-6
    )
