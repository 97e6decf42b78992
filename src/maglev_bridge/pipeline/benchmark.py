"""Time the hot paths on the default config: ``python -m maglev_bridge.pipeline.benchmark``.

Prints modal extraction time per model and, per case, the coupled run's wall time through
``runner.run_case`` (after one warm-up run that loads the compiled kernel) and steps per second.
"""

from __future__ import annotations

import argparse
import time
from functools import partial
from pathlib import Path

from ..catalogue import PAPER
from ..interaction.runner import run_case, run_sections
from ..structure.bridge import model_basis
from . import config as cfg

CONFIG = Path(__file__).resolve().parents[3] / "workflow" / "config" / "config.yaml"


def best_of(repeat: int, job):
    """(best wall time [s], last result) of ``repeat`` calls of ``job``."""
    times, result = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = job()
        times.append(time.perf_counter() - t0)
    return min(times), result


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--config", default=str(CONFIG))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    c = cfg.load(args.config)
    sections = run_sections(c)
    print(f"{'stage':<22}{'best [s]':>10}{'steps/s':>12}")
    for model in PAPER:
        modal = c["modal"]
        seconds, basis = best_of(
            args.repeat, partial(model_basis, c, model, modal["f_max"], modal["local_energy_share"])
        )
        print(f"{'modal ' + model:<22}{seconds:>10.3f}{'':>12}")
        case = {"model": model, "speed_kmh": 100.0}
        run_case(basis, case, sections, "warm-up")
        seconds, (_, meta) = best_of(args.repeat, partial(run_case, basis, case, sections, model))
        steps = meta["n_steps"] / seconds
        print(f"{'run_case ' + model + '_100':<22}{seconds:>10.3f}{steps:>12.0f}")


if __name__ == "__main__":
    main()
