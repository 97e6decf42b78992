"""Study expansion, the irregularity generator and the resonance-speed predictions."""

import copy

import numpy as np
import pytest

from maglev_bridge.analysis.studies import resonance_speeds
from maglev_bridge.interaction import irregularity
from maglev_bridge.pipeline import cases as studies
from maglev_bridge.structure.bridge import build_mesh


def test_expansion_names_variants_and_cases(config):
    variants, cases = studies.expand(config)
    assert {"A", "B", "A_k30", "A_s1.4"} <= set(variants)
    assert cases["A_40"] == {"model": "A", "speed_kmh": 40.0}
    assert cases["B_100_r3"]["irregularity_seed"] == 3
    assert cases["A_k30_100"]["model"] == "A_k30"
    assert cases["A_100_L7.2"]["local_wavelengths"] == [7.2]  # config cases kept
    assert (
        len(
            [
                c
                for c in cases
                if c.startswith(("A_", "B_")) and c.count("_") == 1 and c.split("_")[1].isdigit()
            ]
        )
        == 26
    )  # 13 speeds x 2 models


def test_composite_study_names_its_variants_and_flags_the_physical_range(config):
    """The composite-action study: uz-only beds are the base model itself, the others
    ``A_kl{MN/m}`` with the stiffness as their only track override; rows flag the physical range
    ends inclusively; the reference's case runs too; the mesh of a variant links every bed."""
    spec = config["studies"]["composite_action"]
    variants, cases = studies.expand(config)
    rows = studies.composite_rows(config, "composite_action")
    assert [r["variant"] for r in rows][:3] == ["A", "A_kl3", "A_kl12"]
    assert variants["A_kl144"] == {"base": "A", "track": {"bed_longitudinal_stiffness": 1.44e8}}
    lo, hi = spec["physical_range"]
    flagged = [r["bed_longitudinal_stiffness"] for r in rows if r["physical"]]
    assert min(flagged) == lo and max(flagged) == hi
    assert {"A_kl12_100", "B_100"} <= set(cases)
    sections = studies.variant_sections(config, variants, "A_kl144")
    assert sections["track"]["bed_longitudinal_stiffness"] == 1.44e8
    mesh = build_mesh(studies.merge(config, {"track": sections["track"]}), "A")
    assert len(mesh.links) == len(mesh.springs) == 42  # 21 beds x 2 tracks


def test_spacing_variant_builds_a_consistent_mesh(config):
    variants, _ = studies.expand(config)
    for name in ("A_s0.8", "A_s1", "A_s1.4", "A_s1.6"):
        sections = studies.variant_sections(config, variants, name)
        mesh = build_mesh(config | sections, "A")
        s = sections["track"]["support_spacing"]
        x = mesh.nodes[mesh.springs[:, 0], 0]
        assert np.allclose(np.diff(np.unique(x)), s)  # beds at the new spacing
        assert x.min() == pytest.approx(0.6)
        # the whole number of bays nearest to centring the beds on the 25 m span
        assert x.max() == pytest.approx(0.6 + round(23.8 / s) * s)


def test_spacing_off_the_girder_mesh_is_refused(config):
    with pytest.raises(ValueError, match="support_spacing: 1.3 m"):
        studies.spacing_overrides(1.3, 0.2)


def test_unknown_study_model_is_refused(config):
    from maglev_bridge.pipeline.config import ConfigError
    from maglev_bridge.pipeline.validate import validate

    bad = copy.deepcopy(config)
    bad["studies"]["speed_sweep"]["models"] = ["C"]
    with pytest.raises(
        ConfigError, match="studies.speed_sweep.models.: .C. is not an entry of models"
    ):
        validate(bad)


def test_profile_variance_matches_the_psd(config):
    """Spectral representation: the sample variance over a long record equals the PSD
    integral within the sampling error of ~30 independent 80 m waves (about 10 %)."""
    cfg = dict(config["irregularity"], wavelengths=[1.0, 20.0])
    x = np.arange(0.0, 4000.0, 0.05)
    r = irregularity.magnet_profile(x, cfg, seed=7, magnet_length=1e-9, start=-1e9)
    assert r.std() == pytest.approx(irregularity.rms(cfg), rel=0.05)


