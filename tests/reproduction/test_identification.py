"""The identification of the paper's unknowns and the UQ over them: parameter handling, the
design, the misfit, the optimiser and the Sobol' indices against closed forms; bad
identification input refused by the config validation (before any job runs); and the
identified set of the config equal to what the DAG identified."""

import copy
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from maglev_bridge.analysis import identification as ident
from maglev_bridge.analysis import uq
from maglev_bridge.pipeline import config as cfg
from maglev_bridge.pipeline import io
from maglev_bridge.pipeline import validate as validation

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture()
def spec(config):
    return ident.unknowns(config["identification"]["unknowns"])


def test_set_key_reaches_list_items_and_refuses_unknown_keys(config):
    out = ident.set_key(config, "bridge.damping.f_pair.1", 90.0)
    assert out["bridge"]["damping"]["f_pair"] == [7.0, 90.0]
    assert config["bridge"]["damping"]["f_pair"] == [7.0, 70.0]  # a copy, not in place
    with pytest.raises(KeyError):
        ident.set_key(config, "bridge.damping.zta", 0.1)
    assert ident.get_key(out, "bridge.damping.f_pair.1") == 90.0


def test_design_is_a_seeded_latin_hypercube_per_choice(spec):
    n = 16
    samples = ident.design(spec, n, seed=3)
    assert samples == ident.design(spec, n, seed=3)
    assert len(samples) == 2 * n  # point and spread
    for u in spec:
        values = [s[u.name] for s in samples]
        if u.categorical:
            assert sorted(set(values)) == sorted(u.choices)
            continue
        strata = np.floor((np.array(values[:n]) - u.lo) / (u.hi - u.lo) * n)
        assert sorted(strata) == list(range(n))  # one sample in each of the n strata


def test_misfit_is_one_per_row_at_the_tolerance_edge():
    reported = {"x": {"value": 2.0, "tolerance": {"rel": 0.3}}}
    assert ident.misfit({"stable": 1, "x": 2.6}, reported, ["x"]) == pytest.approx(1.0)
    assert ident.misfit({"stable": 1, "x": 1.4}, reported, ["x"]) == pytest.approx(1.0)
    assert ident.misfit({"stable": 1, "x": 4.0}, reported, ["x"]) == pytest.approx(
        (np.log(2) / np.log(1.3)) ** 2
    )
    assert ident.misfit({"stable": 1, "x": 2.0}, reported, ["x"]) == 0.0
    assert ident.misfit({"stable": 0}, reported, ["x"]) == np.inf


class _AnyMetric(dict):
    """A run's metrics where every key is 1.0: what a measure reads, not what it finds."""

    def __missing__(self, key):
        return 1.0


@pytest.mark.parametrize(
    "rows, models",
    [
        (["bridge_acc80_A", "rail_acc80_A"], ("A",)),  # the paper's fit rows
        (["bridge_acc80_B"], ("B",)),
        (["bridge_acc80_A", "bridge_acc80_B"], ("A", "B")),
        (["acc_orders"], ("A", "B")),  # a relation between the two runs
        ([], ("A",)),  # nothing to read: the first model, not none
    ],
)
def test_the_refinement_runs_the_fewest_models_its_rows_read(rows, models):
    runs = {"prominence": 3.0, "A": _AnyMetric(), "B": _AnyMetric()}
    assert ident.models_read(runs, rows) == models
    some = {"prominence": 3.0} | {m: runs[m] for m in models}
    assert set(rows) <= set(ident.values(some))


def test_a_fit_row_no_run_gives_is_refused_naming_it():
    runs = {"prominence": 3.0, "A": _AnyMetric(), "B": _AnyMetric()}
    with pytest.raises(ValueError, match=r"identification.fit.*f1_model_A"):
        ident.models_read(runs, ["bridge_acc80_A", "f1_model_A"])  # needs the modal summary


