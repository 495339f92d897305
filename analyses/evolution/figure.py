"""Fig. 2 of the paper for any stores: best and mean fitness per generation, one line per run.

A grid with one column per run set and two rows: (top) the best fitness of each run's
population per generation, (bottom) its mean fitness, as in the paper's Fig. 2 a-d. Each run is a
coloured line named in the legend (run and seed); the median over runs (up to the last generation
every run has reached) is a wide pale band beneath them, so a run equal to it still shows; a dashed
line gives the run set's fall-only baseline.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from analyses.output.figures import save_figure
from analyses.output.groups import RunSetGroup, group_of
from analyses.output.tables import group_order
from evolve.lineage import Lineage

_MORPHOLOGY = {1: "fixed morphology", 2: "variable morphology", 3: "fixed blocks", 4: "variable blocks"}


def evolution_curves(lineages: Sequence[Lineage]) -> pd.DataFrame:
    """Best, mean and median per generation of every run: columns store, run, seed, run_set, generation, ..."""
    frames = []
    for lin in lineages:
        runs = lin.runs()
        for row in runs.itertuples():
            if row.generations_completed < 0:
                continue
            df = lin.generation_stats(row.run)
            df.insert(0, "run_set", lin.group(row.run))
            df.insert(0, "seed", row.seed)
            df.insert(0, "run", row.run)
            df.insert(0, "store", str(lin.path))
            frames.append(df)
    if not frames:
        return pd.DataFrame(columns=["store", "run", "seed", "run_set", "generation", "best", "mean", "median"])
    return pd.concat(frames, ignore_index=True)


_MEDIAN = {"color": "black", "lw": 6.0, "alpha": 0.22, "solid_capstyle": "butt", "zorder": 1}
"""The median as a wide pale band beneath the runs, so a run equal to it stays visible on top."""
MAX_RUN_LABELS = 10
"""Runs named one by one in the legend up to this many; beyond, one entry says how many lines there are."""


def run_label(store: str, run: int, seed: int | None, *, with_store: bool) -> str:
    """A run's name in a legend: its run number and seed (and its store's name if a group spans stores)."""
    text = f"run {run}" + ("" if seed is None or pd.isna(seed) else f" (seed {int(seed)})")
    return f"{Path(store).name} {text}" if with_store else text


def draw_runs(part: pd.DataFrame, column: str, ax: Axes, *, baseline: float | None = None,
              legend: bool = True) -> Axes:
    """One panel of Fig. 2: each run of one group as a coloured line, their median beneath as a pale band.

    Args:
        part: The rows of :func:`evolution_curves` of one group.
        column: ``best`` or ``mean``.
        ax: Where to draw.
        baseline: The group's fall-only baseline, drawn dashed.
        legend: Whether to name the runs (in the lower right, which rising curves leave empty).
    """
    runs = list(part.groupby(["store", "run"]))
    with_store = part["store"].nunique() > 1
    by_gen = part.groupby("generation")[column]
    med = by_gen.median()[by_gen.count() == len(runs)]  # only where every run has got to
    name = "the run" if len(runs) == 1 else f"median of {len(runs)} runs"
    ax.plot(med.index, med.values, label=name, **_MEDIAN)
    named = len(runs) <= MAX_RUN_LABELS
    for k, ((store, run), g) in enumerate(runs):
        seed = g["seed"].iloc[0] if "seed" in g else None
        label = run_label(str(store), int(run), seed, with_store=with_store) if named else \
            (f"{len(runs)} runs, one line each" if k == 0 else None)
        ax.plot(g["generation"], g[column], lw=1.0, color=f"C{k % 10}", zorder=2, label=label)
    if baseline is not None:
        ax.axhline(baseline, color="grey", ls="--", lw=1, zorder=1, label=f"fall baseline {baseline:.2f}")
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(loc="lower right", fontsize=7, frameon=True, framealpha=0.8, ncol=2 if len(runs) > 5 else 1)
    return ax


def plot_evolution(curves: pd.DataFrame, out: str | Path, *, baselines: dict[int | str, float] | None = None) -> Path:
    """Draws Fig. 2 for the curves of :func:`evolution_curves` and saves it (PNG or SVG by suffix).

    Args:
        curves: Per-generation statistics of every run.
        out: The figure's path.
        baselines: Fall-only baseline per run set, drawn dashed.

    Returns:
        The path written.
    """
    return save_figure(draw_evolution(curves, baselines=baselines), out)


def draw_evolution(curves: pd.DataFrame, *, baselines: dict[int | str, float] | None = None) -> Figure:
    """The figure of :func:`plot_evolution`, not yet saved: a column a group, best above and mean below."""
    sets = sorted((x.item() if hasattr(x, "item") else x for x in curves["run_set"].unique()), key=group_order)
    fig, axes = plt.subplots(2, len(sets), figsize=(4.2 * len(sets), 6.4), sharex=True, sharey="row", squeeze=False)
    for j, s in enumerate(sets):
        part = curves[curves["run_set"] == s]
        for i, (col, label) in enumerate((("best", "best fitness (ul)"), ("mean", "mean fitness (ul)"))):
            ax = draw_runs(part, col, axes[i][j], baseline=(baselines or {}).get(s), legend=i == 0)
            if j == 0:
                ax.set_ylabel(label)
            if i == 0:
                group = group_of(s)
                ax.set_title(f"{group.name}: {_MORPHOLOGY.get(group.number, '')}" if isinstance(group, RunSetGroup)
                             else group.name)
            else:
                ax.set_xlabel("generation")
    fig.tight_layout()
    return fig