def test_profile_is_seeded_and_averaged_over_the_magnet(config):
    cfg = config["irregularity"]
    x = np.arange(0.0, 200.0, 0.01)
    a = irregularity.magnet_profile(x, cfg, 3, 0.8, start=-1e9)
    assert np.array_equal(a, irregularity.magnet_profile(x, cfg, 3, 0.8, start=-1e9))
    assert not np.allclose(a, irregularity.magnet_profile(x, cfg, 4, 0.8, start=-1e9))
    point = irregularity.magnet_profile(x, cfg, 3, 1e-9, start=-1e9)
    box = np.convolve(point, np.ones(80) / 80, mode="same")  # 0.8 m moving average
    core = slice(500, -500)
    assert np.abs(a[core] - box[core]).max() < 2e-3 * np.abs(point).max()


def test_profile_is_zero_before_the_start_and_tapered(config):
    cfg = config["irregularity"]
    x = np.arange(-50.0, 50.0, 0.01)
    r = irregularity.magnet_profile(x, cfg, 1, 0.8, start=-30.0)
    assert np.all(r[x < -30.0] == 0.0)
    assert np.abs(r[(x > -30.0) & (x < -29.0)]).max() < 0.05 * np.abs(r[x > -20.0]).max()


def test_resonance_speeds():
    """v = f lambda / k (eq. 10): f1 = 7 Hz at a 3.2 m pitch gives 80.6 km/h (k = 1)."""
    marks = dict((label, v) for v, label in resonance_speeds(7.0, 3.2, 69.4, 1.2, (40.0, 160.0)))
    assert marks["f1 · pitch/1"] == pytest.approx(80.64)
    assert marks["f_loc · bed/3"] == pytest.approx(99.94, rel=1e-3)
    assert all(40.0 <= v <= 160.0 for v in marks.values())


def test_user_variants_join_the_expansion_and_are_validated(config):
    from maglev_bridge.pipeline.config import ConfigError
    from maglev_bridge.pipeline.validate import validate

    cfg = copy.deepcopy(config)
    cfg["variants"]["A_z3"] = {"base": "A", "bridge": {"damping": {"zeta": 0.03}}}
    cfg["cases"]["A_z3_100"] = {"model": "A_z3", "speed_kmh": 100.0}
    validate(cfg)
    variants, cases = studies.expand(cfg)
    assert studies.variant_sections(cfg, variants, "A_z3")["bridge"]["damping"]["zeta"] == 0.03
    assert cases["A_z3_100"]["model"] == "A_z3"
    cfg["variants"]["A_z3"]["base"] = "C"
    with pytest.raises(ConfigError, match="variants.A_z3.base"):
        validate(cfg)


def test_structure_ratios_flag_what_exceeds_the_tolerance():
    """Viaduct over single span per speed; a change of exactly the tolerance is not beyond it,
    one just past it is; models without a common speed are refused naming both."""
    import pandas as pd

    from maglev_bridge.analysis.studies import structure_ratios

    table = pd.DataFrame(
        {
            "model": ["one", "one", "three", "three"],
            "speed_kmh": [80.0, 100.0, 80.0, 100.0],
            "rail_acc80_max": [0.5, 0.5, 0.375, 0.25],  # ratios 0.75 and 0.5, exact in binary
        }
    )
    r = structure_ratios(table, "three", "one", {"rail_acc80_max": 0.25})
    assert list(r["ratio"]) == pytest.approx([0.75, 0.5])
    assert list(r["beyond"]) == [False, True]
    assert list(r["one"]) == [0.5, 0.5] and list(r["three"]) == [0.375, 0.25]
    with pytest.raises(ValueError, match="models 'three' and 'none' share no speed"):
        structure_ratios(table, "three", "none", {"rail_acc80_max": 0.25})


