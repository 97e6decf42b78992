"""Data of the study figures (speed sweep, random irregularity, track parameters, structures
against speed) and of the forest plot of the UQ: loaded tables in, the keyword arguments of
``plotting`` out."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from .. import quantities as qty

ACC = qty.axis_label("bridge_acc20_max", "acc.")


def _by_model(table: pd.DataFrame, column: str, what="bridge"):
    """(speed [km/h], value as shown, label) per model of the table (in its order) that has the
    column; the value in the unit ``quantities.shown`` gives it."""
    scale = qty.shown(column)[0]
    lines = []
    for m in dict.fromkeys(table["model"]):
        t = table[table["model"] == m]
        if t[column].notna().any():
            lines.append(
                (t["speed_kmh"].to_numpy(), scale * t[column].to_numpy(), f"{what}, model {m}")
            )
    return lines


def _acc_panels(table: pd.DataFrame, lines) -> list[dict[str, Any]]:
    """One panel per low-pass cut-off of the table's columns (``quantities.cutoffs``): the
    lines ``lines(column, what)`` of each loaded line."""
    return [
        {"lines": [ln for line, what in qty.LINES.items()
                   for ln in lines(f"{line}_acc{fc}_max", what)],
         "ylabel": ACC, "title": f"max acceleration, {fc} Hz low-pass", "logy": True}
        for fc in qty.cutoffs(list(table.columns))
    ]  # fmt: skip


def speed_sweep(csv: pd.DataFrame, marks: list[tuple[float, str]]) -> dict[str, Any]:
    """Responses against speed; dashed: resonance speeds f = v / lambda (``marks``)."""
    t = csv
    rows = [
        {
            "lines": _by_model(t, "bridge_defl_max"),
            "ylabel": qty.axis_label("bridge_defl_max", "max deflection"),
            "vlines": [(v, label) for v, label in marks],
            "numbered_marks": True,
            "title": "mid-span bridge deflection",
        },
        {"lines": _by_model(t, "daf"), "ylabel": qty.axis_label("daf", "DAF"),
         "title": "dynamic amplification"},
        *_acc_panels(t, lambda column, what: _by_model(t, column, what)),
        {
            "lines": _by_model(t, "force_std", what="force"),
            "ylabel": qty.axis_label("force_std", "std"),
            "title": "suspension-force fluctuation (leading point)",
        },
        {
            "lines": _by_model(t, "gap_std", what="gap"),
            "ylabel": qty.axis_label("gap_std", "std"),
            "title": "gap fluctuation (leading point)",
        },
    ]  # fmt: skip
    for r in rows[1:]:
        r["vlines"] = [(v, "") for v, _ in marks]
    for r in rows:
        r["legend_outside"] = True
    key = ", ".join(f"{k + 1} {label} ({v:.0f} km/h)" for k, (v, label) in enumerate(marks))
    return {"rows": rows, "xlabel": "speed [km/h]", "height": 1.75, "width": 7.4,
            "footnote": "Dashed, predicted resonance speeds: " + key}  # fmt: skip


def sweep(
    csv: pd.DataFrame, swept: list[str], units: dict[str, str | None] | None = None
) -> dict[str, Any]:
    """A sweep of config ``sweeps``: deflection, the accelerations at each cut-off, force and
    gap fluctuation against the swept parameter (its column, ``swept`` beyond the vehicle; its
    unit in ``units``, none for a switch), else against the speed; one line per model, vehicle
    and (against the parameter) speed."""
    param = [c for c in swept if c != "vehicle"]
    x = param[0] if param else "speed_kmh"
    keys = [c for c in ("model", "vehicle", "speed_kmh", *param) if c in csv.columns and c != x]
    words = {"speed_kmh": lambda v: f"{v:g} km/h", "model": lambda v: f"model {v}"}
    models = list(dict.fromkeys(csv["model"]))
    others = [k for k in keys if k != "model"]
    colours = {v: f"C{n}" for n, v in enumerate(dict.fromkeys(map(tuple, csv[others].values)))}

    series = list(colours)  # the first drawn widest: a coinciding later series shows inside it

    def lines(column, what):
        """One line per series; colour: the series beyond the model, line style: the model,
        hollow markers: the F-rail; widths falling with the series' order."""
        out = []
        for values, t in csv.groupby(keys, sort=False):
            if t[column].notna().any():
                t, row = t.sort_values(x), dict(zip(keys, values, strict=True))
                label = ", ".join([what, *(words.get(k, str)(row[k]) for k in keys)])
                key = tuple(row[k] for k in others)
                style = {
                    "color": colours[key],
                    "lw": max(0.8, 2.4 - 0.8 * series.index(key)),
                    "zorder": 3 + 0.1 * series.index(key),
                    "ls": ("-", "--", ":", "-.")[models.index(row["model"]) % 4],
                    "marker": "o" if what == "F-rail" else ".",
                    "ms": 4,
                    "mfc": "none",
                }
                out.append((t[x].to_numpy(float), qty.shown(column)[0] * t[column].to_numpy(),
                            label, style))  # fmt: skip
        return out

    rows = _response_rows(csv, lines, "bridge deflection", gap=True)
    unit = (units or {}).get(x)
    xlabel = qty.axis_label("speed_kmh") if x == "speed_kmh" else f"{x} [{unit}]" if unit else x
    return {"rows": rows, "xlabel": xlabel, "height": 1.75, "width": 8.0}


