"""The only module that reads and writes result files (npz arrays, json scalars, csv tables,
figures). Metadata travels inside an npz as a JSON string under the key ``meta``, with the
file format version ``FORMAT``.

A result file that is missing, truncated, corrupt or of another format version is reported as
``InputFileError`` naming its path and the rule that makes it (``producer``: from the job's
provenance, or the manifest that lists it), never as a bare zip or JSON traceback.
"""

from __future__ import annotations

import json
import zipfile
import zlib
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

FORMAT = 2  # version of the npz layout (2: canonical modes, decimated histories)
PRODUCERS: dict[str, str] = {}  # input path -> its rule, set by a job from its provenance
MANIFESTS = Path("results/provenance")  # where every job's manifest lists its outputs


class InputFileError(OSError):
    """A result file is missing, unreadable or of another format version."""


def producer(path: Path | str, manifests: Path | str | None = None) -> str:
    """The rule that writes ``path``: the one the running job's provenance names
    (``PRODUCERS``, set by ``provenance.job``), else the rule of the manifest under
    ``manifests`` that lists it as an output, else "" (a file no job has made yet)."""
    text = Path(path).as_posix()
    if text in PRODUCERS:
        return PRODUCERS[text]
    for manifest in sorted(Path(MANIFESTS if manifests is None else manifests).rglob("*.json")):
        try:
            record = json.loads(manifest.read_text())
        except (OSError, ValueError):
            continue
        if text in record.get("outputs", {}):
            return str(record.get("rule", ""))
    return ""


def _input_error(path: Path | str, what: str) -> InputFileError:
    rule = producer(path)
    fix = (
        f"it is made by rule `{rule}`: delete it and rerun snakemake (or `snakemake "
        f"--forcerun {rule}`)"
        if rule
        else "rerun the step that makes it"
    )
    return InputFileError(f"{path}: {what}; {fix}")


def _ready(path: Path | str) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return path


def _jsonable(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, float) and not np.isfinite(obj):
        return None
    return obj


def save_npz(
    path: Path | str,
    arrays: dict[str, Any],
    meta: dict[str, Any] | None = None,
    compress: bool = True,
    single: tuple[str, ...] = (),
) -> None:
    """Write arrays plus a JSON metadata string; keys in ``single`` are stored as float32
    (response histories: 7 significant digits), ``compress=False`` skips zlib (float noise
    does not compress and costs seconds). The file is what ``np.savez`` writes with every zip
    member dated 1980-01-01, so equal arrays give equal bytes."""
    payload = {k: np.asarray(v, np.float32 if k in single else None) for k, v in arrays.items()}
    payload["meta"] = np.array(json.dumps(_jsonable({"format": FORMAT} | (meta or {}))))
    method = zipfile.ZIP_DEFLATED if compress else zipfile.ZIP_STORED
    with zipfile.ZipFile(_ready(path), "w", compression=method, allowZip64=True) as zf:
        for key, value in payload.items():
            info = zipfile.ZipInfo(f"{key}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = method
            with zf.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, value, allow_pickle=False)


def load_npz(path: Path | str) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """Arrays and metadata written by ``save_npz``; ``InputFileError`` if the file is missing,
    truncated or corrupt, or of another format version."""
    if not Path(path).is_file():
        raise _input_error(path, "missing")
    try:
        with np.load(path, allow_pickle=False) as f:
            arrays = {k: f[k] for k in f.files if k != "meta"}
            meta = json.loads(str(f["meta"])) if "meta" in f.files else {}
    except (zipfile.BadZipFile, zlib.error, EOFError, ValueError, OSError, KeyError) as e:
        raise _input_error(path, f"truncated or not a valid npz file ({type(e).__name__})") from e
    if meta.get("format") != FORMAT:
        raise _input_error(
            path, f"written in format {meta.get('format', 1)}, this code reads format {FORMAT}"
        )
    return arrays, meta


def save_json(path: Path | str, obj: Any) -> None:
    _ready(path).write_text(json.dumps(_jsonable(obj), indent=2) + "\n")


