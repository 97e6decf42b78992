"""The paper's tables laid out for print (``report.print_tables``): cell texts, and a table too
wide for a portrait page on a landscape one or split into column groups that repeat the keys."""

import numpy as np
import pandas as pd

from maglev_bridge.report import print_tables as pt


def test_cells_have_four_significant_digits_and_break_only_where_marked():
    assert pt.cell(30000000.0) == "3e+07" and pt.cell(0.000125) == "0.000125"
    assert pt.cell(2.0) == "2" and pt.cell(np.nan) == "" and pt.cell(None) == ""
    assert pt.cell(1.23456789) == "1.235" and pt.cell(744) == "744"
    assert pt.cell("rail_acc80_A") == "rail_<wbr>acc80_<wbr>A"
    assert pt.cell("results/uq") == "results/<wbr>uq"
    assert pt.cell("see results/uq/bands.csv") == "see results/uq/bands.csv"  # wraps at spaces


def _table(n_columns: int, text: int = 8) -> pd.DataFrame:
    data = {"set": ["default", "identified"], "model": ["A", "B"]}
    data |= {f"column_{k}": [1.0e-4 * (k + 1), 2.5] for k in range(n_columns - 2)}
    data["why"] = ["w" * text, "x"]
    return pd.DataFrame(data)


def test_a_table_goes_portrait_then_landscape_then_split_as_it_widens():
    """At 6, 12 and 30 columns; a split keeps every column once and leads each group with the
    row keys (the leading text columns); no group is wider than the landscape page."""
    page, groups = pt.layout(_table(6))
    assert page is pt.PORTRAIT and groups == [list(_table(6).columns)]
    page, groups = pt.layout(_table(14))
    assert page is pt.LANDSCAPE and len(groups) == 1
    wide = _table(30)
    page, groups = pt.layout(wide)
    assert page is pt.LANDSCAPE and len(groups) > 1
    assert all(g[:2] == ["set", "model"] for g in groups)
    rest = [c for g in groups for c in g[2:]]
    assert rest == list(wide.columns[2:])
    chars = pt._chars(wide)
    assert all(sum(pt.width(chars[c], pt.LANDSCAPE) for c in g) <= pt.LANDSCAPE.width
               for g in groups)  # fmt: skip


def test_long_text_counts_as_wrapping():
    """A 300-character reason wraps at its spaces: it does not push a table off the page."""
    page, groups = pt.layout(_table(4, text=300))
    assert page is pt.PORTRAIT and len(groups) == 1
