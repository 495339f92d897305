import math

import numpy as np
import pytest

from landscape.biped.body import JOINT_RANGES
from landscape.biped.controller import N_WEIGHTS, WEIGHT_NAMES, Controller


def reference_step(w, hidden, touch, angles):
    """The paper's network written out directly, without the controller's folding tricks."""
    sigma = lambda a: 2.0 / (1.0 + np.exp(-a)) - 1.0  # noqa: E731
    lo, hi = np.array(JOINT_RANGES).T
    p = 2.0 * (np.asarray(angles) - lo) / (hi - lo) - 1.0
    x = np.r_[touch, p, 1.0]
    w_in = w[:36].reshape(3, 12)
    new_h = sigma(w_in[:, :9] @ x + w_in[:, 9:] @ hidden)
    w_out = w[36:].reshape(6, 4)
    out = sigma(w_out[:, :3] @ new_h + w_out[:, 3])
    return new_h, lo + (out + 1.0) / 2.0 * (hi - lo)


def test_sixty_named_weights():
    assert N_WEIGHTS == 60 and len(WEIGHT_NAMES) == 60 and len(set(WEIGHT_NAMES)) == 60
    assert WEIGHT_NAMES[:12] == ("T1->H1", "T2->H1", "P1->H1", "P2->H1", "P3->H1", "P4->H1", "P5->H1",
                                 "P6->H1", "B1->H1", "H1->H1", "H2->H1", "H3->H1")
    assert WEIGHT_NAMES[36:40] == ("H1->M1", "H2->M1", "H3->M1", "B2->M1")


def test_matches_reference_network_over_many_steps():
    rng = np.random.default_rng(3)
    w = rng.uniform(-4, 4, 60)
    ctl = Controller(w, JOINT_RANGES)
    hidden = np.zeros(3)
    for _ in range(50):
        touch = rng.choice([-1.0, 1.0], size=2)
        angles = [rng.uniform(lo, hi) for lo, hi in JOINT_RANGES]
        hidden, expected = reference_step(w, hidden, touch, angles)
        got = ctl.act(float(touch[0]), float(touch[1]), angles)
        assert got == pytest.approx(expected.tolist(), abs=1e-12)
        assert ctl.hidden == pytest.approx(hidden.tolist(), abs=1e-12)


def test_outputs_stay_inside_joint_ranges_even_when_saturated():
    ctl = Controller(np.full(60, 50.0), JOINT_RANGES)
    for _ in range(5):
        out = ctl.act(1.0, 1.0, [hi for _, hi in JOINT_RANGES])
        for t, (lo, hi) in zip(out, JOINT_RANGES, strict=True):
            assert lo <= t <= hi


def test_zero_weights_give_range_midpoints_and_reset_clears_state():
    ctl = Controller(np.zeros(60), JOINT_RANGES)
    assert ctl.act(1.0, -1.0, [0.0] * 6) == pytest.approx([0.5 * (lo + hi) for lo, hi in JOINT_RANGES])
    ctl2 = Controller(np.random.default_rng(0).uniform(-4, 4, 60), JOINT_RANGES)
    first = ctl2.act(1.0, 1.0, [0.0] * 6)
    ctl2.act(-1.0, 1.0, [0.1] * 6)
    ctl2.reset()
    assert ctl2.act(1.0, 1.0, [0.0] * 6) == first
    assert math.isfinite(sum(first))


def test_refuses_wrong_weight_count():
    with pytest.raises(ValueError, match="60 weights"):
        Controller(np.zeros(59), JOINT_RANGES)