def load_json(path: Path | str) -> Any:
    """A JSON result; ``InputFileError`` if it is missing or truncated."""
    try:
        return json.loads(Path(path).read_text())
    except FileNotFoundError as e:
        raise _input_error(path, "missing") from e
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise _input_error(path, f"truncated or not valid JSON ({e})") from e


def save_table(path: Path | str, table: pd.DataFrame) -> None:
    table.to_csv(_ready(path), index=False, float_format="%.6g")


def load_table(path: Path | str) -> pd.DataFrame:
    """A CSV result; ``InputFileError`` if it is missing, empty or malformed."""
    import pandas as pd

    try:
        return pd.read_csv(path)
    except FileNotFoundError as e:
        raise _input_error(path, "missing") from e
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as e:
        raise _input_error(path, f"truncated or not a valid table ({e})") from e


def save_figure(fig: Any, paths: list[Path | str]) -> None:
    """Save one matplotlib figure to each path (format from the suffix), then close it."""
    import matplotlib.pyplot as plt

    for path in paths:
        fig.savefig(
            _ready(path), metadata={"CreationDate": None} if str(path).endswith(".pdf") else None
        )
    plt.close(fig)


ROW_KEYS = {"id": True, "quantity": True, "where": True, "tolerance": True, "value": False,
            "unit": False}  # key -> required  # fmt: skip
TOLERANCES = ("rel", "abs", "order", "band", "present")


class ReportedValuesError(ValueError):
    """paper/reported.yaml does not hold rows of the paper's values as this project reads them."""


def _nulls(value: Any, where: str) -> list[str]:
    if value is None:
        return [where]
    if isinstance(value, dict):
        return [n for k, v in value.items() for n in _nulls(v, f"{where}.{k}")]
    if isinstance(value, list):
        return [n for i, v in enumerate(value) for n in _nulls(v, f"{where}[{i}]")]
    return []


def reported_groups(path: Path | str) -> dict[str, list[dict[str, Any]]]:
    """group -> rows of paper/reported.yaml, validated: every row a mapping of the known keys
    (``ROW_KEYS``; an unquoted comma in a flow mapping makes a stray key with a null value),
    no null anywhere, exactly one tolerance kind of ``TOLERANCES``, ids unique. A problem is
    refused naming the file, the row and the key."""
    import yaml

    try:
        groups = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as e:
        raise ReportedValuesError(f"{path}: unreadable ({str(e).splitlines()[0]})") from None
    if not isinstance(groups, dict) or not all(isinstance(g, list) for g in groups.values()):
        raise ReportedValuesError(f"{path}: expected groups, each a list of rows")
    problems, seen = [], set()
    for name, rows in groups.items():
        for i, row in enumerate(rows):
            if not isinstance(row, dict):
                problems.append(f"{name}[{i}]: not a mapping")
                continue
            label = f"{name}[{i}] ({row.get('id', 'no id')})"
            unknown = sorted(set(row) - set(ROW_KEYS), key=str)
            missing = [k for k, required in ROW_KEYS.items() if required and k not in row]
            problems += [f"{label}: unknown key {k!r} (a comma in an unquoted text?)"
                         for k in unknown]  # fmt: skip
            problems += [f"{label}: missing key {k!r}" for k in missing]
            problems += [f"{label}: {where} is null" for where in _nulls(row, "row")]
            tolerance = row.get("tolerance")
            if isinstance(tolerance, dict) and (
                len(tolerance) != 1 or next(iter(tolerance)) not in TOLERANCES
            ):
                problems.append(f"{label}: tolerance {tolerance} is not one of {TOLERANCES}")
            if row.get("id") in seen:
                problems.append(f"{label}: id {row['id']!r} twice")
            seen.add(row.get("id"))
    if problems:
        raise ReportedValuesError(f"{path}: " + "; ".join(problems))
    return groups


def reported_rows(path: Path | str) -> dict[str, dict[str, Any]]:
    """id -> row of paper/reported.yaml (the paper's values and tolerances), validated
    (``reported_groups``)."""
    return {row["id"]: row for group in reported_groups(path).values() for row in group}
