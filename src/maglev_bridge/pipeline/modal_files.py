"""Modal bases in and out: the project's basis (``results/modal/*.npz``, format 2,
docs/modal-basis.md) as plain CSV tables or a Universal File Format file, and a basis from
another FE program read from either.

What a coupled run needs of a basis, and so what an imported one must bring: the frequencies;
mass-normalised shapes (phi^T M phi = 1: a declared modal mass of 1 kg) as vertical
displacement ``uz`` and rotation about the transverse axis ``ry`` at the nodes of every
girder line and, with the F-rail, every rail line (the lines of one kind on one x grid, track
0 the loaded one); the output point (line, x) and the length a train crosses; and, for rail-pad
dashpots, the fastener springs (upper and lower node). An imported basis carries no static
flexibility (it needs the stiffness matrix), so its model runs with truncation ``none``
(``residual.model_truncation``, whatever ``modal.truncation`` the structure models take), and
no classification beyond an optional ``kind`` and ``wavelength`` per mode.

CSV bundle (a folder): ``modes.csv`` (``mode``, ``freq [Hz]``, ``modal_mass [kg]``, optional
``kind``, ``wavelength [m]``), ``nodes.csv`` (``node``, ``x [m]``, ``y [m]``, ``z [m]``,
``line`` girder | rail, ``track``), ``shapes.csv`` (``node``, ``mode``, ``uz [m/kg^0.5]``,
``ry [rad/kg^0.5]``), optional ``springs.csv`` (``upper``, ``lower``), and ``basis.yaml``
(``format``, ``output: {line, x}``, ``length``). Values are written with 17 significant
digits, so a basis goes through CSV and back unchanged.

UFF: dataset 164 (units: SI required), 2411 (nodes), 2467 (groups ``girder 0``, ``rail 0``,
..., ``springs upper`` / ``springs lower``, node order kept) and one 55 per mode (normal mode,
six values per node: ux uy uz rx ry rz; frequency and modal mass in record 7; its kind and
wavelength in id lines 3 and 4, ``kind local``, ``wavelength [m] 7.2``). Dataset 55
holds 6 significant digits (E13.5), as every UFF writer does, so a basis through UFF keeps 6
digits; the output point and the length are not UFF items and come with the import (from the
config entry that names the file).
"""

from __future__ import annotations

import contextlib
import io as _io
import re
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

LENGTH_RTOL = 0.1  # the girder lines' extent against the length a train crosses: any
# overhang beyond its bearings is well inside it; a file in mm is a factor 1000 off
FORMAT = 2  # of the basis npz (``io.save_npz``'s ``format``) and of these files
KINDS = ("girder", "rail")
MASS_RTOL = {"csv": 1e-9, "uff": 2e-5}  # a declared modal mass this close to 1 kg is unit
SHAPE_UNITS = {"uz": "m/kg^0.5", "ry": "rad/kg^0.5"}
COLUMNS = {
    "modes.csv": {"mode": None, "freq": "Hz", "modal_mass": "kg"},
    "nodes.csv": {"node": None, "x": "m", "y": "m", "z": "m", "line": None, "track": None},
    "shapes.csv": {"node": None, "mode": None, **SHAPE_UNITS},
    "springs.csv": {"upper": None, "lower": None},
}
OPTIONAL = {"modes.csv": {"kind": None, "wavelength": "m"}}


GROUP_SETS = dict.fromkeys(  # a 2467 group's active sets: none
    ("active_constraint_set_no_for_group", "active_restraint_set_no_for_group",
     "active_load_set_no_for_group", "active_dof_set_no_for_group",
     "active_temperature_set_no_for_group", "active_contact_set_no_for_group"), 0)  # fmt: skip


KIND_ID, WAVELENGTH_ID = "kind ", "wavelength [m] "  # a mode's classification in its 55
# dataset's id lines 3 and 4 (UFF has no item for it; another writer's files leave them out)


class BasisFileError(ValueError):
    """An external modal basis that the coupled run cannot use, with the reason."""


