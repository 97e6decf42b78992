"""Loading and validating a config (``load``, ``validate``): the schema's messages
(``pipeline.config``), then the references between entries and the expanded cases, then the
physical guards (``pipeline.guards``). Its own module, so that the guards may read the schema
and the validation may read the guards without an import circle."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .cases import expand
from .config import SCHEMA, ConfigError, schema_messages, variant_messages
from .guards import identification_messages, problems, uq_messages


def validate(config: dict[str, Any], schema_path: Path | str = SCHEMA) -> dict[str, Any]:
    """Raise ``ConfigError`` listing every schema violation (base sections, then the sections
    of every model variant) or else every problem of the expanded cases and variants
    (``_case_messages``), then every bad identification entry and UQ setting (a time step
    that the runs refuse comes first, then what it means for the identification's ranges); the
    cases are not expanded while the identified set or an unknown's key is bad. Return the config
    unchanged."""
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
