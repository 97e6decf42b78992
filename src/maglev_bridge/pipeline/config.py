"""Configuration: load the YAML config and validate it against the JSON schema.

Errors name the offending key as a dotted path (``bridge.girder.mass``), say what is wrong and,
for numbers, the allowed range from the schema, so a bad edit stops the run with one clear line
per problem.
"""

from __future__ import annotations

import functools
import math
import re
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from ..catalogue import STUDIES

SCHEMA = Path(__file__).resolve().parents[3] / "workflow" / "schemas" / "config.schema.yaml"


class ConfigError(ValueError):
    """The configuration does not satisfy its schema."""


def _key(path: Any) -> str:
    return ".".join(str(p) for p in path) or "<root>"


def _range(schema: dict[str, Any]) -> str:
    lo = schema.get("minimum", schema.get("exclusiveMinimum"))
    hi = schema.get("maximum", schema.get("exclusiveMaximum"))
    left = "(" if "exclusiveMinimum" in schema else "["
    right = ")" if "exclusiveMaximum" in schema else "]"
    if lo is None and hi is None:
        return ""
    low, high = "-inf" if lo is None else lo, "inf" if hi is None else hi
    return f" (allowed range {left}{low}, {high}{right})"


def _message(error: jsonschema.ValidationError, prefix: tuple[str, ...] = ()) -> str:
    path = [*prefix, *error.absolute_path]
    key = _key(path)
    if error.validator == "required":
        missing = error.message.split("'")[1]
        return f"config key '{_key([*path, missing])}' is missing"
    if error.validator == "additionalProperties":
        return f"config key '{key}': {error.message}"
    types = error.validator_value if error.validator == "type" else ()
    types = [types] if isinstance(types, str) else types
    value = error.instance
    if "integer" in types and isinstance(value, float) and value.is_integer():
        return f"config key '{key}': {value!r} is not an integer (write {int(value)})"
    if {"integer", "number"} & set(types) and isinstance(value, float):
        if not math.isfinite(value):
            return f"config key '{key}': {value!r} is not a finite number{_range(error.schema)}"
    described = error.schema.get("description", "")
    hint = f" [{described}]" if described else ""
    return f"config key '{key}': {error.message}{_range(error.schema)}{hint}"


def load_schema(schema_path: Path | str = SCHEMA) -> dict[str, Any]:
    """The config schema, its ``studies`` sections from ``catalogue.STUDIES`` (each study's
    entry is checked against the section of its kind, ``$defs.study_<kind>``)."""
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    schema = yaml.load(Path(schema_path).read_text(), loader)
    studies = schema["properties"]["studies"]
    studies["properties"] = {
        name: {"$ref": f"#/$defs/study_{s.kind}"} for name, s in STUDIES.items()
    }
    return schema


def key_unit(key: str, schema_path: Path | str = SCHEMA) -> str | None:
    """The unit of the dotted config ``key``: the first ``[...]`` of its schema description
    (``controller.kp`` -> ``A/m``); None for a key without one (a switch, a name). Raise
    ``KeyError`` naming a key the schema does not have."""
    schema = load_schema(schema_path)
    node: dict[str, Any] = schema
    for part in key.split("."):
        if "$ref" in node:
            node = schema["$defs"][node["$ref"].rsplit("/", 1)[-1]]
        if part not in node.get("properties", {}):
            raise KeyError(f"config key {key!r}: the schema has no {part!r} there")
        node = node["properties"][part]
    unit = re.search(r"\[([^\]]+)\]", node.get("description", ""))
    return unit.group(1) if unit else None


def _is_integer(_checker: Any, value: Any) -> bool:
    """An integer is an int: jsonschema's own check takes 2.0 (and True is an int to Python),
    and a float count or index crashes the code that reads it (``range``, ``np.zeros``)."""
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(_checker: Any, value: Any) -> bool:
    """A number is finite: NaN passes every range check (each comparison is false) and an
    infinity makes no length, mass or time of a run."""
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