def test_a_sweep_expands_every_axis_and_shares_the_runs_the_config_makes(config):
    """A sweep of config ``sweeps``: models x parameter values x vehicles x speeds, named
    after the model (the variant at a value the config does not run), the speed and a vehicle
    other than the config's; the parameter reaches the variant's sections, a value the config
    runs is the model itself, and a variant the parameter does not shape shares its basis."""
    cfg = copy.deepcopy(config)
    cfg["sweeps"] = {"grid": {"models": ["A", "B"], "speeds_kmh": [60.0, 100.0],
                              "vehicles": ["changsha", "beijing_s1"],
                              "parameter": {"key": "bridge.damping.zeta",
                                            "values": [0.02, 0.035]}}}  # fmt: skip
    variants, cases = studies.expand(cfg)
    axes = studies.sweep_table_axes(cfg, "grid")
    assert len(axes) == 2 * 2 * 2 * 2
    assert axes["A_100"] == {"model": "A", "speed_kmh": 100.0, "vehicle": "changsha",
                             "bridge.damping.zeta": 0.02}  # fmt: skip
    assert axes["B_zeta0.035_60_beijing_s1"] == {"model": "B", "speed_kmh": 60.0,
                                                 "vehicle": "beijing_s1",
                                                 "bridge.damping.zeta": 0.035}  # fmt: skip
    assert cases["B_zeta0.035_60_beijing_s1"] == {"model": "B_zeta0.035", "speed_kmh": 60.0,
                                                  "vehicle": "beijing_s1"}  # fmt: skip
    assert cases["A_40"] == {"model": "A", "speed_kmh": 40.0}  # the speed sweep's, unchanged
    assert cases["A_60"] == {"model": "A", "speed_kmh": 60.0}  # shared: no vehicle key added
    sections = studies.variant_sections(cfg, variants, "A_zeta0.035")
    assert sections["bridge"]["damping"] == {**config["bridge"]["damping"], "zeta": 0.035}
    assert "A_zeta0.02" not in variants
    assert studies.basis_names(cfg, variants)["A_zeta0.035"] == "A"
    stiff = studies.parameter_variant("A", "track.k_support", 4.5e7)
    assert stiff == ("A_k_support4.5e07", {"base": "A", "track": {"k_support": 4.5e7}})
    assert studies.parameter_variant("B", "bridge.damping.zeta", -0.5)[0] == "B_zetam0.5"


def test_a_sweep_without_vehicles_or_parameter_is_models_by_speeds(config):
    """Without the optional axes: the speed sweep's expansion, cases without a vehicle key."""
    cfg = copy.deepcopy(config) | {"sweeps": {"s": {"models": ["B"], "speeds_kmh": [100.0]}}}
    assert studies.sweep_table_axes(cfg, "s") == {"B_100": {"model": "B", "speed_kmh": 100.0}}
    assert studies.expand(cfg)[1]["B_100"] == {"model": "B", "speed_kmh": 100.0}


def test_a_study_runs_only_its_own_cases_beside_a_sweep(config):
    """A sweep's cases join the case table, never another study's table (the viaduct study
    read the vehicles sweep's A and B runs and failed on them)."""
    cfg = copy.deepcopy(config)
    alone = studies.study_cases(cfg, "viaduct")
    cfg["sweeps"] = {"s": {"models": ["A"], "speeds_kmh": [100.0], "vehicles": ["beijing_s1"]}}
    assert studies.study_cases(cfg, "viaduct") == alone
    assert "A_100_beijing_s1" in studies.expand(cfg)[1]
    assert not any(c.startswith("A_") for c in alone)


def test_a_swept_parameter_is_plotted_against_its_schema_unit():
    """The x axis of a parameter sweep carries the key's unit from the config schema's
    description; a switch (no unit) is its key alone; a key the schema lacks is refused by
    name. The lines of one model and speed run along the parameter, sorted."""
    import pandas as pd

    from maglev_bridge.pipeline.config import key_unit
    from maglev_bridge.report.study_figures import sweep

    assert key_unit("controller.kp") == "A/m"
    assert key_unit("bridge.damping.zeta") == "-"
    assert key_unit("bridge.supports.torsion_restrained") is None
    with pytest.raises(KeyError, match="'bridge.dampng.zeta'.*'dampng'"):
        key_unit("bridge.dampng.zeta")
    key = "bridge.damping.zeta"
    table = pd.DataFrame({"model": ["A"] * 3, "speed_kmh": [100.0] * 3, key: [0.05, 0.02, 0.035],
                          "bridge_defl_max": [1.0, 3.0, 2.0], "force_std": [1.0] * 3,
                          "gap_std": [1.0] * 3, "bridge_acc20_max": [1.0] * 3,
                          "rail_acc20_max": [1.0] * 3})  # fmt: skip
    figure = sweep(table, [key], {key: "-"})
    assert figure["xlabel"] == "bridge.damping.zeta [-]"
    x, y, _, _ = figure["rows"][0]["lines"][0]
    assert x.tolist() == [0.02, 0.035, 0.05] and y.tolist() == pytest.approx([3e3, 2e3, 1e3])
    assert sweep(table, [key])["xlabel"] == key
