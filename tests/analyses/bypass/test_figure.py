"""The pair profile: a path equal to the straight line still shows it; barriers named; equal aspect; units."""

from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from analyses.bypass.detector import Barrier, Detection
from analyses.bypass.figure import draw_detection


def test_equal_paths_stay_visible_and_the_legend_gives_barriers():
    line = np.linspace(np.zeros(4), np.r_[3.0, 0.0, 0.0, 0.0], 21)
    fitness = np.r_[5.0, np.full(19, 1.0), 4.0]
    bent = line.copy()
    bent[10, 1] = 0.03  # a tiny detour off the line
    paths = {"frozen": SimpleNamespace(points=line.copy(), fitness=fitness.copy()),  # what the figure reads
             "free": SimpleNamespace(points=bent, fitness=fitness.copy())}
    d = Detection("no bypass (barrier in both)", 5.0, 4.0, Barrier(3.0, 3.5, 1.0), (3.0,), (3.0,), 3.0, 3.0, 0.0,
                  0.1, 10, paths, (line, fitness))
    fig, (left, right) = plt.subplots(1, 2)
    draw_detection(d, left, right, unit="ul")
    drawn = {line.get_label().split(":")[0]: line for line in left.get_lines()}
    straight, frozen = drawn["straight line"], drawn["best frozen path"]
    assert straight.get_zorder() > frozen.get_zorder() and straight.get_linewidth() < frozen.get_linewidth()
    texts = [t.get_text() for t in left.get_legend().get_texts()]
    assert "straight line: barrier 3 (lowest 1), the same as the best frozen path" in texts
    assert left.get_ylabel() == "fitness (ul)"
    assert right.get_aspect() == 1.0  # PC2 drawn to PC1's scale: the detour looks as small as it is
    plt.close(fig)


def test_a_curve_that_pools_more_seeds_at_one_budget_says_so_in_its_title():
    from analyses.bypass.figure import plot_power
    from analyses.bypass.power import PowerPoint

    def point(budget, seeds):
        return PowerPoint("follow", budget, seeds, 0.5, (0.3, 0.7), 0.0, (0.0, 0.1), {"ridge": 0.5}, budget, budget)

    fig, ax = plt.subplots()
    plot_power([point(5000, 20), point(20000, 60)], ax)  # collected-j: 20 seeds at 5,000 a detection, 60 at 20,000
    assert ax.get_title() == "bypass detectors' power over 20-60 seeds a point"
    ax.clear()
    plot_power([point(5000, 20), point(20000, 20)], ax)
    assert ax.get_title() == "bypass detectors' power over 20 seeds"
    plt.close(fig)
