"""One function per figure rule: result files in, PNG + PDF out (Figs. 7-12 and 14-16).

Signals are filtered and transformed here with ``signals`` (no physics); drawing is
``plotting.panels``. Vertical responses are downward positive; the suspension force and gap are
those of the leading force point (module 1, magnet 1).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib
import numpy as np

from ..analysis.signals import amplitude_spectrum, lowpass
from ..pipeline import io
from ..structure.classify import relative_rail_shape, select_by_wavelength
from . import plotting

Paths = list[str | Path]
RESOLUTION = 0.01  # Hz, zero-padded spectra (the runs start and end at rest)


def _run(path: str | Path) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    run, meta = io.load_npz(path)
    return {k: np.asarray(v, float) for k, v in run.items()}, meta


def _phases(run: dict[str, np.ndarray], meta: dict[str, Any]) -> dict[str, tuple[float, float]]:
    """Times at which the nose reaches 0, span, train length and span + train length."""
    marks = np.interp(
        [0.0, meta["span"], meta["train_length"], meta["train_length"] + meta["span"]],
        run["x_nose"],
        run["t"],
    )
    return {
        "entering": (marks[0], marks[1]),
        "covering": (marks[1], marks[2]),
        "leaving": (marks[2], marks[3]),
    }


def _draw(style: str | Path, build, out: Paths) -> None:
    with matplotlib.rc_context(fname=str(style)):
        io.save_figure(build(), out)


def _dt(run: dict[str, np.ndarray]) -> float:
    return float(run["t"][1] - run["t"][0])


def _spectrum(x: np.ndarray, dt: float, baseline: float = 0.0):
    return amplitude_spectrum(x, dt, RESOLUTION, baseline=baseline)


def fig05(npz_a: str | Path, npz_b: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 5: the FE models A and B."""

    models, counts = {}, {}
    for name, path in (("Model A (train-track-bridge)", npz_a), ("Model B (train-bridge)", npz_b)):
        basis, meta = io.load_npz(path)
        models[name] = basis
        counts[name] = meta["element_counts"]["total"]
    with matplotlib.rc_context(fname=str(style)):
        io.save_figure(plotting.fe_models(models, counts), out)


def fig06(
    npz_a: str | Path, f_max: float, wavelengths: list[float], style: str | Path, out: Paths
) -> None:
    """Fig. 6: modal distribution of model A within ``f_max``."""

    b, _ = io.load_npz(npz_a)
    with matplotlib.rc_context(fname=str(style)):
        fig = plotting.modal_distribution(
            b["freq"], b["kind"], b["wavelength"], f_max, label_wavelengths=tuple(wavelengths)
        )
        io.save_figure(fig, out)


def fig13(npz_a: str | Path, wavelengths: list[float], style: str | Path, out: Paths) -> None:
    """Fig. 13: local F-rail mode shapes nearest to the given wavelengths."""

    b, _ = io.load_npz(npz_a)
    shapes = []
    for m in select_by_wavelength(b, wavelengths):
        track = int(np.argmax(np.sum(relative_rail_shape(b, m) ** 2, axis=1)))
        shapes.append(
            {
                "rail": b["phi_rail_uz"][track, :, m],
                "girder": b["phi_girder_uz"][track, :, m],
                "freq": float(b["freq"][m]),
                "wavelength": float(b["wavelength"][m]),
            }
        )
    with matplotlib.rc_context(fname=str(style)):
        x_supports = np.unique(b["nodes"][b["springs"][:, 0], 0])
        fig = plotting.local_mode_shapes(b["x_rail"], b["x_girder"], x_supports, shapes)
        io.save_figure(fig, out)


