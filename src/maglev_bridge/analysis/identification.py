"""The paper's unknowns on a measured footing: parameter sets, their runs, and the fit.

An *unknown* is a config value the paper does not give (``config["identification"]
["unknowns"]``): a dotted key (``track.fastener_damping``, ``bridge.damping.f_pair.1``) with a
plausible ``range`` [lo, hi] or a list of ``choices``, and the source of that range. A *sample*
maps unknown names to values. ``evaluate`` runs the paper's two cases (models A and B at the
paper's speed) on one sample and returns every comparison value that the two runs determine
(``compare.MEASURES``). The identification fits a named subset of reported rows, in log space
and scaled by each row's tolerance, first on a Latin-hypercube design per choice, then by a
bounded Nelder-Mead refinement from the best design point; the other rows validate it.
"""

from __future__ import annotations

import copy
import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..catalogue import PAPER
from . import compare

if TYPE_CHECKING:  # scipy's optimiser and designs, and pandas, load where they are used: the
    import pandas as pd  # config validation (every snakemake start) imports this module

log = logging.getLogger("maglev_bridge")
Sections = dict[str, dict[str, Any]]


@dataclass(frozen=True)
class Unknown:
    """One unknown of the paper: where it lives in the config and what it may be."""

    name: str
    key: str  # dotted config path, list indices as integers
    lo: float | None = None
    hi: float | None = None
    choices: tuple[str, ...] = ()
    source: str = ""

    @property
    def categorical(self) -> bool:
        return bool(self.choices)

    def value(self, u: float) -> float | str:
        """The value at unit co-ordinate u in [0, 1] (choices: equal bins)."""
        if self.categorical:
            return self.choices[min(int(u * len(self.choices)), len(self.choices) - 1)]
        return float(self.lo + u * (self.hi - self.lo))


def unknowns(spec: dict[str, Any]) -> list[Unknown]:
    """The ``identification.unknowns`` entries, in config order."""
    out = []
    for name, u in spec.items():
        lo, hi = u.get("range", (None, None))
        out.append(Unknown(name, u["key"], lo, hi, tuple(u.get("choices", ())), u["source"]))
    return out


IDENTIFIED_ATOL = 2e-3  # of each unknown's range: twice Nelder-Mead's xatol (1e-3 of the
# range), since two modal extractions differ in their last digits (ARPACK's random start)


def identified_mismatch(
    used: dict[str, Any], found: dict[str, Any], spec: dict[str, Any]
) -> list[tuple[str, Any, Any, float]]:
    """(unknown, value used, value found, tolerance) of every unknown whose identified value
    ``used`` (the config's, which the identified runs use) is not the one ``found`` by the
    identification, within ``IDENTIFIED_ATOL`` of its range (a choice must be equal); an
    unknown missing on either side is a mismatch too."""
    out = []
    for u in unknowns(spec):
        a, b = used.get(u.name), found.get(u.name)
        if u.categorical:
            if a != b:
                out.append((u.name, a, b, 0.0))
            continue
        tol = IDENTIFIED_ATOL * (u.hi - u.lo)
        if a is None or b is None or abs(float(a) - float(b)) > tol:
            out.append((u.name, a, b, tol))
    return out


def set_key(config: dict[str, Any], key: str, value: Any) -> dict[str, Any]:
    """A deep copy of ``config`` with the dotted ``key`` set to ``value``; a path that does not
    exist raises KeyError naming it."""
    out = copy.deepcopy(config)
    *path, last = key.split(".")
    node: Any = out
    for part in path:
        node = node[int(part)] if isinstance(node, list) else node[part]
    if isinstance(node, list):
        node[int(last)] = value
    elif last in node:
        node[last] = value
    else:
        raise KeyError(last)
    return out


def apply(config: dict[str, Any], sample: dict[str, Any], spec: list[Unknown]) -> dict:
    """The config with every unknown of ``sample`` set."""
    for u in spec:
        if u.name in sample:
            config = set_key(config, u.key, sample[u.name])
    return config