def _response_rows(table: pd.DataFrame, lines, deflection: str, gap: bool) -> list[dict]:
    """Panels of a study's responses, legends outside: the bridge deflection (titled
    ``deflection``), the accelerations at each cut-off, the force fluctuation and, with
    ``gap``, the gap's; ``lines(column, what)`` gives each panel's lines."""
    rows = [
        {"lines": lines("bridge_defl_max", "bridge"),
         "ylabel": qty.axis_label("bridge_defl_max", "max defl."), "title": deflection},
        *_acc_panels(table, lines),
        {"lines": lines("force_std", "force"), "ylabel": qty.axis_label("force_std", "std"),
         "title": "suspension-force fluctuation (leading point)"},
    ]  # fmt: skip
    if gap:
        rows.append({"lines": lines("gap_std", "gap"), "ylabel": qty.axis_label("gap_std", "std"),
                     "title": "gap fluctuation (leading point)"})  # fmt: skip
    return [r | {"legend_outside": True} for r in rows]


def structures_vs_speed(csv: pd.DataFrame) -> dict[str, Any]:
    """Study ``viaduct``: each structure's responses at its output point against speed; one
    colour and marker per model (hollow, of two sizes: coinciding runs stay visible), solid the
    bridge, dashed the F-rail."""
    models = list(dict.fromkeys(csv["model"]))
    style = {m: {"color": f"C{k}", "marker": "osD^v"[k % 5], "mfc": "none", "ms": 4 + 2 * (k % 2)}
             for k, m in enumerate(models)}  # fmt: skip

    def lines(column, what):
        ls = "--" if column.startswith("rail_") else "-"
        return [
            (x, y, label, style[label.split("model ")[1]] | {"ls": ls})
            for x, y, label in _by_model(csv, column, what)
        ]

    rows = _response_rows(csv, lines, "bridge deflection at the output point", gap=False)
    return {"rows": rows, "xlabel": qty.axis_label("speed_kmh"), "height": 1.75, "width": 8.0}


def irregularity_spread(csv: pd.DataFrame) -> dict[str, Any]:
    """Each response on the smooth guideway (square) and per random profile (dots)."""
    keys = ["bridge_defl_max", "bridge_acc20_max", "bridge_acc80_max", "rail_acc80_max",
            "force_std", "gap_std"]  # fmt: skip
    return {"table": csv, "columns": [(k, qty.shown(k)[0], qty.axis_label(k)) for k in keys]}


def track_parameters(csv: pd.DataFrame) -> dict[str, Any]:
    """Design chart against fastener stiffness and rail-bed spacing."""
    return {"table": csv}


