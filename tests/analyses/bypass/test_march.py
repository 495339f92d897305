"""The follow search's march (:mod:`analyses.bypass.march`) on small landscapes whose answer is known."""

import numpy as np

from analyses.bypass.follow import FollowSettings
from analyses.bypass.march import Follow, steady
from analyses.bypass.path import Path, remeasure
from evolve import Evaluator
from landscape.synthetic import BypassShape, bypass_family_peaks, bypass_family_problem


def _straight(ev, a, b):
    pivots = a + np.linspace(0, 1, 5)[:, None] * (b - a)
    pivots[-1] = b
    return remeasure(ev, Path("frozen", pivots, np.empty((0, a.size)), np.empty(0), 0, 0, 0), 9)


def test_a_bodys_neighbourhood_redraws_a_chaotic_fitness_and_not_a_smooth_one():
    for white, moved in ((0.0, False), (0.5, True)):
        p = bypass_family_problem(16, 2, kind="ridge", seed=0, shape=BypassShape(peak_width=0.3, white=white))
        a, b = bypass_family_peaks(p)
        with Evaluator(p) as ev:
            c = Follow(ev, _straight(ev, a, b), 1000, FollowSettings())
            body = c.at(0.5)[c.morph]
            (value,) = c.bodies(0.5)(body[None, :])
            mean = steady(c, 0.5, body, float(value), 4, np.random.default_rng(0))
        assert bool(abs(mean - value) > 0.05) is moved and steady(c, 0.5, body, 1.0, 0, None) == 1.0

