"""One results folder per config: the default config's results in ``results/``, any other's in
``results/runs/<name>/``, so every file of a folder describes the config that made its
neighbours (an override never rewrites a default result, its Table 1 or its paper).

The name is the config's ``run`` key, else the stems of the config files given over the
default (``--configfile zeta.yaml`` -> ``results/runs/zeta/``); a config that differs from the
default only by ``--config KEY=VALUE`` must name its folder (``--config run=NAME``)."""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

DEFAULT = "results"  # the default config's folder
RUNS = "results/runs"  # one folder per other config
NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]{0,63}$")  # a run's name: one path component


class FolderError(ValueError):
    """A config whose results folder cannot be named."""


def differences(ours: Any, default: Any, prefix: str = "") -> list[str]:
    """Dotted keys at which ``ours`` differs from ``default`` (leaves, sorted)."""
    if isinstance(ours, Mapping) and isinstance(default, Mapping):
        out = []
        for key in sorted(set(ours) | set(default), key=str):
            where = f"{prefix}{key}"
            if key not in ours or key not in default:
                out.append(where)
            else:
                out.extend(differences(ours[key], default[key], where + "."))
        return out
    return [] if ours == default else [prefix.rstrip(".") or "(root)"]


def results_folder(
    config: Mapping[str, Any], default: Mapping[str, Any], files: Iterable[Path | str] = ()
) -> str:
    """The folder of ``config``'s results: ``results`` when it is ``default`` (the Snakefile's
    config file) and names no ``run``, else ``results/runs/<name>`` (module docstring).
    ``files`` are the config files given, in order; the default file among them is skipped."""
    name = config.get("run")
    if name is None:
        changed = differences(config, default)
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