def composite_action(csv: pd.DataFrame, physical_range: list[float]) -> dict[str, Any]:
    """Composite-action chart: the stiffened rows (``k`` > 0, log axis) and the uz-only row."""
    stiff = csv[csv["bed_longitudinal_stiffness"] > 0].sort_values("bed_longitudinal_stiffness")
    plain = csv[csv["bed_longitudinal_stiffness"] == 0]
    rel = [c for c in csv.columns if c.endswith("_rel")]
    return {
        "k": stiff["bed_longitudinal_stiffness"].to_numpy(),
        "f1_diff": stiff["f1_diff"].to_numpy(),
        "f1_diff_plain": float(plain["f1_diff"].iloc[0]) if len(plain) else None,
        "modes": {"lowest local mode": stiff["local_min_hz"].to_numpy(),
                  "lowest axial mode": stiff["axial_min_hz"].to_numpy()},
        "relative": {c.removesuffix("_rel"): stiff[c].to_numpy() for c in rel},
        "physical_range": physical_range,
    }  # fmt: skip


def row_words(fact: dict[str, Any], width: int = 34) -> str:
    """A reported row in words with its unit, wrapped (``max mid-span bridge dynamic
    deflection, model A [mm]``)."""
    import textwrap

    text = f"{fact['quantity']} [{fact.get('unit', '-')}]"
    return "\n".join(textwrap.wrap(text, width))


def uq_forest(
    comparison: pd.DataFrame, bands: pd.DataFrame, reported: dict[str, dict[str, Any]]
) -> dict[str, Any]:
    """Every numeric reported value with a relative tolerance: ours / paper on the default and
    the identified set and the 5-95 % band over the unknowns of each scenario
    (results/uq/bands.csv)."""
    table = comparison.set_index("id")
    rows = []
    for row_id, fact in reported.items():
        paper = fact.get("value")
        if not isinstance(paper, int | float) or "rel" not in fact["tolerance"]:
            continue
        tol = fact["tolerance"]["rel"]
        mine = bands[bands["id"] == row_id]
        rows.append(
            {
                "label": row_words(fact),
                "tol_lo": 1 - tol,
                "tol_hi": 1 + tol,
                "default": 1 + table.loc[row_id, "rel_error"],
                "identified": 1 + table.loc[row_id, "rel_error_identified"],
                "bands": {r.scenario: (r.p05 / paper, r.p95 / paper) for r in mine.itertuples()},
            }
        )
    return {"rows": rows, "scenarios": list(dict.fromkeys(bands["scenario"]))}


def case_chart(
    csv: pd.DataFrame,
    columns: list[str],
    scales: dict[str, list] | None = None,
    swept: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Any study table: one panel per column. ``scales``: column -> [factor, label] for
    display (e.g. ``bridge_defl_max: [1000.0, "max deflection [mm]"]``); a column without
    one is shown as ``quantities`` gives it (its label and display unit), or in SI under its
    own name when it is not a declared result key. ``swept``: what the study varies, ``{label: "zeta
    [-]", values: {case: value}}`` (each case's value) or ``{label, column}`` (a column of the
    table, e.g. ``speed_kmh``): the panels then plot against it; without it, one bar per
    case."""
    table = csv
    x = None
    if swept is not None:
        if "column" in swept:
            x = csv[swept["column"]].to_numpy(float)
        else:
            missing = sorted(set(csv["case"]) - set(swept["values"]))
            if missing:
                raise ValueError(f"swept.values has no value for the cases {missing}")
            x = csv["case"].map(swept["values"]).to_numpy(float)
        order = np.argsort(x, kind="stable")
        table, x = csv.iloc[order], x[order]
    scales = {c: scales[c] for c in scales or {}}
    for c in columns:
        if c not in scales and qty.match(c):
            scales[c] = [qty.shown(c)[0], qty.axis_label(c)]
    return {
        "labels": list(table["case"]),
        "columns": {c: scales.get(c, [1.0])[0] * table[c].to_numpy() for c in columns},
        "ylabels": {c: scales[c][1] if len(scales.get(c, [])) > 1 else c for c in columns},
        "x": x,
        "xlabel": swept["label"] if swept is not None else "case",
    }
