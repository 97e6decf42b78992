"""Nothing silently wrong: the time-step rule against Newmark itself, physically bad configs
refused before any job with the key named, the memory of a run from its size, canonical modes,
and result files that fail with their path and the rule that makes them."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from maglev_bridge.interaction import timestep
from maglev_bridge.interaction.newmark import Newmark, integrate
from maglev_bridge.pipeline import config as cfg
from maglev_bridge.pipeline import guards, io
from maglev_bridge.pipeline import validate as validation
from maglev_bridge.pipeline.cases import case_sections, expand, merge
from maglev_bridge.structure import modes

ROOT = Path(__file__).resolve().parents[2]


def test_period_error_rule_is_what_newmark_does():
    """At the guard's limit, omega dt = sqrt(12 period_error), an undamped SDOF integrated with
    average acceleration lengthens its period by period_error (to leading order; exactly
    x / arctan(x) - 1 with x = omega dt / 2): measured from zero crossings over 200 periods."""
    guard = {"period_error": 0.01}
    f = 150.0
    lim = timestep.mode_limit(f, guard)
    omega = 2 * np.pi * f
    steps = int(200 / (f * lim.dt))
    t, u, _, _ = integrate(
        Newmark(np.array([1.0]), np.array([0.0]), np.array([omega**2]), lim.dt),
        lambda s: np.zeros(1),
        np.array([1.0]),
        np.zeros(1),
        steps,
    )
    u = u[0]
    up = np.flatnonzero((u[:-1] < 0) & (u[1:] >= 0))  # upward zero crossings, interpolated
    tc = t[up] - u[up] * (t[up + 1] - t[up]) / (u[up + 1] - u[up])
    period = np.diff(tc).mean()
    assert period * f - 1 == pytest.approx(0.01, rel=0.02)
    x = omega * lim.dt / 2
    assert period * f - 1 == pytest.approx(x / math.atan(x) - 1, rel=1e-3)


@pytest.fixture(scope="module")
def base():
    return validation.load(ROOT / "workflow/config/config.yaml")


BAD = {
    "unknown truncation": (
        "modal: {truncation: dynamic}",
        "config key 'modal.truncation': 'dynamic' is not one of ['none', 'static', 'augmented']",
    ),
    "pseudo-modes below the cut-off": (
        "modal: {augmented_f_max: 150.0}",
        "config key 'modal.augmented_f_max': 150 Hz is not above modal.f_max = 150 Hz: the "
        "pseudo-modes stand for the modes above the cut-off (allowed range (150, 2000])",
    ),
    "pseudo-modes dt cannot resolve": (
        "modal: {augmented_f_max: 1000.0}",
        "config key 'simulation.dt': 0.000125 s is above",
    ),
    "surrogate order the runs cannot support": (
        "uq: {surrogate: {max_order: 3}}",
        "config key 'uq.surrogate.max_order': order 3 has 120 terms in 7 unknowns, more than 96 "
        "runs per scenario support at 2 per term (uq.runs_per_scenario 64 + "
        "identification.design_per_choice 32); allowed: 1..2",
    ),
    "negative longitudinal bed stiffness": (
        "track: {bed_longitudinal_stiffness: -1.0}",
        "config key 'track.bed_longitudinal_stiffness': -1.0 is less than the minimum of 0",
    ),
    "UQ runs not a power of two": (
        "uq: {runs_per_scenario: 48}",
        "config key 'uq.runs_per_scenario': 48 is not a power of two",
    ),
    "coarse dt": ("simulation: {dt: 0.002}", "config key 'simulation.dt': 0.002 s is above"),
    "dt above the mode rule": (
        "simulation: {dt: 5.0e-4}",
        "the highest kept mode, 150 Hz, would lengthen its period",
    ),
    "case dt": (
        "cases: {A_100: {model: A, speed_kmh: 100.0, dt: 0.001}}",
        "config key 'cases.A_100.dt'",
    ),
    "stride below the filter": (
        "simulation: {output_stride: 8}",
        "fewer than 20 samples per period of the 80 Hz low-pass cut-off",
    ),
    "variant with a string": (
        "variants: {Ax: {base: A, bridge: {damping: {zeta: high}}}}",
        "config key 'variants.Ax.bridge.damping.zeta': 'high' is not of type 'number'",
    ),
    "variant typo": (
        "variants: {Ax: {base: A, bridge: {dampng: {zeta: 0.01}}}}",
        "config key 'variants.Ax.bridge': Additional properties are not allowed ('dampng'",
    ),
    "variant negative stiffness": (
        "variants: {Ax: {base: A, track: {k_support: -6.0e+7}}}",
        "config key 'variants.Ax.track.k_support': -60000000.0 is less than the minimum",
    ),
    "longer span without its diaphragms": (
        "structures: {twin_box_25: {spans: [30.0]}}",
        "config key 'structures.twin_box_25.diaphragm_x': [0.0, 5.0, 10.0, 15.0, 20.0, 25.0] m: "
        "needs a diaphragm on each bearing [0.0, 30.0] m of the 30.0 m span",
    ),
    "rail that leaves every girder": (
        "structures: {single_box_25: {spans: [8.0]}}\n"
        "variants: {Ax: {base: girder25, track: {bed_end_distance: 5.0}}}",
        "config key 'variants.Ax.track.bed_end_distance' (variant Ax): 5.0 m from both ends "
        "leaves no rail bed on the 8.0 m span at x = 0.0 m: the F-rail would leave that girder",
    ),
    "rail bed off any line": (
        "track: {bed_end_distance: 0.7}",
        "config key 'track.support_spacing': rail beds at 0.7 + k 1.2 m from a span's start "
        "miss the 0.2 m girder mesh",
    ),
    "bearing off the girder": (
        "structures: {viaduct_3x25: {bearings_x: [0.0, 26.0]}}",
        "config key 'structures.viaduct_3x25.bearings_x': [0.0, 26.0] m: bearings must be two "
        "or more ascending girder nodes on the 25.0 m span",
    ),
    "output point off the structure": (
        "structures: {single_box_25: {output: {span: 1}}}",
        "config key 'structures.single_box_25.output': span 1, line 0: off the structure",
    ),
    "output point off its span": (
        "structures: {single_box_30: {output: {x: 31.0}}}",
        "config key 'structures.single_box_30.output.x': 31.0 m is off the 30.0 m span 0",
    ),
    "two diaphragms at one x": (
        "structures: {twin_box_25: {diaphragm_x: [0.0, 0.0, 10.0, 15.0, 20.0, 25.0]}}",
        "config key 'structures.twin_box_25.diaphragm_x': [0.0] m: more than one diaphragm at "
        "the same x",
    ),
    "girder lines not ascending": (
        "structures: {twin_box_25: {girder_lines_y: [2.2, -2.2]}}",
        "config key 'structures.twin_box_25.girder_lines_y': [2.2, -2.2] m: girder lines must "
        "ascend",
    ),
    "joints without a gap": (
        "structures: {viaduct_3x25: {joint_gap: 0.0}}",
        "config key 'structures.viaduct_3x25.joint_gap': 0.0 m: 3 girders in sequence need a "
        "gap > 0",
    ),
    "transverse members on one girder line": (
        "structures: {single_box_30: {diaphragm_x: [0.0, 30.0], diaphragm_dx: 0.2}}",
        "config key 'structures.single_box_30.diaphragm_x': [0.0, 30.0] m: one girder line has "
        "no transverse members",
    ),
    "model on an unknown structure": (
        "models: {C: {structure: twin_box_52, track: f_rail}}",
        "config key 'models.C.structure': 'twin_box_52' is not an entry of structures",
    ),
    "no F-rail over joints": (
        "models: {V0: {structure: viaduct_3x25, track: none}}",
        "config key 'models.V0.track': a model without the F-rail on structures.viaduct_3x25",
    ),
    "unknown study": (
        "studies: {viaductt: {models: [viaduct], speeds_kmh: [100.0]}}",
        "config key 'studies': Additional properties are not allowed ('viaductt'",
    ),
    "study on an unknown model": (
        "studies: {viaduct: {models: [viaduct, viaduct2]}}",
        "config key 'studies.viaduct.models': 'viaduct2' is not an entry of models",
    ),
    "variant of an unknown model": (
        "variants: {Ax: {base: A2}}",
        "config key 'variants.Ax.base': 'A2' is not an entry of models",
    ),
    "duplicate case": (
        "cases: {A_100_again: {model: A, speed_kmh: 100.0}}",
        "config key 'cases.A_100_again': runs the same as case 'A_100'",
    ),
    "duplicate variant": (
        "variants: {A_same: {base: A}}",
        "config key 'variants.A_same': builds the same model as variant 'A'",
    ),
    "gains below the levitation stiffness": (
        "controller: {kp: 3000.0}",
        "config key 'controller.kp': 3000.0 A/m must exceed i0/c0 = 3185 A/m",
    ),
    "a gap gain that reverses the current inside the gap limits": (
        "controller: {kp: 5000.0}",
        "config key 'controller.kp': 5000 A/m reverses the coil current at a gap of 2.9 mm, "
        "inside simulation.gap_limits (from 2 mm)",
    ),
    "a variant's gap gain that reverses the current": (
        "variants: {A_kp: {base: A, controller: {kp: 1.0e+6}}}",
        "config key 'variants.A_kp.controller.kp': 1e+06 A/m reverses the coil current at a "
        "gap of 7.97 mm",
    ),
    "variant with an integral gain too high": (
        "variants: {A_ki: {base: A, controller: {ki: 1.0e+5}}}",
        "config key 'variants.A_ki': the train levitates unstably on a rigid guideway",
    ),
    "unknown range beyond the time-step guard": (
        "identification: {unknowns: {observer_omega: {range: [314.16, 5000.0]}}}",
        "config key 'identification.unknowns.observer_omega': value 5000.0 at "
        "controller.observer.omega: config key 'simulation.dt'",
    ),
    "speed below the schema": (
        "cases: {A_0: {model: A, speed_kmh: 0.5}}",
        "config key 'cases.A_0.speed_kmh': 0.5 is less than the minimum of 1",
    ),
    "identified magnet length outside its range": (
        "identification: {identified: {magnet_length: 0}}",
        "config key 'identification.identified.magnet_length': 0 is not a number within its "
        "unknown's range (allowed range [0.7, 0.8]",
    ),
    "identified observer as a word": (
        "identification: {identified: {observer_omega: fast}}",
        "config key 'identification.identified.observer_omega': 'fast' is not a number",
    ),
    "identified load model not a choice": (
        "identification: {identified: {load_model: smeared}}",
        "config key 'identification.identified.load_model': 'smeared' is not one of "
        "['point', 'spread']",
    ),
    "magnets longer than a module": (
        "train: {l_s: 0.9}",
        "config key 'train.l_s': 4 magnets of 0.9 m exceed the module pitch 3.2 m",
    ),
    "a low-pass cut-off the paper reads left out": (
        "metrics: {lowpass: [20.0]}",
        "config key 'metrics.lowpass': [20.0] lacks the paper's cut-offs [80.0] Hz",
    ),
    "low-pass cut-offs reversed": (
        "metrics: {lowpass: [80.0, 50.0, 20.0]}",
        "config key 'metrics.lowpass': [80.0, 50.0, 20.0] must ascend",
    ),
    "a low-pass cut-off twice": (
        "metrics: {lowpass: [20.0, 80.0, 80.0]}",
        "config key 'metrics.lowpass': [20.0, 80.0, 80.0] has non-unique elements",
    ),
    "a low-pass cut-off above the modal cut-off": (
        "metrics: {lowpass: [20.0, 80.0, 200.0]}",
        "config key 'modal.f_max': 150 Hz is below the 200 Hz low-pass cut-off",
    ),
    "a sweep of a key the config does not have": (
        "sweeps: {z: {models: [A], speeds_kmh: [100.0], parameter: {key: bridge.damping.zetaa, "
        "values: [0.03]}}}",
        "config key 'sweeps.z.parameter.key': 'bridge.damping.zetaa' is not a parameter of the "
        "config",
    ),
    "a sweep of a section's key the variants cannot set": (
        "sweeps: {z: {models: [A], speeds_kmh: [100.0], parameter: {key: simulation.dt, "
        "values: [1.0e-4]}}}",
        "config key 'sweeps.z.parameter.key': 'simulation.dt' does not match",
    ),
    "a swept value out of its key's range": (
        "sweeps: {z: {models: [A], speeds_kmh: [100.0], parameter: {key: bridge.damping.zeta, "
        "values: [0.03, -0.01]}}}",
        "config key 'sweeps.z.parameter.values': -0.01 as bridge.damping.zeta: -0.01 is less "
        "than the minimum of 0",
    ),
    "a swept gain below i0/c0, named by the sweep": (
        "sweeps: {z: {models: [A], speeds_kmh: [100.0], parameter: {key: controller.kp, "
        "values: [4140.0, 1.0]}}}",
        "config key 'sweeps.z.parameter.values': 1.0 A/m must exceed i0/c0 = 3185 A/m",
    ),
    "a swept gain that reverses the coil current, named by the sweep": (
        "sweeps: {z: {models: [A], speeds_kmh: [100.0], parameter: {key: controller.kp, "
        "values: [5000.0]}}}",
        "config key 'sweeps.z.parameter.values': 5000 A/m reverses the coil current",
    ),
    "a sweep of an unknown vehicle": (
        "sweeps: {z: {models: [A], speeds_kmh: [100.0], vehicles: [changsha, maglev9]}}",
        "config key 'sweeps.z.vehicles': 'maglev9' is not an entry of vehicles",
    ),
    "a sweep of an unknown model": (
        "sweeps: {z: {models: [C], speeds_kmh: [100.0]}}",
        "config key 'sweeps.z.models': 'C' is not a model or variant",
    ),
    "a sweep named as a study": (
        "sweeps: {viaduct: {models: [A], speeds_kmh: [100.0]}}",
        "config key 'sweeps.viaduct': a study of that name exists",
    ),
    "a band whose keys are another result's": (
        "metrics: {acc_bands: {peak: [2.0, 20.0]}}",
        "config key 'metrics.acc_bands.peak': the band's result keys ['rail_acc_peak_freq', "
        "'rail_acc_peak_amp'] are those of another result",
    ),
    "a band name no result key can carry": (
        "metrics: {acc_bands: {high_band: [80.0, 90.0]}}",
        "config key 'metrics.acc_bands': 'high_band' does not match",
    ),
    "a band reversed": (
        "metrics: {force_bands: {local: [75.0, 55.0]}}",
        "config key 'metrics.force_bands.local': [75.0, 55.0] must ascend",
    ),
    "gap limits reversed": (
        "simulation: {gap_limits: [0.016, 0.002]}",
        "config key 'simulation.gap_limits': [0.016, 0.002] must ascend",
    ),
    "rated gap outside the gap limits": (
        "variants: {A_c0: {base: A, electromagnet: {c0: 0.02}}}",
        "config key 'variants.A_c0.electromagnet.c0': the rated gap 0.02 m lies outside "
        "simulation.gap_limits",
    ),
    "a case name stating another speed": (
        "cases: {A_100: {model: A, speed_kmh: 120.0}}",
        "config key 'cases.A_100.speed_kmh': 120 km/h, but the name states 100 km/h",
    ),
    "a case cut-off above the basis": (
        "cases: {A_100_f200: {model: A, speed_kmh: 100.0, f_max: 200.0}}",
        "config key 'cases.A_100_f200.f_max': 200 Hz is above the basis cut-off "
        "modal.f_max = 150 Hz",
    ),
    "two diaphragms at one position": (
        "structures: {twin_box_25: {diaphragm_x: [0.0, 0.0, 25.0]}}",
        "config key 'structures.twin_box_25.diaphragm_x': [0.0] appear twice",
    ),
    "a modal cut-off below the 80 Hz rows": (
        "modal: {f_max: 10.0}",
        "config key 'modal.f_max': 10 Hz is below the 80 Hz low-pass cut-off",
    ),
    "a case naming an unknown vehicle": (
        "cases: {A_100: {model: A, speed_kmh: 100.0, vehicle: maglev9}}",
        "config key 'cases.A_100.vehicle': 'maglev9' is not an entry of vehicles",
    ),
    "a default vehicle that is no entry": (
        "vehicle: maglev9",
        "config key 'vehicle': 'maglev9' is not an entry of vehicles",
    ),
    "a vehicle type that does not exist": (
        "vehicles: {car: {type: monorail, mass: 1.0}}",
        "config key 'vehicles.car.type': 'monorail' is not one of",
    ),
    "a sprung mass with negative stiffness": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: -1.0e+6, damping: 0.0}}",
        "config key 'vehicles.car.stiffness': -1000000.0 is less than or equal to the minimum",
    ),
    "a sprung mass with a key of the magnets": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: 1.0e+6, damping: 0.0, "
        "train: {l_s: 0.7}}}",
        "config key 'vehicles.car': Additional properties are not allowed ('train' was unexpected)",
    ),
    "a two-axle body without its pitch inertia": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: 1.0e+6, damping: 0.0, "
        "axle_spacing: 2.0}}",
        "config key 'vehicles.car': 'pitch_inertia' is a dependency of 'axle_spacing'",
    ),
    "contact points closer than the shape-table step": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: 1.0e+6, damping: 0.0, "
        "axle_spacing: 0.005, pitch_inertia: 1000.0}}\n"
        "cases: {B_100_car: {model: B, speed_kmh: 100.0, vehicle: car}}",
        "config key 'vehicles.car.axle_spacing': contact points 0.005 m apart, closer than "
        "simulation.shape_step = 0.01 m",
    ),
    "sprung bodies that overlap": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: 1.0e+6, damping: 0.0, "
        "axle_spacing: 4.0, pitch_inertia: 1000.0, count: 2, spacing: 3.0}}",
        "config key 'vehicles.car.spacing': 3 m between body centres, shorter than the bodies' "
        "axle_spacing 4 m",
    ),
    "sprung bodies counted without their spacing": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: 1.0e+6, damping: 0.0, "
        "count: 3}}",
        "config key 'vehicles.car': 'spacing' is a dependency of 'count'",
    ),
    "an unsprung mass without its contact spring": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: 1.0e+6, damping: 0.0, "
        "unsprung_mass: 500.0}}",
        "config key 'vehicles.car': 'contact_stiffness' is a dependency of 'unsprung_mass'",
    ),
    "an unsprung mass with a negative contact spring": (
        "vehicles: {car: {type: sprung_mass, mass: 5750.0, stiffness: 1.0e+6, damping: 0.0, "
        "unsprung_mass: 500.0, contact_stiffness: -1.0}}",
        "config key 'vehicles.car.contact_stiffness': -1.0 is less than or equal to the minimum",
    ),
    "moving forces that coincide": (
        "vehicles: {f: {type: moving_force, force: 1.0e+5, count: 2, spacing: 0.0}}",
        "config key 'vehicles.f.spacing': contact points 0 m apart, closer than",
    ),
    "moving forces counted without their spacing": (
        "vehicles: {f: {type: moving_force, force: 1.0e+5, count: 2}}",
        "config key 'vehicles.f': 'spacing' is a dependency of 'count'",
    ),
    "an EMS train entry with its rated gap outside the gap limits": (
        "vehicles: {s1: {type: ems_modules, electromagnet: {c0: 0.02}}}",
        "config key 'vehicles.s1.electromagnet.c0': the rated gap 0.02 m lies outside",
    ),
    "an EMS train entry with a typo": (
        "vehicles: {s1: {type: ems_modules, train: {l_ss: 0.7}}}",
        "config key 'vehicles.s1.train': Additional properties are not allowed ('l_ss'",
    ),
    "an EMS train entry with magnets longer than its modules": (
        "vehicles: {s1: {type: ems_modules, train: {module_pitch: 2.0}}}\n"
        "cases: {A_100_s1: {model: A, speed_kmh: 100.0, vehicle: s1}}",
        "config key 'train.l_s': 4 magnets of 0.8 m exceed the module pitch 2.0 m",
    ),
    "1 km/h with a small memory limit": (
        "simulation: {memory_limit: 1.0e+9}\ncases: {A_1: {model: A, speed_kmh: 1.0}}",
        "config key 'cases.A_1': its histories need at least 3.",
    ),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_config_is_refused_naming_the_key(base, name):
    text, message = BAD[name]
    with pytest.raises(cfg.ConfigError) as err:
        validation.validate(merge(base, yaml.safe_load(text)))
    assert message in str(err.value)


def test_the_message_a_user_needs_comes_first(base):
    """A coarse dt is refused for the runs first, then for the identification's observer range
    that it also cuts (12 lines the user did not edit)."""
    with pytest.raises(cfg.ConfigError) as err:
        validation.validate(merge(base, {"simulation": {"dt": 0.002}}))
    lines = str(err.value).splitlines()
    assert lines[1].strip().startswith("config key 'simulation.dt'")
    assert any("identification.unknowns" in line for line in lines[2:])


def test_a_fine_structure_passes(base):
    """The guards refuse only what is wrong: a twin 30 m span with its own diaphragms, as a
    structure entry and a model, with its F-rail from the same track section."""
    good = merge(
        base,
        yaml.safe_load(
            """
            structures:
              twin_box_30:
                girder_lines_y: [-2.2, 2.2]
                spans: [30.0]
                girder_dx: 0.2
                diaphragm_x: [0.0, 6.0, 12.0, 18.0, 24.0, 30.0]
                diaphragm_dx: 0.2
                output: {}
            models: {A30: {structure: twin_box_30, track: f_rail}}
            cases: {A30_100: {model: A30, speed_kmh: 100.0}}
            """
        ),
    )
    validation.validate(good)


def test_history_size_is_the_runs_arrays(config, bases):
    """``RunSize.bytes`` equals the float64 histories a model-A run holds, stored at step 0 and
    every 7th step: n_steps // 7 + 1 samples, the last one at or before the end."""
    from maglev_bridge.interaction.runner import run_case

    variants, cases = expand(config)
    case = cases["A_100"] | {"output_stride": 7}
    sections = case_sections(config, variants, case)
    run, meta = run_case(bases["A"], case, sections, "A_100")
    n_modes = len(meta["modes"]) + meta["pseudo_modes"]  # each a modal co-ordinate
    size = guards.run_size(case, sections, n_modes, meta["structure_length"])
    assert size.samples == len(run["t"]) == meta["n_steps"] // 7 + 1
    assert run["t"][-1] == pytest.approx(7 * (size.samples - 1) * sections["simulation"]["dt"])
    held = sum(a.size for a in run.arrays().values()) * 8
    assert held == size.bytes