def test_refine_finds_a_bounded_minimum(spec):
    """Nelder-Mead on a bowl whose minimum lies inside the box (to 2 % of each range), and on
    one whose minimum lies outside: the answer stops at the bound, to 3 % of the range (the
    clipped simplex flattens against the bound, which is bounded Nelder-Mead's accuracy there;
    a fit row's tolerance spans far more of the ranges)."""
    ranged = [u for u in spec if not u.categorical]
    target = {u.name: u.lo + 0.3 * (u.hi - u.lo) for u in ranged}

    def bowl(sample):
        return sum(((sample[u.name] - target[u.name]) / (u.hi - u.lo)) ** 2 for u in ranged)

    start = {u.name: (u.lo + u.hi) / 2 for u in ranged} | {"load_model": "point"}
    best, history = ident.refine(bowl, spec, start, 400)
    assert best["load_model"] == "point" and len(history) <= 401
    for u in ranged:
        assert best[u.name] == pytest.approx(target[u.name], abs=0.02 * (u.hi - u.lo))
    low = {u.name: u.lo - 0.5 * (u.hi - u.lo) for u in ranged}
    best, _ = ident.refine(
        lambda s: sum(((s[u.name] - low[u.name]) / (u.hi - u.lo)) ** 2 for u in ranged),
        spec,
        start,
        400,
    )
    for u in ranged:
        assert best[u.name] == pytest.approx(u.lo, abs=0.03 * (u.hi - u.lo))


@pytest.mark.parametrize(
    "edit,message",
    [
        (("fastener_damping", "range", [-5.0, 1.0e4]), "track.fastener_damping': -5.0 is less"),
        (("zeta", "range", [0.03, 0.01]), "zeta.range': min 0.03 is not below max 0.01"),
        (("load_model", "choices", ["point", "nodal"]), "'nodal' is not one of"),
        (("zeta", "key", "bridge.damping.zta"), "'bridge.damping.zta' is not a config value"),
        (("observer_omega", "range", [0.5, 300.0]), "controller.observer.omega': 0.5 is less"),
    ],
)
def test_bad_identification_input_is_refused_naming_the_key(config, edit, message):
    bad = copy.deepcopy(config)
    name, field, value = edit
    bad["identification"]["unknowns"][name][field] = value
    with pytest.raises(cfg.ConfigError, match=message.replace("(", r"\(")):
        validation.validate(bad)


def test_unknown_parameter_name_is_refused(config):
    bad = copy.deepcopy(config)
    bad["identification"]["identified"]["rail_pad"] = 1.0
    with pytest.raises(cfg.ConfigError, match="identification.identified.rail_pad': not an"):
        validation.validate(bad)
    bad = copy.deepcopy(config)
    bad["identification"]["fit"] = ["bridge_acc80_A", "bridge_acc81_A"]
    with pytest.raises(cfg.ConfigError, match="'bridge_acc81_A' is not a reported id"):
        validation.validate(bad)


def test_uq_design_runs_the_same_sobol_points_in_every_scenario(spec):
    samples = uq.design(spec, 32, seed=1)
    assert samples == uq.design(spec, 32, seed=1)
    by = {}
    for s in samples:
        by.setdefault(uq.scenario_name(s, spec), []).append(s)
    assert sorted(by) == ["point", "spread"] and all(len(v) == 32 for v in by.values())
    strip = [{k: v for k, v in s.items() if k != "load_model"} for s in by["point"]]
    assert strip == [{k: v for k, v in s.items() if k != "load_model"} for s in by["spread"]]
    x = uq.unit_coordinates(pd.DataFrame(by["point"]), spec)
    assert x.min() >= -1 and x.max() <= 1
    # a scrambled Sobol' set of 32 points: each half of every axis holds 16
    assert ((x > 0).sum(axis=0) == 16).all()


