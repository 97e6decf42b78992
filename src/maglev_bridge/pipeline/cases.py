"""Parameter studies as config entries: expansion into model variants and cases.

A *model variant* is a named modal basis: a base model (an entry of ``models``: a structure and
its track option) plus overrides of the ``bridge``,
``track``, ``train``, ``electromagnet`` and ``controller`` sections. A *case* runs a variant at
a speed, optionally on an irregular guideway.
``expand`` turns the ``studies`` section into variants and cases (named after their parameters)
and merges them with the config's own ``cases``; a case that two studies share (``A_100``) is run
once. Names:

* speed sweep and structures against speed (``viaduct``): ``{model}_{speed_kmh}``;
* irregularity: ``{model}_{speed_kmh}_r{seed}``;
* track parameters: variants ``{model}_k{k_support in MN/m}`` and ``{model}_s{support spacing
  in m}``, cases ``{variant}_{speed_kmh}``;
* composite action: variants ``{model}_kl{bed_longitudinal_stiffness in MN/m}``, cases
  ``{variant}_{speed_kmh}`` and the reference model's ``{reference}_{speed_kmh}``.

The config's own ``variants`` section adds named variants by hand, so a new study can be plain
config entries (variants and cases) plus one rule that collects their metrics.
"""

from __future__ import annotations

import copy
import json
from typing import Any

from ..catalogue import STUDIES
from ..vehicle.registry import EMS, SECTIONS


