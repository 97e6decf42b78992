"""Numbers of ours in prose come from the result that holds them (report.placeholders): a
placeholder resolves through mappings, tables and lists, names what it cannot resolve, and a
rule declares the files its text reads."""

import json

import pandas as pd
import pytest

from maglev_bridge.report import placeholders as ph


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "metrics").mkdir()
    (tmp_path / "uq").mkdir()
    (tmp_path / "metrics/modal.json").write_text(
        json.dumps(
            {"f1_A": 7.12341, "local_band": [61.51, 90.49], "local": {"7.2": {"freq": 63.3}}}
        )
    )
    (tmp_path / "metrics/A_100_L7.2.json").write_text(json.dumps({"force_local_amp": 0.3456}))
    pd.DataFrame(
        [
            {"id": "r", "scenario": "spread", "p05": 0.1111, "holds_share": 0.625},
            {"id": "r", "scenario": "point", "p05": 0.2222, "holds_share": float("nan")},
        ]
    ).to_csv(tmp_path / "uq/bands.csv", index=False)
    return tmp_path


def test_a_placeholder_reads_its_file_through_keys_tables_and_lists(folder):
    load = ph.loader(folder)
    text = (
        "f1 {modal.f1_A:.4f} Hz, band {modal.local_band.0:.1f}-{modal.local_band.1:.1f}, "
        "{modal.local.7.2.freq:.1f} Hz, {metrics.A_100_L7.2.force_local_amp:.2f} N, "
        "{bands.r.point.p05:.3f} / {bands.r.spread.holds_share:.1f %}; {bands.r.point.holds_share}"
    )
    assert ph.fill(text, load) == (
        "f1 7.1234 Hz, band 61.5-90.5, 63.3 Hz, 0.35 N, 0.222 / 62.5 %; None"
    )
    assert ph.fill("{bands.r.point.p05:.3f} m", load, uq=False).startswith(
        "n/a m (n/a: a number of"
    )
    assert ph.fill("{modal.f1_A:.1f}", load, uq=False) == "7.1"  # no UQ placeholder: no note
    assert ph.files(text) == ["metrics/A_100_L7.2.json", "metrics/modal.json", "uq/bands.csv"]


@pytest.mark.parametrize(
    "text,message",
    [
        ("{modal.f1_C:.3f}", r"\{modal.f1_C:.3f\}: no key 'f1_C' in metrics/modal.json"),
        ("{modal.local_band.2}", r"no key '2'"),
        ("{bands.r.none.p05}", r"no key 'none.p05' in uq/bands.csv"),
        ("{nowhere.x}", r"unknown source 'nowhere' \(known: modal, metrics"),
        ("{modal.local:.3f}", r"cannot take format '.3f'"),
    ],
)
def test_a_placeholder_that_does_not_resolve_is_named(folder, text, message):
    with pytest.raises(ph.PlaceholderError, match=message):
        ph.fill(text, ph.loader(folder))


def test_text_without_placeholders_is_unchanged(folder):
    text = "no braces here, a set {like this} is not a placeholder: 1.23"
    assert ph.fill(text, ph.loader(folder)) == text and ph.files(text) == []
