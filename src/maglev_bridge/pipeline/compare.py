"""Stage of rule `compare`: every reported value against ours (results/paper/comparison.csv)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from ..analysis import compare as comparison
from . import io
from .log import log


def compare_stage(
    reported: str | Path,
    modal_json: str | Path,
    local_json: str | Path,
    case_jsons: dict[str, str | Path],
    prominence: float,
    csv: str | Path,
    identified: dict[str, Any] | None = None,
) -> None:
    """results/paper/comparison.csv: every reported value against ours on the default set and,
    with ``identified`` ({"local": json, "cases": {key: json}}), on the identified set
    (columns ``identified``, ``rel_error_identified``, ``status_identified``). The 5-95 % bands
    over the unknowns are the UQ's own file (results/uq/bands.csv), not columns here."""

    facts = io.reported_groups(reported)
    modal_facts = io.load_json(modal_json)

    def results(local: str | Path, cases: dict[str, str | Path]) -> dict[str, Any]:
        return {"modal": modal_facts, "local": io.load_json(local), "prominence": prominence} | {
            k: io.load_json(p) for k, p in cases.items()
        }

    rows = comparison.compare(facts, results(local_json, case_jsons))
    n_match = sum(r["status"] == "match" for r in rows)
    log.info("paper vs reproduced (default set): %d of %d rows match", n_match, len(rows))
    table = pd.DataFrame(rows)
    if identified:
        other = pd.DataFrame(
            comparison.compare(facts, results(identified["local"], identified["cases"]))
        )
        table["identified"] = other["reproduced"]
        table["rel_error_identified"] = other["rel_error"]
        table["status_identified"] = other["status"]
        log.info(
            "paper vs reproduced (identified set): %d of %d rows match",
            int((other["status"] == "match").sum()),
            len(other),
        )
    io.save_table(csv, table)
