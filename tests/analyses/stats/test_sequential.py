"""A test's rejection rate over growing looks, simulated: the final look's alone, and any look's."""

import numpy as np
import pytest
from scipy import stats
from statsmodels.stats.nonparametric import rank_compare_2indep

from analyses.stats.sequential import brunner_munzel_p, simulate_looks
from landscape.errors import InputError


def test_the_brunner_munzel_p_is_statsmodels_row_by_row_with_ties():
    rng = np.random.default_rng(1)
    x = np.round(rng.standard_normal((40, 9)), 1)
    y = np.round(rng.standard_normal((40, 12)) + 0.4, 1)
    upper, lower = brunner_munzel_p(x, y, 0.71, "smaller"), brunner_munzel_p(x, y, 0.29, "larger")
    for i in range(40):
        ref = rank_compare_2indep(x[i], y[i]).tost_prob_superior(0.29, 0.71)
        assert upper[i] == pytest.approx(ref.results_smaller.pvalue, rel=1e-12)
        assert lower[i] == pytest.approx(ref.results_larger.pvalue, rel=1e-12)


def test_one_look_rejects_at_the_exact_tests_size_and_more_looks_reject_more():
    one = simulate_looks("mann-whitney", [(8, 8)], draws=4000, seed=3)
    size = _p_at(next(u for u in range(33, 65) if _p_at(u) <= 0.05))  # the exact size: p at the critical U
    assert abs(one.final - size) < 4 * np.sqrt(size * (1 - size) / 4000)
    assert one.final == one.any_look == one.per_look[0]
    many = simulate_looks("mann-whitney", [(4, 4), (6, 6), (8, 8)], draws=4000, seed=3)
    assert many.final == one.final  # the same draws: the final look is the one-look study
    assert many.any_look > many.final and many.any_look >= max(many.per_look)


def _p_at(u: int) -> float:
    """The exact one-sided p at U = u for 8 against 8 (untied)."""
    return float(stats.mannwhitneyu(*_with_u(u), alternative="greater", method="exact").pvalue)


def _with_u(u: int) -> tuple[np.ndarray, np.ndarray]:
    full, rest = divmod(u, 8)
    x = np.array([8 - 0.5 - i * 1e-3 if i < full else (rest - 0.5 if i == full else -1 - i) for i in range(8)])
    return x, np.arange(8, dtype=float)


def test_the_equivalence_tests_hold_their_level_at_the_margins_edge():
    for test in ("tost", "non-superiority"):
        e = simulate_looks(test, [(20, 20)], a12=0.71, draws=3000, seed=1)
        assert e.final <= 0.05 + 3 * np.sqrt(0.05 * 0.95 / 3000)
    power = simulate_looks("tost", [(20, 20)], a12=0.5, draws=3000, seed=1)
    assert 0.3 < power.final < 0.5  # the 0.39-0.41 docs/statistics.md gives


def test_the_same_draws_whatever_the_chunk_and_bad_input_refused():
    a = simulate_looks("tost", [(5, 5), (10, 12)], a12=0.6, draws=300, seed=2, chunk=7)
    assert a == simulate_looks("tost", [(5, 5), (10, 12)], a12=0.6, draws=300, seed=2, chunk=300)
    for kwargs in ({"test": "t"}, {"looks": [(10, 10), (5, 5)]}, {"looks": [(1, 5)]}, {"looks": []},
                   {"alpha": 0.7, "test": "tost"}, {"draws": 0}, {"a12": 1.5}):
        args = {"test": "mann-whitney", "looks": [(5, 5)], **kwargs}
        with pytest.raises(InputError):
            simulate_looks(args.pop("test"), args.pop("looks"), **args)
