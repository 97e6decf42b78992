"""Stages of rules `table1` and `table2`: the paper's parameter and mode tables."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..analysis.modal_facts import table2_rows
from . import io
from .config import parameter_table


def table2(npz_a: str | Path, npz_b: str | Path, wavelengths: list[float], csv: str | Path) -> None:
    """Table 2: typical overall modes of A and B and six local F-rail modes of A."""
    basis_a, _ = io.load_npz(npz_a)
    basis_b, _ = io.load_npz(npz_b)
    rows = table2_rows(basis_a, basis_b, wavelengths)
    io.save_table(
        csv,
        pd.DataFrame(rows)[
            ["model", "mode_type", "mode", "description", "freq_hz", "wavelength_m"]
        ],
    )


def table1(resolved: str | Path, config_file: str | Path, csv: str | Path) -> None:
    """Table 1: every parameter of the config that ran (``results/config/resolved.yaml``) with
    its value, unit and source tag; units and sources come from the default config file's
    comments, and a value that an override changed is shown as it ran and tagged
    ``override`` (its default in the reason)."""
    import yaml

    ran = yaml.safe_load(Path(resolved).read_text())
    overrides = ran.get("overrides", {})
    rows = parameter_table(config_file)
    for row in rows:
        if row["parameter"] in overrides:
            row["reason"] = f"default {row['value']}: {row['source']}: {row['reason']}"
            row["value"] = _text(overrides[row["parameter"]]["value"])
            row["source"] = "override"
    io.save_table(csv, pd.DataFrame(rows))


def _text(value: object) -> str:
    """A value as YAML's flow style writes it (``[7.0, 70.0]``, ``0.03``)."""
    import yaml

    return yaml.safe_dump(value, default_flow_style=True, width=1000).removesuffix("...\n").strip()


def resolved_config(config: dict, defaults_file: str | Path, out: str | Path) -> None:
    """The merged config the DAG ran (``--configfile`` overrides applied), with ``overrides``:
    every leaf whose value differs from ``defaults_file``, as ``{default, value}``."""
    import yaml

    from .provenance import canonical

    defaults = yaml.safe_load(Path(defaults_file).read_text())
    changed = dict(_differences(canonical(defaults), canonical(config)))
    text = (
        "# The configuration this DAG ran: workflow/config/config.yaml merged with every\n"
        "# --configfile and --config override; `overrides` lists the leaves that differ.\n"
    )
    body = {"overrides": changed} | canonical(config)
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    Path(out).write_text(text + yaml.safe_dump(body, sort_keys=False, width=100))


def _differences(default: object, value: object, key: str = ""):
    """(dotted key, {default, value}) of every leaf where ``value`` differs from ``default``."""
    if isinstance(default, dict) and isinstance(value, dict):
        for k in sorted(set(default) | set(value)):
            yield from _differences(default.get(k), value.get(k), f"{key}.{k}" if key else k)
    elif default != value:
        yield key, {"default": default, "value": value}
