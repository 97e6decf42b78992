"""Provenance of every result: what a job read, what code it ran, and what its inputs were.

* ``closure``: the package modules a script imports, directly or through other modules of
  ``maglev_bridge`` (parsed, not imported; package ``__init__`` files included, imports under
  ``if TYPE_CHECKING:`` left out). A rule's ``code=`` input is its adapter's closure.
* ``canonical`` and ``digest``: config values in one canonical form (keys sorted at every
  level, tuples as lists, floats as Python writes them) and their SHA-256, so a value set to
  what it was, or a merge that reorders keys, changes nothing.
* A job's *fingerprint* digests its rule, its params and the fingerprints of its inputs (a
  source file's fingerprint is its content digest). It is computed when the DAG is built, from
  the config and the sources alone, and passed to the job as a param: an upstream change, or a
  failed upstream job after one, changes every fingerprint below it, so Snakemake reruns them.
* A *manifest* (``results/provenance/<rule>/<wildcards>.json``) is written by every job after
  its outputs: fingerprint, params, the fingerprints of its inputs, and each output's size and
  digest. A job checks its inputs against their producers' manifests before it reads them, and
  refuses, naming the files, a result whose content or fingerprint is not the one expected.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
from collections.abc import Iterable, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

MANIFEST_FORMAT = 1
OWN_PARAMS = ("fingerprint", "provenance", "caption")  # what ``job_params`` adds (and a figure's
# report caption, ``figure_params``): not the rule's own params
MANIFESTS = "results/provenance"
PACKAGE = "maglev_bridge"


class ProvenanceError(OSError):
    """A result is not the one its reader's fingerprint expects."""


# ---------------------------------------------------------------- import closure


def _module_path(module: str, src: Path) -> Path | None:
    """File of a dotted module name under ``src`` (a module file or a package's __init__)."""
    base = src.joinpath(*module.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _package_of(path: Path, src: Path) -> list[str]:
    """Dotted package parts that ``path`` lives in (``pipeline/io.py`` -> [pkg, "pipeline"])."""
    parts = list(path.relative_to(src).with_suffix("").parts)
    return parts[:-1]


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imports(tree: ast.AST) -> Iterable[ast.Import | ast.ImportFrom]:
    """Import statements of a module, also inside functions, but not under TYPE_CHECKING."""
    stack = [tree]
    while stack:
        node = stack.pop()
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child):
                stack.extend(child.orelse)
                continue
            if isinstance(child, ast.Import | ast.ImportFrom):
                yield child
            stack.append(child)


def imported_modules(path: Path, src: Path) -> set[str]:
    """Dotted names of the ``maglev_bridge`` modules that the file ``path`` imports (parsed
    once per version of the file: every rule's closure reads the same modules)."""
    stat = path.stat()
    return set(_imported_modules(path, src, stat.st_mtime_ns, stat.st_size))


