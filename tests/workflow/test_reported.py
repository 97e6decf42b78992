"""The paper's reported values as data (``io.reported_groups``): the project's file holds 34
rows with 34 distinct labels, and a row the loader cannot read as written is refused naming
the file, the row and the key."""

from pathlib import Path

import pytest

from maglev_bridge.pipeline import io

ROOT = Path(__file__).resolve().parents[2]
ROW = (
    '  - {id: f1_model_A, quantity: "fundamental frequency, model A", where: Table 2, '
    "value: 7.0, unit: Hz, tolerance: {rel: 0.03}}\n"
)


def test_the_papers_rows_load_with_distinct_labels():
    rows = io.reported_rows(ROOT / "paper/reported.yaml")
    assert len(rows) == 34
    assert len({r["quantity"] for r in rows.values()}) == 34


@pytest.mark.parametrize(
    "row, says",
    [
        (ROW.replace('"fundamental frequency, model A"', "fundamental frequency, model A"),
         "frequencies[0] (f1_model_A): unknown key 'model A' (a comma in an unquoted text?)"),
        (ROW.replace("unit: Hz", "unit: null"), "frequencies[0] (f1_model_A): row.unit is null"),
        (ROW.replace("where: Table 2, ", ""), "missing key 'where'"),
        (ROW.replace("{rel: 0.03}", "{rel: 0.03, abs: 1}"), "is not one of ('rel', 'abs'"),
        (ROW + ROW, "frequencies[1] (f1_model_A): id 'f1_model_A' twice"),
        (ROW.replace("7.0", "[7.0, null]"), "row.value[1] is null"),
    ],
)  # fmt: skip
def test_a_row_not_read_as_written_is_refused_naming_it(tmp_path, row, says):
    path = tmp_path / "reported.yaml"
    path.write_text("frequencies:\n" + row)
    with pytest.raises(io.ReportedValuesError) as e:
        io.reported_rows(path)
    assert str(path) in str(e.value) and says in str(e.value)
    path.write_text("frequencies:\n" + ROW)
    assert list(io.reported_rows(path)) == ["f1_model_A"]


def test_the_forest_plot_labels_every_row_apart():
    """The UQ forest plot's labels (``study_figures.row_words``) of the rows it draws (a
    numeric value with a relative tolerance): no two alike (model A and B were lost)."""
    from maglev_bridge.report.study_figures import row_words

    rows = io.reported_rows(ROOT / "paper/reported.yaml").values()
    drawn = [row_words(r) for r in rows if isinstance(r.get("value"), int | float)
             and "rel" in r["tolerance"]]  # fmt: skip
    assert len(drawn) > 10 and len(set(drawn)) == len(drawn)