def test_decimated_histories_are_the_full_ones_subsampled(config, bases):
    from maglev_bridge.interaction.runner import run_case

    variants, cases = expand(config)
    sections = case_sections(config, variants, cases["B_100"])
    full, _ = run_case(bases["B"], cases["B_100"], sections, "B_100")
    every4, _ = run_case(bases["B"], cases["B_100"] | {"output_stride": 4}, sections, "B_100")
    for key, value in every4.arrays().items():
        np.testing.assert_allclose(value, full[key][..., ::4], rtol=1e-12, atol=1e-15)


def test_one_km_h_is_refused_with_the_size_it_needs(config, bases):
    """Model A at 1 km/h: 2.1e6 steps; with the 66 modes and 21 pseudo-modes its histories need
    6.65 GB, above the 4 GB limit: refused before any step, with the size and the stride that
    would fit."""
    from maglev_bridge.interaction.runner import run_case

    variants, _ = expand(config)
    case = {"model": "A", "speed_kmh": 1.0}
    sections = case_sections(config, variants, case)
    with pytest.raises(timestep.TimeStepError, match=r"need 6\.65 GB (?s:.*)stride to 2 or"):
        run_case(bases["A"], case, sections, "A_1")


SLOW_RUN = """
import sys, yaml
from maglev_bridge.pipeline import cases as studies
from maglev_bridge.pipeline import config as cfg
from maglev_bridge.pipeline import validate as validation
from maglev_bridge.pipeline.simulate import simulate_stage
c = validation.load(sys.argv[1])
variants, _ = studies.expand(c)
case = {"model": "B", "speed_kmh": 20.0}
sections = studies.case_sections(c, variants, case)
simulate_stage("B_20", case, sys.argv[2], sections, sys.argv[3])
status = open("/proc/self/status").read()  # VmHWM [kB]: this process' own peak
print(int(status.split("VmHWM:")[1].split()[0]) / 1e3)
"""


