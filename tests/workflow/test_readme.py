"""Every command of the README, as written: the two set-up commands are what CI runs
(``.ci/run`` calls ``make test``, whose DAG is ``make reproduce``'s), the walk-through's command
runs in tests/workflow/test_workflow.py, and every other command runs here verbatim, in the
checkout when it only reads or brings up to date the default results (which ``make test`` has
just built), in a scratch copy when it overrides the config."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, scratch

README = (ROOT / "README.md").read_text()


def commands() -> list[str]:
    """Every line of the README's ``sh`` blocks."""
    blocks = re.findall(r"```sh\n(.*?)```", README, flags=re.S)
    return [line.strip() for block in blocks for line in block.splitlines() if line.strip()]


def walkthrough_command() -> str:
    section = README[README.index("## Adding a study") :]
    return re.findall(r"```sh\n(.*?)```", section, flags=re.S)[0].strip()


def test_readme_is_a_short_guide():
    assert len(README.splitlines()) <= 300
    assert not re.search(r"\bissue \d+", README)


def test_set_up_commands_are_what_ci_runs():
    assert commands()[:2] == ["make reproduce", "make test"]
    assert "make test" in (ROOT / ".ci/run").read_text()
    make = (ROOT / "Makefile").read_text()
    test_recipe = make[make.index("\ntest:") : make.index("\n\n", make.index("\ntest:"))]
    assert "$(BIN)/snakemake --cores $(CORES)" in test_recipe  # the DAG make reproduce runs


OTHERS = [c for c in commands()[2:] if c != walkthrough_command()]


@pytest.mark.parametrize("command", OTHERS)
def test_readme_command_runs_as_written(command, tmp_path, comparison):
    """``comparison`` brings the default DAG up to date first (a no-op after make test)."""
    where = scratch(tmp_path / "scratch") if "--configfile" in command else ROOT
    bin_dir = str(Path(sys.executable).parent)
    run = subprocess.run(
        command, shell=True, cwd=where, capture_output=True, text=True, timeout=1800,
        env={**os.environ, "PATH": f"{bin_dir}:{os.environ['PATH']}"},
    )  # fmt: skip
    assert run.returncode == 0, run.stderr[-3000:]
    if "--configfile" in command:  # another config: its own folder, the default one untouched
        (table1,) = (where / "results/runs").glob("*/tables/table1.csv")
        assert "override" in table1.read_text()
        assert sorted(p.name for p in (where / "results").iterdir()) == ["runs"]
