"""Configuration: load the YAML config and validate it against the JSON schema.

Errors name the offending key as a dotted path (``bridge.girder.mass``), say what is wrong and,
for numbers, the allowed range from the schema, so a bad edit stops the run with one clear line
per problem.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import Any

import jsonschema
import yaml

SCHEMA = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"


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
    described = error.schema.get("description", "")
    hint = f" [{described}]" if described else ""
    return f"config key '{key}': {error.message}{_range(error.schema)}{hint}"


@functools.lru_cache(maxsize=4)
def _validator(schema_path: str) -> jsonschema.Draft202012Validator:
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    return jsonschema.Draft202012Validator(yaml.load(Path(schema_path).read_text(), loader))


def _errors(config: dict[str, Any], schema_path: Path | str) -> list[jsonschema.ValidationError]:
    errors = _validator(str(schema_path)).iter_errors(config)
    return sorted(errors, key=lambda e: list(map(str, e.absolute_path)))


def schema_messages(config: dict[str, Any], schema_path: Path | str = SCHEMA) -> list[str]:
    """One message per schema violation, naming the dotted key."""
    return [_message(e) for e in _errors(config, schema_path)]


def variant_messages(config: dict[str, Any], schema_path: Path | str = SCHEMA) -> list[str]:
    """Schema violations of every model variant of the ``variants`` section: each base section
    merged with the variant's overrides is validated like the base (unknown keys refused), and
    the message names the key inside the variant (``variants.A_x.bridge.dampng``)."""
    from .studies import VARIANT_SECTIONS, merge

    out = []
    for name, v in config.get("variants", {}).items():
        own = [k for k in VARIANT_SECTIONS if isinstance(v.get(k), dict)]
        trial = config | {k: merge(config[k], v[k]) for k in own}
        out += [
            _message(e, ("variants", name))
            for e in _errors(trial, schema_path)
            if e.absolute_path and e.absolute_path[0] in own
        ]
    return out


def validate(config: dict[str, Any], schema_path: Path | str = SCHEMA) -> dict[str, Any]:
    """Raise ``ConfigError`` listing every schema violation (base sections, then the sections
    of every model variant), then every bad identification entry, then every problem of the
    expanded cases and variants (``_case_messages``); return the config unchanged."""
    from .identification import check

    messages = schema_messages(config, schema_path) or variant_messages(config, schema_path)
    messages = messages or check(config, schema_path) or _case_messages(config)
    if messages:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(messages))
    return config


def _case_messages(config: dict[str, Any]) -> list[str]:
    """Problems of the expanded variants and cases, each naming its key: dangling references,
    span-dependent geometry that does not fit the span, duplicates, a time step that cannot
    resolve the run, histories that would not fit in ``simulation.memory_limit``."""
    from .studies import expand

    variants, cases = expand(config)
    messages = _references(config, variants, cases)
    return messages or (
        _geometry_messages(config, variants)
        + _vehicle_messages(config, variants)
        + _duplicate_messages(config, variants, cases)
        + _run_size_messages(config, variants, cases)
    )


def _vehicle_messages(config: dict[str, Any], variants: dict[str, dict]) -> list[str]:
    """Every variant's train and controller must build (a positive levitation stiffness) and
    levitate stably on a rigid guideway (``stability.poles``, no bridge mode): unstable gains
    are refused before any job; the coupled check with the bridge modes follows in the run."""
    import json

    from .control import build_controller
    from .stability import poles, state_matrix
    from .studies import variant_sections
    from .train import build_train

    out, seen = [], set()
    for name in variants:
        s = variant_sections(config, variants, name)
        vehicle = {k: s[k] for k in ("train", "electromagnet", "controller")}
        key = json.dumps(vehicle, sort_keys=True)
        if key in seen:
            continue
        seen.add(key)
        where = "controller" if name in ("A", "B") else f"variants.{name}"
        try:
            train = build_train(s["train"])
            ctrl = build_controller(s["electromagnet"], s["controller"], train.static_force)
        except ValueError as e:
            out.append(f"config key '{where}': {e}")
            continue
        p = poles(state_matrix(train, ctrl))
        if not p.stable:
            out.append(
                f"config key '{where}': the train levitates unstably on a rigid guideway with "
                f"these gains (a pole with real part {p.max_real:+.3g} 1/s; least-damped "
                f"oscillation {p.freq:.2f} Hz at {100 * p.zeta:.2f} %): check controller.kp, "
                "kv, ka, ki and controller.observer"
            )
    return out


def _where(config: dict[str, Any], variant: str, section: str, key: str) -> str:
    """The config key a user edits for ``section.key`` of a variant."""
    own = config.get("variants", {}).get(variant, {}).get(section, {})
    return f"variants.{variant}.{section}.{key}" if key in own else f"{section}.{key}"


def _geometry_messages(config: dict[str, Any], variants: dict[str, dict]) -> list[str]:
    """Geometry that depends on the span, checked for every variant (``fe.bridge.geometry``)."""
    from .fe.bridge import geometry_problems
    from .studies import variant_sections

    out = []
    for name in variants:
        s = variant_sections(config, variants, name)
        out += [
            f"config key '{_where(config, name, section, key)}'"
            + (f" (variant {name})" if name not in ("A", "B") else "")
            + f": {text}"
            for section, key, text in geometry_problems(s["bridge"], s["track"], s["base"])
        ]
    return list(dict.fromkeys(out))


def _duplicate_messages(
    config: dict[str, Any], variants: dict[str, dict], cases: dict[str, dict]
) -> list[str]:
    """A variant or case of the config's own sections that runs exactly what another one runs
    under another name would be computed twice and could be read as a different result."""
    import json

    from .studies import variant_sections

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
    from . import timestep
    from .studies import case_sections

    out = timestep.case_messages(config, cases)
    limit = config["simulation"]["memory_limit"]
    for name, case in cases.items():
        size = run_size(case, case_sections(config, variants, case), n_modes=0)
        if size.bytes > limit:
            fit = math.ceil(size.stride * size.bytes / limit)
            out.append(
                f"config key 'cases.{name}': its histories need at least {size.bytes / 1e9:.2f}"
                f" GB ({size.steps:,} steps, stored every {size.stride}; bridge modes not "
                f"counted), above simulation.memory_limit = {limit / 1e9:g} GB: set "
                f"cases.{name}.output_stride to {fit} or more, or raise the limit"
            )
    return out


def run_size(case: dict[str, Any], sections: dict[str, dict[str, Any]], n_modes: int):
    """``timestep.RunSize`` of one case with ``n_modes`` bridge modes."""
    from . import timestep
    from .train import build_train

    sim = sections["simulation"] | {k: case[k] for k in ("dt", "output_stride") if k in case}
    if case.get("irregularity_seed") is not None:
        sim = sim | {"approach": sections["irregularity"]["approach"]}
    train = build_train(sections["train"])
    speed = case["speed_kmh"] / 3.6
    steps = timestep.n_steps(sections["bridge"]["span"], train.length, speed, sim)
    return timestep.RunSize(steps, sim["output_stride"], n_modes, train.n_points, train.n_modules)


def _references(
    config: dict[str, Any], variants: dict[str, dict], expanded: dict[str, dict]
) -> list[str]:
    """Cases used by the ``paper`` section must exist (in ``cases`` or made by a study), and
    every case's model must be A, B or a study's model variant."""
    cases = set(expanded)
    bad_models = [
        f"config key 'cases.{c}.model': {v['model']!r} is not a model variant "
        f"(known: {sorted(variants)})"
        for c, v in expanded.items()
        if v["model"] not in variants
    ]
    paper = config.get("paper", {})
    used = {f"paper.cases.{k}": v for k, v in paper.get("cases", {}).items()}
    used["paper.local_study_case"] = paper.get("local_study_case")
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
