"""Outputs a newcomer can read: every key of results/metrics/*.json and every column of the
result tables is documented with its unit (workflow/schemas/outputs.yaml -> results/README.md)."""

from pathlib import Path

import yaml

from conftest import REPORTED
from maglev_bridge.pipeline.outputs import readme, undocumented

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = yaml.safe_load((ROOT / "workflow/schemas/outputs.yaml").read_text())


def test_every_result_key_and_column_is_documented(comparison):
    """The default DAG's results (brought up to date by the ``comparison`` fixture)."""
    assert undocumented(SCHEMA, ROOT, set(REPORTED)) == []
    assert (ROOT / "results/README.md").read_text() == readme(SCHEMA)


def test_an_undocumented_column_is_found(tmp_path):
    table = tmp_path / "results/studies/speed_sweep.csv"
    table.parent.mkdir(parents=True)
    table.write_text("case,model,speed_kmh,new_column\nA_100,A,100,1\n")
    assert undocumented(SCHEMA, tmp_path, set(REPORTED)) == [f"{table}: new_column"]