def test_indices_per_scenario_match_closed_form(spec):
    """y = sum a_i x_i on x_i uniform on [-1, 1], with a different a in each scenario:
    S1_i = ST_i = a_i^2 / sum a_j^2 per scenario (the load model is a scenario, not an
    index); the held-out error is the log's cubic remainder, the intervals hold the values."""
    names = [u.name for u in uq.ranged(spec)]
    coef = {"point": [0.0, 3.0, 1.0, 0.0, 2.0], "spread": [1.0, 0.0, 0.0, 2.0, 0.0]}
    coef = {k: (v + [0.0, 1.0] * len(names))[: len(names)] for k, v in coef.items()}
    table = pd.DataFrame(uq.design(spec, 128, seed=2))  # 128 runs: 3.6 per term of order 2
    table["scenario"] = [uq.scenario_name(r, spec) for r in table.to_dict("records")]
    x = uq.unit_coordinates(table, spec)
    table["y"] = [x[k] @ coef[sc] + 10.0 for k, sc in enumerate(table["scenario"])]
    table["stable"] = 1
    cfg_s = {"max_order": 2, "bootstrap": 50, "folds": 4}
    idx, models = uq.indices(table, spec, ["y"], cfg_s, seed=0)
    assert set(idx["unknown"]) == set(names)  # no load_model index
    for sc, a in coef.items():
        share = np.array(a) ** 2 / np.sum(np.array(a) ** 2)
        got = idx[idx["scenario"] == sc].set_index("unknown").loc[names]
        # log(10 + sum a x) is not linear: indices of the log within 2 % of the linear ones
        assert got["ST"].to_numpy() == pytest.approx(share, abs=0.02), sc
        assert got["S1"].to_numpy() == pytest.approx(share, abs=0.02), sc
        big = share > 0  # the interval holds every non-zero index; a zero one's stays below 0.01
        assert (got["ST_lo"][big] <= got["ST"][big]).all()
        assert (got["ST"][big] <= got["ST_hi"][big]).all()
        assert (got["ST_hi"][~big] < 0.01).all()
    # fitted to log y: log(10 + a.x) leaves a cubic remainder that order 2 cannot hold
    assert (models["cv_error"] < 5e-3).all() and models["log"].all()


def test_bands_are_the_quantiles_of_each_scenarios_stable_runs():
    values = list(np.arange(101.0))
    samples = pd.DataFrame(
        {"stable": ([1] * 101 + [0]) * 2, "scenario": ["a"] * 102 + ["b"] * 102,
         "x": values + [1e9] + [2 * v for v in values] + [1e9]}
    )  # fmt: skip
    reported = {"x": {"value": 50.0}, "y": {"value": 1.0}}
    band = uq.bands(samples, reported).set_index("scenario")
    assert list(band["id"]) == ["x", "x"]
    assert band.loc["a", ["p05", "p50", "p95"]].tolist() == pytest.approx([5.0, 50.0, 95.0])
    assert band.loc["b", ["p05", "p50", "p95"]].tolist() == pytest.approx([10.0, 100.0, 190.0])
    assert band.loc["a", "inside"] and band.loc["b", "inside"] and band.loc["a", "n_runs"] == 101


@pytest.mark.workflow
def test_config_identified_set_is_what_the_dag_identified(config):
    """The variants A_id / B_id run the config's identified set; it must be the DAG's answer, to
    the optimiser's own resolution (Nelder-Mead's xatol, 1e-3 of each range, twice over): ARPACK
    starts from a random vector, so two extractions differ in the last digits (issue 9)."""
    import subprocess
    import sys

    path = ROOT / "results/identification/identified.yaml"
    run = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", str(path.relative_to(ROOT))],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    found = yaml.safe_load(path.read_text())["identified"]
    ours = config["identification"]["identified"]
    assert set(found) == set(ours)
    assert ident.identified_mismatch(ours, found, config["identification"]["unknowns"]) == []


@pytest.mark.workflow
def test_the_refinement_ran_only_the_models_of_its_objective(config):
    """The fit rows are model A's: the refinement's evaluations hold A's rows and none of B's,
    and its objective's rows are those, while the identified set is still validated on both."""
    out = yaml.safe_load((ROOT / "results/identification/identified.yaml").read_text())
    assert out["objective_models"] == ["A"]
    refined = pd.read_csv(ROOT / "results/identification/refinement.csv")
    reported = set(io.reported_rows(ROOT / "paper/reported.yaml"))
    assert set(refined.columns) & reported == set(out["objective_rows"])
    assert [c for c in refined.columns if c.endswith("_B")] == []
    assert set(config["identification"]["fit"]) < set(out["objective_rows"])
    assert np.isfinite(out["worsening"]) and np.isfinite(out["misfit_default"])


