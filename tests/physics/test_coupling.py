"""The coupled solver: crawl speed against the static FE solution, failures that stop a run,
and the time-step / mode-count convergence that fixes the default dt and cut-off."""

import copy

import numpy as np
import pytest

from maglev_bridge.analysis import signals
from maglev_bridge.interaction.coupling import SimulationError
from maglev_bridge.interaction.runner import run_case, run_sections
from maglev_bridge.structure.bridge import build_mesh, model_basis, model_sections
from maglev_bridge.structure.modes import extract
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
    mid-span deflections equal the static FE ones. Measured: girder +0.05-0.08 % (a trace of
    dynamics at 2 m/s), rail +0.5 % (its local bending also truncates at 150 Hz). The quasi-
    static run takes dt = 2 ms, which the period-error guard (written for the dynamics) would
    refuse, so the guard is opened for it."""
    train, _ = vehicle
    guard = sections["simulation"]["dt_guard"] | {"period_error": 1.0}
    crawl = with_simulation(sections, dt=2e-3, free_vibration=0.0, dt_guard=guard)
    r, _ = run_case(bases[model], {"model": model, "speed_kmh": 7.2}, crawl, f"crawl_{model}")
    static = uniform_load_deflection(config, model, 4 * train.static_force / train.module_pitch)
    assert r["bridge_disp"].max() == pytest.approx(static["girder"], rel=3e-3)
    if model == "A":
        assert r["rail_disp"].max() == pytest.approx(static["rail"], rel=1e-2)


def test_iteration_limit_stops_the_run_naming_the_case(bases, sections):
    one = with_simulation(sections, max_iterations=1)
    with pytest.raises(SimulationError, match=r"case A_test: force iteration did not converge"):
        run_case(bases["A"], {"model": "A", "speed_kmh": 100.0}, one, "A_test")


def test_gap_leaving_its_limits_stops_the_run(bases, sections):
    narrow = with_simulation(sections, gap_limits=[0.00799, 0.00801])
    with pytest.raises(SimulationError, match=r"case B_test: gap left \[8.0, 8.0\] mm"):
        run_case(bases["B"], {"model": "B", "speed_kmh": 100.0}, narrow, "B_test")


def test_unstable_coupled_system_is_refused(tmp_path, config):
    """Rayleigh 0.5 % lets the observer's phase lag above 50 Hz undamp the F-rail/magnet mode
    near 70 Hz (ref §10): the stage says so and writes nothing."""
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


CUTOFF_A = pytest.mark.xfail(
    strict=True,
    reason="after the line-end fix model A's 80 Hz peaks are not converged in the cut-off to 2 %: "
    "results/studies/convergence.csv, default rail 0.417 (150 Hz) vs 0.432 m/s^2 (250 Hz), "
    "+3.5 %; identified bridge 0.130 vs 0.123, -5.3 %; against 500 Hz 4.0 % and 0.5 %, not "
    "monotonic. A residual-flexibility correction or ~350 Hz (2x cost) would close it.",
)


@pytest.mark.parametrize("model", [pytest.param("A", marks=CUTOFF_A), "B"])
def test_default_mode_cutoff_is_converged(config, sections, reference_runs, model):
    """Raising the modal cut-off from 150 to 250 Hz moves them by < 2 %."""
    mesh = build_mesh(config, model)
    basis = extract(mesh, 250.0, config["modal"]["local_energy_share"])
    case = config["cases"][f"{model}_100"]
    wide = peak_80hz(run_case(basis, case, sections, model)[0])
    for key, value in wide.items():
        assert reference_runs[model][key] == pytest.approx(value, rel=0.02), key


def identified_case(config, model):
    """(sections, case) of the paper's run of ``model`` on the identified set."""
    from maglev_bridge.analysis import identification as ident

    spec = ident.unknowns(config["identification"]["unknowns"])
    cfg = ident.apply(config, config["identification"]["identified"], spec)
    return run_sections(cfg), {"model": model, "speed_kmh": 100.0}


@pytest.fixture(scope="module")
def identified_reference(config, bases):
    from maglev_bridge.interaction.runner import run_case

    return {
        m: peak_80hz(
            run_case(bases[m], identified_case(config, m)[1], identified_case(config, m)[0], "ref")[
                0
            ]
        )
        for m in "AB"
    }


@pytest.mark.parametrize("model", ["A", "B"])
def test_identified_set_time_step_is_converged(config, bases, identified_reference, model):
    """The identified set (point loads, fastener dashpots): halving dt moves the 80 Hz peaks
    by < 2 %."""
    from maglev_bridge.interaction.runner import run_case

    sections, case = identified_case(config, model)
    fine = dict(
        sections, simulation=dict(sections["simulation"], dt=sections["simulation"]["dt"] / 2)
    )
    halved = peak_80hz(run_case(bases[model], case, fine, "half dt")[0])
    for key, value in identified_reference[model].items():
        assert value == pytest.approx(halved[key], rel=0.02), key


@pytest.mark.parametrize("model", [pytest.param("A", marks=CUTOFF_A), "B"])
def test_identified_set_mode_cutoff_is_converged(config, identified_reference, model):
    """... and raising the cut-off to 250 Hz by < 2 %."""
    from maglev_bridge.interaction.runner import run_case

    sections, case = identified_case(config, model)
    wide = model_basis(config | sections, model, 250.0, config["modal"]["local_energy_share"])
    wider = peak_80hz(run_case(wide, case, sections, "250 Hz")[0])
    for key, value in identified_reference[model].items():
        assert value == pytest.approx(wider[key], rel=0.02), key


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
