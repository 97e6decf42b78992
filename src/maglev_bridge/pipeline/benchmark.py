"""Time the hot paths on the default config against this machine's floor:
``python -m maglev_bridge.pipeline.benchmark`` (``make bench``).

The floor is a fresh Python that imports numpy and numba, started from this process (the same
process tree, so the same machine, load and disk cache). Each row is a best-of wall time and
its ratio to the floor, which another machine can compare: a job's start-up in its own process
and through the worker (``pipeline.worker``), the coupled run's import, the modal extraction
and the coupled run per model (after a warm-up run that loads the compiled kernel), and, when a
DAG has run, its phases from the benchmark files under ``results/benchmarks`` of the working
directory (wall seconds summed per rule).
"""

from __future__ import annotations

import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from functools import partial
from pathlib import Path

from ..catalogue import PAPER
from ..interaction.runner import run_case, run_sections
from ..structure.bridge import model_basis
from . import validate as validation

CONFIG = Path(__file__).resolve().parents[3] / "workflow" / "config" / "config.yaml"
# a job that imports what the simulate and metrics jobs import, started as Snakemake starts one
JOB = """\
from maglev_bridge.pipeline.worker import forward
forward(__file__)
import maglev_bridge.pipeline.metrics, maglev_bridge.pipeline.simulate
"""


def best_of(repeat: int, job):
    """(best wall time [s], last result) of ``repeat`` calls of ``job``."""
    times, result = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = job()
        times.append(time.perf_counter() - t0)
    return min(times), result


def python(args: list[str], env: dict[str, str] | None = None) -> None:
    """A fresh interpreter of this venv running ``args``; an error is raised, not timed."""
    subprocess.run([sys.executable, *args], check=True, env=env, capture_output=True)


def dag_phases(benchmarks: Path) -> dict[str, tuple[float, int]]:
    """Rule family -> (wall seconds summed, jobs) over the benchmark files of the last DAG."""
    phases: dict[str, list[float]] = defaultdict(list)
    for tsv in sorted(benchmarks.rglob("*.tsv")):
        rel = tsv.relative_to(benchmarks)
        family = rel.parts[0] if len(rel.parts) > 1 else tsv.stem
        with tsv.open() as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        phases[family] += [float(r["s"]) for r in rows[:1]]
    return {k: (sum(v), len(v)) for k, v in sorted(phases.items(), key=lambda kv: -sum(kv[1]))}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--config", default=str(CONFIG))
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--benchmarks", default="results/benchmarks")
    args = parser.parse_args(argv)
    floor, simulate = float("inf"), float("inf")
    for _ in range(args.repeat):  # alternating: the floor and the import see the same load
        floor = min(floor, best_of(1, partial(python, ["-c", "import numpy, numba"]))[0])
        simulate = min(simulate, best_of(1, partial(
            python, ["-c", "import maglev_bridge.pipeline.simulate"]))[0])  # fmt: skip
    print(f"{'stage':<34}{'best [s]':>10}{'x floor':>9}{'steps/s':>10}")

    def row(stage: str, seconds: float, steps: str = "") -> None:
        print(f"{stage:<34}{seconds:>10.3f}{seconds / floor:>9.2f}{steps:>10}")

    row("floor: import numpy, numba", floor)
    row("import pipeline.simulate", simulate)
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "job.py"
        script.write_text(JOB)
        env = os.environ | {"MAGLEV_WORKER_IDLE": "5", "MAGLEV_BENCH": tmp}  # its own worker
        own = best_of(args.repeat, partial(python, [str(script)], env | {"MAGLEV_WORKER": "0"}))
        row("a run's job, in its own process", own[0])
        python([str(script)], env)  # the worker's start and the job's imports, once
        row("a run's job, through the worker", best_of(args.repeat, partial(
            python, [str(script)], env))[0])  # fmt: skip
    c = validation.load(args.config)
    sections = run_sections(c)
    for model in PAPER:
        modal = c["modal"]
        seconds, basis = best_of(
            args.repeat, partial(model_basis, c, model, modal["f_max"], modal["local_energy_share"])
        )
        row(f"modal {model}", seconds)
        case = {"model": model, "speed_kmh": 100.0}
        run_case(basis, case, sections, "warm-up")
        seconds, (_, meta) = best_of(args.repeat, partial(run_case, basis, case, sections, model))
        row(f"run_case {model}_100", seconds, f"{meta['n_steps'] / seconds:.0f}")
    phases = dag_phases(Path(args.benchmarks))
    if phases:
        print(f"\nthe last DAG's phases ({args.benchmarks}, wall seconds summed per rule)")
        for family, (seconds, jobs) in phases.items():
            row(f"{family} ({jobs} job{'s' * (jobs > 1)})", seconds)


if __name__ == "__main__":
    main()