Validator = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine_many(
        {"integer": _is_integer, "number": _is_number}
    ),
)


@functools.lru_cache(maxsize=4)
def _validator(schema_path: str) -> jsonschema.Draft202012Validator:
    return Validator(load_schema(schema_path))


@functools.lru_cache(maxsize=4)
def _sections_validator(schema_path: str) -> jsonschema.Draft202012Validator:
    """The schema without its required sections: validates some sections alone."""
    return Validator(load_schema(schema_path) | {"required": []})


def _errors(
    config: dict[str, Any], schema_path: Path | str, sections: bool = False
) -> list[jsonschema.ValidationError]:
    """Schema violations of a whole ``config``, or with ``sections`` of the sections it holds
    (a variant's merged sections, checked without validating the rest again)."""
    validator = (_sections_validator if sections else _validator)(str(schema_path))
    return sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path)))


def schema_messages(config: dict[str, Any], schema_path: Path | str = SCHEMA) -> list[str]:
    """One message per schema violation, naming the dotted key."""
    return [_message(e) for e in _errors(config, schema_path)]


def variant_messages(config: dict[str, Any], schema_path: Path | str = SCHEMA) -> list[str]:
    """Schema violations of every model variant of ``variants``, every vehicle of
    ``vehicles`` with sections of its own and every value a sweep study sets its
    ``parameter.key`` to: each base section merged with the entry's overrides is validated
    like the base (unknown keys refused), and the message names the key inside the entry
    (``variants.A_x.bridge.dampng``, ``vehicles.s1.train.l_s``,
    ``studies.s.parameter.values``)."""
    from .cases import VARIANT_SECTIONS, VEHICLE_SECTIONS, merge, parameter_variant

    out = []
    for where, keys in (("variants", VARIANT_SECTIONS), ("vehicles", VEHICLE_SECTIONS)):
        for name, v in config.get(where, {}).items():
            own = {k: merge(config[k], v[k]) for k in keys if isinstance(v.get(k), dict)}
            out += [_message(e, (where, name)) for e in _errors(own, schema_path, sections=True)]
    studies = [(f"{group}.{n}", s) for group in ("studies", "sweeps")
               for n, s in config.get(group, {}).items()]  # fmt: skip
    for name, spec in studies:
        if not isinstance(spec, dict) or "parameter" not in spec:
            continue
        key, where = spec["parameter"]["key"], f"{name}.parameter"
        section, *path = key.split(".")
        node = config.get(section, {})
        for part in path:
            node = node.get(part) if isinstance(node, dict) else None
        if node is None or isinstance(node, dict):
            out.append(f"config key '{where}.key': {key!r} is not a parameter of the config "
                       f"(a leaf under {', '.join(VARIANT_SECTIONS)})")  # fmt: skip
            continue
        for value in spec["parameter"]["values"]:
            override = parameter_variant("_", key, value)[1][section]
            trial = {section: merge(config[section], override)}
            out += [f"config key '{where}.values': {value!r} as {key}: "
                    + _message(e).split(": ", 1)[1]
                    for e in _errors(trial, schema_path, sections=True)
                    if list(e.absolute_path)[: len(path) + 1] == [section, *path]]  # fmt: skip
    return out


def validate(config: dict[str, Any], schema_path: Path | str = SCHEMA) -> dict[str, Any]:
    """Raise ``ConfigError`` listing every schema violation (base sections, then the sections
    of every model variant) or else every problem of the expanded cases and variants
    (``_case_messages``), then every bad identification entry and UQ setting (a time step
    that the runs refuse comes first, then what it means for the identification's ranges); the
    cases are not expanded while the identified set or an unknown's key is bad. Return the config
    unchanged."""
    from .guards import identification_messages, uq_messages

    messages = schema_messages(config, schema_path) or variant_messages(config, schema_path)
    if not messages:
        ident, blocking = identification_messages(config, schema_path)
        messages = ([] if blocking else _case_messages(config)) + ident + uq_messages(config)
    if messages:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(messages))
    return config