def design(spec: list[Unknown], per_choice: int, seed: int) -> list[dict[str, Any]]:
    """A Latin-hypercube design (scipy ``qmc``, seeded) over the ranged unknowns, repeated for
    every combination of the categorical ones (one choice set here): ``per_choice`` samples
    each."""
    ranged = [u for u in spec if not u.categorical]
    cats = [u for u in spec if u.categorical]
    combos: list[dict[str, Any]] = [{}]
    for u in cats:
        combos = [c | {u.name: v} for c in combos for v in u.choices]
    from scipy.stats import qmc

    unit = qmc.LatinHypercube(d=len(ranged), seed=seed).random(per_choice)
    return [
        combo | {u.name: u.value(x) for u, x in zip(ranged, row, strict=True)}
        for combo in combos
        for row in unit
    ]


PAPER_MODELS = tuple(PAPER)  # the paper's two runs: models A and B


def evaluate(
    bases: dict[str, dict[str, np.ndarray]],
    config: dict[str, Any],
    sample: dict[str, Any],
    spec: list[Unknown],
    label: str = "sample",
    models: tuple[str, ...] = PAPER_MODELS,
) -> dict[str, Any]:
    """Every comparison value that the runs of ``models`` (the paper's A and B at its speed)
    determine, for one sample: the row ids of ``compare.MEASURES`` (numbers in the paper's
    units, relations as 1 / 0); an unstable or failed run gives ``stable`` 0 and no values. A
    sample that sets a value the modes depend on (a section property:
    ``structure.bridge.modal_inputs``) runs on its own bases, extracted as the modal rule does;
    the others on ``bases``. Its runs are logged as ``{label} {model}`` (``uq 17 (point) A``)."""
    results = run_models(bases, config, sample, spec, label, models)
    return {"stable": 0} if results is None else {"stable": 1} | values(results)


def run_models(bases, config, sample, spec, label, models) -> dict[str, Any] | None:
    """The metrics of each model's run for one sample (``evaluate``), with the prominence the
    relations read; None if a run is refused as unstable."""
    from ..interaction.coupling import SimulationError
    from ..interaction.runner import run_case, run_sections
    from . import metrics

    cfg = apply(config, sample, spec)
    speed = cfg["identification"]["speed_kmh"]
    res: dict[str, Any] = {"prominence": cfg["metrics"]["prominence"]}
    sections = run_sections(cfg)
    try:
        for model in models:
            case = {"model": model, "speed_kmh": speed}
            basis = sample_basis(bases[model], config, cfg, model)
            run, meta = run_case(basis, case, sections, f"{label} {model}")
            res[model] = metrics.run_metrics(run, meta, cfg["metrics"])
    except SimulationError as e:
        log.info("sample refused: %s", e)
        return None
    return res


def values(results: dict[str, Any]) -> dict[str, float]:
    """The comparison values (``compare.MEASURES``) that ``results`` (``run_models``)
    determine; a row that needs a run, the modal summary or a study they lack is left out."""
    out: dict[str, float] = {}
    for row, measure in compare.MEASURES.items():
        try:
            m = measure(results)
        except KeyError:
            continue
        out[row] = float(m.holds) if m.value is None else _scalar(m.value)
    return out


def models_read(results: dict[str, Any], rows: list[str]) -> tuple[str, ...]:
    """The fewest of the paper's models (in catalogue order) whose runs determine every row of
    ``rows``, probed on ``results`` (``run_models`` of all of them); ValueError naming the rows
    that no subset determines."""
    subsets = [
        tuple(m for k, m in enumerate(PAPER_MODELS) if mask >> k & 1)
        for mask in range(1, 2 ** len(PAPER_MODELS))
    ]
    for models in sorted(subsets, key=len):
        got = values({"prominence": results["prominence"]} | {m: results[m] for m in models})
        if set(rows) <= set(got):
            return models
    missing = sorted(set(rows) - set(values(results)))
    raise ValueError(f"identification.fit: no run of the paper's models gives {missing}")


