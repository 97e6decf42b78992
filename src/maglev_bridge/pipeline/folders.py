"""One results folder per config: the default config's results in ``results/``, any other's in
``results/runs/<name>/``, so every file of a folder describes the config that made its
neighbours (an override never rewrites a default result, its Table 1 or its paper).

The name is the config's ``run`` key, else the stems of the config files given over the
default (``--configfile zeta.yaml`` -> ``results/runs/zeta/``); a config that differs from the
default only by ``--config KEY=VALUE`` must name its folder (``--config run=NAME``)."""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Mapping
from pathlib import Path
from typing import Any

DEFAULT = "results"  # the default config's folder
RUNS = "results/runs"  # one folder per other config
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]{0,63}$")  # a run's name: one path component


class FolderError(ValueError):
    """A config whose results folder cannot be named."""


def differences(default: Any, value: Any, key: str = "") -> Iterator[tuple[str, dict[str, Any]]]:
    """(dotted key, {default, value}) of every leaf where ``value`` differs from ``default``
    (a key missing on one side counts as None there)."""
    if isinstance(default, Mapping) and isinstance(value, Mapping):
        for k in sorted(set(default) | set(value), key=str):
            yield from differences(default.get(k), value.get(k), f"{key}.{k}" if key else str(k))
    elif default != value:
        yield key, {"default": default, "value": value}


def results_folder(
    config: Mapping[str, Any], default: Mapping[str, Any], files: Iterable[Path | str] = ()
) -> str:
    """The folder of ``config``'s results: ``results`` when it is ``default`` (the Snakefile's
    config file) and names no ``run``, else ``results/runs/<name>`` (module docstring).
    ``files`` are the config files given, in order; the default file among them is skipped."""
    name = config.get("run")
    if name is None:
        changed = [key for key, _ in differences(default, config)]
        if not changed:
            return DEFAULT
        stems = [Path(f).stem for f in files]
        if not stems:
            raise FolderError(
                f"this config differs from the default at {', '.join(changed[:3])}"
                f"{' ...' if len(changed) > 3 else ''} and its results need a folder of their "
                f"own: name it with --config run=NAME (results/runs/NAME/) or put the overrides "
                f"in a file given with --configfile (named after it)"
            )
        name = "+".join(dict.fromkeys(stems))
    if not isinstance(name, str) or not NAME.match(name):
        raise FolderError(
            f"run: {name!r} names a results folder (results/runs/<run>/): 1-64 letters, digits, "
            f"'_', '.', '+' or '-', starting with a letter or digit"
        )
    return f"{RUNS}/{name}"
