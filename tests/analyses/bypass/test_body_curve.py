"""The body's curve along a frozen path, on small members of the bypass family whose answer is known."""

import numpy as np
import pytest

from analyses.bypass.body_curve import CurveSettings, body_curve
from analyses.bypass.detector import barrier
from analyses.bypass.maximise import maximise
from analyses.bypass.path import Path, remeasure
from evolve import Evaluator
from landscape.errors import InputError
from landscape.synthetic import BypassShape, bypass_family_peaks, bypass_family_problem

SMALL = {"n_control": 16, "n_morphology": 2, "shape": BypassShape(peak_width=0.3)}  # peaks as far apart, in widths


def _straight(ev, a, b):
    pivots = a + np.linspace(0, 1, 5)[:, None] * (b - a)
    pivots[-1] = b  # exactly B, not a + (b - a)
    return remeasure(ev, Path("frozen", pivots, np.empty((0, a.size)), np.empty(0), 0, 0, 0), 9)


@pytest.mark.parametrize("seed", range(4))
def test_the_curve_finds_the_body_ridge_and_keeps_the_controller(seed):
    p = bypass_family_problem(kind="ridge", seed=seed, **SMALL)
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        free = remeasure(ev, body_curve(ev, base, tolerance=0.07, budget=1500, seed=seed), 9)
    assert barrier(base.fitness).below_lower > 0.9  # the straight segment falls into the gulf
    assert barrier(free.fitness).below_lower < 0.5  # the body's curve climbs over it
    ctrl = p.layout.control_loci
    t = (free.pivots[:, ctrl] - a[ctrl]) / (b[ctrl] - a[ctrl])  # every pivot's controller on the straight line
    assert np.allclose(t, t[:, :1], atol=1e-9) and np.all(np.diff(t[:, 0]) > 0)
    assert np.array_equal(free.pivots[0], a) and np.array_equal(free.pivots[-1], b)
    i = p.function.detour_locus
    assert np.max(np.abs(free.pivots[:, i] - a[i])) > 1.0  # it moved the detour locus half its range and more


@pytest.mark.parametrize("kind", ["none", "control"])
def test_without_a_body_ridge_the_frozen_path_comes_back(kind):
    p = bypass_family_problem(kind=kind, seed=1, **SMALL)
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        free = body_curve(ev, base, tolerance=0.07, budget=1500, seed=1)
    assert free.space == "free" and free.pivots is base.pivots and 0 < free.evaluations <= 1500


def test_the_same_bits_for_a_seed_whatever_numpys_global_state():
    p = bypass_family_problem(kind="ridge", seed=2, **SMALL)
    a, b = bypass_family_peaks(p)
    runs = []
    for state in (0, 12345):
        np.random.seed(state)
        with Evaluator(p) as ev:
            runs.append(body_curve(ev, _straight(ev, a, b), tolerance=0.07, budget=800, seed=5))
    assert np.array_equal(runs[0].points, runs[1].points) and np.array_equal(runs[0].fitness, runs[1].fitness)


def test_maximise_climbs_a_bowl_in_one_and_in_three_dimensions():
    rng = np.random.default_rng(0)
    for top in (np.array([0.3]), np.array([0.3, -0.5, 0.1])):
        best, where, used = maximise(lambda xs, t=top: -np.sum((xs - t) ** 2, axis=1), np.zeros(top.size), 0.3, 400,
                                     rng)
        assert used <= 400 and np.allclose(where, top, atol=1e-2) and best > -1e-3


def test_bad_settings_are_one_line():
    with pytest.raises(InputError, match="power of 2"):
        CurveSettings(sobol=100)
    with pytest.raises(InputError, match="step_min"):
        CurveSettings(step=0.5, step_max=0.1)
