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
