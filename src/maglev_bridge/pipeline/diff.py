"""Compare two results/ folders number by number: ``python -m maglev_bridge.pipeline.diff OLD NEW
[--rtol 1e-10]``. Every csv, npz, json and yaml file of OLD must exist in NEW with the same
keys, columns and shapes, strings equal and every number within ``rtol`` relative to the larger
magnitude of the array or value (NaN equal to NaN). Figures, logs and benchmarks are not
compared. Exit status 1 lists the differences."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

SUFFIXES = (".csv", ".npz", ".json", ".yaml")
SKIP = ("logs", "benchmarks")


def values(a: Any, b: Any, where: str, rtol: float) -> list[str]:
    """Differences between two JSON/YAML values."""
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return [f"{where}: keys {sorted(set(a) ^ set(b))}"]
        return [d for k in a for d in values(a[k], b[k], f"{where}.{k}", rtol)]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{where}: length {len(a)} vs {len(b)}"]
        return [
            d
            for i, (x, y) in enumerate(zip(a, b, strict=True))
            for d in values(x, y, f"{where}[{i}]", rtol)
        ]
    numbers = (int, float)
    if isinstance(a, numbers) and isinstance(b, numbers) and not isinstance(a, bool):
        if (math.isnan(a) and math.isnan(b)) or abs(a - b) <= rtol * max(abs(a), abs(b)):
            return []
    elif a == b:
        return []
    return [f"{where}: {a!r} vs {b!r}"]


def arrays(a: np.ndarray, b: np.ndarray, where: str, rtol: float) -> list[str]:
    """Differences between two arrays (relative to the larger magnitude in either)."""
    if a.shape != b.shape:
        return [f"{where}: shape {a.shape} vs {b.shape}"]
    if a.dtype.kind not in "fc" or b.dtype.kind not in "fc":
        return [] if np.array_equal(a, b) else [f"{where}: differs"]
    if not a.size:
        return []
    if not np.array_equal(np.isnan(a), np.isnan(b)):
        return [f"{where}: NaN at other places"]
    finite = ~np.isnan(a)
    scale = max(np.abs(a[finite]).max(initial=0.0), np.abs(b[finite]).max(initial=0.0))
    diff = np.abs(a[finite] - b[finite]).max(initial=0.0)
    return [] if diff <= rtol * scale else [f"{where}: max difference {diff:.3g} of {scale:.3g}"]


def files(old: Path, new: Path, rtol: float) -> list[str]:
    """Differences of one file pair."""
    if not new.exists():
        return [f"{new}: missing"]
    if old.suffix in (".json", ".yaml"):
        import yaml

        load = json.loads if old.suffix == ".json" else yaml.safe_load
        return values(load(old.read_text()), load(new.read_text()), str(new), rtol)
    if old.suffix == ".csv":
        import pandas as pd

        a, b = pd.read_csv(old), pd.read_csv(new)
        if list(a.columns) != list(b.columns) or len(a) != len(b):
            return [f"{new}: columns or rows differ"]
        return [d for c in a.columns for d in arrays(*_column(a[c], b[c]), f"{new}:{c}", rtol)]
    with np.load(old) as A, np.load(new) as B:
        if set(A.files) != set(B.files):
            return [f"{new}: members {sorted(set(A.files) ^ set(B.files))}"]
        out = []
        for k in A.files:
            if k == "meta":
                out += values(json.loads(str(A[k])), json.loads(str(B[k])), f"{new}:meta", rtol)
            else:
                out += arrays(A[k], B[k], f"{new}:{k}", rtol)
        return out


def _column(a, b) -> tuple[np.ndarray, np.ndarray]:
    if a.dtype.kind in "fiub" and b.dtype.kind in "fiub":
        return a.to_numpy(float), b.to_numpy(float)

    def text(column) -> np.ndarray:  # missing cells compare equal to each other
        return np.array(["<missing>" if v != v or v is None else str(v) for v in column])

    return text(a), text(b)


def compare(old: Path, new: Path, rtol: float = 1e-10) -> tuple[int, list[str]]:
    """(files compared, differences) of every result file under ``old`` against ``new``."""
    paths = [
        p
        for p in sorted(old.rglob("*"))
        if p.suffix in SUFFIXES and not set(p.relative_to(old).parts) & set(SKIP)
    ]
    return len(paths), [d for p in paths for d in files(p, new / p.relative_to(old), rtol)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--rtol", type=float, default=1e-10)
    args = parser.parse_args(argv)
    n, problems = compare(args.old, args.new, args.rtol)
    print(f"{n} result files compared at rtol {args.rtol:g}: {len(problems)} differences")
    print("\n".join(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
