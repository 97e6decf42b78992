"""One coupled run from a modal basis, a case and the config sections: the only place a run is
assembled (the ``simulate`` stage, the sample batches of identification and UQ, the tests).

``sections`` holds ``bridge``, ``track``, the vehicle's (``vehicle`` and, for EMS modules,
``train``, ``electromagnet``, ``controller``: ``vehicle.registry``), ``simulation``, ``modal``
(``residual.run_modal``) and, for a case with ``irregularity_seed``, ``irregularity``. The
run is refused (``SimulationError``) when the linearised coupled system with the train frozen
on the structure's centre is unstable, before any step is taken.
"""

from __future__ import annotations

import logging
import time
from typing import Any

import numpy as np

from ..structure.classify import select_modes
from ..structure.residual import case_cut_off, run_modal
from ..structure.shapes import loaded_line
from ..structure.track import modal_track
from ..vehicle import registry
from ..vehicle.control import check_authority
from . import irregularity, timestep
from .coupling import SimulationError, simulate
from .stability import coupled_poles
from .state import History

log = logging.getLogger("maglev_bridge")
SECTIONS = ("bridge", "track", "train", "electromagnet", "controller", "simulation", "irregularity")


def run_sections(config: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """The config sections a coupled run of the paper's train reads (``irregularity`` only
    for a seeded case; of ``modal`` only ``truncation``: the basis is made)."""
    own = {k: config[k] for k in SECTIONS if k in config}
    return own | {"vehicle": {"type": registry.EMS}} | modal_section(config)


def modal_section(config: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """``{"modal": ...}``: what a coupled run reads of ``modal`` (``residual.run_modal``)."""
    return {"modal": run_modal(config["modal"])}


def case_modes(basis: dict[str, np.ndarray], case: dict[str, Any]) -> np.ndarray:
    """Mode indices a case keeps: all up to the case's ``f_max``, optionally truncated to the
    global modes plus the local modes nearest ``local_wavelengths``."""
    modes = select_modes(basis, case.get("local_wavelengths"))
    return modes[basis["freq"][modes] <= case.get("f_max", np.inf)]


def _profile(sections, seed, train, sim, speed, length) -> tuple[np.ndarray, np.ndarray]:
    """(x, r): the magnet-averaged random guideway profile of seed ``seed`` over a structure of
    ``length`` [m]."""
    cfg = sections["irregularity"]
    x = np.arange(
        -sim["approach"] - train.length - 1.0,
        length + train.length + speed * (sim["free_vibration"] + 1) + 1,
        cfg["grid_step"],
    )
    r = irregularity.magnet_profile(x, cfg, seed, train.magnet_length, start=-sim["approach"])
    log.info(
        "guideway irregularity seed %d, profile std %.2f mm",
        seed,
        1e3 * r[x > -sim["approach"] + cfg["taper"]].std(),
    )
    return x, r


def _guard(name, case, sim, freq, sections, train, length) -> timestep.RunSize:
    """Refuse a run whose dt cannot resolve its kept modes or its observer, or whose histories
    exceed ``simulation.memory_limit`` (``timestep``), before any step is taken."""
    guard = sim["dt_guard"]
    key = f"cases.{name}.dt" if "dt" in case else "simulation.dt"
    bounds = []
    if registry.is_magnet(sections):  # a passive contact has no observer
        bounds.append(timestep.observer_limit(sections["controller"]["observer"]["omega"], guard))
    if len(freq):
        bounds.append(timestep.mode_limit(float(freq.max()), guard))
    problems = timestep.check(sim["dt"], key, bounds)
    if problems:
        raise timestep.TimeStepError(f"case {name}: " + "; ".join(problems))
    steps = timestep.n_steps(length, train.length, case["speed_kmh"] / 3.6, sim)
    size = timestep.RunSize(steps, sim["output_stride"], len(freq), train.n_points, train.n_modules)
    too_big = timestep.memory_problem(name, size, sim["memory_limit"])
    if too_big:
        raise timestep.TimeStepError(f"case {name}: {too_big}")
    return size


def _stability(train, ctrl, track) -> dict[str, Any]:
    """Linear stability of the coupled system with the train frozen, centred on the structure."""
    frozen_nose = track.length / 2 + train.length / 2
    P = track.shapes_at(train.point_x(frozen_nose))
    p = coupled_poles(train, ctrl, P, track.omega, track.damping)
    return {
        "stable": p.stable,
        "least_damped_freq_hz": p.freq,
        "least_damped_zeta": p.zeta,
        "max_real_part": p.max_real,
        "verdict": "stable" if p.stable else p.verdict(),
    }


def _meta(name, case, sections, sim, train, ctrl, track, basis, history, size) -> dict[str, Any]:
    """What a run records next to its histories (the npz ``meta``)."""
    bridge, iters = sections["bridge"], history.iterations[1:]
    track_read = "track" in sections  # a model without F-rail does not read it
    return {
        "case": name,
        **case,
        "speed": case["speed_kmh"] / 3.6,
        "dt": sim["dt"],
        "n_steps": size.steps,
        "iterations_mean": float(iters.mean()),
        "iterations_max": int(iters.max()),
        "tolerance": sim["tolerance"],
        "n_modes": len(track.modes),
        "modes": track.modes,
        "freq_modes": basis["freq"][track.modes],
        "structure_length": track.length,
        "output_x": float(basis["output_x"]),
        "static_force": train.static_force,
        "c0": ctrl.c0,
        "i0": ctrl.i0,
        "train_length": train.length,
        "magnet_length": train.magnet_length,
        "point_offsets": train.point_offsets,
        "module_offsets": train.module_offsets,
        "irregularity_seed": case.get("irregularity_seed"),
        "load_model": registry.load_model(sections),
        "truncation": case_cut_off(case, sections["modal"]).truncation,
        "residual_shapes": int(track.residual_table.shape[1]),
        "pseudo_modes": track.n_pseudo,
        "freq_pseudo_modes": track.omega[len(track.modes) :] / (2 * np.pi),
        "config": {
            **{
                k: sections[k]
                for k in ("vehicle", *registry.SECTIONS[registry.EMS])
                if k in sections
            },
            "simulation": sim,
            "damping": bridge["damping"],
            **{k: sections["track"][k] for k in ("fastener_damping", "rail_ends") if track_read},
        },
    }


def _simulation(case: dict[str, Any], sections: dict[str, dict[str, Any]], basis) -> dict:
    """The simulation section of a run: the case's own dt and stride, the irregularity's
    approach, and a start as far before a rail that runs on over the approach."""
    sim = sections["simulation"] | {k: case[k] for k in ("dt", "output_stride") if k in case}
    if case.get("irregularity_seed") is not None:
        sim = sim | {"approach": sections["irregularity"]["approach"]}
    line_start = float(basis[f"x_{loaded_line(basis)}"][0])
    if line_start < 0:
        sim = sim | {"approach": sim["approach"] - line_start}
    return sim


def run_case(
    basis: dict[str, np.ndarray],
    case: dict[str, Any],
    sections: dict[str, dict[str, Any]],
    name: str = "case",
) -> tuple[History, dict[str, Any]]:
    """(histories, meta) of one coupled run; see the module docstring."""
    bridge, load_model = sections["bridge"], registry.load_model(sections)
    train, ctrl = registry.build(sections)
    sim = _simulation(case, sections, basis)
    if registry.is_magnet(sections):
        check_authority(ctrl, sim["gap_limits"][0])
    fastener = sections["track"]["fastener_damping"] if basis["springs"].size else 0.0
    modes = case_modes(basis, case)
    cut = case_cut_off(case, sections["modal"])
    track = modal_track(
        basis, modes, bridge["damping"], train.magnet_length, sim["shape_step"],
        load_model=load_model, fastener_damping=fastener,
        truncation=cut.truncation, augmented_f_max=cut.augmented_f_max,
    )  # fmt: skip
    size = _guard(name, case, sim, track.omega / (2 * np.pi), sections, train, track.length)
    stability = _stability(train, ctrl, track)
    log.info(
        "%s: model %s, %.1f km/h, %d modes (%d local) + %d pseudo-modes, %s load; coupled "
        "system %s, "
        "least-damped mode %.2f Hz with damping ratio %.2f %%",
        name, case["model"], case["speed_kmh"], len(modes),
        int(np.sum(basis["kind"][modes] == "local")), track.n_pseudo, load_model,
        "stable" if stability["stable"] else "UNSTABLE",
        stability["least_damped_freq_hz"], 100 * stability["least_damped_zeta"],
    )  # fmt: skip
    if not stability["stable"]:
        raise SimulationError(f"case {name}: {stability['verdict']}")
    seed, speed = case.get("irregularity_seed"), case["speed_kmh"] / 3.6
    profile = None if seed is None else _profile(sections, seed, train, sim, speed, track.length)
    t0 = time.perf_counter()
    history = simulate(track, train, ctrl, speed, sim, name, irregularity=profile)
    seconds = time.perf_counter() - t0
    iters = history.iterations[1:]
    log.info(
        "%s: %d steps in %.2f s (%.0f steps/s), %.2f force iterations per step (max %d)",
        name, size.steps, seconds, size.steps / seconds, iters.mean(), iters.max(),
    )  # fmt: skip
    meta = _meta(name, case, sections, sim, train, ctrl, track, basis, history, size)
    return history, meta | {"stability": stability}
