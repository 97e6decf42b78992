"""Data of the study figures (speed sweep, random irregularity, track parameters, structures
against speed) and of the forest plot of the UQ: loaded tables in, the keyword arguments of
``plotting`` out."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

ACC = "acc. [m/s$^2$]"


def _by_model(table: pd.DataFrame, column: str, scale=1.0, what="bridge"):
    """(speed [km/h], value, label) per model of the table (in its order) that has the column."""
    lines = []
    for m in dict.fromkeys(table["model"]):
        t = table[table["model"] == m]
        if t[column].notna().any():
            lines.append(
                (t["speed_kmh"].to_numpy(), scale * t[column].to_numpy(), f"{what}, model {m}")
            )
    return lines


def speed_sweep(csv: pd.DataFrame, marks: list[tuple[float, str]]) -> dict[str, Any]:
    """Responses against speed; dashed: resonance speeds f = v / lambda (``marks``)."""
    t = csv

    def rail(column):
        return _by_model(t, column, what="F-rail")

    rows = [
        {
            "lines": _by_model(t, "bridge_defl_max", 1e3),
            "ylabel": "max deflection [mm]",
            "vlines": [(v, label) for v, label in marks],
            "numbered_marks": True,
            "title": "mid-span bridge deflection",
        },
        {"lines": _by_model(t, "daf"), "ylabel": "DAF [-]", "title": "dynamic amplification"},
        {
            "lines": _by_model(t, "bridge_acc20_max") + rail("rail_acc20_max"),
            "ylabel": ACC,
            "title": "max acceleration, 20 Hz low-pass",
            "logy": True,
        },
        {
            "lines": _by_model(t, "bridge_acc80_max") + rail("rail_acc80_max"),
            "ylabel": ACC,
            "logy": True,
            "title": "max acceleration, 80 Hz low-pass",
        },
        {
            "lines": _by_model(t, "force_std", what="force"),
            "ylabel": "std [N]",
            "title": "suspension-force fluctuation (leading point)",
        },
        {
            "lines": _by_model(t, "gap_std", 1e3, what="gap"),
            "ylabel": "std [mm]",
            "title": "gap fluctuation (leading point)",
        },
    ]
    for r in rows[1:]:
        r["vlines"] = [(v, "") for v, _ in marks]
    for r in rows:
        r["legend_outside"] = True
    key = ", ".join(f"{k + 1} {label} ({v:.0f} km/h)" for k, (v, label) in enumerate(marks))
    return {"rows": rows, "xlabel": "speed [km/h]", "height": 1.75, "width": 7.4,
            "footnote": "Dashed, predicted resonance speeds: " + key}  # fmt: skip


def structures_vs_speed(csv: pd.DataFrame) -> dict[str, Any]:
    """Study ``viaduct``: each structure's responses at its output point against speed; one
    colour and marker per model (hollow, of two sizes: coinciding runs stay visible), solid the
    bridge, dashed the F-rail."""
    models = list(dict.fromkeys(csv["model"]))
    style = {m: {"color": f"C{k}", "marker": "osD^v"[k % 5], "mfc": "none", "ms": 4 + 2 * (k % 2)}
             for k, m in enumerate(models)}  # fmt: skip

    def lines(column, what, ls="-", scale=1.0):
        return [
            (x, y, label, style[label.split("model ")[1]] | {"ls": ls})
            for x, y, label in _by_model(csv, column, scale, what)
        ]

    def both(band):
        return lines(f"bridge_{band}_max", "bridge") + lines(f"rail_{band}_max", "F-rail", "--")

    rows = [
        {"lines": lines("bridge_defl_max", "bridge", scale=1e3), "ylabel": "max defl. [mm]",
         "title": "bridge deflection at the output point"},
        {"lines": both("acc20"), "ylabel": ACC, "title": "max acceleration, 20 Hz low-pass",
         "logy": True},
        {"lines": both("acc80"), "ylabel": ACC, "title": "max acceleration, 80 Hz low-pass",
         "logy": True},
        {"lines": lines("force_std", "force"), "ylabel": "std [N]",
         "title": "suspension-force fluctuation (leading point)"},
    ]  # fmt: skip
    for r in rows:
        r["legend_outside"] = True
    return {"rows": rows, "xlabel": "speed [km/h]", "height": 1.75, "width": 8.0}


def irregularity_spread(csv: pd.DataFrame) -> dict[str, Any]:
    """Each response on the smooth guideway (square) and per random profile (dots)."""
    columns = [
        ("bridge_defl_max", 1e3, "bridge defl. [mm]"),
        ("bridge_acc20_max", 1.0, "bridge acc. 20 Hz [m/s$^2$]"),
        ("bridge_acc80_max", 1.0, "bridge acc. 80 Hz [m/s$^2$]"),
        ("rail_acc80_max", 1.0, "F-rail acc. 80 Hz [m/s$^2$]"),
        ("force_std", 1.0, "force std [N]"),
        ("gap_std", 1e3, "gap std [mm]"),
    ]
    return {"table": csv, "columns": columns}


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
    scales: dict[str, list],
    swept: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Any study table: one panel per column. ``scales``: column -> [factor, label] for
    display (e.g. ``bridge_defl_max: [1000.0, "max deflection [mm]"]``); columns without one
    are shown in SI under their own name. ``swept``: what the study varies, ``{label: "zeta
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
    return {
        "labels": list(table["case"]),
        "columns": {c: scales.get(c, [1.0])[0] * table[c].to_numpy() for c in columns},
        "ylabels": {c: scales[c][1] if len(scales.get(c, [])) > 1 else c for c in columns},
        "x": x,
        "xlabel": swept["label"] if swept is not None else "case",
    }