def _case_messages(config: dict[str, Any]) -> list[str]:
    """Problems of the expanded variants and cases, each naming its key: dangling references,
    geometry that does not fit its structure, duplicates, a time step that cannot
    resolve the run, histories that would not fit in ``simulation.memory_limit``."""
    from .cases import expand
    from .guards import problems

    bad = _model_references(config)
    if bad:
        return bad
    variants, cases = expand(config)
    return _references(config, variants, cases) or problems(config, variants, cases)


def _model_references(config: dict[str, Any]) -> list[str]:
    """Every model's structure must be an entry of ``structures``, every variant's base and
    every study's model an entry of ``models`` (the track-parameter study's with the F-rail),
    the default ``vehicle`` an entry of ``vehicles``."""
    models, structures = config["models"], config["structures"]
    bad = [msg for m, e in models.items() for msg in _model_entry_messages(m, e, structures)]
    bad += [
        f"config key 'variants.{v}.base': {e['base']!r} is not an entry of models "
        f"(known: {sorted(models)})"
        for v, e in config.get("variants", {}).items()
        if e["base"] not in models
    ]
    known = {**models, **config.get("variants", {})}  # a study may run a model or a variant
    for study, spec in config.get("studies", {}).items():
        for key, value in spec.items():
            if key in ("model", "models", "reference"):
                bad += [
                    f"config key 'studies.{study}.{key}': {m!r} is not an entry of models or "
                    f"variants (known: {sorted(known)})"
                    for m in ([value] if key != "models" else value)
                    if m not in known
                ]
    if config["vehicle"] not in config["vehicles"]:
        bad.append(
            f"config key 'vehicle': {config['vehicle']!r} is not an entry of vehicles "
            f"(known: {sorted(config['vehicles'])})"
        )
    tp = config.get("studies", {}).get("track_parameters")
    if tp and tp["model"] in models and models[tp["model"]]["track"] != "f_rail":
        bad.append(
            f"config key 'studies.track_parameters.model': {tp['model']!r} has no F-rail "
            "(models.<name>.track: none)"
        )
    return bad


IMPORTED = ("basis", "output", "length")  # the keys of a model built from an imported basis


def _model_entry_messages(name: str, entry: dict[str, Any], structures: dict) -> list[str]:
    """A model is built from a structure (``structure``, an entry of ``structures``) or read
    from an imported basis (``basis``, an existing CSV folder or UFF file, with ``output`` and
    ``length``), not both."""
    key = f"config key 'models.{name}"
    if "structure" in entry:
        extra = [k for k in (*IMPORTED, "truncation") if k in entry]  # a structure's: modal.
        if extra:
            return [f"{key}': {extra} belong to an imported basis, not to a structure entry"]
        if entry["structure"] not in structures:
            return [f"{key}.structure': {entry['structure']!r} is not an entry of structures "
                    f"(known: {sorted(structures)})"]  # fmt: skip
        return []
    if "basis" not in entry:
        return [f"{key}': needs 'structure' (an entry of structures) or 'basis' (a file)"]
    missing = [k for k in IMPORTED if k not in entry]
    if missing:
        return [f"{key}': an imported basis needs {missing} (its output point and the length "
                "the train crosses are not in a UFF file)"]  # fmt: skip
    if "extra_dead_load" in entry:
        return [f"{key}.extra_dead_load': an imported basis has its masses already"]
    path = Path(entry["basis"])
    if not (path.is_dir() or path.is_file()):
        return [f"{key}.basis': {entry['basis']!r} does not exist (a CSV folder or a UFF file)"]
    return []


