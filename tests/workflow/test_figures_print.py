"""Figures fit to print (``report.layout``): the checks every figure rule applies find
overlapping texts and a legend over data, and pass a figure that has neither; every figure
the DAG drew passed them (a figure rule refuses one that does not)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from maglev_bridge.report import layout  # noqa: E402


def test_overlapping_texts_are_found_and_separate_ones_pass():
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.text(0.5, 0.5, "first label", transform=ax.transAxes)
    ax.text(0.52, 0.5, "second label", transform=ax.transAxes)
    ax.text(0.1, 0.1, "far away", transform=ax.transAxes)
    assert layout.problems(fig) == ["texts overlap: 'first label' / 'second label'"]
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("deflection [mm]")
    ax.plot([0, 1], [0, 1], label="model A")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    assert layout.problems(fig) == []
    plt.close(fig)


def test_a_legend_over_data_is_found():
    fig, ax = plt.subplots(figsize=(4, 3))
    x = np.linspace(0, 1, 200)
    ax.plot(x, np.ones_like(x), label="flat line under the legend")
    ax.set_ylim(0, 1.05)
    ax.legend(loc="upper right")
    assert layout.legends_over_data(fig) == [
        "axes 0: its legend covers 'flat line under the legend'"
    ]
    plt.close(fig)


def test_a_vertical_mark_is_not_data():
    """axvline marks (unlabelled, in axes co-ordinates) may pass under a legend."""
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1], [0.1, 0.1], label="low line")
    ax.set_ylim(0, 1)
    ax.axvline(0.9, color="0.3")
    ax.legend(loc="upper right")
    assert layout.legends_over_data(fig) == []
    plt.close(fig)


def test_a_tick_outside_the_view_is_not_drawn_text():
    """matplotlib keeps tick labels outside the axis limits without drawing them: such a label
    (x = -0.5 left of a view that starts at 0) meets no y tick label."""
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0.0, 3.5], [-0.04, 0.04], label="line")
    ax.set_xticks([-0.5, 0.0, 1.0, 2.0, 3.0])
    ax.set_xlim(0.0, 3.5)
    fig.tight_layout()
    assert layout.text_overlaps(fig) == []
    plt.close(fig)


def test_a_log_axis_of_any_span_is_labelled_without_overlap():
    """``plotting.finish`` labels a log axis legibly whatever its span: a sweep of two speeds
    on model B only spans a factor 1.24 (0.0164-0.0203 m/s^2, the smoke sweep that CI runs),
    where matplotlib's log locator falls back to a tick every 0.0005; at least two labels
    remain on every axis so the scale can be read."""
    from maglev_bridge.report.plotting import finish

    for lo, hi in ((0.0164, 0.0203), (1.0, 1.05), (0.9, 1.1), (0.03, 0.2), (0.01, 3.0),
                   (1e-3, 10.0)):  # fmt: skip
        fig, axes = plt.subplots(6, 1, figsize=(7.4, 6 * 1.75), sharex=True)
        for ax in axes:
            ax.plot([90.0, 100.0], [lo, hi], marker="o")
            ax.set_yscale("log")
            ax.set_ylabel("max [m/s$^2$]")  # the sweep's ylabel
        finish(fig)
        assert layout.problems(fig) == [], (lo, hi)  # draws the figure first
        for ax in axes:
            y0, y1 = sorted(ax.get_ylim())
            drawn = [t for t in ax.get_yticklabels()
                     if t.get_text() and y0 <= t.get_position()[1] <= y1]  # fmt: skip
            assert len(drawn) >= 2, ((lo, hi), [t.get_text() for t in drawn])
        plt.close(fig)


def test_the_generic_study_chart_plots_against_the_swept_value():
    """``case_chart`` with ``swept``: the panels against the swept value, in its order, with
    the axis labelled and each panel's label from the scales (no raw key as a title); without
    it, a bar per case on an axis labelled "case"; without scales, a result key's label and
    display unit from ``quantities``, any other column in SI under its name; a case without a
    value is refused."""
    import pandas as pd
    import pytest

    from maglev_bridge.report.plotting import case_bars
    from maglev_bridge.report.study_figures import case_chart

    csv = pd.DataFrame({"case": ["A_z4_100", "A_100", "A_z3_100"], "rail_acc80_max": [1, 3, 2]})
    scales = {"rail_acc80_max": [1.0, "F-rail acc. 80 Hz [m/s$^2$]"]}
    swept = {"label": "zeta [-]", "values": {"A_100": 0.02, "A_z3_100": 0.03, "A_z4_100": 0.04}}
    data = case_chart(csv, ["rail_acc80_max"], scales, swept)
    assert list(data["x"]) == [0.02, 0.03, 0.04] and list(data["labels"])[0] == "A_100"
    ax = case_bars(**data).axes[0]
    assert ax.get_xlabel() == "zeta [-]" and ax.get_ylabel() == scales["rail_acc80_max"][1]
    assert ax.get_title(loc="left") == ""
    assert list(ax.lines[0].get_ydata()) == [3, 2, 1]
    bars = case_bars(**case_chart(csv, ["rail_acc80_max"], {})).axes[0]
    assert bars.get_xlabel() == "case" and bars.get_ylabel() == "F-rail acc., 80 Hz [m/s²]"
    defl = csv.assign(bridge_defl_max=[1e-3, 2e-3, 3e-3], mine=[4, 5, 6])
    data = case_chart(defl, ["bridge_defl_max", "mine"])
    assert data["ylabels"] == {"bridge_defl_max": "bridge deflection [mm]", "mine": "mine"}
    assert list(data["columns"]["bridge_defl_max"]) == [1.0, 2.0, 3.0]
    with pytest.raises(ValueError, match=r"no value for the cases \['A_z4_100'\]"):
        case_chart(
            csv,
            ["rail_acc80_max"],
            scales,
            {"label": "z", "values": {"A_100": 0.02, "A_z3_100": 0.03}},
        )
