"""The F-rail on its rail beds against Hetenyi's beam on an elastic foundation: the decay
length that ``track.approach_length`` must reach with ``rail_ends: continuous``
(``structure.bridge.approach_decay_length``)."""

import numpy as np
import pytest

from beams import line_mesh, static_uz
from maglev_bridge.structure.bridge import approach_decay_length, rail_on_bed_beta, rail_section


def test_a_rail_end_s_influence_has_decayed_to_one_percent_at_the_approach_length(config):
    """A 30 m F-rail (default track) on discrete beds at 1.2 m, loaded at its free end on a
    bed: FE deflections (the project's beam element, beds as springs to ground) stay within
    the smeared foundation's exp(-beta x) envelope: beyond approach_decay_length (3.1 m)
    within 1 % of the end's (+50 %: the beds are 1.2 m apart, beta s = 1.8, so the smeared
    shape is only an envelope; its near-end shape is 0.26 off at 0.3 m), and at half of it
    not (the limit is not generous)."""
    track = config["track"]
    dx, spacing = 0.15, track["support_spacing"]
    n_el = round(30.0 / dx)
    mesh = line_mesh(30.0, n_el, rail_section(track))
    x = mesh.nodes[:, 0]
    beds = np.flatnonzero(np.isclose(np.mod(x + 1e-9, spacing), 0.0, atol=1e-6))
    ground = np.arange(len(beds)) + len(x)
    mesh.nodes = np.vstack([mesh.nodes, mesh.nodes[beds] - [0.0, 0.0, 1.0]])
    mesh.fixed = np.vstack([mesh.fixed, np.ones((len(beds), 6), dtype=bool)])
    mesh.springs = np.column_stack([beds, ground])
    mesh.spring_k = np.full(len(beds), track["k_support"])
    w = static_uz(mesh, {0: 1.0})[: len(x)]
    ratio = np.abs(w) / w[0]
    need = approach_decay_length(track)
    assert need == pytest.approx(np.log(100) / rail_on_bed_beta(track))
    assert ratio[x >= need].max() <= 0.015
    assert ratio[x >= need / 2].max() > 0.02