def _references(
    config: dict[str, Any], variants: dict[str, dict], expanded: dict[str, dict]
) -> list[str]:
    """Cases used by the ``paper`` section must exist (in ``cases`` or made by a study), and
    every case's model must be a model or a study's model variant, its vehicle an entry of
    ``vehicles``."""
    cases = set(expanded)
    studies = {f"studies.{n}": s for n, s in config.get("studies", {}).items()}
    studies |= {f"sweeps.{n}": s for n, s in config.get("sweeps", {}).items()}
    own = [f"config key 'sweeps.{n}': a study of that name exists (catalogue.STUDIES); its "
           "table would be that study's: name it otherwise"
           for n in config.get("sweeps", {}) if n in config.get("studies", {})]  # fmt: skip
    for where, s in studies.items():
        own += [f"config key '{where}.vehicles': {v!r} is not an entry of vehicles (known: "
                f"{sorted(config['vehicles'])})" for v in s.get("vehicles", [])
                if v not in config["vehicles"]]  # fmt: skip
        own += [f"config key '{where}.models': {m!r} is not a model or variant (known: "
                f"{sorted(variants)})"
                for m in s.get("models", []) if m not in variants]  # fmt: skip
    bad_models = own + [
        f"config key 'cases.{c}.model': {v['model']!r} is not a model variant "
        f"(known: {sorted(variants)})"
        for c, v in expanded.items()
        if v["model"] not in variants
    ]
    bad_models += [
        f"config key 'cases.{c}.vehicle': {v['vehicle']!r} is not an entry of vehicles "
        f"(known: {sorted(config['vehicles'])})"
        for c, v in expanded.items()
        if v.get("vehicle", config["vehicle"]) not in config["vehicles"]
    ]
    paper = config.get("paper", {})
    used = {f"paper.cases.{k}": v for k, v in paper.get("cases", {}).items()}
    used["paper.local_study_case"] = paper.get("local_study_case")
    used["paper.rail_ends_case"] = paper.get("rail_ends_case")
    used |= {f"paper.euler_cases.{k}": v for k, v in paper.get("euler_cases", {}).items()}
    used |= {
        f"paper.single_mode_cases.{k}": v for k, v in paper.get("single_mode_cases", {}).items()
    }
    return bad_models + [
        f"config key '{k}': case {v!r} is not in 'cases' (known: {sorted(cases)})"
        for k, v in used.items()
        if v is not None and v not in cases
    ]


def load(path: Path | str, schema_path: Path | str = SCHEMA) -> dict[str, Any]:
    """Read a YAML config file and validate it."""
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    return validate(yaml.load(Path(path).read_text(), loader), schema_path)


TAGS = ("published", "inferred", "assumed", "literature-unverified", "derived", "identified")


def parameter_table(path: Path | str) -> list[dict[str, str]]:
    """Every leaf parameter of a config file with its value, unit and source, read from the
    file's own comments (``key: value  # unit; tag: reason``): Table 1 has one source of truth."""
    rows: list[dict[str, str]] = []
    stack: list[tuple[int, str]] = []
    for raw in Path(path).read_text().splitlines():
        body, _, comment = raw.partition("#")
        if not body.strip() or ":" not in body:
            continue
        indent = len(body) - len(body.lstrip())
        key, _, value = body.strip().partition(":")
        while stack and stack[-1][0] >= indent:
            stack.pop()
        name = ".".join([k for _, k in stack] + [key.strip()])
        if not value.strip():
            stack.append((indent, key.strip()))
            continue
        unit, _, rest = comment.strip().partition(";")
        if any(unit.strip().startswith(t) for t in TAGS):
            unit, rest = "", comment.strip()
        tag = next((t for t in TAGS if rest.strip().startswith(t)), "")
        note = rest.strip()[len(tag) :].lstrip(": ").strip()
        rows.append(
            {
                "parameter": name,
                "value": value.strip(),
                "unit": unit.strip() or "-",
                "source": tag,
                "reason": note,
            }
        )
    return rows
