"""Data of the figures drawn from coupled runs (Figs. 7-12): loaded results in, the
keyword arguments of ``plotting.panels`` out.

A run is ``(arrays, meta)`` as ``io.load_npz`` returns it (float arrays). Signals are filtered
and transformed with ``signals``; the passage phases come from ``passage``. Vertical responses
are downward positive; the suspension force and gap are those of the leading force point
(module 1, magnet 1).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..analysis.passage import phase_times
from ..analysis.signals import amplitude_spectrum, lowpass

Run = tuple[dict[str, np.ndarray], dict[str, Any]]
ACC = "acc. [m/s$^2$]"
ACC_AMP = "amplitude [m/s$^2$]"


def phases(run: Run) -> dict[str, tuple[float, float]]:
    """Times at which the train enters, covers and leaves the structure."""
    a, meta = run
    return phase_times(a["t"], a["x_nose"], meta["structure_length"], meta["train_length"])


def time_step(run: Run) -> float:
    """The stored histories' time step [s]."""
    return float(run[0]["t"][1] - run[0]["t"][0])


def deflections(sim_a: Run, sim_b: Run) -> dict[str, Any]:
    """Fig. 7: mid-span dynamic deflections of the F-rail (A) and the bridges (A, B)."""
    (a, _), (b, _) = sim_a, sim_b
    panel = {
        "lines": [
            (a["t"], a["rail_disp"], "F-rail, model A"),
            (a["t"], a["bridge_disp"], "bridge, model A"),
            (
                b["t"],
                b["bridge_disp"],
                "bridge, model B (wide: A lies on it)",
                {"lw": 3.5, "alpha": 0.3, "ls": "-", "color": "tab:green", "zorder": 1},
            ),
        ],
        "scale": 1e3,
        "ylabel": "deflection [mm] (down +)",
        "phases": phases(sim_a),
    }
    return {"rows": [panel], "xlabel": "time [s]", "height": 3.0, "phase_legend": True}


def rail_local_deflection(sim_a: Run) -> dict[str, Any]:
    """Fig. 8: the F-rail's local deflection (F-rail minus girder) in model A."""
    a, _ = sim_a
    local = a["rail_disp"] - a["bridge_disp"]
    panel = {
        "lines": [(a["t"], local, "F-rail minus bridge, model A")],
        "scale": 1e3,
        "ylabel": "local deflection [mm]",
        "phases": phases(sim_a),
        "legend": True,
        "title": f"max {1e3 * local.max():.3f} mm = "
        f"{100 * local.max() / a['rail_disp'].max():.1f} % of the F-rail's "
        f"{1e3 * a['rail_disp'].max():.3f} mm",
    }
    return {"rows": [panel], "xlabel": "time [s]", "height": 3.0, "phase_legend": True}


def accelerations(
    sim_a: Run, sim_b: Run, cutoff: float, resolution: float, log_spectrum: bool
) -> dict[str, Any]:
    """Figs. 9 and 10: accelerations after a ``cutoff`` [Hz] low-pass and their spectra up to
    the cut-off (model A's on a log scale with ``log_spectrum``)."""
    (a, _), (b, _) = sim_a, sim_b
    dt, ph, log_rail = time_step(sim_a), phases(sim_a), log_spectrum

    def spectrum(x):
        return amplitude_spectrum(x, dt, resolution, baseline=0.0)

    def time_panel(lines, **extra):
        lows = [(t, lowpass(x, dt, cutoff), label) for t, x, label in lines]
        return {"lines": lows, "ylabel": ACC, "phases": ph, "xlabel": "time [s]"} | extra

    def spectrum_panel(lines, title, **extra):
        shown = [(*spectrum(x), label) for x, label in lines]
        return (
            {"lines": shown, "ylabel": ACC_AMP, "xlim": (0, cutoff), "title": title}
            | {"xlabel": "frequency [Hz]"}
            | extra
        )

    rail = [(a["t"], a["rail_acc"], "F-rail, model A")]
    bridges = [
        (a["t"], a["bridge_acc"], "bridge, model A"),
        (b["t"], b["bridge_acc"], "bridge, model B"),
    ]
    rows = [
        time_panel(rail, legend=True, title=f"F-rail, {cutoff:g} Hz low-pass"),
        time_panel(bridges, title=f"bridges, {cutoff:g} Hz low-pass"),
        spectrum_panel([(x, label) for _, x, label in bridges], "spectra, bridges"),
        spectrum_panel(
            [(a["rail_acc"], "F-rail, model A"), (a["bridge_acc"], "bridge, model A")],
            "spectra, model A",
            logy=log_rail,
            **({"ylim": (1e-5, None)} if log_rail else {}),
        ),
    ]
    for r in rows:
        r["legend_outside"] = True
    return {"rows": rows, "xlabel": "", "height": 1.9, "sharex": False, "letters": True,
            "width": 7.4}  # fmt: skip


def force_gap(sim_a: Run, sim_b: Run, labels: tuple[str, str]) -> dict[str, Any]:
    """Figs. 11: force and gap of the leading force point; time counts from the nose reaching
    the span, so runs that start at different distances before it line up."""
    (a, meta), (b, _) = sim_a, sim_b
    starts = [float(np.interp(0.0, r["x_nose"], r["t"])) for r in (a, b)]
    ph = {k: (t0 - starts[0], t1 - starts[0]) for k, (t0, t1) in phases(sim_a).items()}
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
    xlabel = "time since the nose reached the span [s]"
    return {"rows": rows, "xlabel": xlabel, "height": 2.2, "phase_legend": True}


def force_spectra(
    sim_a: Run,
    sim_b: Run,
    reported: dict[str, dict[str, Any]],
    cutoffs: list[float],
    band: list[float],
    resolution: float,
) -> dict[str, Any]:
    """Fig. 12: spectra of the suspension force (deviation from the rated force) up to each
    low-pass cut-off, with the reported low peak and the local ``band`` [Hz] marked."""
    (a, meta), (b, _) = sim_a, sim_b
    dt, f0 = time_step(sim_a), meta["static_force"]
    lines = [
        (*amplitude_spectrum(a["force"][0], dt, resolution, baseline=f0), "model A"),
        (*amplitude_spectrum(b["force"][0], dt, resolution, baseline=f0), "model B"),
    ]
    low_peak = reported["force_peak_1p7"]["value"]
    low, high = cutoffs
    rows = [
        {
            "lines": lines,
            "ylabel": "amplitude [N]",
            "xlim": (0, low),
            "title": f"0-{low:g} Hz",
            "vlines": [(low_peak, f"{low_peak:g} Hz")],
        },
        {
            "lines": lines,
            "ylabel": "amplitude [N]",
            "xlim": (0, high),
            "logy": True,
            "ylim": (1e-2, None),
            "title": f"0-{high:g} Hz",
            "spans": [(band[0], band[1], f"local band {band[0]:g}-{band[1]:g} Hz")],
        },
    ]
    for r in rows:
        r["legend_outside"] = True
    return {"rows": rows, "xlabel": "frequency [Hz]", "height": 2.3, "sharex": False,
            "letters": True, "width": 7.4}  # fmt: skip
