"""Stages of rules `table1` and `table2`: the paper's parameter and mode tables."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..analysis.modal_facts import table2_rows
from . import io
from .config import parameter_table
from .folders import differences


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
    rows = parameter_table(config_file)
    by_name = {row["parameter"]: row for row in rows}
    for key in ran.get("overrides", {}):
        parts = key.split(".")
        # the row of the key itself, or of the flow mapping that holds it (cases.A_100)
        name = next((".".join(parts[:n]) for n in range(len(parts), 0, -1)
                     if ".".join(parts[:n]) in by_name), None)  # fmt: skip
        if name is None:  # a key the default config does not have: a new entry
            by_name[key] = {"parameter": key, "value": "-", "unit": "-", "source": "override",
                            "reason": "a new entry, not in the default config"}  # fmt: skip
            rows.append(by_name[key])
            name = key
        row = by_name[name]
        if row["source"] != "override":
            row["reason"] = f"default {row['value']}: {row['source']}: {row['reason']}"
            row["source"] = "override"
        row["value"] = _text(_at(ran, name.split(".")))
    io.save_table(csv, pd.DataFrame(rows))


def _at(tree: dict, keys: list[str]) -> object:
    """The value at a dotted key's parts (a list index where a part is a number)."""
    for k in keys:
        tree = tree[int(k)] if isinstance(tree, list) else tree[k]
    return tree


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
    changed = dict(differences(canonical(defaults), canonical(config)))
    text = (
        "# The configuration this DAG ran: workflow/config/config.yaml merged with every\n"
        "# --configfile and --config override; `overrides` lists the leaves that differ.\n"
    )
    body = {"overrides": changed} | canonical(config)
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    Path(out).write_text(text + yaml.safe_dump(body, sort_keys=False, width=100))
