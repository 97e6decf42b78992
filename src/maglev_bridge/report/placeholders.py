"""Numbers of ours in prose, filled in from the result that holds them: a reason of
``paper/differences.yaml`` writes ``{modal.f1_A:.4f}`` instead of typing 7.0030, so it cannot
drift from the run.

A placeholder is ``{source.key.key...[:format]}``: ``source`` one of ``SOURCES`` (a file of the
results folder), then keys into it (a JSON or YAML mapping, or a table by the index it names;
a key may hold dots, as a case name does: the longest one that fits is taken; a list takes an
index), then a Python format spec (one ending in " %" prints a share as a percentage). ``fill``
refuses a placeholder whose source, key or format does not resolve, naming it; ``files`` lists
the files they read, so a rule can declare them."""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Source:
    """A results file a placeholder reads: its path in the results folder, the table's index
    columns (one key each, in order; none for a mapping), and whether only the UQ writes it."""

    path: str
    index: tuple[str, ...] = ()
    uq: bool = False


SOURCES = {
    "modal": Source("metrics/modal.json"),
    "metrics": Source("metrics/{key}.json"),  # metrics.<case>.<key>
    "comparison": Source("paper/comparison.csv", ("id",)),
    "identified": Source("identification/identified.yaml"),
    "values": Source("paper/values.json"),
    "bands": Source("uq/bands.csv", ("id", "scenario"), uq=True),
    "indices": Source("uq/indices.csv", ("id", "scenario", "unknown"), uq=True),
}
PLACEHOLDER = re.compile(r"\{([a-z_]+)\.([^{}:]+?)(?::([^{}]*))?\}")


class PlaceholderError(KeyError):
    """A placeholder whose source, key or format does not resolve."""

    def __str__(self) -> str:
        return str(self.args[0])


def placeholders(text: str) -> Iterator[tuple[str, str, str]]:
    """(source, keys, format) of each placeholder of ``text``."""
    for m in PLACEHOLDER.finditer(text):
        yield m.group(1), m.group(2), m.group(3) or ""


def files(text: str) -> list[str]:
    """The results files (paths in the results folder) the placeholders of ``text`` read."""
    out = []
    for name, keys, _ in placeholders(text):
        if name in SOURCES:
            out.append(SOURCES[name].path.format(key=case_of(keys)))
    return sorted(set(out))


def case_of(keys: str) -> str:
    """The case of the keys ``<case>.<key>`` of a ``metrics`` placeholder (the case name may
    hold dots, the metric's key does not)."""
    return keys.rsplit(".", 1)[0]


def lookup(tree: Any, keys: str) -> Any:
    """``tree`` followed along the dotted ``keys``, the longest key that fits first (a list by
    its index)."""
    if not keys:
        return tree
    if isinstance(tree, list | tuple):  # an index: modal.local_band.0
        head, _, rest = keys.partition(".")
        if not head.isdigit() or int(head) >= len(tree):
            raise KeyError(keys)
        return lookup(tree[int(head)], rest)
    if not isinstance(tree, Mapping):
        raise KeyError(keys)
    parts = keys.split(".")
    for n in range(len(parts), 0, -1):
        key = ".".join(parts[:n])
        if key in tree:
            return lookup(tree[key], ".".join(parts[n:]))
    raise KeyError(keys)


def fill(text: str, load: Callable[[str, str], Any], uq: bool = True) -> str:
    """``text`` with each placeholder replaced by its value, formatted; ``load(source, keys)``
    returns the loaded tree of the source the keys read (for ``metrics``, ``{case: file}``).
    Without the UQ (``uq`` False) a placeholder of a UQ file reads "n/a", said once at the end."""

    def value(m: re.Match) -> str:
        name, keys, spec = m.group(1), m.group(2), m.group(3) or ""
        if name not in SOURCES:
            raise PlaceholderError(
                f"{m.group(0)}: unknown source {name!r} (known: {', '.join(SOURCES)})"
            )
        if SOURCES[name].uq and not uq:
            return "n/a"
        try:
            found = lookup(load(name, keys), keys)
        except KeyError as e:
            raise PlaceholderError(f"{m.group(0)}: no key {e} in {SOURCES[name].path}") from None
        try:
            if spec.endswith(" %"):  # a share as a percentage: {...:.1f %} of 0.375 is 37.5 %
                return format(100 * found, spec[:-2]) + " %"
            return format(found, spec)
        except (TypeError, ValueError) as e:
            raise PlaceholderError(
                f"{m.group(0)}: {found!r} cannot take format {spec!r} ({e})"
            ) from None

    filled = PLACEHOLDER.sub(value, text)
    if not uq and any(SOURCES.get(n, Source("")).uq for n, _, _ in placeholders(text)):
        filled += " (n/a: a number of the UQ, which this paper does not run; see the full paper.)"
    return filled


def tree(table: Any, index: tuple[str, ...]) -> dict:
    """A table (a DataFrame) as nested mappings, one level per ``index`` column, the rows'
    other columns as the leaves' mappings (NaN as None)."""
    out: dict = {}
    for row in table.to_dict("records"):
        node = out
        for column in index[:-1]:
            node = node.setdefault(str(row[column]), {})
        node[str(row[index[-1]])] = {
            k: (None if isinstance(v, float) and v != v else v) for k, v in row.items()
        }
    return out


def loader(folder: Any) -> Callable[[str, str], Any]:
    """``load(source, keys)`` for ``fill``, reading the files of the results folder ``folder``
    (each once)."""
    import json
    from functools import cache
    from pathlib import Path

    @cache
    def read(path: str) -> Any:
        file = Path(folder) / path
        if file.suffix == ".csv":
            import pandas as pd

            return pd.read_csv(file)
        if file.suffix == ".json":
            return json.loads(file.read_text())
        import yaml

        return yaml.safe_load(file.read_text())

    def load(name: str, keys: str) -> Any:
        source = SOURCES[name]
        if "{key}" in source.path:
            case = case_of(keys)
            return {case: read(source.path.format(key=case))}
        data = read(source.path)
        return tree(data, source.index) if source.index else data

    return load
