"""ECDFs of a measure per group, with their DKW bands, and their figure."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest

from analyses.stats.empirical_cdf import ecdf, ecdfs
from analyses.stats.figure import draw_ecdfs


def test_worked_by_hand():
    e = ecdf([3.0, 1.0, 2.0, 2.0], name="set 1")
    assert e.values == (1.0, 2.0, 3.0) and e.probabilities == (0.25, 0.75, 1.0) and e.n == 4
    assert list(e.at([0.0, 1.0, 1.5, 2.0, 2.9, 3.0, 9.0])) == [0.0, 0.25, 0.25, 0.75, 0.75, 1.0, 1.0]
    assert e.band == pytest.approx(np.sqrt(np.log(2 / 0.05) / 8))


def test_the_band_holds_the_true_curve_about_as_often_as_it_says():
    # DKW is conservative: the true normal CDF leaves the band in at most about 5 % of samples
    grid = np.linspace(-3, 3, 601)
    from scipy import stats
    misses = 0
    for seed in range(200):
        e = ecdf(np.random.default_rng(seed).normal(size=30))
        misses += np.any(np.abs(e.at(grid) - stats.norm.cdf(grid)) > e.band)
    assert misses <= 16


def test_several_groups_and_their_figure():
    groups = ecdfs({"set 1": [1.0, 2.0, 3.0], "set 2": [2.0, 4.0, 6.0, 8.0]})
    assert [g.name for g in groups] == ["set 1", "set 2"] and groups[1].at(5.0) == 0.5
    fig, ax = plt.subplots()
    draw_ecdfs(ax, groups)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["set 1 (n = 3)", "set 2 (n = 4)"]
    assert len(ax.lines) == 2
    plt.close(fig)