def test_declared_memory_covers_a_slow_run(tmp_path, config, bases):
    """The memory a simulate job declares (``timestep.job_memory_mb``) covers the peak RSS
    of the whole stage, measured in a fresh process, for a run five times the default length
    (model B at 20 km/h)."""
    basis = tmp_path / "B.npz"
    io.save_npz(basis, bases["B"])
    run = subprocess.run(
        [sys.executable, "-c", SLOW_RUN, str(ROOT / "workflow/config/config.yaml"), str(basis),
         str(tmp_path / "B_20.npz")],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr[-2000:]
    peak_mb = float(run.stdout.split()[-1])
    variants, _ = expand(config)
    case = {"model": "B", "speed_kmh": 20.0}
    sections = case_sections(config, variants, case)
    size = guards.run_size(case, sections, len(bases["B"]["freq"]), 25.0)
    declared = timestep.job_memory_mb(size)
    assert peak_mb < declared < 4 * peak_mb


def test_modal_extraction_twice_gives_the_same_bytes(tmp_path, config):
    from maglev_bridge.pipeline.modal import modal_stage
    from maglev_bridge.structure.bridge import model_sections

    for k in (1, 2):
        modal_stage(
            model_sections(config, "A"), config["modal"], "A",
            tmp_path / f"A{k}.npz", tmp_path / f"modes{k}.csv",
        )  # fmt: skip
    for name in ("A{}.npz", "modes{}.csv"):
        one, two = (tmp_path / name.format(k) for k in (1, 2))
        assert one.read_bytes() == two.read_bytes(), name


def test_modes_do_not_depend_on_the_start_vector(config, monkeypatch):
    """Another ARPACK start vector gives the same canonical basis: the degenerate pair is
    rotated to the same two modes, every sign is the same (to the solver's accuracy)."""
    from maglev_bridge.structure.bridge import build_mesh

    mesh = build_mesh(config, "A")
    one = modes.extract(mesh, 150.0, 0.5)
    monkeypatch.setattr(modes, "START_SEED", 7)
    two = modes.extract(mesh, 150.0, 0.5)
    assert len(modes.degenerate_groups(one["freq"])) >= 1
    for key in ("phi_girder_uz", "phi_rail_uz", "spring_delta", "freq"):
        np.testing.assert_allclose(one[key], two[key], atol=1e-9, rtol=0)


def test_canonical_rotation_localises_a_degenerate_pair():
    """Two identical uncoupled oscillators at x = 0 and x = 1 (M = I), given as an arbitrary
    rotation of their modes: the canonical basis is one oscillator each, in ascending x."""
    import scipy.sparse as sp

    angle = 0.7
    R = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    phi = modes.canonical_rotation(R, np.array([5.0, 5.0]), sp.eye(2), np.array([0.0, 1.0]))
    np.testing.assert_allclose(np.abs(phi), np.eye(2), atol=1e-14)
    assert modes.degenerate_groups(np.array([1.0, 2.0, 2.0 * (1 + 1e-12), 3.0]))[0].tolist() == [
        1,
        2,
    ]
    assert modes.degenerate_groups(np.array([1.0, 1.0 + 1e-6])) == []


def test_inertia_count_matches_the_eigenvalues():
    rng = np.random.default_rng(3)
    import scipy.sparse as sp

    Q, _ = np.linalg.qr(rng.standard_normal((12, 12)))
    w = np.array([-3.0, -0.5, *np.linspace(0.1, 9.0, 10)])
    A = sp.csc_matrix(Q @ np.diag(w) @ Q.T)
    assert modes.negative_pivots(A) == 2
    assert modes.negative_pivots(sp.csc_matrix(Q @ np.diag(np.abs(w)) @ Q.T)) == 0


def test_negative_stiffness_is_refused_naming_the_model(tmp_path, config):
    from maglev_bridge.pipeline.modal import modal_stage
    from maglev_bridge.structure.bridge import model_sections

    sections = model_sections(config, "A")
    sections["track"] = sections["track"] | {"k_support": -6.0e7}
    with pytest.raises(modes.ModalError, match="model A: the stiffness matrix is not positive"):
        modal_stage(sections, config["modal"], "A", tmp_path / "A.npz",
                    tmp_path / "modes.csv")  # fmt: skip
    assert not (tmp_path / "A.npz").exists()


def test_result_files_fail_with_path_and_rule(tmp_path, monkeypatch):
    """In a job, the rule that makes an input comes from the job's provenance (the manifest it
    expects); outside one, from the manifest that lists the file; a file no job made names
    no rule."""
    from maglev_bridge.pipeline import provenance as prov

    modal_dir = tmp_path / "results/modal"
    expects = {
        str(modal_dir / "B.npz"): prov.manifest_path("modal", {"model": "B"}),
        str(tmp_path / "results/sim/X.npz"): prov.manifest_path("simulate", {"case": "X"}),
    }
    inputs = {path: {"manifest": m, "fingerprint": "0"} for path, m in expects.items()}
    monkeypatch.setattr(io, "PRODUCERS", prov.producers({"inputs": inputs}))
    good = modal_dir / "A.npz"
    io.save_npz(good, {"freq": np.arange(3.0)})
    assert io.load_npz(good)[1]["format"] == io.FORMAT
    data = good.read_bytes()
    bad = modal_dir / "B.npz"
    bad.write_bytes(data[: len(data) // 2])  # a half-written file
    with pytest.raises(io.InputFileError, match=r"results/modal/B\.npz: truncated .*rule `modal`"):
        io.load_npz(bad)
    with pytest.raises(io.InputFileError, match=r"results/sim/X\.npz: missing; .*`simulate`"):
        io.load_npz(tmp_path / "results/sim/X.npz")
    old = modal_dir / "old.npz"
    np.savez(old, freq=np.arange(3.0))  # written by an earlier layout: no format
    with pytest.raises(io.InputFileError, match="written in format 1, this code reads format 2"):
        io.load_npz(old)
    js = tmp_path / "results/metrics/A_100.json"
    js.parent.mkdir(parents=True)
    js.write_text('{"a": 1,')
    with pytest.raises(
        io.InputFileError, match=r"A_100\.json: truncated .*; rerun the step that makes it"
    ):
        io.load_json(js)  # no job and no manifest names it
    manifests = tmp_path / "results/provenance"
    record = {"rule": "metrics", "outputs": {js.as_posix(): {"bytes": 9, "sha256": "0"}}}
    (manifests / "metrics").mkdir(parents=True)
    (manifests / "metrics/case-A_100.json").write_text(json.dumps(record))
    monkeypatch.setattr(io, "MANIFESTS", manifests)
    with pytest.raises(io.InputFileError, match=r"A_100\.json: truncated .*rule `metrics`"):
        io.load_json(js)
    assert prov.producers({"inputs": {"x": {"manifest": prov.manifest_path("compare", {})}}}) == {
        "x": "compare"
    }


MODAL_PEAK = """
import json, sys
from maglev_bridge.pipeline import config as cfg
from maglev_bridge.pipeline import validate as validation
from maglev_bridge.pipeline.cases import expand, merge, modal_sections
from maglev_bridge.pipeline.modal import modal_stage
c = merge(validation.load(sys.argv[1]), json.loads(sys.argv[2]))
variants, _ = expand(c)
modal = {k: c["modal"][k] for k in ("f_max", "local_energy_share")}
modal_stage(modal_sections(c, variants, sys.argv[3]), modal, sys.argv[3], sys.argv[4], sys.argv[5])
status = open("/proc/self/status").read()  # VmHWM: this process' peak (ru_maxrss keeps the
print(int(status.split("VmHWM:")[1].split()[0]) / 1024)  # parent's, through fork and exec)
"""


@pytest.mark.parametrize(
    "model, override",
    [
        ("A", {}),
        ("B", {"structures": {"twin_box_25": {"girder_dx": 0.05}}}),
        ("A", {"structures": {"twin_box_25": {"girder_dx": 0.05}}, "track": {"rail_dx": 0.05}}),
    ],
)
def test_a_modal_job_declares_the_memory_it_peaks_at(tmp_path, config, model, override):
    """The modal stage in a process of its own (peak RSS, VmHWM) stays below what its
    job declares (``guards.modal_memory_mb``), and the declaration is not twice the peak
    (the 1.7 GB job of a 0.01 m mesh declared 1 GB before)."""
    run = subprocess.run(
        [sys.executable, "-c", MODAL_PEAK, str(ROOT / "workflow/config/config.yaml"),
         json.dumps(override), model, str(tmp_path / "b.npz"), str(tmp_path / "m.csv")],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr[-2000:]
    peak = float(run.stdout.split()[-1])
    c = merge(config, override)
    entry = c["models"][model]
    track = c["track"] if entry["track"] == "f_rail" else None
    declared = guards.modal_memory_mb(c["structures"][entry["structure"]], track)
    assert peak < declared < 2 * peak, (peak, declared)


def test_a_mesh_the_machine_cannot_extract_is_refused_naming_its_key(base, monkeypatch):
    """A 0.02 m girder mesh on a 1 GB machine: model B's extraction (1.3 GB declared) is
    refused before any job, naming the girder mesh key; model A's (the F-rail's nodes size
    its matrices) is not."""
    monkeypatch.setattr(guards, "machine_memory_mb", lambda: 1000)
    fine = merge(base, {"structures": {"twin_box_25": {"girder_dx": 0.02}}})
    with pytest.raises(cfg.ConfigError) as err:
        validation.validate(fine)
    lines = [line for line in str(err.value).splitlines() if "modal extraction" in line]
    assert lines and all("'structures.twin_box_25.girder_dx' (model B" in x for x in lines)
    assert "above this machine's 1.0 GB" in lines[0]


AUGMENTED = {"truncation": "augmented", "augmented_f_max": 400.0}


@pytest.mark.parametrize(
    "case, modal, expected",
    [
        ({}, {"truncation": "static"}, (150.0, "static", 0.0, 150.0)),
        ({}, {"truncation": "none"}, (150.0, "none", 0.0, 150.0)),
        ({}, AUGMENTED, (150.0, "augmented", 400.0, 400.0)),
        ({"f_max": 80.0}, AUGMENTED, (80.0, "augmented", 400.0, 400.0)),
        ({"f_max": 500.0}, {"truncation": "static"}, (150.0, "static", 0.0, 150.0)),  # basis ends
        ({"local_wavelengths": [7.2]}, AUGMENTED, (150.0, "none", 0.0, 150.0)),
    ],
)
def test_a_cases_cut_off_is_one_plan(case, modal, expected):
    """What of the basis (extracted to 150 Hz) a case runs on: its f_max below the basis', the
    model's truncation except none for a case that selects its modes, and the highest frequency
    it integrates (the pseudo-modes' with augmentation): what the runner and the guard read."""
    from maglev_bridge.structure.residual import case_cut_off

    cut = case_cut_off(case, modal, 150.0)
    assert (cut.f_max, cut.truncation, cut.augmented_f_max, cut.f_top) == expected


def test_the_time_step_guard_reads_each_models_own_truncation(config):
    """A dt that resolves the basis' 150 Hz but not the 400 Hz pseudo-modes: refused for a case
    on a model that runs augmented (the base config's), accepted for one on a model that runs
    without the correction (an imported basis: ``residual.model_truncation``), and for one
    that selects its modes, which the runner runs uncorrected too."""
    guard = config["simulation"]["dt_guard"]
    limits = [timestep.mode_limit(f, guard).dt for f in (config["modal"]["f_max"], 400.0)]
    trial = merge(config, {"simulation": {"dt": 0.5 * sum(limits)}})
    cases = {"base": {"speed_kmh": 100.0}, "imported": {"speed_kmh": 100.0},
             "selected": {"speed_kmh": 100.0, "local_wavelengths": [7.2]}}  # fmt: skip
    modal = {"imported": {"truncation": "none"}}
    out = timestep.case_messages(trial, cases, modal=modal)
    assert len(out) == 1 and "400 Hz" in out[0] and "simulation.dt" in out[0]
    assert timestep.case_messages(trial, {"imported": cases["imported"]}, modal=modal) == []
    assert timestep.case_messages(trial, {"selected": cases["selected"]}) == []
