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
        cfg.validate(bad)


def test_unknown_parameter_name_is_refused(config):
    bad = copy.deepcopy(config)
    bad["identification"]["identified"]["rail_pad"] = 1.0
    with pytest.raises(cfg.ConfigError, match="identification.identified.rail_pad': not an"):
        cfg.validate(bad)
    bad = copy.deepcopy(config)
    bad["identification"]["fit"] = ["bridge_acc80_A", "bridge_acc81_A"]
    with pytest.raises(cfg.ConfigError, match="'bridge_acc81_A' is not a reported id"):
        cfg.validate(bad)


def test_sobol_indices_of_a_linear_model_match_closed_form(spec):
    """y = sum a_i x_i with x_i uniform on [0, 1] (unit co-ordinates): S1_i = ST_i =
    a_i^2 / sum a_j^2; the categorical unknown (two equal bins) enters as a step of height b,
    variance b^2 / 4 against a_i^2 / 12."""
    names = [u.name for u in spec]
    a = dict(zip(names, [0.0, 3.0, 1.0, 0.0, 2.0, 0.0], strict=True))
    b = 1.0  # step between the two load models
    unit, samples = uq.design(spec, 512, seed=1)
    y = unit[:, 1:] @ np.array([a[n] for n in names[1:]]) + b * (unit[:, 0] >= 0.5)
    table = pd.DataFrame(samples).assign(stable=1, y=y)
    idx = uq.indices(table, spec, ["y"], seed=1).set_index("unknown")
    var = {n: a[n] ** 2 / 12 for n in names[1:]} | {names[0]: b**2 / 4}
    total = sum(var.values())
    for n in names:
        assert idx.loc[n, "S1"] == pytest.approx(var[n] / total, abs=0.05), n
        assert idx.loc[n, "ST"] == pytest.approx(var[n] / total, abs=0.05), n


def test_bands_are_the_quantiles_of_the_stable_runs():
    samples = pd.DataFrame({"stable": [1] * 101 + [0], "x": list(np.arange(101.0)) + [1e9]})
    reported = {"x": {"value": 50.0}, "y": {"value": 1.0}}
    band = uq.bands(samples, reported).set_index("id")
    assert list(band.index) == ["x"]
    assert band.loc["x", ["p05", "p50", "p95"]].tolist() == pytest.approx([5.0, 50.0, 95.0])
    assert band.loc["x", "inside"] and band.loc["x", "n_runs"] == 101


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
    for u in ident.unknowns(config["identification"]["unknowns"]):
        if u.categorical:
            assert found[u.name] == ours[u.name], u.name
        else:
            assert found[u.name] == pytest.approx(ours[u.name], abs=2e-3 * (u.hi - u.lo)), u.name
