"""The bridge mesh builder and the config validation."""

import copy

import numpy as np
import pytest

from conftest import REPORTED
from maglev_bridge.pipeline import config as cfg
from maglev_bridge.pipeline import validate as validation
from maglev_bridge.structure.assembly import assemble
from maglev_bridge.structure.bridge import build_mesh


@pytest.mark.parametrize("model", ["A", "B"])
def test_element_counts_match_the_paper(config, model):
    """Fig. 5: the element counts of models A and B (paper/reported.yaml)."""
    count = build_mesh(config, model).element_counts()["total"]
    assert count == REPORTED[f"elements_{model}"]["value"]


def test_model_b_carries_the_track_mass_as_dead_load(config):
    """Both models carry the same total mass (derivations §3.3): B lumps the F-rail on the
    girders."""
    totals = []
    for model in "AB":
        mesh = build_mesh(config, model)
        _, M = assemble(mesh)
        ez = np.zeros(mesh.n_dof)
        ez[2::6] = 1.0
        totals.append(ez @ M @ ez)
    rail_length = 24.0  # the F-rail over 0.6-24.6 m: 20 bays of 1.2 m
    rail_short = 2 * config["track"]["m_track"] * (25.0 - rail_length)
    assert totals[1] - totals[0] == pytest.approx(rail_short, rel=1e-9)


def test_misplaced_diaphragm_is_refused(config):
    bad = copy.deepcopy(config)
    bad["structures"]["twin_box_25"]["diaphragm_x"] = [0.0, 5.1]
    with pytest.raises(ValueError, match="diaphragm at x = 5.1"):
        build_mesh(bad, "B")


@pytest.mark.parametrize(
    "path,value,expected",
    [
        (
            ("structures", "twin_box_25", "spans", 0),
            -25.0,
            "'structures.twin_box_25.spans.0': -25.0 is less than the minimum of 5",
        ),
        (("track", "k_support"), "6e7", "config key 'track.k_support': '6e7' is not of type"),
        (("bridge", "girder", "mass"), 1.0e9, "allowed range [500, 50000]"),
    ],
)
def test_bad_config_names_the_key(config, path, value, expected):
    bad = copy.deepcopy(config)
    node = bad
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(cfg.ConfigError) as err:
        validation.validate(bad)
    assert expected in str(err.value)


def test_missing_and_unknown_keys_are_named(config):
    bad = copy.deepcopy(config)
    del bad["modal"]["f_max"]
    bad["track"]["k_suport"] = 1.0
    with pytest.raises(cfg.ConfigError) as err:
        validation.validate(bad)
    assert "config key 'modal.f_max' is missing" in str(err.value)
    assert "k_suport" in str(err.value)


def continuous_track(config, approach=12.0):
    """The config with a continuous F-rail running ``approach`` [m] on beyond its end beds."""
    track = config["track"] | {"rail_ends": "continuous", "approach_length": approach}
    return config | {"track": track}


def test_continuous_rail_runs_on_over_rigid_approach_beds(config):
    """rail_ends continuous: the F-rail extends ``approach_length`` beyond both ends of rail_x
    at the same 0.15 m mesh, on beds every 1.2 m; beds off the span sit on fixed ground."""
    mesh = build_mesh(continuous_track(config, 6.0), "A")
    x_r = mesh.nodes[mesh.node_sets["rail_0"], 0]
    assert (x_r[0], x_r[-1]) == pytest.approx((-5.4, 30.6))
    counts = mesh.element_counts()
    assert counts["rail"] == 2 * 240 and counts["spring"] == 2 * 31
    ground = mesh.node_sets["ground"]
    assert len(ground) == 10 and mesh.fixed[ground].all()
    below = mesh.springs[:, 1]
    x_bed = mesh.nodes[mesh.springs[:, 0], 0]
    off_span = (x_bed < 0) | (x_bed > 25.0)
    assert np.isin(below[off_span], ground).all() and not np.isin(below[~off_span], ground).any()


def test_uniform_load_on_the_approach_rail_settles_by_q_s_over_k(config):
    """Far from its end and from the span, a uniformly loaded rail on equal beds deflects at
    every bed by q s / k (each bed carries q s): the approach beds are rigidly grounded."""
    from maglev_bridge.structure.static import uniform_line_load

    continuous = continuous_track(config, 12.0)
    track = continuous["track"]
    mesh = build_mesh(continuous, "A")
    q = 2.0e4  # N/m
    x_bed = -5.4  # 6 m from the rail's free end at -11.4 and 5.4 m from the girder end
    w = uniform_line_load(mesh, "rail_0", q, x_bed)["rail_0"]
    expected = q * track["support_spacing"] / track["k_support"]
    assert w == pytest.approx(expected, rel=1e-3)
