"""The body's CMA-ES: the reference's arithmetic with the main class's step-size rule and constants."""

import math

import numpy as np
import pytest

from analyses.bypass.maximise import _CMAES, maximise


@pytest.mark.parametrize(("n", "popsize"), [(2, 6), (3, 6), (3, 7), (5, 8), (8, 6), (8, 10)])
def test_the_step_size_constants_are_the_main_classs(n, popsize):
    cma = pytest.importorskip("cma")
    es = _CMAES([0.0] * n, 0.1, popsize=popsize)
    main = cma.CMAEvolutionStrategy(np.zeros(n), 0.1, {"popsize": popsize, "verbose": -9})
    assert es.params.lam == main.popsize
    assert math.isclose(es.params.cs, main.adapt_sigma.cs, rel_tol=1e-12)
    assert math.isclose(es.params.damps, main.adapt_sigma.damps, rel_tol=1e-12)
    assert math.isclose(es.params.cmu, main.sp.cmu, rel_tol=1e-12)


def test_the_step_follows_the_paths_length_not_its_square():
    rng = np.random.default_rng(3)
    es = _CMAES([0.0] * 8, 0.2, popsize=6, randn=lambda _m, _s: float(rng.standard_normal()))
    for _ in range(5):
        sigma, asked = es.sigma, es.ask()
        es.tell(asked, [sum((x - 0.5) ** 2 for x in a) for a in asked])
        p, length = es.params, math.sqrt(sum(x * x for x in es.ps))
        assert es.sigma == pytest.approx(sigma * math.exp(min(1.0, p.cs / p.damps * (length / p.chiN - 1))), rel=1e-12)
        squared = sigma * math.exp(min(1.0, p.cs / p.damps * (sum(x * x for x in es.ps) / 8 - 1) / 2))
        assert es.sigma != pytest.approx(squared, rel=1e-9)


def test_the_same_seed_gives_the_same_bits():
    def run():
        return maximise(lambda xs: -np.sum((xs - 0.4) ** 2, axis=1), np.zeros(8), 0.2, 300, np.random.default_rng(7),
                        popsize=6)

    (b1, w1, u1), (b2, w2, u2) = run(), run()
    assert b1 == b2 and u1 == u2 and np.array_equal(w1, w2)
