"""Refusals that need the physics, run on every expanded variant and case when the config is
validated (``validate.validate``), before any job: the geometry of every structure and its
F-rail, train gains,
duplicates, the time step and the memory of each run (``timestep``). Each message names the
config key a user edits.
"""

from __future__ import annotations

import json
import os
from typing import Any

import numpy as np

from .. import quantities
from ..analysis.compare import MEASURES
from ..analysis.identification import set_key
from ..catalogue import PAPER_LOWPASS
from ..errors import ParameterError
from ..interaction import timestep
from ..interaction.stability import coupled_poles
from ..structure.bridge import geometry_problems, line_nodes
from ..vehicle import registry
from ..vehicle.control import check_authority
from .cases import (
    case_sections,
    case_vehicle,
    structure_length,
    sweep_value_key,
    variant_model,
    variant_sections,
    vehicle_sections,
)
from .config import SCHEMA, schema_messages


def problems(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """Every problem of the expanded variants and cases (see the module docstring); the run
    sizes only once every variant's structure and train build."""
    built = _geometry_messages(config, variants) + _vehicle_messages(config, variants, cases)
    first = (
        _ordering_messages(config, variants)
        + _case_name_messages(config, cases)
        + built
        + _duplicate_messages(config, variants, cases)
    )
    if built:  # a structure or a train that does not build has no run size
        return list(dict.fromkeys(first))
    return (
        first
        + _modal_memory_messages(config, variants)
        + _run_size_messages(config, variants, cases)
        + _imported_messages(config, variants, cases)
    )


def _imported_messages(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """An imported basis carries no static flexibility: its model runs with truncation
    ``none`` (``residual.model_truncation``), and a ``static`` or ``augmented`` set on its
    entry is refused, naming the key."""
    del variants, cases  # every imported model is checked, run or not
    return [
        f"config key 'models.{name}.truncation': {entry['truncation']} needs the static "
        f"flexibility of the modes left out, which the imported basis (models.{name}.basis) does "
        "not carry: only none"
        for name, entry in config["models"].items()
        if "basis" in entry and entry.get("truncation", "none") != "none"
    ]


def _ordering_messages(config: dict[str, Any], variants: dict[str, dict]) -> list[str]:
    """Cross-field rules the schema cannot state, each naming its key: every spectrum band
    and the gap limits ascending; the low-pass cut-offs ascending and holding the paper's;
    the rated gap within the gap limits (for every variant's ``electromagnet.c0``); the modal
    cut-off at or above the highest low-pass cut-off (its rows need the modes below it) and
    below the pseudo-modes'; positions on a span
    (diaphragms, bearings) unique."""
    out = []
    lowpass = config["metrics"]["lowpass"]
    high = max(lowpass)
    if list(lowpass) != sorted(lowpass):
        out.append(f"config key 'metrics.lowpass': {lowpass} must ascend")
    for band, keys in quantities.clashes(config["metrics"]).items():
        group = "acc_bands" if band in config["metrics"]["acc_bands"] else "force_bands"
        out.append(f"config key 'metrics.{group}.{band}': the band's result keys {keys} are "
                   "those of another result (quantities); name it otherwise")  # fmt: skip
    lacking = [f for f in PAPER_LOWPASS if f not in lowpass]
    if lacking:
        out.append(f"config key 'metrics.lowpass': {lowpass} lacks the paper's cut-offs "
                   f"{lacking} Hz (catalogue.PAPER_LOWPASS: its rows and Figs. 9-10 read them); "
                   "keep them and add others")  # fmt: skip
    for group in ("acc_bands", "force_bands"):
        for name, (lo, hi) in config["metrics"][group].items():
            if not lo < hi:
                out.append(f"config key 'metrics.{group}.{name}': [{lo}, {hi}] must ascend")
    pairs = {"irregularity.wavelengths": config.get("irregularity", {}).get("wavelengths")}
    pairs |= {f"studies.{n}.physical_range": st.get("physical_range")
              for n, st in config.get("studies", {}).items()}  # fmt: skip
    for key, pair in pairs.items():
        if pair is not None and not pair[0] < pair[1]:
            out.append(f"config key '{key}': {pair} must ascend ([low, high])")
    beta, gamma = config["simulation"]["newmark"]["beta"], config["simulation"]["newmark"]["gamma"]
    if 2 * beta < gamma:
        out.append(
            f"config key 'simulation.newmark.beta': {beta} with gamma {gamma} is only "
            "conditionally stable; the time-step guard assumes an unconditionally stable "
            f"Newmark scheme, 2 beta >= gamma (allowed range [{gamma / 2:g}, 0.5])"
        )
    g_lo, g_hi = config["simulation"]["gap_limits"]
    if not g_lo < g_hi:
        out.append(f"config key 'simulation.gap_limits': [{g_lo}, {g_hi}] must ascend")
    else:
        for name in variants:
            c0 = variant_sections(config, variants, name)["electromagnet"]["c0"]
            if not g_lo < c0 < g_hi:
                key = _where(config, name, "electromagnet", "c0")
                out.append(f"config key '{key}': the rated gap {c0} m lies outside "
                           f"simulation.gap_limits [{g_lo}, {g_hi}] m")  # fmt: skip
        for name, entry in config["vehicles"].items():
            c0 = entry.get("electromagnet", {}).get("c0")
            if c0 is not None and not g_lo < c0 < g_hi:
                out.append(f"config key 'vehicles.{name}.electromagnet.c0': the rated gap {c0} "
                           f"m lies outside simulation.gap_limits [{g_lo}, {g_hi}] m")  # fmt: skip
    f_max = config["modal"]["f_max"]
    if f_max < high:
        out.append(
            f"config key 'modal.f_max': {f_max:g} Hz is below the {high:g} Hz low-pass cut-off "
            f"(metrics.lowpass): its rows and Table 2's local modes need the modes up to "
            f"it (allowed range [{high:g}, 1000])"
        )
    aug = config["modal"]["augmented_f_max"]
    if config["modal"]["truncation"] == "augmented" and not aug > f_max:
        out.append(
            f"config key 'modal.augmented_f_max': {aug:g} Hz is not above modal.f_max = "
            f"{f_max:g} Hz: the pseudo-modes stand for the modes above the cut-off "
            f"(allowed range ({f_max:g}, 2000])"
        )
    for name, st in config["structures"].items():
        for key in ("diaphragm_x", "bearings_x"):
            xs = st.get(key, [])
            if len(set(xs)) < len(xs):
                twice = sorted({x for x in xs if xs.count(x) > 1})
                out.append(f"config key 'structures.{name}.{key}': {twice} appear twice "
                           "(positions must be unique)")  # fmt: skip
    out += _wavelength_messages(config, variants)
    return list(dict.fromkeys(out))


def _wavelength_messages(config: dict[str, Any], variants: dict[str, dict]) -> list[str]:
    """A local-mode wavelength must fit the structure it is a mode of (the paper's model A for
    the tables and figures, the case's model for a case): longer, the nearest mode is not a
    local one and would be reported as if it were."""
    from ..catalogue import PAPER

    out = []
    paper_model = PAPER.track
    keys = {f"modal.{k}": config["modal"][k] for k in ("table2_wavelengths", "fig13_wavelengths")}
    keys |= {f"paper.{k}": config["paper"][k] for k in ("local_wavelengths", "fig14_wavelengths")}
    checks = [(k, v, paper_model) for k, v in keys.items() if paper_model in variants]
    checks += [(f"cases.{n}.local_wavelengths", c["local_wavelengths"], c["model"])
               for n, c in config.get("cases", {}).items()
               if c.get("local_wavelengths") and c["model"] in variants]  # fmt: skip
    for key, values, model in checks:
        length = structure_length(config, variants, model)
        long = [w for w in values if w > length]
        if long:
            out.append(f"config key '{key}': {long} m exceed the {length:g} m structure of "
                       f"model {model} (a local mode is shorter than its structure)")  # fmt: skip
    return out


def _case_name_messages(config: dict[str, Any], cases: dict[str, dict]) -> list[str]:
    """A configured case whose name states a speed (``<model>_<speed_kmh>[_...]``) runs at
    that speed, and a case's own ``f_max`` lies within the basis' (``modal.f_max``): the
    paper and the tables read a case by its name, and a case cannot keep modes the basis
    does not have."""
    out = []
    for name, case in config.get("cases", {}).items():
        model = case["model"]
        rest = name[len(model) + 1 :].split("_")[0] if name.startswith(f"{model}_") else ""
        try:
            stated = float(rest)
        except ValueError:
            stated = None
        if stated is not None and stated != case["speed_kmh"]:
            out.append(
                f"config key 'cases.{name}.speed_kmh': {case['speed_kmh']:g} km/h, but the "
                f"name states {stated:g} km/h (<model>_<speed_kmh>[_...]): rename the case or "
                "fix its speed"
            )
    f_max = config["modal"]["f_max"]
    for name, case in cases.items():
        if case.get("f_max", 0.0) > f_max:
            out.append(
                f"config key 'cases.{name}.f_max': {case['f_max']:g} Hz is above the basis "
                f"cut-off modal.f_max = {f_max:g} Hz (allowed range [10, {f_max:g}])"
            )
    return out


def _where(
    config: dict[str, Any], variant: str, section: str, key: str, vehicle: str | None = None
) -> str:
    """The config key a user edits for ``section.key`` of a variant (and its vehicle): the
    variant's override (a sweep's values for the variant its parameter makes), the vehicle
    entry's, else the base section's."""
    own = config.get("variants", {}).get(variant, {}).get(section, {})
    if key in own:
        return f"variants.{variant}.{section}.{key}"
    swept = sweep_value_key(config, variant)
    if swept:
        return swept
    entry = config["vehicles"][vehicle] if vehicle else {}
    if key in entry.get(section, {}):
        return f"vehicles.{vehicle}.{section}.{key}"
    if entry and entry["type"] != registry.EMS:
        return f"vehicles.{vehicle}"
    return f"{section}.{key}"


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


MODAL_BASE_MB = 320  # a modal job's memory beside its basis (measured 183 MB on model A's
# 0.2 m mesh once the config validation stopped importing scipy.stats and pandas, 2026-12-25;
# the same stage peaked 76 MB higher in a second venv of the same package versions,
# unexplained)
MODAL_PER_BASIS = 5  # peak RSS per byte of the residual-flexibility matrices (measured 4.4-5.3:
# the sparse solves' copies and the npz write; model B 0.01-0.05 m, model A 0.05 m meshes)


def flexibility_mb(structure: dict[str, Any], track: dict[str, Any] | None) -> float:
    """Size [MB] of a basis' residual-flexibility matrices: three of the loaded line,
    (2 n)^2 doubles (flex_loaded, flex2_loaded and flex_rail or flex_girder's square), and one
    of the girder line against it, (2 n_g)(2 n) (``structure.residual``)."""
    n, n_g = line_nodes(structure, track)
    return (3 * (2 * n) ** 2 + (2 * n_g) * (2 * n)) * 8 / 1e6


def modal_memory_mb(structure: dict[str, Any], track: dict[str, Any] | None) -> int:
    """Memory [MB] a ``modal`` job declares: its residual-flexibility matrices
    (``flexibility_mb``) times the measured peak-to-matrices ratio, plus its base.
    Peak RSS measured on 2026-12-24 (one process, this stage): model B at girder_dx 0.2 /
    0.05 / 0.02 / 0.01 m 207 / 323 / 850 / 2694 MB, model A at 0.2 m 221 MB and at 0.05 m
    with rail_dx 0.05 m 384 MB (460 MB in a fresh clone's venv); 37 MB less each on
    2026-12-25 (183 / 286 / 347 MB for A 0.2 m, B 0.05 m, A 0.05 m), when the validation
    stopped importing scipy.stats and pandas; tests/physics/test_guards.py measures it again."""
    return int(MODAL_BASE_MB + MODAL_PER_BASIS * flexibility_mb(structure, track))


def machine_memory_mb() -> int:
    """Physical memory of this machine [MB]."""
    return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 1e6)


def _modal_memory_messages(config: dict[str, Any], variants: dict[str, dict]) -> list[str]:
    """A variant whose modal extraction would need more memory than the machine has is
    refused before any job, naming the mesh key that sizes it."""
    out, have = [], machine_memory_mb()
    for name in variants:
        built = variant_model(config, variants, name)
        if "structure" not in built:
            continue
        need = modal_memory_mb(built["structure"], built.get("track"))
        if need > have:
            structure = built["model"]["structure"]
            key = "track.rail_dx" if built.get("track") else f"structures.{structure}.girder_dx"
            flex = flexibility_mb(built["structure"], built.get("track"))
            out.append(
                f"config key '{key}' (model {name}): the modal extraction would need about "
                f"{need / 1e3:.1f} GB (residual flexibility matrices of {flex / 1e3:.2f} GB), "
                f"above this machine's {have / 1e3:.1f} GB: use a coarser mesh"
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
        key = fingerprint(case | {"vehicle": case_vehicle(config, case)})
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
    observers = {
        name: s["controller"]["observer"]["omega"] if registry.is_magnet(s) else None
        for name, s in sections.items()
    }
    modal = {name: s["modal"] for name, s in sections.items()}  # each model's own truncation
    out = timestep.case_messages(config, cases, observers, modal)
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
    train, _ = registry.build(sections)
    speed = case["speed_kmh"] / 3.6
    steps = timestep.n_steps(length, train.length, speed, sim)
    return timestep.RunSize(steps, sim["output_stride"], n_modes, train.n_points, train.n_modules)


def _vehicle_messages(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """Every vehicle a variant or case runs (the config's ``vehicle`` on every variant, each
    case's own on its variant, every entry of ``vehicles`` on the first model) must build
    (for EMS modules a positive levitation stiffness), space its contact points no closer
    than ``simulation.shape_step`` (the step of the tables that place them on the
    structure), keep a positive coil current over simulation.gap_limits
    (``control.check_authority``) and be stable on a rigid guideway
    (``stability.coupled_poles``, no bridge mode): refused before any job; the coupled check
    with the bridge modes follows in the run."""
    pairs = [(v, config["vehicle"]) for v in variants]
    pairs += [(c["model"], case_vehicle(config, c)) for c in cases.values()]
    pairs += [(next(iter(config["models"])), name) for name in config["vehicles"]]  # every entry
    out, seen = [], set()
    for variant, vehicle in dict.fromkeys(pairs):
        s = vehicle_sections(config, vehicle, variants[variant])
        key = json.dumps(s, sort_keys=True)
        if key in seen:
            continue
        seen.add(key)
        try:
            train, law = registry.build(s)
            if registry.is_magnet(s):
                check_authority(law, config["simulation"]["gap_limits"][0])
        except ParameterError as e:  # it names its section and key
            section, _, key = e.key.partition(".")
            out.append(f"config key '{_where(config, variant, section, key, vehicle)}': {e.reason}")
            continue
        out += _spacing_messages(config, variant, vehicle, train)
        p = coupled_poles(train, law)
        if not p.stable:
            what = (
                "the train levitates unstably on a rigid guideway with these gains"
                if registry.is_magnet(s)
                else "the vehicle is unstable on a rigid guideway"
            )
            out.append(
                f"config key '{_vehicle_key(config, variant, vehicle)}': {what} (a pole with "
                f"real part {p.max_real:+.3g} 1/s; least-damped oscillation {p.freq:.2f} Hz at "
                f"{100 * p.zeta:.2f} %)"
                + (": check controller.kp, kv, ka, ki and controller.observer"
                   if registry.is_magnet(s) else "")
            )  # fmt: skip
    return out


def _vehicle_key(config: dict[str, Any], variant: str, vehicle: str) -> str:
    """Where a vehicle's gains are edited: a variant's (a sweep's values for the variant its
    parameter makes), a vehicle entry's, the base section."""
    if variant not in config["models"]:
        return sweep_value_key(config, variant) or f"variants.{variant}"
    if (
        config["vehicles"][vehicle]["type"] != registry.EMS
        or "controller" in config["vehicles"][vehicle]
    ):
        return f"vehicles.{vehicle}"
    return "controller"


def _spacing_messages(config: dict[str, Any], variant: str, vehicle: str, train) -> list[str]:
    """Contact points closer than ``simulation.shape_step`` would share a cell of the shape
    tables that place them on the structure; sprung bodies closer than their axles overlap."""
    entry = config["vehicles"][vehicle]
    kind, axles = entry["type"], entry.get("axle_spacing", 0.0)
    if kind == registry.SPRUNG and entry.get("count", 1) > 1 and entry["spacing"] < axles:
        return [f"config key 'vehicles.{vehicle}.spacing': {entry['spacing']:g} m between body "
                f"centres, shorter than the bodies' axle_spacing {axles:g} m: they would "
                f"overlap (allowed: at least {axles:g} m)"]  # fmt: skip
    gaps = np.diff(np.sort(train.point_x(0.0)))
    step = config["simulation"]["shape_step"]
    if not len(gaps) or gaps.min() >= step * (1 - 1e-9):
        return []
    if kind != registry.EMS:
        between = entry.get("spacing", 0.0) - axles  # contacts of neighbouring bodies
        inner = (
            kind == registry.SPRUNG
            and "axle_spacing" in entry
            and (entry.get("count", 1) == 1 or axles <= between)
        )
        where = f"vehicles.{vehicle}." + ("axle_spacing" if inner else "spacing")
    else:
        where = _where(config, variant, "train", "l_s", vehicle)
    return [
        f"config key '{where}': contact points {gaps.min():g} m apart, closer than "
        f"simulation.shape_step = {step:g} m, the step of the tables that place them on the "
        f"structure (allowed: at least {step:g} m)"
    ]


def identification_messages(
    config: dict[str, Any], schema_path: Any = None
) -> tuple[list[str], bool]:
    """(problems, blocking): problems of the ``identification`` section, each naming its key:
    an unknown whose key is not a config value, a range with min >= max, a range end or choice
    that the config schema or the time-step guard refuses at that key (a negative damping, a
    load model that does not exist, an observer too fast for dt), a fit row that is not a
    reported id, an identified value that is not its unknown's. ``blocking``: one of them is a
    key or an identified value, so the identified variants cannot be built."""
    ident = config.get("identification")
    if not ident:
        return [], False
    problems, blocking = [], False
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
                blocking = True
                break
            section = u["key"].split(".")[0]  # only its section can break: validated alone
            own = schema_messages({section: trial[section]}, schema_path or SCHEMA)
            detail = "; ".join(m for m in own if m.startswith(f"config key '{section}"))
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
    before = len(problems)
    for name, value in ident.get("identified", {}).items():
        where = f"config key 'identification.identified.{name}'"
        u = ident["unknowns"].get(name)
        if u is None:
            problems.append(f"{where}: not an unknown (known: {sorted(ident['unknowns'])})")
        elif "choices" in u and value not in u["choices"]:
            problems.append(f"{where}: {value!r} is not one of {u['choices']}")
        elif "range" in u and not (
            isinstance(value, int | float) and not isinstance(value, bool)
            and u["range"][0] <= value <= u["range"][1]
        ):  # fmt: skip
            lo, hi = u["range"]
            problems.append(
                f"{where}: {value!r} is not a number within its unknown's range (allowed "
                f"range [{lo}, {hi}], identification.unknowns.{name}.range)"
            )
    return problems, blocking or len(problems) > before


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
