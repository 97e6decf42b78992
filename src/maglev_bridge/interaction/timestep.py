"""Time-step and history-size guards: a run is refused, naming ``simulation.dt`` (or the case's
``dt``), when its step cannot resolve what it is asked to resolve, and, naming the memory limit,
when its histories would not fit.

Rules (``simulation.dt_guard``):

* **kept modes and observer**: the average-acceleration Newmark rule and the trapezoidal
  observer update lengthen a period by (omega dt)^2 / 12 (Hughes, *The Finite Element
  Method*, 1987, sec. 9.3, eq. 9.3.38; Bathe, *Finite Element Procedures*, sec. 9.4.4). It must
  stay below ``period_error`` at the highest kept mode and at the observer bandwidth, so
  dt <= sqrt(12 period_error) / omega.
* **filters**: the stored histories must hold ``samples_per_cutoff`` samples per period of the
  highest low-pass cut-off (``metrics.lowpass``): a peak sampled at n points per period is
  low by at most 1 - cos(pi / n) (1.2 % at n = 20).
* **measured error**: the convergence study (``results/studies/convergence.csv``) runs the
  paper's cases at 2 dt, dt and dt / 2; the Richardson estimate of the error at dt of a
  second-order scheme, 4/3 |y(dt) - y(dt/2)| / |y(dt/2)|, must stay below
  ``convergence_error`` for every 80 Hz peak (``convergence_messages``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from ..structure.residual import case_cut_off, run_modal

BYTES = 8  # float64 histories in the run


class TimeStepError(ValueError):
    """The time step cannot resolve the kept modes, the observer or the filters."""


@dataclass(frozen=True)
class Limit:
    """An upper bound on dt and the reason for it."""

    dt: float
    why: str


def mode_limit(f_top: float, guard: dict[str, float]) -> Limit:
    """Newmark period error at the highest kept mode ``f_top`` [Hz]."""
    return Limit(
        math.sqrt(12 * guard["period_error"]) / (2 * math.pi * f_top),
        f"the highest kept mode, {f_top:g} Hz, would lengthen its period by more than "
        f"{100 * guard['period_error']:g} % (Newmark period error (omega dt)^2/12)",
    )


def observer_limit(omega: float, guard: dict[str, float]) -> Limit:
    """Trapezoidal period error at the observer bandwidth ``omega`` [rad/s]."""
    return Limit(
        math.sqrt(12 * guard["period_error"]) / omega,
        f"the observer bandwidth, {omega:g} rad/s (controller.observer.omega), would be "
        f"discretised with more than {100 * guard['period_error']:g} % period error",
    )


def output_limit(lowpass: list[float], stride: int, guard: dict[str, float]) -> Limit:
    """Stored samples per period of the highest low-pass cut-off [Hz]."""
    n, fc = guard["samples_per_cutoff"], max(lowpass)
    return Limit(
        1.0 / (n * fc * stride),
        f"histories stored every {stride} step(s) would hold fewer than {n:g} samples per "
        f"period of the {fc:g} Hz low-pass cut-off (metrics.lowpass)",
    )


def check(dt: float, key: str, bounds: list[Limit]) -> list[str]:
    """One message per bound that ``dt`` exceeds, naming ``key``."""
    return [
        f"config key '{key}': {dt:g} s is above the limit {b.dt:.3g} s: {b.why}"
        for b in bounds
        if dt > b.dt * (1 + 1e-12)
    ]


def case_messages(
    config: dict[str, Any],
    cases: dict[str, dict],
    observers: dict[str, float] | None = None,
    modal: dict[str, dict[str, Any]] | None = None,
) -> list[str]:
    """Config-time dt check of every case (before any job runs): the highest frequency it
    integrates is its cut-off's (``residual.case_cut_off``, the runner's own: the case's or the
    basis' ``modal.f_max``, or the pseudo-modes' where it runs augmented); ``observers`` maps a
    case to its variant's observer bandwidth [rad/s] (default: the base config's; None: no
    observer), ``modal`` to its model's run modal section (default: the base config's,
    ``residual.run_modal``)."""
    sim, guard = config["simulation"], config["simulation"]["dt_guard"]
    base = run_modal(config["modal"])
    out: list[str] = []
    for name, case in cases.items():
        own = (modal or {}).get(name, base)
        f_top = case_cut_off(case, own, config["modal"]["f_max"]).f_top
        stride = case.get("output_stride", sim["output_stride"])
        omega = (observers or {}).get(name, config["controller"]["observer"]["omega"])
        lowpass = config["metrics"]["lowpass"]
        bounds = [mode_limit(f_top, guard), output_limit(lowpass, stride, guard)]
        if omega is not None:  # None: a passive vehicle, no observer
            bounds.insert(1, observer_limit(omega, guard))
        key = f"cases.{name}.dt" if "dt" in case else "simulation.dt"
        out += check(case.get("dt", sim["dt"]), key, bounds)
    return list(dict.fromkeys(out))


def convergence_messages(rows: list[dict[str, Any]], columns: tuple[str, ...], limit: float):
    """Problems of the convergence study: every (set, model) whose Richardson error estimate at
    the configured dt exceeds ``limit`` for one of ``columns`` (rows at 2 dt, dt and dt / 2
    with the basis cut-off; see the module docstring)."""
    out = []
    groups: dict[tuple, dict[float, dict]] = {}
    for r in rows:
        groups.setdefault((r["set"], r["model"], r["f_max"]), {})[r["dt"]] = r
    for (which, model, _), by_dt in groups.items():
        steps = sorted(by_dt)
        if len(steps) < 3:
            continue
        fine, dt = by_dt[steps[0]], by_dt[steps[1]]
        for col in columns:
            y, y_fine = dt.get(col), fine.get(col)
            if y is None or y_fine is None or not math.isfinite(y) or not y_fine:
                continue
            error = 4 / 3 * abs(y - y_fine) / abs(y_fine)
            if error > limit:
                out.append(
                    f"config key 'simulation.dt': {steps[1]:g} s gives an estimated error of "
                    f"{100 * error:.2f} % in {col} ({which} set, model {model}; convergence "
                    f"study, Richardson from dt and dt/2), above simulation.dt_guard."
                    f"convergence_error = {100 * limit:g} %: halve dt"
                )
    return out


@dataclass(frozen=True)
class RunSize:
    """The stored histories of one run (``coupling.simulate``): q and qdd per mode; force, gap
    and current per force point; body and frame accelerations per module; time, nose position,
    iterations and four response channels (two in model B: there an upper bound); every
    ``stride``-th step and step 0."""

    steps: int
    stride: int
    n_modes: int
    n_points: int
    n_modules: int

    @property
    def samples(self) -> int:
        return self.steps // self.stride + 1

    @property
    def channels(self) -> int:
        return 2 * self.n_modes + 3 * self.n_points + 2 * self.n_modules + 3 + 4

    @property
    def bytes(self) -> int:
        return BYTES * self.channels * self.samples


def n_steps(span: float, train_length: float, speed: float, sim: dict[str, Any]) -> int:
    """Time steps of a run (``coupling.simulate``)."""
    t_cross = (sim["approach"] + span + train_length) / speed
    return int(math.ceil((t_cross + sim["free_vibration"]) / sim["dt"]))


def memory_problem(case: str, size: RunSize, limit: float, what: str = "") -> str | None:
    """The refusal of a run whose histories exceed ``limit`` [bytes]: its size and the
    ``output_stride`` that fits; None when it fits. ``what`` qualifies the size (a bound)."""
    if size.bytes <= limit:
        return None
    fit = math.ceil(size.stride * size.bytes / limit)
    return (
        f"its histories need {what}{size.bytes / 1e9:.2f} GB ({size.samples:,} "
        f"samples x {size.channels} channels x 8 B), above simulation.memory_limit = "
        f"{limit / 1e9:g} GB: set cases.{case}.output_stride to {fit} or more, or raise the limit"
    )


def job_memory_mb(size: RunSize) -> int:
    """Memory [MB] a ``simulate`` job declares: measured peak RSS of the stage (run, float32
    copies, compressed save) was 381 MB with 81 MB of histories and 1165 MB with 613 MB (model A
    at 100 and 10 km/h), 260 MB + 1.5 x histories; declared with margin as 500 MB + 2 x."""
    return int(500 + 2 * size.bytes / 1e6)
