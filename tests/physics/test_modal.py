"""Modal extraction: normalisation, completeness, classification and wavelength estimation."""

import numpy as np
import pytest

from maglev_bridge.structure.classify import dominant_wavelength


def test_dominant_wavelength_of_a_sampled_sine():
    x = np.arange(0.6, 24.6 + 1e-9, 0.15)
    w = np.stack([np.sin(2 * np.pi * x / 7.2 + 0.4), 0.3 * np.cos(2 * np.pi * x / 7.2)])
    assert dominant_wavelength(x, w[:, :, None])[0] == pytest.approx(7.2, rel=2e-3)


def test_modes_are_mass_normalised_and_complete(bases, config):
    for basis in bases.values():
        assert basis["modal_mass"] == pytest.approx(1.0, rel=1e-10)
        assert basis["freq"].max() <= config["modal"]["f_max"]
        assert np.all(np.diff(basis["freq"]) >= 0)
    # A holds B's bridge modes plus 2 x (local band) F-rail modes: far more modes
    assert len(bases["A"]["freq"]) > 2 * len(bases["B"]["freq"])


def test_model_b_has_no_local_modes_and_a_has_paired_ones(bases):
    assert np.all(bases["B"]["kind"] == "global")
    local = bases["A"]["freq"][bases["A"]["kind"] == "local"]
    # two identical tracks: every local mode has an up/down-track partner within 1 %
    gaps = np.abs(local[:, None] / local[None, :] - 1) + np.eye(len(local))
    assert gaps.min(axis=1).max() < 0.01


def test_global_modes_of_a_and_b_agree(bases):
    """The F-rail on uz springs adds <0.1 % stiffness: the bridge modes of A and B coincide."""
    fa = bases["A"]["freq"][bases["A"]["kind"] == "global"][:4]
    fb = bases["B"]["freq"][:4]
    assert fa == pytest.approx(fb, rel=1e-2)


def test_basis_does_not_depend_on_damping(config):
    """Rule `modal` reads neither the Rayleigh damping nor the fastener dashpots (a change of
    either must not rerun it): the basis of model A is the same array for array without them."""
    import copy

    from maglev_bridge.structure.bridge import model_basis

    changed_config = copy.deepcopy(config)
    reference = model_basis(config, "A", 80.0, 0.5)
    changed_config["bridge"]["damping"] = {"zeta": 0.05, "f_pair": [1.0, 200.0]}
    changed_config["track"]["fastener_damping"] = 4.0e4
    changed = model_basis(changed_config, "A", 80.0, 0.5)
    assert reference.keys() == changed.keys()
    for key in reference:
        assert np.array_equal(reference[key], changed[key], equal_nan=key == "wavelength"), key