def test_a_config_whose_identified_set_is_not_identifys_stops_the_paper(tmp_path, config):
    """The paper's job checks the set the *_id runs used against rule identify's: a changed
    value (and a changed choice) is refused naming both values, with the block to paste."""
    from maglev_bridge.pipeline.identification import IdentificationMismatch, check_identified

    spec, used = config["identification"]["unknowns"], config["identification"]["identified"]
    found = dict(used, zeta=used["zeta"] + 0.003, load_model="spread")
    path = tmp_path / "identified.yaml"
    path.write_text(yaml.safe_dump({"identified": found}))
    with pytest.raises(IdentificationMismatch) as e:
        check_identified(path, used, spec)
    text = str(e.value)
    assert f"zeta: config {used['zeta']!r}, identify {found['zeta']!r}" in text
    assert "load_model: config 'point', identify 'spread'" in text
    assert "identification:\n  identified:\n" in text and "    load_model: spread\n" in text
    path.write_text(yaml.safe_dump({"identified": dict(used, zeta=used["zeta"] + 1e-5)}))
    check_identified(path, used, spec)  # within the optimiser's resolution: accepted


def test_a_sample_that_shapes_the_modes_runs_on_its_own_basis(config, spec):
    """Damping and fastener dashpots leave the given basis in use (the same object); a
    section property (the girders' Timoshenko share) gets the basis extracted for it: the
    Euler-Bernoulli girder (t = 0) is stiffer, its f1 higher than the given basis's."""
    given = {"freq": np.array([7.003])}  # stands for results/modal/A.npz
    damped = ident.apply(config, {"zeta": 0.03, "fastener_damping": 2e4}, spec)
    assert ident.sample_basis(given, config, damped, "A") is given
    euler = ident.apply(config, {"girder_timoshenko": 0.0}, spec)
    own = ident.sample_basis(given, config, euler, "A")
    assert own is not given and own["freq"][0] > 7.1


def test_one_design_scores_every_source_and_its_best_may_come_from_either(tmp_path, config, spec):
    """The identification's and the UQ's batches are one design: each stable sample gets its
    fit misfit (the UQ's tables carry none) and objective, a refused one inf, and the best is
    found across both sources (here the UQ's, on the paper's values at the config's own set)."""
    from maglev_bridge.pipeline.identification import scored_design

    facts = io.reported_rows(ROOT / "paper/reported.yaml")
    fit = config["identification"]["fit"]
    own = {u.name: ident.get_key(config, u.key) for u in spec}  # prior distance 0
    hit = own | {"stable": 1} | {r: facts[r]["value"] for r in fit}
    off = own | {"stable": 1} | {r: 1.5 * facts[r]["value"] for r in fit}
    refused = own | {"stable": 0}
    tables = {"identification": [(0, off), (1, refused)], "uq": [(0, hit)]}
    designs = {}
    for source, rows in tables.items():
        path = tmp_path / f"{source}.csv"
        frame = pd.DataFrame([{"sample": i} | r for i, r in rows])
        io.save_table(path, frame.assign(misfit=-1.0) if source == "identification" else frame)
        designs[source] = [path]
    design = scored_design(designs, {"stable": 1}, spec, config, facts)
    assert list(design.columns[:2]) == ["source", "sample"] and len(design) == 3
    best = design.loc[design["objective"].idxmin()]
    assert (best["source"], best["sample"], best["misfit"]) == ("uq", 0, 0.0)
    expected = sum((np.log(1.5) / np.log1p(facts[r]["tolerance"]["rel"])) ** 2 for r in fit)
    first = design[design["source"] == "identification"].set_index("sample")
    assert first.loc[0, "misfit"] == pytest.approx(expected, rel=1e-12)  # recomputed, not -1
    assert first.loc[0, "objective"] == pytest.approx(expected, rel=1e-12)
    assert np.isinf(first.loc[1, "misfit"]) and np.isinf(first.loc[1, "objective"])
