"""Drawings of the structure and its modes (Figs. 5, 6, 13): arrays in, a matplotlib Figure out
(no physics, no file I/O). Inputs are SI."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from .plotting import finish  # noqa: E402

GROUP_STYLE = {
    "girder": {"color": "0.35", "lw": 1.6, "label": "box girder (BEAM188-type)"},
    "diaphragm": {"color": "tab:blue", "lw": 1.0, "label": "diaphragm"},
    "rail": {"color": "tab:red", "lw": 1.2, "label": "F-rail line"},
}


def _oblique(xyz: np.ndarray, y0: float, slant: tuple[float, float]) -> np.ndarray:
    """Cabinet projection: (x, y, z) -> (x + a (y - y0), z + b (y - y0))."""
    dy = xyz[..., 1] - y0
    return np.stack([xyz[..., 0] + slant[0] * dy, xyz[..., 2] + slant[1] * dy], axis=-1)


def _segments(ax, pts2: np.ndarray, **style) -> None:
    """Draw (n, 2, 2) segments as one polyline with NaN breaks."""
    line = np.full((len(pts2) * 3, 2), np.nan)
    line[0::3], line[1::3] = pts2[:, 0], pts2[:, 1]
    ax.plot(line[:, 0], line[:, 1], **style)


def fe_models(models: dict[str, dict[str, np.ndarray]], counts: dict[str, int]) -> Figure:
    """Fig. 5: the FE models in oblique projection (x true scale along the near girder, the
    y axis drawn slanted), fastener springs as green verticals. ``models`` maps a title to
    arrays ``nodes``, ``beams``, ``beam_group``, ``springs``."""
    slant = (0.9, 0.55)
    fig, axes = plt.subplots(len(models), 1, figsize=(7.0, 1.9 * len(models) + 0.5), sharex=True)
    for ax, (name, m) in zip(np.atleast_1d(axes), models.items(), strict=True):
        nodes = m["nodes"]
        y0 = float(nodes[:, 1].min())
        for group, style in GROUP_STYLE.items():
            segs = m["beams"][m["beam_group"] == group]
            if len(segs):
                _segments(
                    ax,
                    _oblique(nodes[segs], y0, slant),
                    color=style["color"],
                    lw=style["lw"],
                    label=style["label"],
                )
        if len(m["springs"]):
            _segments(
                ax,
                _oblique(nodes[m["springs"]], y0, slant),
                color="tab:green",
                lw=0.8,
                label="fastener spring (COMBIN14-type, uz only)",
            )
        supports = nodes[
            (
                np.isclose(nodes[:, 0], nodes[:, 0].min())
                | np.isclose(nodes[:, 0], nodes[:, 0].max())
            )
            & np.isclose(nodes[:, 2], 0.0)
            & np.isin(np.round(nodes[:, 1], 6), np.round(nodes[:, 1], 6)[[0, -1]])
        ]
        sp2 = _oblique(supports, y0, slant)
        ax.plot(sp2[:, 0], sp2[:, 1] - 0.12, "^", color="k", ms=5, label="bearing")
        ax.set_aspect("equal")
        ax.set_ylabel("z [m], y slanted")
        ax.set_title(f"{name}: {counts[name]} elements", loc="left")
        ax.grid(False)
        y_span = float(nodes[:, 1].max() - y0)
        ax.annotate(
            "",
            xy=(-1.2 + slant[0] * 1.5, slant[1] * 1.5),
            xytext=(-1.2, 0.0),
            arrowprops=dict(arrowstyle="->", lw=0.7),
        )
        ax.text(-1.2 + slant[0] * 1.6, slant[1] * 1.6, "y", fontsize=7)
        ax.set_ylim(-0.5, slant[1] * y_span + nodes[:, 2].max() + 0.4)
    handles = {}
    for ax in np.atleast_1d(axes):
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(lab, h)
    np.atleast_1d(axes)[-1].set_xlabel("x along the span [m] (true scale on the near girder)")
    fig.legend(handles.values(), handles.keys(), loc="lower center", ncol=3, frameon=False)
    finish(fig, rect=(0, 0.09, 1, 1))
    return fig


def modal_distribution(
    freq: np.ndarray,
    kind: np.ndarray,
    wavelength: np.ndarray,
    f_max: float,
    band: tuple[float, float],
    label_wavelengths: tuple[float, ...] = (),
) -> Figure:
    """Fig. 6: every mode of model A below ``f_max`` on a frequency-frequency diagonal, local
    F-rail modes apart from global bridge modes (both axes in Hz, same scale)."""
    fig, ax = plt.subplots(figsize=(4.6, 4.4))
    keep = freq <= f_max
    ax.axvspan(*band, color="tab:red", alpha=0.08, lw=0, label=f"{band[0]:.0f}-{band[1]:.0f} Hz")
    ax.axhspan(*band, color="tab:red", alpha=0.08, lw=0)
    for k, style in (
        ("global", dict(marker="s", color="0.2", label="global (bridge) mode")),
        ("local", dict(marker="o", color="tab:red", label="local F-rail mode")),
    ):
        sel = keep & (kind == k)
        ax.scatter(
            freq[sel],
            freq[sel],
            s=16,
            facecolors="none",
            edgecolors=style["color"],
            marker=style["marker"],
            label=f"{style['label']} ({sel.sum()})",
            lw=0.9,
        )
    local = np.flatnonzero(keep & (kind == "local"))
    for k, target in enumerate(label_wavelengths if len(local) else ()):
        m = local[np.argmin(np.abs(np.log(wavelength[local] / target)))]
        ax.annotate(
            f"λ = {wavelength[m]:.1f} m: {freq[m]:.1f} Hz",
            (freq[m], freq[m]),
            xytext=(0.62 * f_max, (0.36 - 0.08 * k) * f_max),
            fontsize=7,
            arrowprops=dict(arrowstyle="-", lw=0.5, color="0.4"),
        )
    ax.set_xlim(0, f_max)
    ax.set_ylim(0, f_max)
    ax.set_aspect("equal")
    ax.set_xlabel("modal frequency [Hz]")
    ax.set_ylabel("modal frequency [Hz]")
    ax.set_title(f"Model A: modes within {f_max:.0f} Hz")
    ax.legend(loc="upper left")
    return fig


def local_mode_shapes(
    x_rail: np.ndarray,
    x_girder: np.ndarray,
    x_supports: np.ndarray,
    shapes: list[dict[str, np.ndarray | float | str]],
) -> Figure:
    """Fig. 13: local F-rail modes; each entry of ``shapes`` has ``rail`` and ``girder``
    vertical shapes (mass-normalised, the more active track), ``freq`` [Hz], ``wavelength`` [m].
    Rail beds (fasteners) at ``x_supports`` are dotted."""
    fig, axes = plt.subplots(len(shapes), 1, figsize=(7.0, 1.7 * len(shapes) + 0.3), sharex=True)
    for ax, s in zip(np.atleast_1d(axes), shapes, strict=True):
        for xs in x_supports:
            ax.axvline(xs, color="tab:green", lw=0.4, ls=":")
        ax.plot(
            x_rail,
            s["rail"] - np.interp(x_rail, x_girder, s["girder"]),
            color="tab:red",
            label="F-rail relative to girder",
        )
        ax.plot(x_girder, s["girder"], color="0.35", lw=1.4, label="girder")
        ax.set_ylabel("φ [kg$^{-1/2}$]")
        ax.set_title(f"λ = {s['wavelength']:.2f} m, f = {s['freq']:.2f} Hz", loc="left")
    np.atleast_1d(axes)[-1].set_xlabel("x along span [m] (dotted: rail beds)")
    fig.legend(
        *np.atleast_1d(axes)[0].get_legend_handles_labels(),
        loc="upper right",
        ncol=2,
        frameon=False,
    )
    finish(fig, rect=(0, 0, 1, 0.96))
    return fig