def tree_copy(obj: Any) -> Any:
    """A deep copy of config data (dicts, lists, scalars): ``copy.deepcopy``'s result, four
    times faster (no memo; config data holds no cycles and no shared objects that matter)."""
    if isinstance(obj, dict):
        return {k: tree_copy(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [tree_copy(v) for v in obj]
    return copy.deepcopy(obj) if not isinstance(obj, str | int | float | bool | None) else obj


def merge(base: dict[str, Any], override: dict[str, Any]) -> dict[str, Any]:
    """Deep merge: ``override`` wins, nested dicts merge."""
    out = tree_copy(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge(out[key], value)
        else:
            out[key] = tree_copy(value)
    return out


def speeds(spec: dict[str, float] | list[float]) -> list[float]:
    """A list of speeds [km/h] from a list or {start, stop, step} (stop included)."""
    if isinstance(spec, list):
        return [float(v) for v in spec]
    n = int(round((spec["stop"] - spec["start"]) / spec["step"]))
    return [float(spec["start"] + k * spec["step"]) for k in range(n + 1)]


def spacing_overrides(spacing: float, girder_dx: float) -> dict:
    """Track overrides for another rail-bed spacing: eight F-rail elements per bay (the beds
    follow from ``track.bed_end_distance``, ``structure.bridge.bed_pieces``); every bed must
    fall on a girder node."""
    if abs(spacing / girder_dx - round(spacing / girder_dx)) > 1e-9:
        raise ValueError(
            f"studies.track_parameters.support_spacing: {spacing} m puts rail "
            f"beds off the {girder_dx} m girder mesh"
        )
    return {"support_spacing": spacing, "rail_dx": spacing / 8}


def _name(x: float) -> str:
    return f"{x:g}"


def _sweep(config: dict[str, Any], s: dict[str, Any]) -> tuple[dict, dict]:
    """Models x parameter values x vehicles x speeds (``sweep_axes``): its variants and cases,
    a case naming its vehicle only where it is not the config's (so a run another study makes
    is the same case entry)."""
    axes = sweep_axes(config, s)
    variants = {row["model"]: v for row in axes.values() if (v := row.pop("variant", None))}
    cases = {}
    for name, row in axes.items():
        own = {"vehicle": row["vehicle"]} if row["vehicle"] != config["vehicle"] else {}
        cases[name] = {"model": row["model"], "speed_kmh": row["speed_kmh"]} | own
    return variants, cases


def parameter_variant(model: str, key: str, value: Any) -> tuple[str, dict[str, Any]]:
    """(name, entry) of the variant of ``model`` with the config key ``key`` (dotted, under
    a section of ``VARIANT_SECTIONS``) set to ``value``: ``{model}_{leaf}{value}``."""
    section, *path = key.split(".")
    entry: dict[str, Any] = {"base": model}
    node = entry.setdefault(section, {})
    for part in path[:-1]:
        node = node.setdefault(part, {})
    node[path[-1]] = value
    text = _name(value) if isinstance(value, int | float) else str(value)
    return f"{model}_{path[-1]}{text.replace('+', '').replace('-', 'm')}", entry


def sweep_value_key(config: dict[str, Any], variant: str) -> str | None:
    """Where a user edits the variant ``variant`` that a sweep's ``parameter`` generates
    (``parameter_variant``): ``sweeps.<name>.parameter.values``; None for another variant."""
    for name, s in config.get("sweeps", {}).items():
        param = s.get("parameter")
        for model in s["models"] if param else ():
            if any(parameter_variant(model, param["key"], v)[0] == variant
                   for v in param["values"]):  # fmt: skip
                return f"sweeps.{name}.parameter.values"
    return None


def config_value(config: dict[str, Any], model: str, key: str) -> Any:
    """The value of the dotted config ``key`` that ``model`` (a model or a variant of
    ``config["variants"]``) runs with; None where it has none."""
    section, *path = key.split(".")
    node = merge(
        config.get(section, {}), config.get("variants", {}).get(model, {}).get(section, {})
    )
    for part in path:
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def sweep_axes(config: dict[str, Any], s: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Case -> its case entry and swept values of a ``sweep`` study entry: every model of
    ``models`` x value of ``parameter`` (``{key, values}``: a model variant per value,
    ``parameter_variant``, its entry under ``variant``) x vehicle of ``vehicles`` (default:
    the config's) x speed of ``speeds_kmh``. Named ``{model}_{speed_kmh}``, the variant's name
    for the model (the model itself at the value it runs with) and ``_{vehicle}`` after it
    for a vehicle other than the config's, so the paper's runs are shared."""
    out = {}
    param = s.get("parameter")
    values = param["values"] if param else [None]
    for model in s["models"]:
        for value in values:
            name, variant = (
                parameter_variant(model, param["key"], value)
                if param and value != config_value(config, model, param["key"])
                else (model, None)
            )
            for vehicle in s.get("vehicles", [config["vehicle"]]):
                for v in speeds(s["speeds_kmh"]):
                    suffix = "" if vehicle == config["vehicle"] else f"_{vehicle}"
                    row = {"model": name, "speed_kmh": v, "vehicle": vehicle}
                    if param:
                        row |= {"parameter": value, "variant": variant}
                    out[f"{name}_{_name(v)}{suffix}"] = row
    return out


def _irregularity(config: dict[str, Any], s: dict[str, Any]) -> tuple[dict, dict]:
    """Each model smooth and on every seed's random profile: ``{model}_{speed_kmh}[_r{seed}]``."""
    cases = {}
    for model in s["models"]:
        v = float(s["speed_kmh"])
        cases[f"{model}_{_name(v)}"] = {"model": model, "speed_kmh": v}
        for seed in s["seeds"]:
            cases[f"{model}_{_name(v)}_r{seed}"] = {
                "model": model,
                "speed_kmh": v,
                "irregularity_seed": int(seed),
            }
    return {}, cases


def _track_parameters(config: dict[str, Any], s: dict[str, Any]) -> tuple[dict, dict]:
    """Variants of fastener stiffness and bed spacing, each at the study's speed."""
    own = track_parameter_variants(config, s)
    v = float(s["speed_kmh"])
    return own, {f"{name}_{_name(v)}": {"model": name, "speed_kmh": v} for name in own}


def _composite(config: dict[str, Any], s: dict[str, Any]) -> tuple[dict, dict]:
    """Variants of the beds' longitudinal stiffness, each and the reference at the speed."""
    own = composite_variants(config, s)
    v = float(s["speed_kmh"])
    cases = {f"{name}_{_name(v)}": {"model": name, "speed_kmh": v} for name in own}
    return own, cases | {f"{s['reference']}_{_name(v)}": {"model": s["reference"], "speed_kmh": v}}


EXPANSIONS = {  # study kind (catalogue.KINDS) -> (variants, cases) of its config entry
    "speed_sweep": _sweep,
    "sweep": _sweep,
    "irregularity": _irregularity,
    "track_parameters": _track_parameters,
    "composite": _composite,
}


def expand(config: dict[str, Any]) -> tuple[dict[str, dict], dict[str, dict]]:
    """(variants, cases): variants map name -> {base, bridge, track} overrides; cases map name ->
    case entry (model = a variant name). Each study of ``config["studies"]`` expands by its
    kind in ``catalogue.STUDIES``; an unknown study is refused, naming it."""
    variants: dict[str, dict] = {m: {"base": m} for m in config["models"]}
    variants |= copy.deepcopy(config.get("variants", {}))  # user-defined model variants
    cases: dict[str, dict] = {}
    kinds = [(STUDIES[n].kind if n in STUDIES else None, n, s)
             for n, s in config.get("studies", {}).items()]  # fmt: skip
    for kind, name, spec in [
        *kinds,
        *(("sweep", n, s) for n, s in config.get("sweeps", {}).items()),
    ]:
        if kind is None:
            raise ValueError(f"config key 'studies.{name}': not a study (known: {list(STUDIES)})")
        own_variants, own_cases = EXPANSIONS[kind](config, spec)
        for key, value in own_variants.items():
            variants.setdefault(key, value)
        cases |= own_cases
    cases |= config.get("cases", {})
    if config.get("identification", {}).get("identified"):
        ident_variants, ident_cases = identified_cases(config, cases)
        variants |= ident_variants
        cases |= ident_cases
    return variants, cases


IDENTIFIED = "id"  # suffix of the identified variants: A_id, B_id


def identified_cases(
    config: dict[str, Any], cases: dict[str, dict]
) -> tuple[dict[str, dict], dict[str, dict]]:
    """Variants ``{model}_id`` (the identified set of ``identification.identified`` applied to
    each model of the paper's cases) and the paper's cases on them (``A_100`` -> ``A_id_100``)."""
    from ..analysis.identification import apply, unknowns

    spec = unknowns(config["identification"]["unknowns"])
    full = apply(config, config["identification"]["identified"], spec)
    sections = {key: full[key] for key in VARIANT_SECTIONS}
    names = [n for n in paper_case_names(config) if n in cases]  # the rest: config._references
    models = dict.fromkeys(cases[name]["model"] for name in names)
    variants = {f"{m}_{IDENTIFIED}": {"base": m} | copy.deepcopy(sections) for m in models}
    out = {}
    for name in names:
        case = cases[name]
        model = f"{case['model']}_{IDENTIFIED}"
        out[identified_name(name, case["model"])] = case | {"model": model}
    return variants, out


def identified_name(case: str, model: str) -> str:
    """``A_100_L7.2`` on model A -> ``A_id_100_L7.2``."""
    return f"{model}_{IDENTIFIED}" + case[len(model) :]


def paper_case_names(config: dict[str, Any]) -> list[str]:
    """The cases the paper's comparison reads: both models and the single-local-mode runs."""
    paper = config["paper"]
    return list(dict.fromkeys([*paper["cases"].values(), *paper["single_mode_cases"].values()]))


VARIANT_SECTIONS = ("bridge", "track", "train", "electromagnet", "controller")


def variant_sections(
    config: dict[str, Any], variants: dict[str, dict], name: str
) -> dict[str, Any]:
    """The config sections of a variant (each base section merged with the variant's
    overrides), with its base model."""
    v = variants[name]
    return {"base": v["base"]} | {
        key: merge(config[key], v.get(key, {})) for key in VARIANT_SECTIONS
    }


def variant_model(config: dict[str, Any], variants: dict[str, dict], name: str) -> dict:
    """What a variant is built from (``structure.bridge.model_sections``: its model and
    structure entries, ``bridge`` and, with the F-rail, ``track``), its overrides merged."""
    from ..structure.bridge import model_sections

    sections = variant_sections(config, variants, name)
    return model_sections(config | sections, sections["base"])


def modal_sections(config: dict[str, Any], variants: dict[str, dict], name: str) -> dict:
    """What the modal basis of a variant reads: ``variant_model`` as far as it shapes the
    modes (``structure.bridge.modal_inputs``)."""
    from ..structure.bridge import modal_inputs

    return modal_inputs(variant_model(config, variants, name))


def basis_names(config: dict[str, Any], variants: dict[str, dict]) -> dict[str, str]:
    """Variant -> the variant whose modal basis it runs on: the first (in ``variants`` order,
    the models first) with the same ``modal_sections``. A basis is keyed by what shapes the
    modes (structure, track, sections, mesh), never by the train, the controller or the
    damping: variants that differ only there share one modal job."""
    first: dict[str, str] = {}
    out = {}
    for name in variants:
        key = json.dumps(modal_sections(config, variants, name), sort_keys=True, default=str)
        out[name] = first.setdefault(key, name)
    return out


def structure_length(config: dict[str, Any], variants: dict[str, dict], name: str) -> float:
    """Length [m] of the structure a variant's train crosses."""
    from ..structure import bridge

    built = variant_model(config, variants, name)
    if bridge.imported(built["model"]):
        return float(built["model"]["length"])
    return bridge.structure_length(built["structure"])


def case_sections(config: dict[str, Any], variants: dict[str, dict], case: dict) -> dict:
    """Every section a coupled run of ``case`` reads (``runner.run_case``): its vehicle's
    (``vehicle_sections``), ``track`` only for a model with the F-rail, ``irregularity`` only
    for a case with ``irregularity_seed``."""
    from ..structure.bridge import with_track
    from ..structure.residual import run_modal

    sections = variant_sections(config, variants, case["model"])
    entry = config["models"][sections.pop("base")]
    for key in VEHICLE_SECTIONS:  # the vehicle's, from its entry (vehicle_sections)
        del sections[key]
    sections |= vehicle_sections(config, case_vehicle(config, case), variants[case["model"]])
    if not with_track(entry):
        del sections["track"]  # a model without F-rail reads no track section
    sections["simulation"] = config["simulation"]
    sections["modal"] = run_modal(config["modal"], entry)  # the model's own truncation
    if case.get("irregularity_seed") is not None:
        sections["irregularity"] = config["irregularity"]
    return sections


def case_vehicle(config: dict[str, Any], case: dict[str, Any]) -> str:
    """The vehicle entry a case runs: its own ``vehicle`` or the config's ``vehicle``."""
    return case.get("vehicle", config["vehicle"])


def vehicle_sections(
    config: dict[str, Any], name: str, variant: dict[str, Any] | None = None
) -> dict[str, Any]:
    """The sections of the vehicle ``name`` of ``vehicles``: ``vehicle``, the entry's type and
    own parameters, and the config sections its type reads (``vehicle.registry.SECTIONS``:
    ``ems_modules``' train, electromagnet and controller), each with the entry's overrides and
    then ``variant``'s (a model variant's entry) merged."""
    entry, variant = config["vehicles"][name], variant or {}
    own = SECTIONS[entry["type"]]
    out = {k: merge(merge(config[k], entry.get(k, {})), variant.get(k, {})) for k in own}
    return out | {"vehicle": {k: v for k, v in entry.items() if k not in own}}


VEHICLE_SECTIONS = SECTIONS[EMS]  # the config sections a vehicle entry may override


def track_parameter_variants(config: dict[str, Any], s: dict[str, Any]) -> dict[str, dict]:
    """The variants of the track-parameter study only (the base model for the default values,
    ``{model}_k{MN/m}`` and ``{model}_s{m}`` for the others), in the study's order."""
    track = config["track"]
    base = s["model"]
    out: dict[str, dict] = {}
    for k in s["k_support"]:
        name = base if k == track["k_support"] else f"{base}_k{_name(k / 1e6)}"
        out.setdefault(
            name, {"base": base} | ({} if name == base else {"track": {"k_support": float(k)}})
        )
    for spacing in s["support_spacing"]:
        name = base if spacing == track["support_spacing"] else f"{base}_s{_name(spacing)}"
        structure = config["structures"][config["models"][base]["structure"]]
        overrides = spacing_overrides(spacing, structure["girder_dx"])
        out.setdefault(name, {"base": base} | ({} if name == base else {"track": overrides}))
    return out


def track_parameter_rows(config: dict[str, Any], variants: dict[str, dict]) -> list[dict]:
    """(variant, k_support, support_spacing, case) of the track-parameter study."""
    s = config["studies"]["track_parameters"]
    rows = []
    for name in track_parameter_variants(config, s):
        v = variants[name]
        track = merge(config["track"], v.get("track", {}))
        rows.append(
            {
                "variant": name,
                "k_support": track["k_support"],
                "support_spacing": track["support_spacing"],
                "case": f"{name}_{_name(s['speed_kmh'])}",
            }
        )
    return rows


COMPOSITE_KEY = "bed_longitudinal_stiffness"


def composite_variants(config: dict[str, Any], s: dict[str, Any]) -> dict[str, dict]:
    """The variants of the composite-action study: the base model where the stiffness is the
    config's own, ``{model}_kl{MN/m}`` for the others, in the study's order."""
    own = config["track"].get(COMPOSITE_KEY, 0.0)
    out: dict[str, dict] = {}
    for k in s[COMPOSITE_KEY]:
        name = s["model"] if k == own else f"{s['model']}_kl{_name(k / 1e6)}"
        track = {} if k == own else {"track": {COMPOSITE_KEY: float(k)}}
        out.setdefault(name, {"base": s["model"]} | track)
    return out


def composite_rows(config: dict[str, Any], study: str) -> list[dict]:
    """(variant, bed_longitudinal_stiffness, physical, case) of a composite-action study;
    ``physical``: the stiffness lies in the study's ``physical_range``."""
    s = config["studies"][study]
    lo, hi = s["physical_range"]
    rows = []
    for name, v in composite_variants(config, s).items():
        k = v.get("track", {}).get(COMPOSITE_KEY, config["track"].get(COMPOSITE_KEY, 0.0))
        case = f"{name}_{_name(s['speed_kmh'])}"
        rows.append({"variant": name, COMPOSITE_KEY: k, "physical": bool(lo <= k <= hi),
                     "case": case})  # fmt: skip
    return rows


def sweep_table_axes(config: dict[str, Any], name: str) -> dict[str, dict[str, Any]]:
    """Case -> the swept values of the sweep ``name`` of ``config["sweeps"]`` (its table's
    axis columns): ``model`` (the study's), ``speed_kmh``, ``vehicle`` where it sweeps
    vehicles and the parameter's key where it sweeps one."""
    spec = config["sweeps"][name]
    out = {}
    for case, row in sweep_axes(config, spec).items():
        model = row["variant"]["base"] if row.get("variant") else row["model"]
        axes = {"model": model, "speed_kmh": row["speed_kmh"]}
        if "vehicles" in spec:
            axes["vehicle"] = row["vehicle"]
        if "parameter" in spec:
            axes[spec["parameter"]["key"]] = row["parameter"]
        out[case] = axes
    return out


def study_cases(config: dict[str, Any], study: str) -> list[str]:
    """The cases one study of ``studies`` runs, in a stable order (no sweep's, no config
    case's, no identified one)."""
    only = {k: v for k, v in config.items() if k not in ("identification", "sweeps")}
    _, cases = expand(only | {"studies": {study: config["studies"][study]}, "cases": {}})
    return list(cases)
