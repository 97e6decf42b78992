"""Panels of time histories and spectra, study charts and the forest plot: arrays in, a
matplotlib Figure out (no physics, no file I/O).

Unit conversions for people (mm, km/h) happen here and only here; inputs are SI.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.ticker import (  # noqa: E402
    FormatStrFormatter,
    LogFormatterSciNotation,
    LogLocator,
    MaxNLocator,
    NullFormatter,
)

from .. import quantities  # noqa: E402

LINE_STYLES = ("-", "--", (0, (1, 1)), "-.")
PHASE_COLOURS = {"entering": "tab:green", "covering": "0.6", "leaving": "tab:purple"}


def finish(fig: Figure, rect: tuple[float, float, float, float] = (0, 0, 1, 1)) -> Figure:
    """Lay a figure out for print: axes far enough apart that the tick labels of neighbours
    do not meet, and a log axis of under two decades labelled at 1, 2 and 5 per decade only
    (matplotlib labels every minor tick there), or, where fewer than two of those fall in
    view, at three or four plain round values (matplotlib then falls back to a tick every
    few per mille of the value)."""
    for ax in fig.axes:
        for axis, scale, (lo, hi) in ((ax.xaxis, ax.get_xscale(), ax.get_xlim()),
                                      (ax.yaxis, ax.get_yscale(), ax.get_ylim())):  # fmt: skip
            lo, hi = min(lo, hi), max(lo, hi)
            if scale != "log" or not 0 < lo < hi < 100 * lo:  # two decades up: matplotlib's
                continue
            axis.set_minor_formatter(NullFormatter())
            if len(_round_values_in(lo, hi)) >= 2:
                axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
                axis.set_major_formatter(LogFormatterSciNotation(labelOnlyBase=False))
            else:  # a narrow log axis reads as a linear one
                axis.set_major_locator(MaxNLocator(nbins=3, steps=[1, 2, 2.5, 5, 10]))
                axis.set_major_formatter(FormatStrFormatter("%.3g"))
    fig.tight_layout(rect=rect, h_pad=1.2, w_pad=1.2)
    return fig


def _round_values_in(lo: float, hi: float) -> list[float]:
    """The values 1, 2 and 5 times a power of ten within [lo, hi] (0 < lo < hi)."""
    decades = range(int(np.floor(np.log10(lo))), int(np.ceil(np.log10(hi))) + 1)
    return [m * 10.0**k for k in decades for m in (1, 2, 5) if lo <= m * 10.0**k <= hi]


def _decorate(ax, panel: dict) -> None:
    for name, (t0, t1) in panel.get("phases", {}).items():
        ax.axvspan(t0, t1, color=PHASE_COLOURS[name], alpha=0.07, lw=0)
    for x0, x1, label in panel.get("spans", []):  # a named band, shaded and labelled
        ax.axvspan(x0, x1, color="tab:orange", alpha=0.12, lw=0)
        ax.annotate(label, ((x0 + x1) / 2, 1.0), xycoords=("data", "axes fraction"),
                    xytext=(0, -9), textcoords="offset points", fontsize=7, color="0.3",
                    ha="center")  # fmt: skip
    for k, (x, label) in enumerate(panel.get("vlines", [])):
        ax.axvline(x, color="0.3", lw=0.7, ls="--")
        if panel.get("numbered_marks") and label:  # a number above the axes, keyed below
            label = str(k + 1)
            ax.annotate(label, (x, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(0, -2 - 8 * (k % 2)), textcoords="offset points", fontsize=6.5,
                        color="0.3", ha="center", va="top")  # fmt: skip
            continue
        ax.annotate(
            label,
            (x, 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(2, -10 - 9 * k),
            textcoords="offset points",
            fontsize=7,
            color="0.3",
        )
    ax.set_ylabel(panel["ylabel"])
    if "xlabel" in panel:
        ax.set_xlabel(panel["xlabel"])
    if "title" in panel:
        ax.set_title(panel["title"], loc="left")
    if "xlim" in panel:
        ax.set_xlim(*panel["xlim"])
    if "ylim" in panel:
        ax.set_ylim(*panel["ylim"])
    if panel.get("logy"):
        ax.set_yscale("log")
    if panel.get("legend_outside"):
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)
    elif len(panel["lines"]) > 1 or panel.get("legend"):
        where = "lower left" if panel.get("logy") else "upper right"
        ax.legend(loc=panel.get("legend_loc", where), ncol=panel.get("ncol", 1))


def panels(
    rows: list[dict],
    xlabel: str,
    width: float = 7.0,
    height: float = 2.0,
    sharex: bool = True,
    phase_legend: bool = False,
    letters: bool = False,
    footnote: str = "",
) -> Figure:
    """A column of panels; each panel dict has ``lines`` [(x, y, label)] (or (x, y, label,
    matplotlib style keywords)) already in the units of its ``ylabel`` ([mm], [kN] ...),
    optional ``scale`` (y multiplier for display), ``title``, ``xlabel`` (per panel, for mixed
    time/frequency columns), ``xlim``, ``ylim``, ``logy``, ``legend_outside`` (right of the
    axes), ``vlines`` [(x, label)] (with ``numbered_marks``: numbered inside the axes, the
    labels keyed in ``footnote``) and ``phases`` {name: (t0, t1)} shading when the train
    enters, covers and leaves the span; ``letters``: (a), (b), ... before each panel's title,
    as the paper letters its panels; ``footnote``: a line of text under the figure."""
    fig, axes = plt.subplots(
        len(rows), 1, figsize=(width, height * len(rows)), sharex=sharex, squeeze=False
    )
    for k, (ax, panel) in enumerate(zip(axes[:, 0], rows, strict=True)):
        if letters:
            panel = panel | {"title": f"({chr(97 + k)}) {panel.get('title', '')}".strip()}
        scale = panel.get("scale", 1.0)
        for k, (x, y, label, *style) in enumerate(panel["lines"]):  # dashes: overlaps show
            x, y = np.asarray(x), scale * np.asarray(y)
            if "xlim" in panel:  # autoscale y on what is shown
                keep = (x >= panel["xlim"][0]) & (x <= panel["xlim"][1])
                x, y = x[keep], y[keep]
            kw = {"lw": panel.get("lw", 0.9), "ls": LINE_STYLES[k % len(LINE_STYLES)],
                  "zorder": 3 - 0.1 * k}  # fmt: skip
            ax.plot(x, y, label=label, **(kw | (style[0] if style else {})))
        _decorate(ax, panel)
    if xlabel:
        axes[-1, 0].set_xlabel(xlabel)
    if phase_legend and rows[0].get("phases"):
        handles = [plt.Rectangle((0, 0), 1, 1, color=c, alpha=0.15) for c in PHASE_COLOURS.values()]
        fig.legend(
            handles,
            [f"train {p} the span" for p in PHASE_COLOURS],
            loc="lower center",
            ncol=3,
            frameon=False,
        )
        return finish(fig, rect=(0, 0.05, 1, 1))
    if footnote:
        fig.text(0.01, 0.005, footnote, fontsize=6.5, color="0.3", wrap=True, va="bottom")
        return finish(fig, rect=(0, 0.6 / (height * len(rows)), 1, 1))
    return finish(fig)


def spread(table, columns: list[tuple[str, float, str]]) -> Figure:
    """Smooth guideway (squares) against random profiles (dots, one per seed) per model."""
    n_cols = 3
    n_rows = -(-len(columns) // n_cols)
    fig, axes = plt.subplots(n_rows, n_cols, figsize=(7.0, 2.3 * n_rows), squeeze=False)
    axes = axes.ravel()
    for ax in axes[len(columns) :]:
        ax.set_visible(False)
    models = list(dict.fromkeys(table["model"]))
    for ax, (col, scale, label) in zip(axes, columns, strict=False):
        for k, model in enumerate(models):
            t = table[table["model"] == model]
            smooth = t[t["seed"].isna()][col] * scale
            rough = t[t["seed"].notna()][col] * scale
            if rough.notna().any():
                ax.plot(
                    np.full(len(rough), k) + np.linspace(-0.12, 0.12, len(rough)),
                    rough,
                    "o",
                    ms=3,
                    color="tab:red",
                    label="irregular" if k == 0 else None,
                )
            if smooth.notna().any():
                ax.plot([k], smooth, "s", ms=5, color="k", label="smooth" if k == 0 else None)
        ax.set_xticks(range(len(models)), models)
        ax.set_xlim(-0.5, len(models) - 0.5)
        ax.set_title(label)
        ax.grid(axis="x", visible=False)
    axes[0].legend(loc="best", fontsize=6)
    return finish(fig)


def design_chart(table) -> Figure:
    """Local band, local share and high-band responses against fastener stiffness (left) and
    rail-bed spacing (right); the default sits in both columns."""
    default_k = table["k_support"].mode()[0]
    default_s = table["support_spacing"].mode()[0]
    cols = [
        (
            "k_support",
            table["support_spacing"] == default_s,
            1e-6,
            "fastener stiffness [MN/m per bed]",
        ),
        ("support_spacing", table["k_support"] == default_k, 1.0, "rail-bed spacing [m]"),
    ]
    rows = [
        {
            "series": [("local_min_hz", "lowest"), ("local_median_hz", "median")],
            "ylabel": "local band [Hz]",
            "scale": 1.0,
            "band": True,
        },
        {
            "series": [("rail_local_share", "F-rail")],
            "ylabel": "local / overall [%]",
            "scale": 100.0,
        },
        {
            "series": [("bridge_acc_local_amp", "bridge")],
            "ylabel": "55-75 Hz bridge acc. [m/s$^2$]",
            "scale": 1.0,
        },
        {"series": [("force_local_amp", "force")], "ylabel": "55-75 Hz force [N]", "scale": 1.0},
    ]
    fig, axes = plt.subplots(len(rows), 2, figsize=(7.0, 6.4), sharex="col")
    for j, (xcol, mask, xscale, xlabel) in enumerate(cols):
        t = table[mask].sort_values(xcol)
        for i, row in enumerate(rows):
            ax = axes[i, j]
            for k, (col, lab) in enumerate(row["series"]):
                ax.plot(
                    t[xcol] * xscale,
                    t[col] * row["scale"],
                    marker="o",
                    ms=3,
                    ls=LINE_STYLES[k],
                    label=lab,
                )
            if row.get("band"):
                ax.axhspan(55, 75, color="tab:red", alpha=0.08, lw=0, label="55-75 Hz")
                ax.legend(loc="best", fontsize=6)
            if j == 0:
                ax.set_ylabel(row["ylabel"])
        axes[-1, j].set_xlabel(xlabel)
    return finish(fig)


def forest(rows: list[dict], scenarios: list[str]) -> Figure:
    """Forest plot of reported values, each as ours / paper on a log axis: the paper (1) and
    its tolerance (shaded), the 5-95 % band over the unknowns of each scenario (one bar per
    scenario, where the runs give one), the default and the identified set (markers).
    ``rows``: label, tol_lo, tol_hi, default, identified (ratios) and bands (scenario ->
    (p05, p95) ratios)."""
    fig, ax = plt.subplots(figsize=(7.0, 0.48 * len(rows) + 1.8))
    y = np.arange(len(rows))[::-1]
    offsets = np.linspace(-0.18, 0.18, len(scenarios)) if len(scenarios) > 1 else [0.0]
    colours = {s: f"C{k}" for k, s in zip((0, 4, 5, 6, 7), scenarios, strict=False)}
    for yi, r in zip(y, rows, strict=True):
        ax.fill_betweenx([yi - 0.45, yi + 0.45], r["tol_lo"], r["tol_hi"], color="0.88", lw=0)
        for dy, name in zip(offsets, scenarios, strict=True):
            if name in r["bands"]:
                lo, hi = r["bands"][name]
                ax.plot([lo, hi], [yi + dy] * 2, color=colours[name], lw=3.5, alpha=0.6,
                        solid_capstyle="butt")  # fmt: skip
    ax.plot([r["default"] for r in rows], y, "o", color="C1", ms=4, label="default set")
    ax.plot([r["identified"] for r in rows], y, "D", color="C2", ms=4, label="identified set")
    for name in scenarios:
        ax.plot([], [], color=colours[name], lw=3.5, alpha=0.6, label=f"5-95 % band, {name}")
    ax.fill_between([], [], color="0.88", label="paper's value and tolerance")
    ax.axvline(1.0, color="0.2", lw=0.8)
    ax.set_xscale("log")
    lo, hi = ax.get_xlim()
    ticks = [t for t in (0.1, 0.2, 0.3, 0.5, 0.7, 1, 1.5, 2, 3, 5) if lo <= t <= hi]
    ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_yticks(y, [r["label"] for r in rows], fontsize=7)
    ax.set_xlabel("reproduced / paper [-]")
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2, fontsize=7, frameon=False)
    return finish(fig)


def composite_chart(
    k: np.ndarray,
    f1_diff: np.ndarray,
    f1_diff_plain: float | None,
    modes: dict[str, np.ndarray],
    relative: dict[str, np.ndarray],
    physical_range: list[float],
) -> Figure:
    """Three panels against the beds' longitudinal stiffness (log axis): f1 - f1_reference,
    the lowest local and axial modes, the rows relative to uz-only beds; the physical range
    shaded, the uz-only value dashed."""
    fig, axes = plt.subplots(3, 1, figsize=(6.0, 7.2), sharex=True)
    for ax in axes:
        ax.axvspan(*physical_range, color="0.9", lw=0, label="physical range")
    a, b, c = axes
    a.plot(k, 1e3 * f1_diff, "o-", color="C0", label="longitudinal beds")
    if f1_diff_plain is not None:
        a.axhline(1e3 * f1_diff_plain, color="C0", ls="--", lw=1, label="uz-only beds")
    a.axhline(0.0, color="0.3", lw=0.8)
    a.set_ylabel("f1(A) - f1(B) [mHz]")
    for (name, f), style in zip(modes.items(), ("o-", "s-"), strict=False):
        b.plot(k, f, style, label=name)
    b.set_ylabel("frequency [Hz]")
    for name, r in relative.items():
        c.plot(k, 100 * r, "o-", label=quantities.describe(name).label or name)
    c.axhline(0.0, color="0.3", lw=0.8)
    c.set_ylabel("change from uz-only beds [%]")
    c.set_xscale("log")
    c.set_xlabel("longitudinal stiffness per rail bed and track [N/m]")
    for ax, letter in zip(axes, "abc", strict=True):
        ax.legend(fontsize=7, loc="best", frameon=False)
        ax.set_title(f"({letter})", loc="left")
    return finish(fig)


def case_bars(
    labels: list[str],
    columns: dict[str, np.ndarray],
    ylabels: dict[str, str],
    x: np.ndarray | None = None,
    xlabel: str = "case",
) -> Figure:
    """One panel per column: against the swept value ``x`` (markers joined in its order,
    axis ``xlabel``), or without one a bar per case (``labels``) side by side."""
    fig, axes = plt.subplots(
        len(columns), 1, figsize=(7.0, 1.8 * len(columns) + 0.4), sharex=True, squeeze=False
    )
    for ax, (name, values) in zip(axes[:, 0], columns.items(), strict=True):
        if x is None:
            ax.bar(np.arange(len(labels)), values, width=0.6, color="tab:blue")
        else:
            ax.plot(x, values, "o-", color="tab:blue", ms=4)
        ax.set_ylabel(ylabels.get(name, name))
    if x is None:
        axes[-1, 0].set_xticks(np.arange(len(labels)), labels, rotation=30, ha="right")
    axes[-1, 0].set_xlabel(xlabel)
    return finish(fig)
