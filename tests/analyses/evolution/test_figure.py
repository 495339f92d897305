"""Fig. 2's panels: every run named in the legend, the median beneath the runs."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from analyses.evolution.figure import draw_runs


def _curves(runs):
    rows = []
    for run, values in runs.items():
        rows += [{"store": "s.db", "run": run, "seed": 7, "run_set": 2, "generation": g, "best": v, "mean": v / 2}
                 for g, v in enumerate(values)]
    return pd.DataFrame(rows)


def test_a_run_equal_to_the_median_is_drawn_over_it_and_each_run_is_named():
    part = _curves({0: np.arange(5.0), 1: np.arange(5.0) + 1, 2: np.arange(5.0) + 2})  # run 1 is the median
    fig, ax = plt.subplots()
    draw_runs(part, "best", ax, baseline=0.5)
    lines = {line.get_label(): line for line in ax.get_lines()}
    median = lines["median of 3 runs"]
    assert np.array_equal(median.get_ydata(), lines["run 1 (seed 7)"].get_ydata())
    assert all(lines[f"run {r} (seed 7)"].get_zorder() > median.get_zorder() for r in range(3))
    assert median.get_linewidth() > 2 * lines["run 1 (seed 7)"].get_linewidth()  # wider, beneath: both seen
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend[:4] == ["median of 3 runs", "run 0 (seed 7)", "run 1 (seed 7)", "run 2 (seed 7)"]
    plt.close(fig)