def sample_basis(
    basis: dict[str, np.ndarray], config: dict[str, Any], sampled: dict[str, Any], model: str
) -> dict[str, np.ndarray]:
    """``basis`` (of ``config``'s model) where ``sampled`` leaves the modes' inputs as they
    were, else the basis of ``sampled`` (``structure.bridge.model_basis``, the config's
    ``modal.f_max`` and ``local_energy_share``)."""
    from ..structure.bridge import modal_inputs, model_basis, model_sections

    if modal_inputs(model_sections(sampled, model)) == modal_inputs(model_sections(config, model)):
        return basis
    modal = sampled["modal"]
    return model_basis(sampled, model, modal["f_max"], modal["local_energy_share"])


def _scalar(value: Any) -> float:
    return float(value) if np.isscalar(value) else float("nan")


def misfit(values: dict[str, Any], reported: dict[str, dict[str, Any]], rows: list[str]) -> float:
    """Sum over the fit rows of their squared ``row_error``: 1 per row at the edge of its
    tolerance; inf for a refused sample."""
    if not values.get("stable"):
        return float("inf")
    return float(sum(row_error(values[row], reported[row]) ** 2 for row in rows))


def row_error(value: float, fact: dict[str, Any]) -> float:
    """A row's error in units of its tolerance: for relative rows |log(ours / paper)| over
    log(1 + rel) above the paper and |log(1 - rel)| below it (1 at either edge of the status
    test |ours / paper - 1| <= rel, a factor of two costing alike up and down); |ours - paper| /
    abs for absolute rows; relations 0 when they hold, 1 when not."""
    tol = fact["tolerance"]
    if "rel" in tol:
        ratio = np.log(value / fact["value"])
        return abs(ratio) / (np.log1p(tol["rel"]) if ratio > 0 else -np.log1p(-tol["rel"]))
    if "abs" in tol and isinstance(fact.get("value"), int | float):
        return abs(value - fact["value"]) / tol["abs"]
    return 1.0 - float(value)  # order / present: 1 holds, 0 does not


def worsening(
    values: dict[str, Any],
    default: dict[str, Any],
    reported: dict[str, dict[str, Any]],
    fit: list[str],
) -> float:
    """Sum over the validation rows (every row the two runs give, except the fit rows) of the
    squared growth of their error beyond the default set's: the identification may not make
    a validation row worse, it may leave it or improve it for free."""
    if not values.get("stable"):
        return float("inf")
    total = 0.0
    for row, fact in reported.items():
        if row in fit or row not in values or row not in default:
            continue
        grown = row_error(values[row], fact) - row_error(default[row], fact)
        total += max(0.0, grown) ** 2
    return float(total)


def prior(sample: dict[str, Any], spec: list[Unknown], config: dict[str, Any]) -> float:
    """Sum of squared distances of the ranged unknowns from the config's own (inferred) values,
    in units of their ranges: among sets that fit equally, the one nearest the reference
    parameters wins (a broad Gaussian prior; the data term dominates)."""
    total = 0.0
    for u in spec:
        if u.categorical or u.name not in sample:
            continue
        nominal = get_key(config, u.key)
        total += ((sample[u.name] - nominal) / (u.hi - u.lo)) ** 2
    return float(total)


def get_key(config: dict[str, Any], key: str) -> Any:
    """The value at a dotted key (list indices as integers)."""
    node: Any = config
    for part in key.split("."):
        node = node[int(part)] if isinstance(node, list) else node[part]
    return node


