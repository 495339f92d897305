"""The replication report's figures, each drawn on the axes it is given (the caller composes and saves).

* :func:`draw_curves`: the paper's Fig. 2 for a set, the median best fitness over generations with
  the interquartile band over runs beneath, and every run on top, named by seed;
* :func:`draw_means`: the paper's Fig. 4, the population's mean fitness over generations: each
  run's mean a generation, then the median of those run means over a set's runs with their
  interquartile band, the sets compared on one axes;
* :func:`draw_body_distances`: how far each final best's and final population's body is from the
  default body, per body locus, as a share of the locus's range.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from analyses.replication.collect import ArchivedRun

if TYPE_CHECKING:
    from matplotlib.axes import Axes

SET_COLOURS = {"1": "tab:blue", "2": "tab:orange", "3": "tab:green", "4": "tab:red", "1t": "tab:purple"}
"""One colour a set, the same in every figure."""


def colour(label: str) -> str:
    """The set's colour (grey for a set without one)."""
    return SET_COLOURS.get(label, "tab:gray")


def draw_curves(ax: Axes, runs: Sequence[ArchivedRun], label: str, *, title: str | None = None) -> None:
    """Median and interquartile band of the best fitness per generation over a set's runs, each run on top.

    The band and the median (a wide pale line) lie beneath the runs, so a run equal to the median
    (the one run of a set of one, say) is drawn over it and stays visible; the legend names the
    runs by seed, each in its own dash pattern (one entry for all of them beyond four).
    """
    curves = np.array([r.best_curve for r in runs], dtype=float)
    generations = np.arange(curves.shape[1])
    q1, median, q3 = np.quantile(curves, [0.25, 0.5, 0.75], axis=0)
    if len(runs) > 1:  # one run has no band to draw
        ax.fill_between(generations, q1, q3, color=colour(label), alpha=0.2, lw=0, zorder=1,
                        label="interquartile band")
    ax.plot(generations, median, color="black", lw=5.0, alpha=0.25, solid_capstyle="butt", zorder=2,
            label=f"median of {len(runs)} runs" if len(runs) > 1 else "median (the one run)")
    seeds = [r.seed for r in runs]
    for k, c in enumerate(curves):
        text = (f"seed {seeds[k]}" if len(runs) <= 4 else
                f"each run (seeds {', '.join(map(str, seeds[:3]))}, ...)" if k == 0 else None)
        ax.plot(generations, c, color=colour(label), alpha=0.9 if len(runs) <= 4 else 0.5, lw=0.9, zorder=3,
                ls=("-", "--", "-.", ":")[k] if len(runs) <= 4 else "-", label=text)
    ax.set_xlabel("generation")
    ax.set_ylabel("best fitness (ul)")
    ax.set_title(title or f"set {label}")
    ax.grid(alpha=0.3)
    # below the axes: once runs plateau, no corner of the plot is free of curves
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize=8, frameon=False)


def draw_means(ax: Axes, runs_by_set: dict[str, Sequence[ArchivedRun]], *, title: str) -> None:
    """Median over runs (and interquartile band) of the population's mean fitness per generation, one line a set."""
    for label, runs in runs_by_set.items():
        curves = np.array([r.mean_curve for r in runs], dtype=float)
        generations = np.arange(curves.shape[1])
        q1, median, q3 = np.quantile(curves, [0.25, 0.5, 0.75], axis=0)
        if len(runs) > 1:
            ax.fill_between(generations, q1, q3, color=colour(label), alpha=0.2, lw=0)
        ax.plot(generations, median, color=colour(label), lw=1.6,
                label=f"set {label}: median of {len(runs)} run means" if len(runs) > 1 else
                f"set {label}: the one run's mean")
    ax.set_xlabel("generation")
    ax.set_ylabel("population mean fitness (ul):\nmedian over runs")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)  # mean fitness rises from near 0: the lower right stays empty


def draw_body_distances(ax: Axes, runs: Sequence[ArchivedRun], names: Sequence[str], label: str) -> None:
    """Each body locus's distance from the default body, as a share of its range, for a variable-body set.

    A gene of 0 is the middle of the range (the fixed body of sets 1 and 3), so ``|gene| / 2`` is
    the distance as a share of the range; 0.5 is a range's end. Final populations are drawn as
    boxes, the final bests as dots.
    """
    n = len(names)
    pops = [np.concatenate([np.abs(r.population_body_genes[:, j]) / 2 for r in runs]) for j in range(n)]
    ax.boxplot(pops, positions=np.arange(n), widths=0.5, showfliers=False,
               boxprops={"color": "0.5"}, medianprops={"color": "0.3"}, whiskerprops={"color": "0.5"},
               capprops={"color": "0.5"})
    rng = np.random.default_rng(0)
    for j in range(n):
        best = np.array([abs(r.body_genes[j]) / 2 for r in runs])
        ax.scatter(j + rng.uniform(-0.12, 0.12, best.size), best, color=colour(label), s=18, zorder=3,
                   label="final bests" if j == 0 else None)
    ax.plot([], [], color="0.5", label="final populations, runs pooled (boxes)")
    ax.set_xticks(np.arange(n), [x.replace("_", " ") for x in names], rotation=20, ha="right", fontsize=8)
    ax.set_ylim(0, 0.6)  # nothing lies beyond 0.5 (a range's end): the legend goes above it
    ax.axhline(0.5, color="0.7", ls=":", lw=1)
    ax.set_yticks(np.arange(0, 0.51, 0.1))
    ax.set_ylabel("distance from the default body\n(share of the locus's range)")
    ax.set_title(f"set {label}: bodies at the end of evolution")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(loc="upper center", fontsize=8, ncol=2, frameon=False)
