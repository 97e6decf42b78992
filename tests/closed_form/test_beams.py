"""Beams against closed forms: frequencies (Timoshenko and Euler-Bernoulli), static deflections,
mesh convergence, and a beam on discrete springs against the elastic-foundation dispersion."""

import numpy as np
import pytest

from beams import (
    I_Y,
    KAPPA,
    A,
    E,
    G,
    euler_cantilever_frequency,
    frequencies,
    line_mesh,
    section,
    static_uz,
    timoshenko_ss_frequency,
)
from maglev_bridge.structure.assembly import Mesh

L = 4.0  # m; L/h = 10, so shear and rotary inertia matter (~10 % on mode 5)


def simply_supported(n_el, **kw):
    mesh = line_mesh(L, n_el, section(**kw))
    mesh.fixed[[0, n_el], 2] = True
    return mesh


def cantilever(n_el, **kw):
    mesh = line_mesh(L, n_el, section(**kw))
    mesh.fixed[0, :] = True
    return mesh


@pytest.mark.parametrize("shear,rotary", [(True, True), (False, False), (False, True)])
def test_simply_supported_first_five_frequencies(shear, rotary):
    f = frequencies(simply_supported(40, shear=shear, rotary=rotary), 5)
    exact = [timoshenko_ss_frequency(n, L, shear, rotary) for n in range(1, 6)]
    # 40 elements resolve mode 5 with 8 elements per half-wave: discretisation error < 0.5 %
    assert f == pytest.approx(exact, rel=5e-3)


def test_shear_deformation_is_really_there():
    """The Timoshenko and Euler answers differ by far more than the tolerance above."""
    tim = frequencies(simply_supported(40), 5)
    eb = frequencies(simply_supported(40, shear=False, rotary=False), 5)
    assert (eb[4] - tim[4]) / eb[4] > 0.10


def test_cantilever_first_five_frequencies_euler():
    f = frequencies(cantilever(40, shear=False, rotary=False), 5)
    exact = [euler_cantilever_frequency(n, L) for n in range(1, 6)]
    assert f == pytest.approx(exact, rel=5e-3)


def test_static_deflections_exact_with_shear():
    """The interdependent-interpolation element is nodally exact for point loads:
    mid-span PL^3/48EI + PL/4kGA, cantilever tip PL^3/3EI + PL/kGA."""
    P, n = -1.0e5, 10
    w = static_uz(simply_supported(n), {n // 2: P})
    mid = P * L**3 / (48 * E * I_Y) + P * L / (4 * KAPPA * G * A)
    assert w[n // 2] == pytest.approx(mid, rel=1e-9)
    w = static_uz(cantilever(n), {n: P})
    tip = P * L**3 / (3 * E * I_Y) + P * L / (KAPPA * G * A)
    assert w[n] == pytest.approx(tip, rel=1e-9)


@pytest.mark.parametrize("shear,rate", [(False, 4.0), (True, 2.0)])
def test_mesh_convergence_rate(shear, rate):
    """Frequency error of mode 3 under mesh halving: h^4 for Hermite cubics with consistent
    mass (Strang & Fix); h^2 once shear enters the interdependent shape functions, whose
    consistent mass is exact only for the static deflection shape."""
    exact = timoshenko_ss_frequency(3, L, shear=shear, rotary=shear)
    n_el = np.array([10, 20, 40])
    err = [
        abs(frequencies(simply_supported(n, shear=shear, rotary=shear), 3)[2] / exact - 1)
        for n in n_el
    ]
    slope = np.polyfit(np.log(1.0 / n_el), np.log(err), 1)[0]
    assert slope == pytest.approx(rate, abs=0.3)


def test_beam_on_discrete_springs_matches_foundation_dispersion():
    """Pinned rail on springs at spacing d << wavelength: w^2 = (k/d + EI kappa^4) / m with
    kappa = n pi / L (Hetenyi, Beams on Elastic Foundation, 1946)."""
    EI, m, length, d = 2.67e6, 270.0, 24.0, 0.24
    k_per_length = 5.0e7  # N/m^2: the default F-rail's 6e7 N/m per 1.2 m
    n_el = 200
    sec = section()
    sec = type(sec)(**{**sec.__dict__, "Iy": EI / E, "mass": m, "rotary_y": 0.0})
    rail = line_mesh(length, n_el, sec)
    x_s = np.arange(d / 2, length, d)
    ground = np.column_stack([x_s, 0 * x_s, 0 * x_s - 0.5])
    nodes = np.vstack([rail.nodes, ground])
    rail_node = np.round(x_s / (length / n_el)).astype(int)  # spring at the nearest node
    mesh = Mesh(
        nodes=nodes,
        beams=rail.beams,
        beam_section=rail.beam_section,
        beam_up=rail.beam_up,
        beam_group=rail.beam_group,
        sections=[sec],
        group_names=["rail"],
        springs=np.column_stack([rail_node, n_el + 1 + np.arange(len(x_s))]),
        spring_k=np.full(len(x_s), k_per_length * d),
    )
    mesh.fixed[: n_el + 1, [0, 1, 3, 5]] = True
    mesh.fixed[n_el + 1 :, :] = True
    mesh.fixed[[0, n_el], 2] = True
    f = frequencies(mesh, 5)
    kappa = np.arange(1, 6) * np.pi / length
    exact = np.sqrt((k_per_length + EI * kappa**4) / m) / (2 * np.pi)
    # discrete springs with d / wavelength <= 0.025 act as a continuous bed to well below 0.5 %
    assert f == pytest.approx(exact, rel=5e-3)
