"""One coupled run from a modal basis, a case and the config sections: the only place a run is
assembled (the ``simulate`` stage, the sample batches of identification and UQ, the tests).

``sections`` holds ``bridge``, ``track``, ``train``, ``electromagnet``, ``controller``,
``simulation`` and, for a case with ``irregularity_seed``, ``irregularity``. The run is refused
(``SimulationError``) when the linearised coupled system with the train frozen on mid-span is
unstable, before any step is taken.
"""

from __future__ import annotations

import logging
import time
from typing import Any

import numpy as np

from ..structure.classify import select_modes
from ..structure.shapes import loaded_line
from ..structure.track import modal_track
from ..vehicle.control import build_controller
from ..vehicle.train import build_train
from . import irregularity, timestep
from .coupling import SimulationError, simulate
from .stability import poles, state_matrix
from .state import History

log = logging.getLogger("maglev_bridge")


def case_modes(basis: dict[str, np.ndarray], case: dict[str, Any]) -> np.ndarray:
    """Mode indices a case keeps: all up to the case's ``f_max``, optionally truncated to the
    global modes plus the local modes nearest ``local_wavelengths``."""
    modes = select_modes(basis, case.get("local_wavelengths"))
    return modes[basis["freq"][modes] <= case.get("f_max", np.inf)]


def _profile(sections, seed, train, sim, speed) -> tuple[np.ndarray, np.ndarray]:
    """(x, r): the magnet-averaged random guideway profile of seed ``seed``."""
    cfg, span = sections["irregularity"], sections["bridge"]["span"]
    x = np.arange(
        -sim["approach"] - train.length - 1.0,
        span + train.length + speed * (sim["free_vibration"] + 1) + 1,
        cfg["grid_step"],
    )
    r = irregularity.magnet_profile(x, cfg, seed, train.magnet_length, start=-sim["approach"])
    log.info(
        "guideway irregularity seed %d, profile std %.2f mm",
        seed,
        1e3 * r[x > -sim["approach"] + cfg["taper"]].std(),
    )
    return x, r


def _guard(name, case, sim, freq, sections, train) -> timestep.RunSize:
    """Refuse a run whose dt cannot resolve its kept modes or its observer, or whose histories
    exceed ``simulation.memory_limit`` (``timestep``), before any step is taken."""
    guard = sim["dt_guard"]
    key = f"cases.{name}.dt" if "dt" in case else "simulation.dt"
    bounds = [timestep.observer_limit(sections["controller"]["observer"]["omega"], guard)]
    if len(freq):
        bounds.append(timestep.mode_limit(float(freq.max()), guard))
    problems = timestep.check(sim["dt"], key, bounds)
    if problems:
        raise timestep.TimeStepError(f"case {name}: " + "; ".join(problems))
    steps = timestep.n_steps(sections["bridge"]["span"], train.length, case["speed_kmh"] / 3.6, sim)
    size = timestep.RunSize(steps, sim["output_stride"], len(freq), train.n_points, train.n_modules)
    too_big = timestep.memory_problem(name, size, sim["memory_limit"])
    if too_big:
        raise timestep.TimeStepError(f"case {name}: {too_big}")
    return size


def run_case(
    basis: dict[str, np.ndarray],
    case: dict[str, Any],
    sections: dict[str, dict[str, Any]],
    name: str = "case",
) -> tuple[History, dict[str, Any]]:
    """(histories, meta) of one coupled run; see the module docstring."""
    bridge, track_cfg, em = sections["bridge"], sections["track"], sections["electromagnet"]
    sim = sections["simulation"] | {k: case[k] for k in ("dt", "output_stride") if k in case}
    seed = case.get("irregularity_seed")
    if seed is not None:
        sim = sim | {"approach": sections["irregularity"]["approach"]}
    train = build_train(sections["train"])
    ctrl = build_controller(em, sections["controller"], train.static_force)
    modes = case_modes(basis, case)
    track = modal_track(
        basis,
        modes,
        bridge["damping"],
        train.magnet_length,
        sim["shape_step"],
        bridge["span"],
        load_model=em["load_model"],
        fastener_damping=track_cfg["fastener_damping"] if basis["springs"].size else 0.0,
    )
    line_start = float(basis[f"x_{loaded_line(basis)}"][0])
    if line_start < 0:  # a rail running on over the approach: start as far before its end
        sim = sim | {"approach": sim["approach"] - line_start}
    size = _guard(name, case, sim, basis["freq"][modes], sections, train)
    speed = case["speed_kmh"] / 3.6
    frozen_nose = bridge["span"] / 2 + train.length / 2  # train centred on the span
    p = poles(
        state_matrix(
            train, ctrl, track.shapes_at(train.point_x(frozen_nose)), track.omega, track.damping
        )
    )
    stability = {
        "stable": p.stable,
        "least_damped_freq_hz": p.freq,
        "least_damped_zeta": p.zeta,
        "max_real_part": p.max_real,
    }
    log.info(
        "%s: model %s, %.1f km/h, %d modes (%d local), %s load; coupled system %s, "
        "least-damped mode %.2f Hz with damping ratio %.2f %%",
        name,
        case["model"],
        case["speed_kmh"],
        len(modes),
        int(np.sum(basis["kind"][modes] == "local")),
        em["load_model"],
        "stable" if p.stable else "UNSTABLE",
        p.freq,
        100 * p.zeta,
    )
    if not p.stable:
        raise SimulationError(
            f"case {name}: the linearised coupled system is unstable (pole "
            f"at {p.freq:.2f} Hz, damping ratio {100 * p.zeta:.2f} %)"
        )
    profile = None if seed is None else _profile(sections, seed, train, sim, speed)
    t0 = time.perf_counter()
    result = simulate(track, train, ctrl, speed, sim, name, irregularity=profile)
    seconds = time.perf_counter() - t0
    n_steps = size.steps
    iters = result["iterations"][1:]  # at the stored steps
    log.info(
        "%s: %d steps in %.2f s (%.0f steps/s), %.2f force iterations per step (max %d)",
        name,
        n_steps,
        seconds,
        n_steps / seconds,
        iters.mean(),
        iters.max(),
    )
    meta = {
        "case": name,
        **case,
        "speed": speed,
        "dt": sim["dt"],
        "n_steps": n_steps,
        "iterations_mean": float(iters.mean()),
        "iterations_max": int(iters.max()),
        "tolerance": sim["tolerance"],
        "n_modes": len(modes),
        "modes": modes,
        "freq_modes": basis["freq"][modes],
        "span": bridge["span"],
        "stability": stability,
        "static_force": train.static_force,
        "c0": ctrl.c0,
        "i0": ctrl.i0,
        "train_length": train.length,
        "magnet_length": train.magnet_length,
        "point_offsets": train.point_offsets,
        "module_offsets": train.module_offsets,
        "irregularity_seed": seed,
        "load_model": em["load_model"],
        "config": {
            "train": sections["train"],
            "electromagnet": em,
            "controller": sections["controller"],
            "simulation": sim,
            "damping": bridge["damping"],
            "fastener_damping": track_cfg["fastener_damping"],
            "rail_ends": track_cfg["rail_ends"],
        },
    }
    return result, meta
