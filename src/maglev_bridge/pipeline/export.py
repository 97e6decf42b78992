"""Histories out (``maglev-bridge export``): a coupled run's accelerations, displacements,
forces, gaps and currents with units and point names, as Universal File Format dataset 58
(function data, ASCII; read by test and modal software) or as one wide CSV table.

Channels, each one function of time (the run's stored steps, equally spaced):

- ``bridge_disp`` / ``bridge_acc``: mid-span of the loaded girder (UFF node 1), and
  ``rail_disp`` / ``rail_acc``: mid-span of the F-rail (node 2); downward positive, so UFF
  direction -Z (-3);
- per exported module m (from the nose) and magnet pair r (from the module's front,
  ``vehicle.train.point_names``: ``M01P1``): ``force`` (N, +Z on the train), ``gap`` (m) and
  ``current`` (A), node 100 m + r;
- per exported module: ``body_acc`` and ``frame_acc`` (m/s^2, upward, +Z), node 100 m.

UFF 58 with pyuff (a maintained reader and writer of the format, also used to read the file
back in the tests): record 8's data types (8 displacement, 12 acceleration, 13 excitation
force, 0 unknown for gap and current, 17 time) and SI unit labels.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..interaction.state import directions, units
from ..vehicle.train import point_names

FORMATS = ("uff58", "csv")
SPEC = {"disp": 8, "acc": 12, "force": 13, "gap": 0, "current": 0}  # UFF 58 record 8
LENGTH_EXP = {"disp": 1, "acc": 1, "force": 0, "gap": 1, "current": 0}
FORCE_EXP = {"disp": 0, "acc": 0, "force": 1, "gap": 0, "current": 0}


@dataclass(frozen=True)
class Channel:
    """One exported history: ``name`` (``bridge_acc``, ``force M01P1``), the point it is at
    (``entity``: ``GIRDER``, ``FRAIL``, ``M01P1``, ``M01``), its ``kind`` (a key of
    ``SPEC``), SI ``unit``, UFF ``node`` and ``direction`` (3 = +Z, -3 = -Z)."""

    name: str
    entity: str
    kind: str
    unit: str
    node: int
    direction: int
    data: np.ndarray


def channels(
    run: dict[str, np.ndarray], meta: dict[str, Any], modules: list[int] | None = None
) -> list[Channel]:
    """The channels of a run (a loaded ``results/sim`` npz and its meta) for ``modules``
    (1-based, from the nose; None: every module)."""
    offsets = np.asarray(meta["point_offsets"])
    n_modules = len(meta["module_offsets"])
    chosen = list(range(1, n_modules + 1)) if modules is None else modules
    bad = [m for m in chosen if not 1 <= m <= n_modules]
    if bad:
        raise ValueError(f"modules {bad}: the train has modules 1-{n_modules}")
    out = []
    for node, line, entity in ((1, "bridge", "GIRDER"), (2, "rail", "FRAIL")):
        for kind in ("disp", "acc"):
            key = f"{line}_{kind}"
            if key in run:
                out.append(Channel(key, entity, kind, units()[key], node, _dir(key), run[key]))
    names, per = point_names(offsets, n_modules), len(offsets)
    for m in chosen:
        rows = sorted(range((m - 1) * per, m * per), key=lambda j: names[j])  # front pair first
        for j in rows:
            node = 100 * m + int(names[j][4:])
            for kind in ("force", "gap", "current"):
                out.append(
                    Channel(f"{kind} {names[j]}", names[j], kind, units()[kind], node,
                            _dir(kind), run[kind][j])
                )  # fmt: skip
        for key in ("body_acc", "frame_acc"):
            entity = f"M{m:02d}"
            out.append(
                Channel(
                    f"{key} {entity}",
                    entity,
                    "acc",
                    units()[key],
                    100 * m,
                    _dir(key),
                    run[key][m - 1],
                )
            )
    return out


def _dir(key: str) -> int:
    """UFF direction of a channel: -3 (-Z) downward positive, 3 (+Z) upward or none."""
    return -3 if directions().get(key) == "down" else 3


def _header(c: Channel) -> str:
    """CSV header ``name [unit]``, with ``, down+`` / ``, up+`` for a vertical channel."""
    way = directions().get(c.name.split()[0])
    return f"{c.name} [{c.unit}{f', {way}+' if way else ''}]"


def time_step(t: np.ndarray) -> float:
    """The spacing of ``t``, which must be uniform (a function-data abscissa)."""
    dt = float(t[1] - t[0])
    if not np.allclose(np.diff(t), dt, rtol=1e-9, atol=0.0):
        raise ValueError("the run's time samples are not equally spaced")
    return dt


def write_csv(path: Path | str, t: np.ndarray, chans: list[Channel]) -> None:
    """One row per stored step: ``t [s]`` and ``name [unit, direction+]`` per channel."""
    import pandas as pd

    table = pd.DataFrame({"t [s]": t} | {_header(c): c.data for c in chans})
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(path, index=False, float_format="%.9g")


def write_uff58(path: Path | str, t: np.ndarray, chans: list[Channel], case: str) -> None:
    """One ASCII dataset 58 (time response, function type 1) per channel."""
    import pyuff

    dt = time_step(t)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    zero = dict.fromkeys(
        ("abscissa_len_unit_exp", "abscissa_force_unit_exp", "abscissa_temp_unit_exp",
         "ordinate_temp_unit_exp", "orddenom_spec_data_type", "orddenom_len_unit_exp",
         "orddenom_force_unit_exp", "orddenom_temp_unit_exp", "z_axis_spec_data_type",
         "z_axis_len_unit_exp", "z_axis_force_unit_exp", "z_axis_temp_unit_exp", "ver_num",
         "load_case_id"), 0)  # fmt: skip
    sets = [
        pyuff.prepare_58(
            binary=0,
            func_type=1,
            id1=c.name,
            id2=f"case {case}",
            id3=f"unit {c.unit}",
            id4="maglev-bridge export",
            id5="",
            rsp_ent_name=c.entity,
            rsp_node=c.node,
            rsp_dir=c.direction,
            ref_ent_name="NONE",
            ref_node=0,
            ref_dir=0,
            ord_data_type=4,
            num_pts=len(t),
            abscissa_spacing=1,
            abscissa_min=float(t[0]),
            abscissa_inc=dt,
            z_axis_value=0.0,
            abscissa_spec_data_type=17,
            abscissa_axis_units_lab="s",
            ordinate_spec_data_type=SPEC[c.kind],
            ordinate_len_unit_exp=LENGTH_EXP[c.kind],
            ordinate_force_unit_exp=FORCE_EXP[c.kind],
            ordinate_axis_units_lab=c.unit,
            orddenom_axis_units_lab="",
            z_axis_axis_units_lab="",
            data=np.asarray(c.data, dtype=float),
            x=t,
            **zero,
        )  # fmt: skip
        for c in chans
    ]
    pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")


def export(
    run: dict[str, np.ndarray],
    meta: dict[str, Any],
    fmt: str,
    path: Path | str,
    modules: list[int] | None = None,
) -> list[Channel]:
    """Write the run's ``channels`` to ``path`` as ``fmt`` (one of ``FORMATS``)."""
    if fmt not in FORMATS:
        raise ValueError(f"format {fmt!r}: one of {FORMATS}")
    chans = channels(run, meta, modules)
    t = np.asarray(run["t"], dtype=float)
    if fmt == "csv":
        write_csv(path, t, chans)
    else:
        write_uff58(path, t, chans, meta["case"])
    return chans
