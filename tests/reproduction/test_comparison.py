"""CI verification: every reported value of the paper against the regenerated results.

The session fixture brings the default DAG up to date (``make test`` has already run it, so this
is a no-op there) and reads results/paper/comparison.csv. Each row of paper/reported.yaml is one
test per parameter set (the default config and the identified set); the rows that
paper/differences.yaml lists for a set, with the measured mechanism, are strict xfails there.
"""

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
REPORTED = yaml.safe_load((ROOT / "paper/reported.yaml").read_text())
DIFFERENCES = yaml.safe_load((ROOT / "paper/differences.yaml").read_text())
IDS = [row["id"] for group in REPORTED.values() for row in group]
SETS = {"default": "status", "identified": "status_identified"}


def differs(row_id: str, which: str) -> bool:
    return which in DIFFERENCES.get(row_id, {}).get("sets", [])


pytestmark = pytest.mark.workflow


def test_every_reported_value_has_a_row(comparison):
    assert list(comparison.index) == IDS
    assert set(DIFFERENCES) <= set(IDS)
    assert set(comparison.columns) >= {
        "quantity",
        "where",
        "unit",
        "paper",
        "reproduced",
        "rel_error",
        "tolerance",
        "status",
    }


@pytest.mark.parametrize(
    "which,row_id",
    [
        pytest.param(w, i, marks=pytest.mark.xfail(strict=True, reason=DIFFERENCES[i]["reason"]))
        if differs(i, w)
        else (w, i)
        for w in SETS
        for i in IDS
    ],
)
def test_reported_value_reproduced(comparison, which, row_id):
    row = comparison.loc[row_id]
    ours = row["reproduced" if which == "default" else "identified"]
    assert row[SETS[which]] == "match", f"{row_id}: paper {row['paper']}, ours {ours}"


def test_identified_set_keeps_every_default_match(comparison):
    """Validation: no row that matches on the default set is lost on the identified set."""
    lost = comparison[
        (comparison["status"] == "match") & (comparison["status_identified"] != "match")
    ]
    assert lost.empty, list(lost.index)


def test_every_difference_names_a_results_file(comparison):
    """A reason is a measurement: it cites the results file that shows the mechanism."""
    for row_id, entry in DIFFERENCES.items():
        assert set(entry["sets"]) <= set(SETS), row_id
        assert "results/" in entry["reason"], row_id


def test_paper_page_is_complete_and_self_contained(comparison):
    html = (ROOT / "results/paper/paper.html").read_text()
    assert html.count("data:image/png;base64") >= 12  # every figure embedded
    for section in (
        "1. Model",
        "2. Calculation parameters",
        "3. Modal analysis",
        "4. Dynamic responses",
        "5. Causal analysis",
        "6. Conclusions",
        "Paper vs reproduced",
    ):
        assert section in html, section
    import nbformat

    nb = nbformat.read(ROOT / "results/paper/paper.ipynb", as_version=4)
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [
        o
        for o in outputs
        if o.output_type == "error" or (o.output_type == "stream" and o.name == "stderr")
    ]
    for row_id in DIFFERENCES:  # the page says why each differing row differs
        assert DIFFERENCES[row_id]["reason"].split()[0] in html


def test_snakemake_report_builds(comparison, tmp_path):
    """`snakemake --report` carries every figure and the paper."""
    out = tmp_path / "report.html"
    run = subprocess.run(
        [sys.executable, "-m", "snakemake", "--report", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    html = out.read_text(errors="replace")
    assert all(f"fig{n:02d}" in html for n in (5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16))


def test_study_tables(comparison):
    """The extended studies wrote their tables with the promised columns and sane values."""
    sweep = pd.read_csv(ROOT / "results/studies/speed_sweep.csv")
    required = {
        "model",
        "speed_kmh",
        "bridge_defl_max",
        "daf",
        "bridge_acc20_max",
        "bridge_acc80_max",
        "rail_acc80_max",
        "force_std",
        "gap_std",
    }
    assert required <= set(sweep.columns)
    assert set(sweep["speed_kmh"]) == set(range(40, 161, 10)) and set(sweep["model"]) == {"A", "B"}
    assert sweep["daf"].between(1.0, 1.1).all()  # alpha = v / (2 f1 L) <= 0.13: DAF near 1
    assert sweep[sweep["model"] == "B"]["rail_acc80_max"].isna().all()  # B has no F-rail
    irr = pd.read_csv(ROOT / "results/studies/irregularity.csv")
    assert irr["seed"].notna().sum() == 10 and irr["seed"].isna().sum() == 2
    rough = irr[irr["seed"].notna()].groupby("model")["force_std"].min()
    smooth = irr[irr["seed"].isna()].set_index("model")["force_std"]
    assert (rough > smooth).all()  # a rough guideway always shakes the suspension more
    tp = pd.read_csv(ROOT / "results/studies/track_parameters.csv")
    stiff = tp[tp["support_spacing"] == 1.2].sort_values("k_support")
    assert stiff["local_median_hz"].is_monotonic_increasing  # f_local ~ sqrt(k / m)
    assert stiff["rail_local_share"].is_monotonic_decreasing  # delta_local ~ q d / k
