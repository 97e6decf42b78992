"""The passage phases (``analysis.passage``) at and beyond their ends: the train entering,
covering and leaving a span, from the nose position."""

import numpy as np
import pytest

from maglev_bridge.analysis.passage import nose_windows, phase_masks, phase_times

SPAN, LENGTH = 25.0, 48.0


def test_windows_tile_the_passage():
    w = nose_windows(SPAN, LENGTH)
    assert w == {"entering": (0.0, SPAN), "covering": (SPAN, LENGTH), "leaving": (LENGTH, 73.0)}


@pytest.mark.parametrize("structure", [75.0, LENGTH, 200.0])
def test_windows_of_a_structure_as_long_as_or_longer_than_the_train(structure):
    """A 48 m train on a 75 m viaduct: it enters over its own length, lies wholly on the
    structure until the nose reaches the far end, then leaves; no window is reversed."""
    w = nose_windows(structure, LENGTH)
    assert w == {
        "entering": (0.0, LENGTH),
        "covering": (LENGTH, structure),
        "leaving": (structure, structure + LENGTH),
    }
    nose = np.linspace(-1.0, structure + LENGTH + 1.0, 20001)
    m = phase_masks(nose, structure, LENGTH)
    inside = (nose > 0) & (nose <= structure + LENGTH)
    assert ((m["entering"].astype(int) + m["covering"] + m["leaving"]) == inside).all()


def test_masks_at_and_beyond_the_ends():
    """A sample belongs to at most one phase; the ends go to the phase they close (nose at 0:
    none; at the span: entering; at L + span: leaving; beyond: none)."""
    nose = np.array([-5.0, 0.0, 1e-9, SPAN, SPAN + 1e-9, LENGTH, LENGTH + SPAN, 80.0])
    m = phase_masks(nose, SPAN, LENGTH)
    assert (m["entering"].astype(int) + m["covering"] + m["leaving"]).max() == 1
    assert m["entering"].tolist() == [False, False, True, True, False, False, False, False]
    assert m["covering"].tolist() == [False, False, False, False, True, True, False, False]
    assert m["leaving"].tolist() == [False, False, False, False, False, False, True, False]


def test_times_from_a_history_that_starts_before_the_span():
    speed, approach = 27.78, 0.5
    t = np.linspace(0.0, 3.0, 3001)
    nose = -approach + speed * t
    times = phase_times(t, nose, SPAN, LENGTH)
    assert times["entering"][0] == pytest.approx(approach / speed, abs=1e-6)
    assert times["leaving"][1] == pytest.approx((approach + LENGTH + SPAN) / speed, abs=1e-6)
    assert times["entering"][1] == times["covering"][0]