@functools.lru_cache(maxsize=4096)
def _imported_modules(path: Path, src: Path, mtime_ns: int, size: int) -> frozenset[str]:
    tree = ast.parse(path.read_text(), str(path))
    inside = path.is_relative_to(src)
    package = _package_of(path, src) if inside else []
    found: set[str] = set()
    for node in _imports(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            if node.level:
                if not inside:
                    continue
                base = package[: len(package) - node.level + 1]
                stem = ".".join([*base, *([node.module] if node.module else [])])
            else:
                stem = node.module or ""
            names = [stem] + [f"{stem}.{a.name}" for a in node.names]  # `from p import module`
        for name in names:
            if name.split(".")[0] == PACKAGE and _module_path(name, src):
                found.add(name)
    return frozenset(found)


def closure(script: Path | str, src: Path | str) -> list[Path]:
    """Every ``maglev_bridge`` source file that running ``script`` may execute: its imports
    inside the package, theirs, and the ``__init__`` of each package on the way; sorted."""
    src = Path(src)
    seen: set[Path] = set()
    todo = [Path(script)]
    while todo:
        path = todo.pop()
        for module in imported_modules(path, src):
            parts = module.split(".")
            for k in range(1, len(parts) + 1):  # the packages on the way are executed too
                file = _module_path(".".join(parts[:k]), src)
                if file is not None and file not in seen:
                    seen.add(file)
                    todo.append(file)
    return sorted(seen)


# ---------------------------------------------------------------- canonical values, digests


def canonical(value: Any) -> Any:
    """``value`` with dict keys sorted at every level, tuples as lists, numpy scalars and
    arrays as Python values."""
    if isinstance(value, Mapping):
        return {str(k): canonical(value[k]) for k in sorted(value, key=str)}
    if isinstance(value, list | tuple):
        return [canonical(v) for v in value]
    if hasattr(value, "tolist"):  # numpy scalar or array
        return canonical(value.tolist())
    return value


def type_signature(value: Any) -> Any:
    """``value`` with every leaf replaced by its type's name: what a compiled (numba) function
    specialises on, where the values themselves do not change the compiled code."""
    if isinstance(value, Mapping):
        return {str(k): type_signature(value[k]) for k in sorted(value, key=str)}
    if isinstance(value, list | tuple):
        return [type_signature(v) for v in value]
    return type(value).__name__


def digest(value: Any) -> str:
    """SHA-256 (hex) of the canonical JSON of ``value``."""
    text = json.dumps(canonical(value), sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


def file_digest(path: Path | str) -> str:
    """SHA-256 (hex) of a file's bytes."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def fingerprint(rule: str, params: Mapping[str, Any], inputs: Mapping[str, str]) -> str:
    """A job's fingerprint: its rule, its params and its inputs' fingerprints."""
    return digest({"rule": rule, "params": params, "inputs": inputs})


def manifest_path(rule: str, wildcards: Mapping[str, str]) -> str:
    """Where the manifest of a job of ``rule`` with ``wildcards`` lives."""
    if not wildcards:
        return f"{MANIFESTS}/{rule}.json"
    name = "_".join(f"{k}-{wildcards[k]}" for k in sorted(wildcards))
    return f"{MANIFESTS}/{rule}/{name}.json"


# ---------------------------------------------------------------- manifests


def _read_manifest(path: Path | str) -> dict[str, Any]:
    try:
        manifest = json.loads(Path(path).read_text())
    except (OSError, ValueError) as e:
        raise ProvenanceError(f"{path}: missing or unreadable manifest ({e})") from e
    if manifest.get("format") != MANIFEST_FORMAT:
        raise ProvenanceError(f"{path}: manifest format {manifest.get('format')} unknown")
    return manifest


def producers(provenance: Mapping[str, Any]) -> dict[str, str]:
    """Input path -> the rule that makes it, from the manifests a job's provenance expects
    (``manifest_path``: results/provenance/<rule>.json or <rule>/<wildcards>.json)."""
    out = {}
    for path, expected in provenance["inputs"].items():
        if "manifest" in expected:
            rel = Path(expected["manifest"]).relative_to(MANIFESTS)
            out[path] = rel.parts[0] if len(rel.parts) > 1 else rel.stem
    return out


def check_inputs(provenance: Mapping[str, Any]) -> None:
    """Refuse a job's inputs that are not what its fingerprint was computed from: for each
    input made by a rule, its producer's manifest must carry the expected fingerprint and the
    file must be the bytes that job wrote. One error names every such file."""
    problems = []
    for path, expected in provenance["inputs"].items():
        if "manifest" not in expected:
            continue  # a source file: its content is in the fingerprint already
        try:
            manifest = _read_manifest(expected["manifest"])
        except ProvenanceError as e:
            problems.append(f"{path}: {e}")
            continue
        if manifest["fingerprint"] != expected["fingerprint"]:
            problems.append(
                f"{path}: made by a job of rule `{manifest['rule']}` with fingerprint "
                f"{manifest['fingerprint'][:12]}, this job expects "
                f"{expected['fingerprint'][:12]} (made from other config values or code)"
            )
            continue
        written = manifest["outputs"].get(path)
        if written is None or not Path(path).is_file():
            problems.append(f"{path}: missing, or not an output of {expected['manifest']}")
        elif (
            Path(path).stat().st_size != written["bytes"] or file_digest(path) != written["sha256"]
        ):
            problems.append(
                f"{path}: changed after rule `{manifest['rule']}` wrote it (truncated or "
                f"edited; {expected['manifest']} records {written['bytes']} bytes)"
            )
    if problems:
        raise ProvenanceError(
            "inputs that do not match their provenance (rerun snakemake, or --forcerun the "
            "rule named):\n  " + "\n  ".join(problems)
        )


def write_manifest(
    path: Path | str,
    rule: str,
    wildcards: Mapping[str, str],
    params: Mapping[str, Any],
    provenance: Mapping[str, Any],
    outputs: Iterable[str],
) -> None:
    """The manifest of one finished job (written last: a job that fails leaves none)."""
    record = {
        "format": MANIFEST_FORMAT,
        "rule": rule,
        "wildcards": dict(wildcards),
        "fingerprint": provenance["fingerprint"],
        "params": canonical(params),
        "inputs": {p: v["fingerprint"] for p, v in provenance["inputs"].items()},
        "outputs": {
            str(p): {"bytes": Path(p).stat().st_size, "sha256": file_digest(p)}
            for p in outputs
            if Path(p).is_file()
        },
    }
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(f"{path}.tmp")
    tmp.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
    tmp.replace(path)


def damaged_outputs(root: Path | str = ".") -> dict[str, str]:
    """Result files that no longer have the size their job's manifest records (truncated or
    rewritten after the job), path -> what is wrong: a cheap check before the DAG is built."""
    out = {}
    for manifest in sorted(Path(root, MANIFESTS).rglob("*.json")):
        try:
            record = json.loads(manifest.read_text())
        except (OSError, ValueError):
            continue
        for path, written in record.get("outputs", {}).items():
            file = Path(root, path)
            if file.is_file() and file.stat().st_size != written["bytes"]:
                out[path] = (
                    f"{file.stat().st_size} bytes, but rule `{record['rule']}` wrote "
                    f"{written['bytes']} ({manifest.relative_to(root)})"
                )
    return out


def remove_damaged(root: Path | str = ".", dry_run: bool = False) -> list[str]:
    """Delete every damaged result (``damaged_outputs``) and its manifest, so that Snakemake
    rebuilds it when a target needs it; one line per file, saying what was (or, in a dry run,
    would be) removed."""
    lines = []
    for path, why in damaged_outputs(root).items():
        lines.append(f"{path}: {why}: {'would be removed' if dry_run else 'removed'}, to rebuild")
        if not dry_run:
            Path(root, path).unlink()
    return lines


def declared_params(sm: Any) -> dict[str, Any]:
    """A job's params as its rule declares them, without the provenance ones."""
    return {k: v for k, v in sm.params.items() if k not in OWN_PARAMS}


@contextmanager
def job(sm: Any):
    """The frame of every Snakemake adapter: log to the rule's log, refuse inputs that do not
    match their provenance, run the stage, then write the job's manifest. A rule without a
    ``provenance`` param (one a user wrote without ``job_params``) is only logged."""
    from . import io
    from .log import log_to

    provenance = sm.params.get("provenance")
    with log_to(sm.log[0] if sm.log else None):
        if provenance is not None:
            io.PRODUCERS.update(producers(provenance))
            check_inputs(provenance)
        yield
        if provenance is not None and "manifest" in sm.output.keys():
            params = declared_params(sm)
            outputs = [o for name, o in sm.output.items() if name != "manifest"]
            write_manifest(
                sm.output.manifest, sm.rule, dict(sm.wildcards.items()), params, provenance, outputs
            )
