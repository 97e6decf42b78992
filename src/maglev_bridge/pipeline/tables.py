"""Stages of rules `table1` and `table2`: the paper's parameter and mode tables."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..analysis.modal_facts import table2_rows
from . import io
from .config import parameter_table


def table2(npz_a: str | Path, npz_b: str | Path, wavelengths: list[float], csv: str | Path) -> None:
    """Table 2: typical overall modes of A and B and six local F-rail modes of A."""
    basis_a, _ = io.load_npz(npz_a)
    basis_b, _ = io.load_npz(npz_b)
    rows = table2_rows(basis_a, basis_b, wavelengths)
    io.save_table(
        csv,
        pd.DataFrame(rows)[
            ["model", "mode_type", "mode", "description", "freq_hz", "wavelength_m"]
        ],
    )


def table1(config_file: str | Path, csv: str | Path) -> None:
    """Table 1: every parameter with value, unit and source tag, from the config's comments."""
    io.save_table(csv, pd.DataFrame(parameter_table(config_file)))