def fig07(sim_a: str | Path, sim_b: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 7: mid-span dynamic deflections of the F-rail (A) and the bridges (A, B)."""
    a, meta = _run(sim_a)
    b, _ = _run(sim_b)
    panel = {
        "lines": [
            (a["t"], a["rail_disp"], "F-rail, model A"),
            (a["t"], a["bridge_disp"], "bridge, model A"),
            (b["t"], b["bridge_disp"], "bridge, model B"),
        ],
        "scale": 1e3,
        "ylabel": "deflection [mm] (down +)",
        "phases": _phases(a, meta),
    }
    _draw(style, lambda: plotting.panels([panel], "time [s]", height=3.0, phase_legend=True), out)


def fig08(sim_a: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 8: the F-rail's local deflection (F-rail minus girder) in model A."""
    a, meta = _run(sim_a)
    local = a["rail_disp"] - a["bridge_disp"]
    panel = {
        "lines": [(a["t"], local, "F-rail minus bridge, model A")],
        "scale": 1e3,
        "ylabel": "local deflection [mm]",
        "phases": _phases(a, meta),
        "legend": True,
        "title": f"max {1e3 * local.max():.3f} mm = "
        f"{100 * local.max() / a['rail_disp'].max():.1f} % of the F-rail's "
        f"{1e3 * a['rail_disp'].max():.3f} mm",
    }
    _draw(style, lambda: plotting.panels([panel], "time [s]", height=3.0, phase_legend=True), out)


def _acc_figure(a, b, meta, cutoff: float, f_max: float, log_rail: bool):
    dt = _dt(a)
    ph = _phases(a, meta)
    rows = [
        {
            "lines": [(a["t"], lowpass(a["rail_acc"], dt, cutoff), "F-rail, model A")],
            "ylabel": "acc. [m/s$^2$]",
            "phases": ph,
            "legend": True,
            "title": f"(a) time domain, {cutoff:g} Hz low-pass",
            "xlabel": "time [s]",
        },
        {
            "lines": [
                (a["t"], lowpass(a["bridge_acc"], dt, cutoff), "bridge, model A"),
                (b["t"], lowpass(b["bridge_acc"], dt, cutoff), "bridge, model B"),
            ],
            "ylabel": "acc. [m/s$^2$]",
            "phases": ph,
            "xlabel": "time [s]",
        },
        {
            "lines": [
                (*_spectrum(a["bridge_acc"], dt), "bridge, model A"),
                (*_spectrum(b["bridge_acc"], dt), "bridge, model B"),
            ],
            "ylabel": "amplitude [m/s$^2$]",
            "xlim": (0, f_max),
            "xlabel": "frequency [Hz]",
            "title": "(b) frequency domain, bridges",
        },
    ]
    rows.append(
        {
            "lines": [
                (*_spectrum(a["rail_acc"], dt), "F-rail, model A"),
                (*_spectrum(a["bridge_acc"], dt), "bridge, model A"),
            ],
            "ylabel": "amplitude [m/s$^2$]",
            "xlim": (0, f_max),
            "logy": log_rail,
            "xlabel": "frequency [Hz]",
            "title": "(c) frequency domain, model A",
        }
        | ({"ylim": (1e-5, None)} if log_rail else {})
    )
    return plotting.panels(rows, "", height=1.9, sharex=False)


def fig09(sim_a: str | Path, sim_b: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 9: accelerations after a 20 Hz low-pass, and their spectra within 20 Hz."""
    (a, meta), (b, _) = _run(sim_a), _run(sim_b)
    _draw(style, lambda: _acc_figure(a, b, meta, 20.0, 20.0, False), out)


def fig10(sim_a: str | Path, sim_b: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 10: accelerations after an 80 Hz low-pass, spectra within 80 Hz."""
    (a, meta), (b, _) = _run(sim_a), _run(sim_b)
    _draw(style, lambda: _acc_figure(a, b, meta, 80.0, 80.0, True), out)


def _force_gap(sim_a, sim_b, labels: tuple[str, str]):
    """Force and gap panels; time counts from the nose reaching the span, so runs that start at
    different distances before it (a continuous rail's longer approach) line up."""
    (a, meta), (b, _) = _run(sim_a), _run(sim_b)
    starts = [float(np.interp(0.0, r["x_nose"], r["t"])) for r in (a, b)]
    ph = {k: (t0 - starts[0], t1 - starts[0]) for k, (t0, t1) in _phases(a, meta).items()}
    a, b = (r | {"t": r["t"] - t0} for r, t0 in zip((a, b), starts, strict=True))
    rows = [
        {
            "lines": [(a["t"], a["force"][0], labels[0]), (b["t"], b["force"][0], labels[1])],
            "scale": 1e-3,
            "ylabel": "force [kN]",
            "phases": ph,
            "title": f"(a) suspension force (rated {meta['static_force'] / 1e3:.2f} kN)",
        },
        {
            "lines": [(a["t"], a["gap"][0], labels[0]), (b["t"], b["gap"][0], labels[1])],
            "scale": 1e3,
            "ylabel": "gap [mm]",
            "phases": ph,
            "title": f"(b) suspension gap (rated {meta['c0'] * 1e3:.1f} mm)",
        },
    ]
    return lambda: plotting.panels(
        rows, "time since the nose reached the span [s]", height=2.2, phase_legend=True
    )


def fig11(sim_a: str | Path, sim_b: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 11: suspension force and gap of the leading force point, models A and B."""
    _draw(style, _force_gap(sim_a, sim_b, ("model A", "model B")), out)


def fig11_rail_ends(sim_a: str | Path, sim_b: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 11 for model A with the F-rail's free ends on the span (0.6 / 24.6 m, the paper's
    744 elements) and with the rail continuing over rigid approach beds."""
    _draw(style, _force_gap(sim_a, sim_b, ("A, free rail ends", "A, continuous rail")), out)


def fig12(sim_a: str | Path, sim_b: str | Path, style: str | Path, out: Paths) -> None:
    """Fig. 12: spectra of the suspension force (deviation from the rated force)."""
    (a, meta), (b, _) = _run(sim_a), _run(sim_b)
    dt, f0 = _dt(a), meta["static_force"]
    lines = [
        (*_spectrum(a["force"][0], dt, f0), "model A"),
        (*_spectrum(b["force"][0], dt, f0), "model B"),
    ]
    rows = [
        {
            "lines": lines,
            "ylabel": "amplitude [N]",
            "xlim": (0, 20),
            "title": "(a) 0-20 Hz",
            "vlines": [(1.7, "1.7 Hz")],
        },
        {
            "lines": lines,
            "ylabel": "amplitude [N]",
            "xlim": (0, 80),
            "logy": True,
            "ylim": (1e-2, None),
            "title": "(b) 0-80 Hz",
            "vlines": [(55.0, "55"), (75.0, "75 Hz")],
        },
    ]
    _draw(style, lambda: plotting.panels(rows, "frequency [Hz]", height=2.3, sharex=False), out)


def _local(study_npz: str | Path, study_json: str | Path):
    arrays, _ = io.load_npz(study_npz)
    summary = io.load_json(study_json)
    return {k: np.asarray(v, float) for k, v in arrays.items()}, summary


def fig14(
    study_npz: str | Path,
    study_json: str | Path,
    sim_a: str | Path,
    wavelengths: list[float],
    style: str | Path,
    out: Paths,
) -> None:
    """Fig. 14: F-rail acceleration carried by single local modes (20 Hz low-pass)."""
    arr, summary = _local(study_npz, study_json)
    a, meta = _run(sim_a)
    keys = [k for k, w in enumerate(summary["wavelengths"]) if float(w) in wavelengths]
    info = list(summary["wavelengths"].values())
    rows = [
        {
            "lines": [
                (
                    arr["t"],
                    arr[f"rail_acc_{k}"],
                    f"λ = {info[k]['wavelength']:.2f} m ({info[k]['freq'][0]:.1f} Hz)",
                )
                for k in keys
            ],
            "ylabel": "acc. [m/s$^2$]",
            "phases": _phases(a, meta),
            "xlabel": "time [s]",
            "title": "(a) mid-span F-rail acceleration of the local mode pair, 20 Hz low-pass",
        },
        {
            "lines": [
                (
                    arr[f"spectrum_freq_{k}"],
                    arr[f"spectrum_amp_{k}"],
                    f"λ = {info[k]['wavelength']:.2f} m",
                )
                for k in keys
            ],
            "ylabel": "amplitude [m/s$^2$]",
            "xlim": (0, 20),
            "xlabel": "frequency [Hz]",
            "title": "(b) frequency domain; dashed: v / λ (eq. 10)",
            "vlines": [
                (info[k]["excitation_freq"], f"{info[k]['excitation_freq']:.2f}") for k in keys
            ],
        },
    ]
    _draw(style, lambda: plotting.panels(rows, "", height=2.4, sharex=False), out)


def fig15(
    study_npz: str | Path, study_json: str | Path, sim_a: str | Path, style: str | Path, out: Paths
) -> None:
    """Fig. 15: generalised loads of the local modes (20 Hz low-pass)."""
    arr, summary = _local(study_npz, study_json)
    a, meta = _run(sim_a)
    rows = [
        {
            "lines": [(arr["t"], arr[f"load_{k}"], f"λ = {s['wavelength']:.2f} m")],
            "scale": 1e-3,
            "ylabel": "Q [kN kg$^{-1/2}$]",
            "phases": _phases(a, meta),
            "legend": True,
        }
        for k, s in enumerate(summary["wavelengths"].values())
    ]
    rows[0]["title"] = "generalised load -Σ φ̄(x_j) f_j of one mode of each pair, 20 Hz low-pass"
    _draw(style, lambda: plotting.panels(rows, "time [s]", height=1.7, phase_legend=True), out)


def fig16(
    sims: list[str | Path], labels: list[str], study_json: str | Path, style: str | Path, out: Paths
) -> None:
    """Fig. 16: suspension force of runs that keep one local mode each (``labels``: their
    wavelengths)."""
    runs = {w: _run(p) for w, p in zip(labels, sims, strict=True)}
    any_run, meta = next(iter(runs.values()))
    f0, dt = meta["static_force"], _dt(any_run)
    summary = io.load_json(study_json)["wavelengths"]
    local_freqs = {w: summary[f"{float(w):g}"]["freq"] for w in runs}
    rows = [
        {
            "lines": [(r["t"], r["force"][0], f"λ = {w} m") for w, (r, _) in runs.items()],
            "scale": 1e-3,
            "ylabel": "force [kN]",
            "phases": _phases(any_run, meta),
            "title": "(a) leading suspension force, global modes + one local mode pair",
            "xlabel": "time [s]",
        },
        {
            "lines": [
                (*_spectrum(r["force"][0], dt, f0), f"λ = {w} m") for w, (r, _) in runs.items()
            ],
            "ylabel": "amplitude [N]",
            "xlim": (0, 80),
            "logy": True,
            "ylim": (1e-2, None),
            "xlabel": "frequency [Hz]",
            "title": "(b) frequency domain; dashed: the kept local mode",
            "vlines": [(float(f[0]), f"{w} m") for w, f in local_freqs.items() if len(f)],
        },
    ]
    _draw(style, lambda: plotting.panels(rows, "", height=2.5, sharex=False), out)


def _by_model(table, column: str, scale: float = 1.0, models=("A", "B"), what="bridge"):
    lines = []
    for m in models:
        t = table[table["model"] == m]
        if t[column].notna().any():
            lines.append(
                (t["speed_kmh"].to_numpy(), scale * t[column].to_numpy(), f"{what}, model {m}")
            )
    return lines


def speed_sweep(
    csv: str | Path, marks: list[tuple[float, str]], style: str | Path, out: Paths
) -> None:
    """Extended study: responses against speed; dashed: resonance speeds f = v / lambda."""
    t = io.load_table(csv)
    vlines = [(v, label) for v, label in marks]
    acc80 = _by_model(t, "bridge_acc80_max") + _by_model(
        t, "rail_acc80_max", models=("A",), what="F-rail"
    )
    rows = [
        {
            "lines": _by_model(t, "bridge_defl_max", 1e3),
            "ylabel": "max deflection [mm]",
            "vlines": vlines,
            "title": "mid-span bridge deflection",
        },
        {"lines": _by_model(t, "daf"), "ylabel": "DAF [-]", "title": "dynamic amplification"},
        {
            "lines": _by_model(t, "bridge_acc20_max")
            + _by_model(t, "rail_acc20_max", models=("A",), what="F-rail"),
            "ylabel": "acc. [m/s$^2$]",
            "title": "max acceleration, 20 Hz low-pass",
            "logy": True,
        },
        {
            "lines": acc80,
            "ylabel": "acc. [m/s$^2$]",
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
    _draw(style, lambda: plotting.panels(rows, "speed [km/h]", height=1.75), out)


def irregularity_spread(csv: str | Path, style: str | Path, out: Paths) -> None:
    """Extended study: each response smooth (square) and per random profile (dots)."""
    t = io.load_table(csv)
    columns = [
        ("bridge_defl_max", 1e3, "bridge defl. [mm]"),
        ("bridge_acc20_max", 1.0, "bridge acc. 20 Hz [m/s$^2$]"),
        ("bridge_acc80_max", 1.0, "bridge acc. 80 Hz [m/s$^2$]"),
        ("rail_acc80_max", 1.0, "F-rail acc. 80 Hz [m/s$^2$]"),
        ("force_std", 1.0, "force std [N]"),
        ("gap_std", 1e3, "gap std [mm]"),
    ]
    return _draw(style, lambda: plotting.spread(t, columns), out)


def track_parameters(csv: str | Path, style: str | Path, out: Paths) -> None:
    """Extended study: design chart against fastener stiffness and rail-bed spacing."""
    t = io.load_table(csv)
    return _draw(style, lambda: plotting.design_chart(t), out)


# The identified set's Figs. 10 and 12 (the same figures on the A_id / B_id runs).
fig10_identified = fig10
fig12_identified = fig12


def uq_forest(
    comparison: str | Path, bands: str | Path, reported: str | Path, style: str | Path, out: Paths
) -> None:
    """Forest plot: every numeric reported value, ours / paper for the default and identified
    sets and the 5-95 % band over the unknowns (results/uq/bands.csv)."""

    table = io.load_table(comparison).set_index("id")
    band = io.load_table(bands).set_index("id")
    facts = io.reported_rows(reported)
    rows = []
    for row_id, fact in facts.items():
        paper = fact.get("value")
        if not isinstance(paper, int | float) or "rel" not in fact["tolerance"]:
            continue
        tol = fact["tolerance"]["rel"]
        have = row_id in band.index
        rows.append(
            {
                "label": f"{row_id} ({fact.get('unit', '-')})",
                "tol_lo": 1 - tol,
                "tol_hi": 1 + tol,
                "default": 1 + table.loc[row_id, "rel_error"],
                "identified": 1 + table.loc[row_id, "rel_error_identified"],
                "p05": band.loc[row_id, "p05"] / paper if have else np.nan,
                "p95": band.loc[row_id, "p95"] / paper if have else np.nan,
            }
        )
    _draw(style, lambda: plotting.forest(rows), out)
