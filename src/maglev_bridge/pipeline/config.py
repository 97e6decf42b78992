"""Configuration schema: the JSON schema, its messages, units and Table 1's parameter rows
(``pipeline.validate`` loads a config and runs these and the physical guards on it).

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