# ------------------------------------------------------------------------- out of a basis
def node_tables(basis: dict[str, np.ndarray]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(nodes, shapes) of the girder and rail lines: node ids are the basis' node indices
    plus one; shapes per node and mode (``uz``, ``ry``)."""
    nodes, shapes = [], []
    n_modes = len(basis["freq"])
    for kind in KINDS:
        for track, line in enumerate(basis[f"nodes_{kind}"]):
            xyz = basis["nodes"][line]
            nodes.append(pd.DataFrame({"node": line + 1, "x": xyz[:, 0], "y": xyz[:, 1],
                                       "z": xyz[:, 2], "line": kind, "track": track}))  # fmt: skip
            uz, ry = basis[f"phi_{kind}_uz"][track], basis[f"phi_{kind}_ry"][track]
            shapes.append(pd.DataFrame({
                "node": np.repeat(line + 1, n_modes), "mode": np.tile(np.arange(1, n_modes + 1),
                len(line)), "uz": uz.ravel(), "ry": ry.ravel()}))  # fmt: skip
    return pd.concat(nodes, ignore_index=True), pd.concat(shapes, ignore_index=True)


def _with_units(table: pd.DataFrame, name: str) -> pd.DataFrame:
    units = COLUMNS[name] | OPTIONAL.get(name, {})
    return table.rename(columns={c: f"{c} [{units[c]}]" for c in table if units.get(c)})


def write_csv(folder: Path | str, basis: dict[str, np.ndarray]) -> None:
    """The CSV bundle of ``basis`` (module docstring)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    nodes, shapes = node_tables(basis)
    modes = pd.DataFrame({"mode": np.arange(1, len(basis["freq"]) + 1), "freq": basis["freq"],
                          "modal_mass": basis["modal_mass"], "kind": basis["kind"],
                          "wavelength": basis["wavelength"]})  # fmt: skip
    springs = pd.DataFrame(basis["springs"] + 1, columns=["upper", "lower"])
    for name, table in (("modes.csv", modes), ("nodes.csv", nodes), ("shapes.csv", shapes),
                        ("springs.csv", springs)):  # fmt: skip
        _with_units(table, name).to_csv(folder / name, index=False, float_format="%.17g")
    (folder / "basis.yaml").write_text(yaml.safe_dump(_info(basis), sort_keys=False))


def _info(basis: dict[str, np.ndarray]) -> dict[str, Any]:
    return {
        "format": FORMAT,
        "output": {"line": int(basis["output_line"]), "x": float(basis["output_x"])},
        "length": float(basis["length"]),
    }


def write_uff(path: Path | str, basis: dict[str, np.ndarray]) -> None:
    """The UFF file of ``basis`` (module docstring): 164, 2411, 2467 and one 55 per mode."""
    import pyuff

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    nodes, shapes = node_tables(basis)
    nodes = nodes.drop_duplicates("node")
    none = np.zeros(len(nodes), dtype=int)  # co-ordinate systems and colours: the global, 0
    sets = [
        pyuff.prepare_164(units_code=1, units_description="SI: meter, newton", temp_mode=2,
                          length=1.0, force=1.0, temp=1.0, temp_offset=273.15),
        pyuff.prepare_2411(node_nums=nodes["node"].to_numpy(), def_cs=none, disp_cs=none,
                           color=none, x=nodes["x"].to_numpy(), y=nodes["y"].to_numpy(),
                           z=nodes["z"].to_numpy()),
    ]  # fmt: skip
    groups = [(f"{k} {t}", basis[f"nodes_{k}"][t] + 1) for k in KINDS
              for t in range(len(basis[f"nodes_{k}"]))]  # fmt: skip
    if len(basis["springs"]):
        groups += [("springs upper", basis["springs"][:, 0] + 1),
                   ("springs lower", basis["springs"][:, 1] + 1)]  # fmt: skip
    sets.append(pyuff.prepare_2467([
        {"group_number": i + 1, "group_name": name, **GROUP_SETS,
         "entity_type_code": [7] * len(ids),
         "entity_tag": [int(n) for n in ids], "entity_node_leaf_id": [0] * len(ids),
         "entity_component_id": [0] * len(ids)}
        for i, (name, ids) in enumerate(groups)]))  # fmt: skip
    ids = nodes["node"].to_numpy()
    for m in range(len(basis["freq"])):
        at = shapes[shapes["mode"] == m + 1].drop_duplicates("node").set_index("node").loc[ids]
        zero = np.zeros(len(ids))
        sets.append(pyuff.prepare_55(
            id1=f"mode {m + 1}", id2="maglev-bridge modal basis",
            id3=f"{KIND_ID}{basis['kind'][m]}",
            id4=f"{WAVELENGTH_ID}{float(basis['wavelength'][m])!r}",
            id5="",
            model_type=1, analysis_type=2, data_ch=2, spec_data_type=8, data_type=2,
            n_data_per_node=6, load_case=1, mode_n=m + 1, freq=float(basis["freq"][m]),
            modal_m=float(basis["modal_mass"][m]), modal_damp_vis=0.0, modal_damp_his=0.0,
            node_nums=ids, r1=zero, r2=zero, r3=at["uz"].to_numpy(), r4=zero,
            r5=at["ry"].to_numpy(), r6=zero))  # fmt: skip
    pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")


# --------------------------------------------------------------------------- into a basis
def _read_table(folder: Path, name: str, required: bool = True) -> pd.DataFrame | None:
    """A table of the CSV bundle, its columns stripped of their units after checking them."""
    path = folder / name
    if not path.is_file():
        if required:
            raise BasisFileError(f"{path}: missing (a CSV basis has {sorted(COLUMNS)})")
        return None
    try:
        table = pd.read_csv(path)
    except (UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
        raise BasisFileError(f"{path}: not a UTF-8 CSV table ({e})") from None
    expected = COLUMNS[name] | OPTIONAL.get(name, {})
    renamed = {}
    for column in table.columns:
        m = re.fullmatch(r"\s*([^\[\]]+?)\s*(?:\[(.*)\])?\s*", column)
        base, unit = (m.group(1), m.group(2)) if m else (column, None)
        if base not in expected:
            continue
        if (unit or None) != expected[base]:
            raise BasisFileError(
                f"{path}: column {base!r} is in {unit or 'no unit'!r}, expected "
                f"{expected[base] or 'no unit'!r} (SI, mass-normalised shapes)"
            )
        renamed[column] = base
    table = table.rename(columns=renamed)
    missing = [c for c in COLUMNS[name] if c not in table]
    if missing:
        raise BasisFileError(f"{path}: missing column(s) {missing}")
    if table.empty:
        raise BasisFileError(f"{path}: no rows")
    for column in (c for c in expected if c in table and c not in TEXT_COLUMNS):
        _check_numbers(table[column], f"{path}: column {column!r}", column not in COLUMNS[name])
    return table


TEXT_COLUMNS = {"line", "kind"}  # every other column of the tables holds numbers


def _check_numbers(values: pd.Series | np.ndarray, where: str, empty: bool = False) -> None:
    """Refuse a word, an empty cell or a non-finite value among numbers, naming the row; with
    ``empty`` an empty cell (NaN: a global mode's wavelength) is allowed."""
    series = pd.Series(values).reset_index(drop=True)
    numbers = pd.to_numeric(series, errors="coerce").astype(float).to_numpy()
    ok = np.isfinite(numbers) | (empty & series.isna().to_numpy())
    bad = np.flatnonzero(~ok)
    if bad.size:
        i = int(bad[0])
        value = series.iloc[i]
        shown = repr(value) if isinstance(value, str) else f"{float(numbers[i])}"
        raise BasisFileError(
            f"{where}: row {i + 1} holds {shown}, not a finite number ({bad.size} such value(s))"
        )


def read_csv(folder: Path | str, output: dict | None = None, length: float | None = None):
    """The basis of a CSV bundle (``from_tables``); ``output`` / ``length`` override
    basis.yaml's."""
    folder = Path(folder)
    info_path = folder / "basis.yaml"
    info = {}
    if info_path.is_file():
        try:
            info = yaml.safe_load(info_path.read_text())
        except (UnicodeDecodeError, yaml.YAMLError) as e:
            raise BasisFileError(f"{info_path}: not YAML ({str(e).splitlines()[0]})") from None
        if not isinstance(info, dict):
            raise BasisFileError(f"{info_path}: not a mapping (format, output, length)")
    if info.get("format", FORMAT) != FORMAT:
        raise BasisFileError(f"{info_path}: format {info['format']}, this version reads {FORMAT}")
    modes = _read_table(folder, "modes.csv")
    springs = _read_table(folder, "springs.csv", required=False)
    return from_tables(
        modes, _read_table(folder, "nodes.csv"), _read_table(folder, "shapes.csv"), springs,
        output or info.get("output"), length if length is not None else info.get("length"),
        str(folder), "csv",
    )  # fmt: skip


def read_uff(path: Path | str, output: dict | None = None, length: float | None = None):
    """The basis of a UFF file (module docstring; ``from_tables``)."""
    import pyuff

    path = Path(path)
    if not path.is_file():
        raise BasisFileError(f"{path}: missing")
    _check_complete(path)
    try:
        with contextlib.redirect_stdout(_io.StringIO()):  # pyuff's 2467 reader prints groups
            sets = pyuff.UFF(str(path)).read_sets()
    except Exception as e:  # pyuff raises what its parsers meet (ValueError, IndexError, ...)
        raise BasisFileError(f"{path}: not a readable UFF file ({type(e).__name__}: {e})") from None
    sets = sets if isinstance(sets, list) else [sets]
    by = {t: [s for s in sets if s["type"] == t] for t in (164, 2411, 2467, 55)}
    for t, what in ((2411, "nodes"), (2467, "groups of line nodes"), (55, "mode shapes")):
        if not by[t]:
            raise BasisFileError(f"{path}: no dataset {t} ({what})")
    if not by[164]:
        raise BasisFileError(f"{path}: no dataset 164: the units are unknown (SI required)")
    units = by[164][0]  # factors: file units per SI unit (a file in mm: length 1000)
    if not (np.isclose(units["length"], 1.0) and np.isclose(units["force"], 1.0)):
        raise BasisFileError(
            f"{path}: dataset 164 gives a length unit of {1 / units['length']:g} m and a force "
            f"unit of {1 / units['force']:g} N; SI (1 m, 1 N: factors 1) required"
        )
    nd = by[2411][0]
    xyz = pd.DataFrame({"node": nd["node_nums"].astype(int), "x": nd["x"], "y": nd["y"],
                        "z": nd["z"]}).set_index("node")  # fmt: skip
    groups = {g["group_name"].strip(): list(map(int, g["entity_tag"])) for s in by[2467]
              for g in s["groups"]}  # fmt: skip
    rows = []
    for name, ids in groups.items():
        kind, _, track = name.partition(" ")
        if kind in KINDS and track.isdigit():
            rows.append(xyz.loc[ids].reset_index().assign(line=kind, track=int(track)))
    if not rows:
        raise BasisFileError(f"{path}: dataset 2467 names no 'girder 0' group (line nodes)")
    nodes = pd.concat(rows, ignore_index=True)
    modes = pd.DataFrame({"mode": [int(s["mode_n"]) for s in by[55]],
                          "freq": [float(s["freq"]) for s in by[55]],
                          "modal_mass": [float(s["modal_m"]) for s in by[55]]})  # fmt: skip
    kinds = [str(s.get("id3", "")).strip() for s in by[55]]
    if all(k.startswith(KIND_ID) for k in kinds):  # written by write_uff: the classification
        modes["kind"] = [k[len(KIND_ID) :] for k in kinds]
        lengths = [str(s.get("id4", "")).strip() for s in by[55]]
        modes["wavelength"] = [float(w[len(WAVELENGTH_ID) :]) if w.startswith(WAVELENGTH_ID)
                               else np.nan for w in lengths]  # fmt: skip
    shapes = pd.concat([pd.DataFrame({"node": s["node_nums"].astype(int), "mode": int(s["mode_n"]),
                                      "uz": s["r3"], "ry": s["r5"]}) for s in by[55]])  # fmt: skip
    springs = None
    if "springs upper" in groups:
        springs = pd.DataFrame({"upper": groups["springs upper"], "lower": groups["springs lower"]})
    return from_tables(modes, nodes, shapes, springs, output, length, str(path), "uff")


def _check_complete(path: Path) -> None:
    """Refuse a UFF file cut short: every dataset opens and closes with a line ``-1``, so a
    file that ends inside one has an odd number of them, or text after the last."""
    try:
        lines = path.read_text().splitlines()
    except UnicodeDecodeError as e:
        raise BasisFileError(f"{path}: not an ASCII UFF file ({e})") from None
    marks = [i for i, line in enumerate(lines) if line.strip() == "-1"]
    last = max((i for i, line in enumerate(lines) if line.strip()), default=-1)
    if not marks or len(marks) % 2 or marks[-1] != last:
        raise BasisFileError(
            f"{path}: truncated: it ends inside a dataset (line {last + 1}; every dataset "
            f"closes with a line -1)"
        )


def from_tables(
    modes: pd.DataFrame,
    nodes: pd.DataFrame,
    shapes: pd.DataFrame,
    springs: pd.DataFrame | None,
    output: dict | None,
    length: float | None,
    source: str,
    fmt: str,
) -> dict[str, np.ndarray]:
    """A basis (the arrays ``structure.modes.extract`` gives a coupled run) from the tables
    of the module docstring, refusing with the reason: no girder line 0, lines of one kind on
    different x grids, a missing shape value, a modal mass that is not 1 kg (shapes not
    mass-normalised), frequencies not ascending or not positive, a spring node off the lines,
    an output point off its girder line."""
    modes = modes.sort_values("mode").reset_index(drop=True)
    for column in ("mode", "freq", "modal_mass"):
        _check_numbers(modes[column], f"{source}: modes, {column!r}")
    for column in ("node", "x", "y", "z", "track"):
        _check_numbers(nodes[column], f"{source}: nodes, {column!r}")
    for column in ("uz", "ry"):
        _check_numbers(shapes[column], f"{source}: shapes, {column!r}")
    numbers = modes["mode"].to_numpy(float)
    if not np.array_equal(numbers, np.arange(1, len(numbers) + 1)):
        missing = sorted(set(range(1, len(numbers) + 1)) - set(numbers.astype(int)))
        raise BasisFileError(
            f"{source}: modes must be numbered 1..{len(numbers)} once each (missing "
            f"{missing[:5]}, or a number twice)"
        )
    freq, mass = modes["freq"].to_numpy(float), modes["modal_mass"].to_numpy(float)
    n = len(freq)
    if n == 0 or not np.all(freq > 0) or not np.all(np.diff(freq) >= 0):
        raise BasisFileError(f"{source}: frequencies must be positive and ascending (mode order)")
    off = np.flatnonzero(~np.isclose(mass, 1.0, rtol=MASS_RTOL[fmt], atol=0.0))
    if off.size:
        m = int(off[0])
        raise BasisFileError(
            f"{source}: mode {m + 1} has a modal mass of {mass[m]:.6g} kg, not 1: the shapes must "
            f"be mass-normalised (phi^T M phi = 1; divide mode {m + 1} by {np.sqrt(mass[m]):.6g})"
        )
    if not ((nodes["line"] == "girder") & (nodes["track"] == 0)).any():
        raise BasisFileError(f"{source}: no girder line 0 (the loaded track's girder)")
    table = shapes.set_index(["node", "mode"]).sort_index()
    out: dict[str, Any] = {"freq": freq, "modal_mass": mass}
    index_of: dict[int, int] = {}
    all_nodes = []
    for kind in KINDS:
        lines = nodes[nodes["line"] == kind]
        tracks = sorted(lines["track"].unique())
        if tracks and tracks != list(range(len(tracks))):
            raise BasisFileError(f"{source}: {kind} lines are tracks {tracks}, expected 0..n-1")
        grids, uz, ry, ids = [], [], [], []
        for t in tracks:
            line = lines[lines["track"] == t].sort_values("x")
            grids.append(line["x"].to_numpy(float))
            node_ids = line["node"].to_numpy(int)
            try:
                at = table.loc[[(i, m) for i in node_ids for m in range(1, n + 1)]]
            except KeyError:
                raise BasisFileError(f"{source}: {kind} line {t}: a node has no shape value for "
                                     "every mode") from None  # fmt: skip
            uz.append(at["uz"].to_numpy(float).reshape(len(node_ids), n))
            ry.append(at["ry"].to_numpy(float).reshape(len(node_ids), n))
            for i in node_ids:
                index_of.setdefault(int(i), len(index_of))
            ids.append([index_of[int(i)] for i in node_ids])
            all_nodes.append(line)
        if any(len(g) != len(grids[0]) or not np.allclose(g, grids[0]) for g in grids):
            raise BasisFileError(f"{source}: the {kind} lines do not share one x grid")
        out[f"x_{kind}"] = grids[0] if grids else np.zeros(0)
        out[f"nodes_{kind}"] = np.array(ids, dtype=np.int64).reshape(len(ids), -1)
        for d, values in (("uz", uz), ("ry", ry)):
            out[f"phi_{kind}_{d}"] = np.stack(values) if values else np.zeros((0, 0, n))
    y = [float(nodes[(nodes["line"] == "girder") & (nodes["track"] == t)]["y"].iloc[0])
         for t in range(len(out["nodes_girder"]))]  # fmt: skip
    xyz = pd.concat(all_nodes).drop_duplicates("node").set_index("node")
    out["nodes"] = np.array([xyz.loc[i, ["x", "y", "z"]].to_numpy(float) for i in index_of])
    out["y_lines"] = np.array(y)
    xg = out["x_girder"]
    if length is not None and not abs((xg[-1] - xg[0]) - float(length)) <= LENGTH_RTOL * length:
        raise BasisFileError(
            f"{source}: the girder lines span {xg[-1] - xg[0]:.6g} (x {xg[0]:.6g} to "
            f"{xg[-1]:.6g}), but the length the train crosses is {float(length):g} m: the file "
            f"is not in metres, or length is not its structure's"
        )
    output = output or {"line": 0, "x": 0.5 * (xg[0] + xg[-1])}
    if not (0 <= int(output["line"]) < len(y) and xg[0] <= float(output["x"]) <= xg[-1]):
        raise BasisFileError(f"{source}: output point {output} is off the girder lines")
    out["output_line"] = np.array(int(output["line"]))
    out["output_x"] = np.array(float(output["x"]))
    out["length"] = np.array(float(length if length is not None else xg[-1]))
    out |= _springs(springs, index_of, table, n, source)
    kind = modes["kind"].to_numpy(str) if "kind" in modes else np.full(n, "global")
    wavelength = (
        modes["wavelength"].to_numpy(float) if "wavelength" in modes else np.full(n, np.nan)
    )
    return out | {
        "kind": kind, "wavelength": wavelength, "rail_share": np.full(n, np.nan),
        "diaphragm_share": np.full(n, np.nan), "axial_share": np.full(n, np.nan),
        "description": np.full(n, f"imported from {Path(source).name}"),
        "beams": np.zeros((0, 2), dtype=np.int64), "beam_group": np.zeros(0, dtype="<U9"),
    }  # fmt: skip


def _springs(springs, index_of, table, n, source) -> dict[str, np.ndarray]:
    """``springs`` (basis node indices) and ``spring_delta`` (upper minus lower uz)."""
    if springs is None or springs.empty:
        return {"springs": np.zeros((0, 2), dtype=np.int64), "spring_delta": np.zeros((0, n))}
    pairs = springs[["upper", "lower"]].to_numpy(int)
    off = sorted({int(i) for i in pairs.ravel() if int(i) not in index_of})
    if off:
        raise BasisFileError(f"{source}: spring node(s) {off[:5]} are not on a girder or rail line")
    uz = table["uz"]
    delta = np.array([[uz[(int(a), m)] - uz[(int(b), m)] for m in range(1, n + 1)]
                      for a, b in pairs])  # fmt: skip
    return {"springs": np.array([[index_of[int(a)], index_of[int(b)]] for a, b in pairs]),
            "spring_delta": delta}  # fmt: skip


def read(path: Path | str, output: dict | None = None, length: float | None = None):
    """A basis from a CSV bundle (a folder) or a UFF file (``.uff``, ``.unv``)."""
    path = Path(path)
    if path.is_dir():
        return read_csv(path, output, length)
    if path.suffix.lower() in (".uff", ".unv"):
        return read_uff(path, output, length)
    raise BasisFileError(f"{path}: a modal basis is a CSV folder or a .uff / .unv file")
