"""Provenance of every result: what a job read, what code it ran, and what its inputs were.

* ``closure`` (``maglev_bridge.source``): the package modules a script imports, directly or
  through other modules of ``maglev_bridge``. A rule's ``code=`` input is its adapter's closure,
  and a module's fingerprint its ``code_digest``.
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
* Before the DAG is built (``workflow/rules/provenance.smk``), every job the targets need is
  checked the same way (``stale_job``): one whose outputs were made from other values or code,
  lack a manifest, or lost or changed bytes is rebuilt with all its outputs, whether or not
  Snakemake's own records (``.snakemake/``) are there.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterable, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from ..source import (  # noqa: F401 (re-exported: the rule files and tests read them here)
    PACKAGE,
    canonical,
    closure,
    code_digest,
    digest,
    imported_modules,
)

MANIFEST_FORMAT = 1
OWN_PARAMS = ("fingerprint", "provenance", "caption")  # what ``job_params`` adds (and a figure's
# report caption, ``figure_params``): not the rule's own params
MANIFESTS = "provenance"  # inside a results folder (pipeline.folders)


class ProvenanceError(OSError):
    """A result is not the one its reader's fingerprint expects."""


# ---------------------------------------------------------------- canonical values, digests


def type_signature(value: Any) -> Any:
    """``value`` with every leaf replaced by its type's name: what a compiled (numba) function
    specialises on, where the values themselves do not change the compiled code."""
    if isinstance(value, Mapping):
        return {str(k): type_signature(value[k]) for k in sorted(value, key=str)}
    if isinstance(value, list | tuple):
        return [type_signature(v) for v in value]
    return type(value).__name__


def file_digest(path: Path | str) -> str:
    """SHA-256 (hex) of a file's bytes."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def fingerprint(rule: str, params: Mapping[str, Any], inputs: Mapping[str, str]) -> str:
    """A job's fingerprint: its rule, its params and its inputs' fingerprints."""
    return digest({"rule": rule, "params": params, "inputs": inputs})


def manifest_path(rule: str, wildcards: Mapping[str, str], results: str = "results") -> str:
    """Where the manifest of a job of ``rule`` with ``wildcards`` lives in the results folder
    ``results``."""
    if not wildcards:
        return f"{results}/{MANIFESTS}/{rule}.json"
    name = "_".join(f"{k}-{wildcards[k]}" for k in sorted(wildcards))
    return f"{results}/{MANIFESTS}/{rule}/{name}.json"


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
    (``manifest_path``: <results>/provenance/<rule>.json or <rule>/<wildcards>.json)."""
    out = {}
    for path, expected in provenance["inputs"].items():
        if "manifest" in expected:
            parts = Path(expected["manifest"]).parts
            at = max(i for i, part in enumerate(parts) if part == MANIFESTS)
            out[path] = parts[at + 1] if len(parts) > at + 2 else Path(parts[at + 1]).stem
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


class DigestCache:
    """SHA-256 of result files, remembered per (size, mtime, ctime, inode) in
    ``<results>/provenance/.digests`` so that checking every output before the DAG is built
    reads only what changed (ctime cannot be set back: an edit in place is always hashed
    again). A lost or unreadable cache is rebuilt; it is never a reason to trust a file."""

    def __init__(self, root: Path | str = ".", results: str = "results"):
        self.path = Path(root, results, MANIFESTS, ".digests")
        self.root = Path(root)
        try:
            self.known: dict[str, list] = json.loads(self.path.read_text())
        except (OSError, ValueError):
            self.known = {}
        self.changed = False

    def digest(self, path: str) -> str:
        st = Path(self.root, path).stat()
        key = [st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino]
        cached = self.known.get(path)
        if cached is not None and cached[:4] == key:
            return cached[4]
        value = file_digest(Path(self.root, path))
        self.known[path], self.changed = [*key, value], True
        return value

    def save(self) -> None:
        if not self.changed:
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_name(f".digests.{os.getpid()}.tmp")
        tmp.write_text(json.dumps(self.known, sort_keys=True))
        tmp.replace(self.path)