def refine(
    objective: Any, spec: list[Unknown], start: dict[str, Any], max_evaluations: int
) -> tuple[dict[str, Any], list[tuple[dict[str, Any], float]]]:
    """Bounded Nelder-Mead (scipy) over the ranged unknowns in unit co-ordinates, the
    categorical ones held at ``start``'s; returns the best sample and every evaluation."""
    ranged = [u for u in spec if not u.categorical]
    fixed = {u.name: start[u.name] for u in spec if u.categorical}
    history: list[tuple[dict[str, Any], float]] = []

    def sample_at(x: np.ndarray) -> dict[str, Any]:
        return fixed | {u.name: u.value(float(xi)) for u, xi in zip(ranged, x, strict=True)}

    def f(x: np.ndarray) -> float:
        s = sample_at(np.clip(x, 0.0, 1.0))
        value = objective(s)
        history.append((s, value))
        return value

    x0 = np.array([(start[u.name] - u.lo) / (u.hi - u.lo) for u in ranged])
    from scipy.optimize import minimize

    result = minimize(
        f,
        x0,
        method="Nelder-Mead",
        bounds=[(0.0, 1.0)] * len(ranged),
        options={"maxfev": max_evaluations, "xatol": 1e-3, "fatol": 1e-4},
    )
    return sample_at(np.clip(result.x, 0.0, 1.0)), history


IDENTIFIABILITY_BINS = 5  # parts of a ranged unknown's range in the design's misfit profile
IDENTIFIABILITY_MARGIN = 1.0  # misfit above the best still "as good": a fit row at its edge


def identifiability(
    points: pd.DataFrame,
    spec: list[Unknown],
    identified: dict[str, Any],
    bins: int = IDENTIFIABILITY_BINS,
    margin: float = IDENTIFIABILITY_MARGIN,
) -> pd.DataFrame:
    """What the fit rows tell about each unknown, from the design's points (``points``: one row
    per sample with the unknowns and ``misfit``): the profile of the least fit misfit over each
    part of the unknown's range (``bins`` equal parts; a choice: each choice), the other
    unknowns free, among the points of the identified choice of the other categorical unknowns.
    A part is ``consistent`` with the fit rows when a point in it comes within ``margin`` of the
    best (moving no fit row further than to its tolerance edge). An unknown with one consistent
    part is ``determined`` (to that part), with more ``not determined by the fit rows``: the
    design found points as good in two parts of its range. The design samples each part with a
    few points, so a part it calls inconsistent may hold a good point it missed: "determined" is
    the design's verdict, "not determined" is shown by the points themselves."""
    import pandas as pd

    ok = points[np.isfinite(points["misfit"])]
    choices = [u for u in spec if u.categorical]
    rows = []
    for u in spec:
        pool = ok
        for c in choices:
            if c.name != u.name:
                pool = pool[pool[c.name] == identified[c.name]]
        best = float(pool["misfit"].min())
        if u.categorical:
            parts = [(str(c), pool[pool[u.name] == c]) for c in u.choices]
        else:
            edges = np.linspace(u.lo, u.hi, bins + 1)
            index = np.clip(np.searchsorted(edges, pool[u.name], side="right") - 1, 0, bins - 1)
            pairs = zip(edges[:-1], edges[1:], strict=True)
            parts = [(f"{lo:.4g}-{hi:.4g}", pool[index == k]) for k, (lo, hi) in enumerate(pairs)]
        profile = [(lab, float(p["misfit"].min()) if len(p) else np.nan, len(p))
                   for lab, p in parts]  # fmt: skip
        consistent = [bool(m <= best + margin) for _, m, _ in profile]
        verdict = "determined" if sum(consistent) == 1 else "not determined by the fit rows"
        rows += [
            {"unknown": u.name, "identified": identified[u.name], "part": label,
             "least_misfit": m, "points": n, "consistent": ok_part, "verdict": verdict}
            for (label, m, n), ok_part in zip(profile, consistent, strict=True)
        ]  # fmt: skip
    return pd.DataFrame(rows)
