"""Benchmarks as contracts: a YAML file of a published vehicle-bridge case, its inputs and its
reference outputs with tolerances (``tests/contracts/*.yaml``), run through the project's own
FE modal basis and coupled loop and compared.

``sprung_mass``: one mass on a spring and dashpot whose lower end rides on the structure
(``vehicle.registry.sprung_mass``, the config's vehicle type of that name), over a simply
supported Euler-Bernoulli span built by ``structure.bridge`` (one girder line, no track, rigid
bearings, no damping) at a constant speed, entering from a rigid approach in static
equilibrium. Quantities:
``midspan_defl_max`` (downward), ``midspan_defl_mass_at_midspan`` and
``midspan_defl_mass_leaving`` (interpolated at the mass's arrival at L / 2 and L),
``mass_acc_max`` (largest |acceleration| while on the span), ``contact_force_max`` /
``contact_force_min`` (while on the span).
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..errors import ParameterError
from ..vehicle.registry import sprung_mass

KEYS = {"name", "source", "structure", "vehicle", "g", "speed_kmh", "start", "reference"}
STRUCTURE = {"span", "E", "I", "mass"}
VEHICLES = {"sprung_mass": {"type", "mass", "stiffness", "damping"}}  # required keys
OPTIONAL = {"sprung_mass": {"axle_spacing", "pitch_inertia"}}  # both or neither: a two-axle car
QUANTITIES = {
    "midspan_defl_max", "midspan_defl_mass_at_midspan", "midspan_defl_mass_leaving",
    "mass_acc_max", "contact_force_max", "contact_force_min",
}  # fmt: skip


def _exact(where: str, given: dict[str, Any], allowed: set[str]) -> None:
    """Refuse an unknown or missing key, or a null, naming it."""
    if not isinstance(given, dict):
        raise ParameterError(where, f"{given!r} is not a mapping")
    unknown, missing = set(given) - allowed, allowed - set(given)
    if unknown or missing:
        raise ParameterError(where, f"unknown keys {sorted(unknown)}, missing {sorted(missing)}")
    for k, v in given.items():
        if v is None:
            raise ParameterError(f"{where}.{k}", "is null")


def load(path: str | Path) -> dict[str, Any]:
    """A contract file, validated: every key known and given, no null, each reference a value
    with one tolerance (``rel`` or ``abs``)."""
    c = yaml.safe_load(Path(path).read_text())
    where = Path(path).name
    _exact(where, c, KEYS)
    _exact(f"{where}: structure", c["structure"], STRUCTURE)
    kind = c["vehicle"].get("type")
    if kind not in VEHICLES:
        raise ParameterError(f"{where}: vehicle.type", f"{kind!r} is not one of {sorted(VEHICLES)}")
    extra = OPTIONAL[kind] & set(c["vehicle"])
    _exact(f"{where}: vehicle", c["vehicle"], VEHICLES[kind] | (OPTIONAL[kind] if extra else set()))
    for name, ref in c["reference"].items():
        if name not in QUANTITIES:
            raise ParameterError(f"{where}: reference.{name}", f"not one of {sorted(QUANTITIES)}")
        tol = set(ref) - {"value"}
        if "value" not in ref or len(tol) != 1 or not tol <= {"rel", "abs"}:
            raise ParameterError(f"{where}: reference.{name}", "needs value and one of rel, abs")
        _exact(f"{where}: reference.{name}", ref, {"value", *tol})
    return c


def span_config(config: dict[str, Any], structure: dict[str, Any]) -> dict[str, Any]:
    """The project config with one Euler-Bernoulli girder line of the contract's span and
    section, no track, no damping: model ``contract``."""
    c = copy.deepcopy(config)
    name = "contract_span"
    c["structures"] = {name: {"girder_lines_y": [0.0], "spans": [structure["span"]],
                              "girder_dx": config["structures"]["single_box_25"]["girder_dx"],
                              "output": {"span": 0, "line": 0}}}  # fmt: skip
    c["models"] = {"contract": {"structure": name, "track": "none"}}
    c["bridge"]["E"] = structure["E"]
    c["bridge"]["girder"] |= {"mass": structure["mass"], "I_vertical": structure["I"],
                              "timoshenko": 0.0}  # fmt: skip
    return c


def run(
    contract: dict[str, Any], config: dict[str, Any], dt: float = 1e-4, f_max: float | None = None
) -> dict[str, Any]:
    """The contract's quantities from the project's FE basis (to ``f_max``, by default
    modal.f_max, with the static correction) and coupled loop, and the histories they come
    from (``history``)."""
    from ..interaction.coupling import simulate
    from ..structure.bridge import model_basis
    from ..structure.track import modal_track

    span = contract["structure"]["span"]
    m = config["modal"]
    f_max = m["f_max"] if f_max is None else f_max
    basis = model_basis(span_config(config, contract["structure"]), "contract", f_max, 1.0)
    damping = {"zeta": 0.0, "f_pair": config["bridge"]["damping"]["f_pair"]}
    track = modal_track(
        basis, np.arange(len(basis["freq"])), damping, 0.0, config["simulation"]["shape_step"],
        "point", truncation="static",
    )  # fmt: skip
    train, law = sprung_mass(contract["vehicle"], contract["g"])
    speed = contract["speed_kmh"] / 3.6
    sim = config["simulation"] | {"dt": dt, "free_vibration": 0.0, "gap_limits": [-1.0, 1.0]}
    h = simulate(track, train, law, speed, sim, "contract")
    x, defl = h.x_nose, h.bridge_disp
    on = (x >= 0.0) & (x <= span + train.length)  # the nose on the span to the tail off it
    return {
        "f1": float(basis["freq"][0]),
        "midspan_defl_max": float(defl.max()),
        "midspan_defl_mass_at_midspan": float(np.interp(span / 2, x, defl)),
        "midspan_defl_mass_leaving": float(np.interp(span, x, defl)),
        "mass_acc_max": float(np.abs(h.body_acc[0, on]).max()),
        "contact_force_max": float(h.force[0, on].max()),
        "contact_force_min": float(h.force[0, on].min()),
        "history": h,
    }