def _changed_keys(old: Any, new: Any, path: str = "") -> list[str]:
    """Dotted keys whose values differ between two canonical param trees."""
    if isinstance(old, dict) and isinstance(new, dict):
        keys = sorted(set(old) | set(new), key=str)
        return [
            k
            for key in keys
            for k in _changed_keys(old.get(key), new.get(key), f"{path}.{key}".lstrip("."))
        ]
    return [] if old == new else [path or "<params>"]


def what_changed(record: Mapping[str, Any], inputs: Mapping[str, str], params: Any) -> str:
    """Which inputs (path -> fingerprint) and params of a job differ from its manifest's."""
    made = record.get("inputs", {})
    files = sorted(p for p in set(made) | set(inputs) if made.get(p) != inputs.get(p))
    keys = _changed_keys(record.get("params"), canonical(params))
    parts = [f"input {', '.join(files[:3])}{' ...' if len(files) > 3 else ''}"] if files else []
    parts += [f"params {', '.join(keys[:3])}{' ...' if len(keys) > 3 else ''}"] if keys else []
    return " and ".join(parts) or "the rule"


def stale_job(
    expected: str,
    manifest: str,
    outputs: Iterable[str],
    digests: DigestCache,
    inputs: Mapping[str, str] | None = None,
    params: Any = None,
) -> str | None:
    """Why the existing outputs of a job are not what this config and code make: no manifest
    (an interrupted job, or one from before manifests), a manifest of another fingerprint, or
    an output whose size or bytes are not the ones the job wrote. None when every output that
    exists is current (missing ones Snakemake rebuilds by itself). With the job's expected
    ``inputs`` (path -> fingerprint) and ``params``, a new fingerprint says what changed."""
    present = [o for o in outputs if Path(digests.root, o).is_file()]
    if not present:
        return None
    try:
        record = _read_manifest(Path(digests.root, manifest))
    except ProvenanceError as e:
        return f"{e}: its job did not finish, or ran before this check"
    rule = record["rule"]
    if record["fingerprint"] != expected:
        changed = "" if inputs is None else f" (changed: {what_changed(record, inputs, params)})"
        return (
            f"made by a job of rule `{rule}` with fingerprint {record['fingerprint'][:12]}, "
            f"this config and code give {expected[:12]}{changed}"
        )
    for path in present:
        written = record["outputs"].get(path)
        size = Path(digests.root, path).stat().st_size
        if written is None:
            return f"{path} is not an output of {manifest}"
        if size != written["bytes"]:
            return f"{path}: {size} bytes, but rule `{rule}` wrote {written['bytes']} ({manifest})"
        if digests.digest(path) != written["sha256"]:
            return f"{path}: changed after rule `{rule}` wrote it (same size, other bytes)"
    return None


def check_package(root: Path | str) -> None:
    """Refuse to run a job whose ``maglev_bridge`` is not the one under ``root``/src, the code
    its fingerprint digests (a copy of the project run with another checkout's venv would
    otherwise run that checkout's code under this one's manifests)."""
    import maglev_bridge

    expected = (Path(root) / "src" / PACKAGE).resolve()
    actual = Path(maglev_bridge.__file__).resolve().parent
    if actual != expected:
        raise ProvenanceError(
            f"this job imports {PACKAGE} from {actual}, but the workflow's code (the code its "
            f"fingerprint digests) is {expected}: run snakemake from the workflow's folder with "
            f"PYTHONPATH unset (the Snakefile puts {expected.parent} first), or install this "
            f"checkout (make setup)"
        )


def declared_params(sm: Any) -> dict[str, Any]:
    """A job's params as its rule declares them, without the provenance ones."""
    return {k: v for k, v in sm.params.items() if k not in OWN_PARAMS}


@contextmanager
def job(sm: Any):
    """The frame of every Snakemake adapter: log to the rule's log, refuse to run another
    checkout's package (``check_package``) and inputs that do not
    match their provenance, run the stage, then write the job's manifest. A rule without a
    ``provenance`` param (one a user wrote without ``job_params``) is only logged."""
    from . import io
    from .log import log_to

    provenance = sm.params.get("provenance")
    with log_to(sm.log[0] if sm.log else None):
        check_package(Path(os.path.normpath(sm.scriptdir)).parents[1])  # workflow/scripts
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
