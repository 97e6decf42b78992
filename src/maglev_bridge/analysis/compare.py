"""Paper vs reproduced: every value of ``paper/reported.yaml`` measured from our results.

``MEASURES`` maps each reported id to a function of the collected results that returns the
reproduced value in the paper's unit (or, for relations, a bool and a short text). The row's
status follows its tolerance kind: rel |x/p - 1| <= tol; abs |x - p| <= tol; band lo <= min and
max <= hi; order / present: the relation holds. Nothing is typed in: every number comes from
the metrics files.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..catalogue import PAPER

TRACK, NO_TRACK = PAPER  # the paper's models A (with the F-rail) and B (without)

Results = dict[str, Any]  # modal, A, B, local, L7.2, L6.0, L4.2 (see pipeline.compare)
UNIT_SCALE = {"mm": 1e3, "%": 100.0, "Hz": 1.0, "m/s^2": 1.0, None: 1.0}


@dataclass(frozen=True)
class Measured:
    value: float | list[float] | None  # in the paper's unit; None for relations
    text: str  # what a person reads in the table
    holds: bool | None = None  # for order / present rows


def _num(x: float, unit: str | None = None) -> Measured:
    v = x * UNIT_SCALE[unit]
    return Measured(v, f"{v:.4g}")


def _rel(ok: bool, text: str) -> Measured:
    return Measured(None, text, bool(ok))


def _present(res: Results, a: str, b: str, prefix: str) -> Measured:
    """A distinct peak in model A's band, none in B's: A's peak stands ``prominence`` x above
    its neighbourhood and B's band peak is below 1/``prominence`` of A's (common axes)."""
    k = res["prominence"]
    pa, aa, ab = (
        res[a][f"{prefix}_local_prominence"],
        res[a][f"{prefix}_local_amp"],
        res[b][f"{prefix}_local_amp"],
    )
    fa = res[a][f"{prefix}_local_freq"]
    return _rel(
        pa >= k and ab <= aa / k,
        f"A: {fa:.1f} Hz, {pa:.0f}x its neighbourhood; B/A peak ratio {ab / aa:.3f}",
    )


def _local(res: Results, wl: str) -> Measured:
    m = res["modal"]["local"][wl]
    return Measured(m["freq"], f"{m['freq']:.2f} (at {m['wavelength']:.2f} m)")


def _force_order(res: Results) -> Measured:
    hi = {w: res[f"L{w}"]["force_local_amp"] for w in ("7.2", "6.0", "4.2")}
    lo = {w: res[f"L{w}"]["force_frame_amp"] for w in ("7.2", "6.0", "4.2")}
    ok = hi["4.2"] > hi["6.0"] > hi["7.2"] and lo["4.2"] < lo["7.2"]
    return _rel(
        ok,
        "high-band peak "
        + " / ".join(f"{hi[w]:.1f}" for w in hi)
        + " N, ~10 Hz peak "
        + " / ".join(f"{lo[w]:.2f}" for w in lo)
        + " N (7.2 / 6.0 / 4.2 m)",
    )


def _enter_leave(res: Results) -> Measured:
    ok, parts = True, []
    for wl, s in res["local"]["wavelengths"].items():
        ratio = {}
        for q in ("rail_acc", "load"):
            edge = max(s[f"{q}_max_entering"], s[f"{q}_max_leaving"])
            ratio[q] = edge / s[f"{q}_max_covering"]
            ok &= ratio[q] > 1.0
        parts.append(f"{wl} m: acc x{ratio['rail_acc']:.1f}, load x{ratio['load']:.1f}")
    return _rel(ok, "edge/covering maxima: " + "; ".join(parts))


MEASURES: dict[str, Callable[[Results], Measured]] = {
    "f1_model_A": lambda r: _num(r["modal"]["f1_A"]),
    "f1_model_B": lambda r: _num(r["modal"]["f1_B"]),
    "f1_A_ge_B": lambda r: _rel(
        r["modal"]["f1_A"] >= r["modal"]["f1_B"],
        f"{r['modal']['f1_A']:.4f} vs {r['modal']['f1_B']:.4f} Hz",
    ),
    "first_local_mode": lambda r: _num(r["modal"]["first_local"]),
    "local_band": lambda r: Measured(
        r["modal"]["local_band"], "{:.1f}-{:.1f}".format(*r["modal"]["local_band"])
    ),
    "local_7p2": lambda r: _local(r, "7.2"),
    "local_6p0": lambda r: _local(r, "6"),
    "local_4p2": lambda r: _local(r, "4.2"),
    "elements_A": lambda r: Measured(r["modal"]["elements_A"], str(r["modal"]["elements_A"])),
    "elements_B": lambda r: Measured(r["modal"]["elements_B"], str(r["modal"]["elements_B"])),
    "bridge_defl_A": lambda r: _num(r[TRACK]["bridge_defl_max"], "mm"),
    "bridge_defl_B": lambda r: _num(r[NO_TRACK]["bridge_defl_max"], "mm"),
    "rail_defl_A": lambda r: _num(r[TRACK]["rail_defl_max"], "mm"),
    "rail_local_defl_A": lambda r: _num(r[TRACK]["rail_local_defl_max"], "mm"),
    "rail_local_share": lambda r: _num(r[TRACK]["rail_local_share"], "%"),
    "rail_gt_bridge": lambda r: _rel(
        r[TRACK]["rail_defl_max"] > r[TRACK]["bridge_defl_max"],
        f"{1e3 * r[TRACK]['rail_defl_max']:.3f} > {1e3 * r[TRACK]['bridge_defl_max']:.3f} mm",
    ),
    "bridge_acc20_A": lambda r: _num(r[TRACK]["bridge_acc20_max"]),
    "bridge_acc20_B": lambda r: _num(r[NO_TRACK]["bridge_acc20_max"]),
    "rail_acc20_A": lambda r: _num(r[TRACK]["rail_acc20_max"]),
    "bridge_acc80_A": lambda r: _num(r[TRACK]["bridge_acc80_max"]),
    "bridge_acc80_B": lambda r: _num(r[NO_TRACK]["bridge_acc80_max"]),
    "rail_acc80_A": lambda r: _num(r[TRACK]["rail_acc80_max"]),
    "acc_orders": lambda r: _rel(
        r[TRACK]["bridge_acc20_max"] > r[NO_TRACK]["bridge_acc20_max"]
        and r[TRACK]["bridge_acc80_max"] > r[NO_TRACK]["bridge_acc80_max"]
        and r[TRACK]["rail_acc20_max"] > r[TRACK]["bridge_acc20_max"]
        and r[TRACK]["rail_acc80_max"] > r[TRACK]["bridge_acc80_max"],
        "20 Hz: bridge A {:.3f} / B {:.3f}, rail {:.3f}; 80 Hz: A {:.3f} / B {:.3f}, "
        "rail {:.3f} m/s^2".format(
            *(
                r[m][k]
                for m, k in (
                    (TRACK, "bridge_acc20_max"),
                    (NO_TRACK, "bridge_acc20_max"),
                    (TRACK, "rail_acc20_max"),
                    (TRACK, "bridge_acc80_max"),
                    (NO_TRACK, "bridge_acc80_max"),
                    (TRACK, "rail_acc80_max"),
                )
            )
        ),
    ),
    "bridge_acc_peak_7hz": lambda r: Measured(
        r[TRACK]["bridge_acc_fundamental_freq"],
        f"A {r[TRACK]['bridge_acc_fundamental_freq']:.2f} Hz, B "
        f"{r[NO_TRACK]['bridge_acc_fundamental_freq']:.2f} Hz; A/B amplitude "
        f"{r[TRACK]['bridge_acc_fundamental_amp'] / r[NO_TRACK]['bridge_acc_fundamental_amp']:.2f}",
    ),
    "bridge_acc_55_75_A": lambda r: _present(r, TRACK, NO_TRACK, "bridge_acc"),
    "force_peak_1p7": lambda r: Measured(
        r[TRACK]["force_low_freq"],
        f"A {r[TRACK]['force_low_freq']:.2f} Hz, B {r[NO_TRACK]['force_low_freq']:.2f} Hz; A/B "
        f"amplitude {r[TRACK]['force_low_amp'] / r[NO_TRACK]['force_low_amp']:.2f}",
    ),
    "force_55_75_A": lambda r: _present(r, TRACK, NO_TRACK, "force"),
    "fluct_A_gt_B": lambda r: _rel(
        r[TRACK]["force_std"] > r[NO_TRACK]["force_std"]
        and r[TRACK]["gap_std"] > r[NO_TRACK]["gap_std"],
        f"std force {r[TRACK]['force_std']:.1f} / {r[NO_TRACK]['force_std']:.1f} N, gap "
        f"{1e6 * r[TRACK]['gap_std']:.1f} / {1e6 * r[NO_TRACK]['gap_std']:.1f} um (A / B)",
    ),
    "rail_acc_peak_7p2": lambda r: _num(r["local"]["wavelengths"]["7.2"]["rail_acc_peak_freq"]),
    "rail_acc_peak_4p2": lambda r: _num(r["local"]["wavelengths"]["4.2"]["rail_acc_peak_freq"]),
    "excitation_7p2": lambda r: _num(r["local"]["wavelengths"]["7.2"]["excitation_freq_nominal"]),
    "excitation_4p2": lambda r: _num(r["local"]["wavelengths"]["4.2"]["excitation_freq_nominal"]),
    "force_high_peak_order": _force_order,
    "enter_leave": _enter_leave,
}

# Rows whose value is a pair of models: both must satisfy the tolerance.
SECOND_MODEL = {
    "bridge_acc_peak_7hz": lambda r: (
        r[NO_TRACK]["bridge_acc_fundamental_freq"],
        r[TRACK]["bridge_acc_fundamental_amp"] > r[NO_TRACK]["bridge_acc_fundamental_amp"],
    ),
    "force_peak_1p7": lambda r: (
        r[NO_TRACK]["force_low_freq"],
        r[TRACK]["force_low_amp"] > r[NO_TRACK]["force_low_amp"],
    ),
}


def _status(row: dict[str, Any], m: Measured, res: Results) -> tuple[bool, float | None]:
    tol = row["tolerance"]
    paper = row.get("value")
    rel_error = None
    if isinstance(paper, int | float) and isinstance(m.value, int | float):
        rel_error = (m.value - paper) / paper
    if "order" in tol or "present" in tol:
        return bool(m.holds), rel_error
    if "band" in tol:
        lo, hi = tol["band"]
        return bool(lo <= min(m.value) and max(m.value) <= hi), rel_error
    if "rel" in tol:
        ok = abs(rel_error) <= tol["rel"]
    else:
        ok = abs(m.value - paper) <= tol["abs"]
    if row["id"] in SECOND_MODEL:
        other, relation = SECOND_MODEL[row["id"]](res)
        ok = ok and abs(other - paper) <= tol["abs"] and relation
    return bool(ok), rel_error


def _tolerance_text(tol: dict[str, Any]) -> str:
    kind, value = next(iter(tol.items()))
    return f"{kind} {value}" if kind in ("rel", "abs", "band") else kind


def compare(reported: dict[str, list[dict[str, Any]]], res: Results) -> list[dict[str, Any]]:
    """One row per reported value: id, quantity, where, unit, paper, reproduced, rel_error,
    tolerance, status (``match`` / ``differs``)."""
    rows = []
    for group in reported.values():
        for row in group:
            m = MEASURES[row["id"]](res)
            ok, rel_error = _status(row, m, res)
            paper = row.get(
                "value", row["tolerance"].get("order") or row["tolerance"].get("present")
            )
            rows.append(
                {
                    "id": row["id"],
                    "quantity": row["quantity"],
                    "where": row["where"],
                    "unit": row.get("unit", ""),
                    "paper": paper
                    if not isinstance(paper, list)
                    else "-".join(f"{p:g}" for p in paper),
                    "reproduced": m.text,
                    "rel_error": np.nan if rel_error is None else rel_error,
                    "tolerance": _tolerance_text(row["tolerance"]),
                    "status": "match" if ok else "differs",
                }
            )
    missing = set(MEASURES) - {r["id"] for r in rows}
    if missing:
        raise KeyError(f"reported.yaml lacks ids {sorted(missing)}")
    return rows
