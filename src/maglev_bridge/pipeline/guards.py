"""Refusals that need the physics, run on every expanded variant and case when the config is
validated (``config.validate``), before any job: the geometry of every structure and its
F-rail, train gains,
duplicates, the time step and the memory of each run (``timestep``). Each message names the
config key a user edits.
"""

from __future__ import annotations

import json
from typing import Any

from ..analysis.compare import MEASURES
from ..analysis.identification import set_key
from ..interaction import timestep
from ..interaction.stability import coupled_poles
from ..structure.bridge import geometry_problems
from ..vehicle.control import build_controller
from ..vehicle.train import build_train
from .cases import case_sections, structure_length, variant_model, variant_sections
from .config import SCHEMA, schema_messages


def problems(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """Every problem of the expanded variants and cases (see the module docstring)."""
    return (
        _geometry_messages(config, variants)
        + _vehicle_messages(config, variants)
        + _duplicate_messages(config, variants, cases)
        + _run_size_messages(config, variants, cases)
        + _imported_messages(config, variants, cases)
    )


def _imported_messages(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """A case on an imported basis cannot take the static correction (no static flexibility
    in the file): ``modal.truncation: static`` is refused for it, naming the model."""
    if config["modal"]["truncation"] != "static":
        return []
    models = sorted({
        variants[c["model"]]["base"] for c in cases.values()
        if "basis" in config["models"][variants[c["model"]]["base"]]
        and not c.get("local_wavelengths")
    })  # fmt: skip
    return [
        f"config key 'modal.truncation': static needs the static flexibility of the modes left "
        f"out, which the imported basis of model {m} (models.{m}.basis) does not carry: set "
        "modal.truncation: none"
        for m in models
    ]


def _where(config: dict[str, Any], variant: str, section: str, key: str) -> str:
    """The config key a user edits for ``section.key`` of a variant."""
    own = config.get("variants", {}).get(variant, {}).get(section, {})
    return f"variants.{variant}.{section}.{key}" if key in own else f"{section}.{key}"


def _geometry_messages(config: dict[str, Any], variants: dict[str, dict]) -> list[str]:
    """The geometry of every variant's structure and F-rail
    (``structure.bridge.geometry_problems``), and a model without the F-rail on girders in
    sequence (its magnets would act on the joint gaps)."""
    out = []
    for name in variants:
        built = variant_model(config, variants, name)
        if "structure" not in built:  # an imported basis: its file is checked when read
            continue
        where = f"structures.{built['model']['structure']}"
        structure, track = built["structure"], built.get("track")
        for key, text in geometry_problems(structure, track):
            section, _, rest = key.partition(".")
            key = _where(config, name, section, rest) if section == "track" else f"{where}.{key}"
            out.append(
                f"config key '{key}'"
                + (f" (variant {name})" if name not in config["models"] else "")
                + f": {text}"
            )
        if track is None and len(structure["spans"]) > 1:
            out.append(
                f"config key 'models.{variants[name]['base']}.track': a model without the "
                f"F-rail on "
                f"{where} (girders in sequence) would load the joint gaps; use track: f_rail"
            )
    return list(dict.fromkeys(out))


def _duplicate_messages(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """A variant or case of the config's own sections that runs exactly what another one runs
    under another name would be computed twice and could be read as a different result."""

    def fingerprint(obj: Any) -> str:
        return json.dumps(obj, sort_keys=True, default=str)

    out = []
    seen: dict[str, str] = {}
    for name in variants:
        key = fingerprint(variant_sections(config, variants, name))
        if key in seen and name in config.get("variants", {}):
            out.append(
                f"config key 'variants.{name}': builds the same model as variant "
                f"{seen[key]!r} (same base and sections); remove one or change it"
            )
        seen.setdefault(key, name)
    seen = {}
    for name, case in cases.items():
        key = fingerprint(case)
        if key in seen and name in config.get("cases", {}):
            out.append(
                f"config key 'cases.{name}': runs the same as case {seen[key]!r} (same model "
                "and parameters); remove one or change it"
            )
        seen.setdefault(key, name)
    return out


def _run_size_messages(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """The time-step guard of every case (``timestep.case_messages``) and the smallest memory
    its histories need (no bridge mode counted), against ``simulation.memory_limit``."""
    sections = {name: case_sections(config, variants, case) for name, case in cases.items()}
    observers = {name: s["controller"]["observer"]["omega"] for name, s in sections.items()}
    out = timestep.case_messages(config, cases, observers)
    limit = config["simulation"]["memory_limit"]
    for name, case in cases.items():
        length = structure_length(config, variants, case["model"])
        size = run_size(case, sections[name], 0, length)
        too_big = timestep.memory_problem(name, size, limit, "at least ")
        if too_big:
            out.append(f"config key 'cases.{name}': {too_big} (bridge modes not yet counted)")
    return out


def run_size(
    case: dict[str, Any], sections: dict[str, dict[str, Any]], n_modes: int, length: float
):
    """``timestep.RunSize`` of one case with ``n_modes`` bridge modes on a structure of
    ``length`` [m] (without the lead-in of a continuous rail, which the run adds and checks
    exactly)."""
    sim = sections["simulation"] | {k: case[k] for k in ("dt", "output_stride") if k in case}
    if case.get("irregularity_seed") is not None:
        sim = sim | {"approach": sections["irregularity"]["approach"]}
    train = build_train(sections["train"])
    speed = case["speed_kmh"] / 3.6
    steps = timestep.n_steps(length, train.length, speed, sim)
    return timestep.RunSize(steps, sim["output_stride"], n_modes, train.n_points, train.n_modules)


def _vehicle_messages(config: dict[str, Any], variants: dict[str, dict]) -> list[str]:
    """Every variant's train and controller must build (a positive levitation stiffness) and
    levitate stably on a rigid guideway (``stability.coupled_poles``, no bridge mode):
    unstable gains are refused before any job; the coupled check with the bridge modes
    follows in the run."""
    out, seen = [], set()
    for name in variants:
        s = variant_sections(config, variants, name)
        vehicle = {k: s[k] for k in ("train", "electromagnet", "controller")}
        key = json.dumps(vehicle, sort_keys=True)
        if key in seen:
            continue
        seen.add(key)
        where = "controller" if name in config["models"] else f"variants.{name}"
        try:
            train = build_train(s["train"])
            ctrl = build_controller(s["electromagnet"], s["controller"], train.static_force)
        except ValueError as e:
            out.append(f"config key '{where}': {e}")
            continue
        p = coupled_poles(train, ctrl)
        if not p.stable:
            out.append(
                f"config key '{where}': the train levitates unstably on a rigid guideway with "
                f"these gains (a pole with real part {p.max_real:+.3g} 1/s; least-damped "
                f"oscillation {p.freq:.2f} Hz at {100 * p.zeta:.2f} %): check controller.kp, "
                "kv, ka, ki and controller.observer"
            )
    return out


def identification_messages(config: dict[str, Any], schema_path: Any = None) -> list[str]:
    """Problems of the ``identification`` section, each naming its key: an unknown whose key is
    not a config value, a range with min >= max, a range end or choice that the config schema
    or the time-step guard refuses at that key (a negative damping, a load model that does not
    exist, an observer too fast for dt), a fit row that is not a reported id."""
    ident = config.get("identification")
    if not ident:
        return []
    problems = []
    base = {k: config[k] for k in config if k != "identification"}
    for name, u in ident["unknowns"].items():
        where = f"identification.unknowns.{name}"
        values = list(u.get("choices", []))
        if "range" in u:
            lo, hi = u["range"]
            if not lo < hi:
                problems.append(f"config key '{where}.range': min {lo} is not below max {hi}")
                continue
            values = [lo, hi]
        for v in values:
            try:
                trial = set_key(base, u["key"], v)
            except (KeyError, IndexError, ValueError, TypeError):
                problems.append(f"config key '{where}.key': {u['key']!r} is not a config value")
                break
            detail = "; ".join(schema_messages(trial, schema_path or SCHEMA))
            if not detail:  # a sample there must pass the time-step guard too
                probe = {"probe": {"speed_kmh": ident["speed_kmh"]}}  # any model: dt only
                detail = "; ".join(timestep.case_messages(trial, probe))
            if detail:
                problems.append(f"config key '{where}': value {v!r} at {u['key']}: {detail}")
    known = set(MEASURES)
    problems += [
        f"config key 'identification.fit': {row!r} is not a reported id"
        for row in ident["fit"]
        if row not in known
    ]
    for name in ident.get("identified", {}):
        if name not in ident["unknowns"]:
            problems.append(
                f"config key 'identification.identified.{name}': not an unknown "
                f"(known: {sorted(ident['unknowns'])})"
            )
    return problems


def uq_messages(config: dict[str, Any]) -> list[str]:
    """Problems of the ``uq`` section, each naming its key: runs per scenario not a power of
    two (the Sobol' sequence's balance), a surrogate order whose terms the runs per scenario
    (the UQ's and the identification design's) cannot support at ``OVERSAMPLING`` runs per
    term, held-out folds that leave a fold empty."""
    from ..analysis import surrogate

    cfg, ident = config.get("uq"), config.get("identification")
    if not cfg or not ident:
        return []
    problems = []
    n = cfg["runs_per_scenario"]
    if n & (n - 1):
        problems.append(
            f"config key 'uq.runs_per_scenario': {n} is not a power of two (Sobol' points "
            f"keep their balance in powers of two: {1 << (n.bit_length() - 1)} or "
            f"{1 << n.bit_length()})"
        )
    dims = sum("range" in u for u in ident["unknowns"].values())
    runs = n + ident["design_per_choice"]
    order = cfg["surrogate"]["max_order"]
    if surrogate.n_terms(dims, order) * surrogate.OVERSAMPLING > runs:
        problems.append(
            f"config key 'uq.surrogate.max_order': order {order} has "
            f"{surrogate.n_terms(dims, order)} terms in {dims} unknowns, more than {runs} runs "
            f"per scenario support at {surrogate.OVERSAMPLING} per term (uq.runs_per_scenario "
            f"{n} + identification.design_per_choice {ident['design_per_choice']}); allowed: "
            f"1..{surrogate.max_supported_order(dims, runs)}"
        )
    if cfg["surrogate"]["folds"] > runs:
        problems.append(
            f"config key 'uq.surrogate.folds': {cfg['surrogate']['folds']} folds, more than "
            f"the {runs} runs per scenario"
        )
    return problems
