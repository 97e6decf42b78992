"""The field's benchmarks as contracts (tests/contracts/*.yaml): each run through the project's
FE basis and coupled loop, every reference quantity within its tolerance."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from maglev_bridge.analysis import contracts
from maglev_bridge.errors import ParameterError

CONTRACTS = sorted((Path(__file__).parents[1] / "contracts").glob("*.yaml"))


@pytest.fixture(scope="module", params=CONTRACTS, ids=[p.stem for p in CONTRACTS])
def measured(request, config):
    c = contracts.load(request.param)
    return c, contracts.run(c, config)


def test_the_contract_span_is_the_euler_bernoulli_beam(measured):
    """The FE span's first mode against pi / (2 L^2) sqrt(E I / m)."""
    c, r = measured
    s = c["structure"]
    f1 = np.pi / (2 * s["span"] ** 2) * np.sqrt(s["E"] * s["I"] / s["mass"])
    assert r["f1"] == pytest.approx(f1, rel=1e-6)


def test_every_reference_quantity_within_its_tolerance(measured):
    c, r = measured
    for name, ref in c["reference"].items():
        assert r[name] == pytest.approx(ref["value"], rel=ref.get("rel"), abs=ref.get("abs")), name


def _write(tmp_path, change):
    c = yaml.safe_load(CONTRACTS[0].read_text())
    change(c)
    path = tmp_path / "contract.yaml"
    path.write_text(yaml.safe_dump(c))
    return path


@pytest.mark.parametrize(
    "change, match",
    [
        (lambda c: c.update(speed=1.0), r"unknown keys \['speed'\]"),
        (lambda c: c.pop("g"), r"missing \['g'\]"),
        (lambda c: c["structure"].update(E=None), r"structure.E: is null"),
        (lambda c: c["vehicle"].update(type="sprung_masses"), r"'sprung_masses' is not one of"),
        (lambda c: c["reference"].update(peak={"value": 1.0, "rel": 0.01}), r"reference.peak"),
        (lambda c: c["reference"]["mass_acc_max"].update(abs=0.1), r"needs value and one of"),
    ],
)
def test_a_bad_contract_is_refused_naming_the_key(tmp_path, change, match):
    with pytest.raises(ParameterError, match=match):
        contracts.load(_write(tmp_path, change))


@pytest.mark.parametrize("k, c, match", [(-1.0, 0.0, "stiffer than 0"), (1.0, -1.0, "negative")])
def test_a_spring_contact_refuses_a_negative_spring_or_dashpot(k, c, match):
    from maglev_bridge.vehicle.contact import SpringContact

    with pytest.raises(ParameterError, match=match):
        SpringContact(k, c, 1.0)


def test_the_spring_contact_rate_is_the_trapezoidal_derivative():
    """d'_1 = 2 (d_1 - d_0) / dt - d'_0 through the observer step, d_hat tracking d: for
    d = t^2 (from d'(0) = 0) the trapezoidal rule is exact, d' = 2 t."""
    from maglev_bridge.vehicle.contact import SpringContact

    dt = 1e-3
    P, Q = SpringContact(1.0, 0.0, 1.0).observer_step(dt)
    x, y0 = np.zeros(2), np.zeros(2)
    for n in range(1, 11):
        y1 = np.array([(n * dt) ** 2, 0.0])
        x = P @ x + Q @ (y0 + y1)
        y0 = y1
    assert x == pytest.approx([(10 * dt) ** 2, 2 * 10 * dt], rel=1e-9)
