"""Fig. 2 of the paper for any stores: best and mean fitness per generation, one line per run.

A grid with one column per run set and two rows: (top) the best fitness of each run's
population per generation, (bottom) its mean fitness, as in the paper's Fig. 2 a-d. A thick line
gives the median over runs (up to the last generation every run has reached), and a dashed line
the run set's fall-only baseline.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from analyses.output.figures import save_figure
from analyses.output.groups import RunSetGroup, group_of
from analyses.output.tables import group_order
from evolve.lineage import Lineage

_MORPHOLOGY = {1: "fixed morphology", 2: "variable morphology", 3: "fixed blocks", 4: "variable blocks"}


def evolution_curves(lineages: Sequence[Lineage]) -> pd.DataFrame:
    """Best, mean and median per generation of every run: columns store, run, run_set, generation, ..."""
    frames = []
    for lin in lineages:
        runs = lin.runs()
        for row in runs.itertuples():
            if row.generations_completed < 0:
                continue
            df = lin.generation_stats(row.run)
            df.insert(0, "run_set", lin.group(row.run))
            df.insert(0, "run", row.run)
            df.insert(0, "store", str(lin.path))
            frames.append(df)
    if not frames:
        return pd.DataFrame(columns=["store", "run", "run_set", "generation", "best", "mean", "median"])
    return pd.concat(frames, ignore_index=True)


def plot_evolution(curves: pd.DataFrame, out: str | Path, *, baselines: dict[int | str, float] | None = None) -> Path:
    """Draws Fig. 2 for the curves of :func:`evolution_curves` and saves it (PNG or SVG by suffix).

    Args:
        curves: Per-generation statistics of every run.
        out: The figure's path.
        baselines: Fall-only baseline per run set, drawn dashed.

    Returns:
        The path written.
    """
    sets = sorted((x.item() if hasattr(x, "item") else x for x in curves["run_set"].unique()), key=group_order)
    fig, axes = plt.subplots(2, len(sets), figsize=(4.2 * len(sets), 6.4), sharex=True, sharey="row", squeeze=False)
    for j, s in enumerate(sets):
        part = curves[curves["run_set"] == s]
        groups = list(part.groupby(["store", "run"]))
        for i, (col, label) in enumerate((("best", "best fitness (ul)"), ("mean", "mean fitness (ul)"))):
            ax = axes[i][j]
            for _, g in groups:
                ax.plot(g["generation"], g[col], lw=0.8, alpha=0.6)
            by_gen = part.groupby("generation")[col]
            med = by_gen.median()[by_gen.count() == len(groups)]  # only where every run has got to
            name = "the run" if len(groups) == 1 else f"median of {len(groups)} runs"
            ax.plot(med.index, med.values, color="black", lw=2.2, label=name)
            if baselines and s in baselines:
                ax.axhline(baselines[s], color="grey", ls="--", lw=1, label=f"fall baseline {baselines[s]:.2f}")
            ax.grid(alpha=0.3)
            if j == 0:
                ax.set_ylabel(label)
            if i == 0:
                group = group_of(s)
                ax.set_title(f"{group.name}: {_MORPHOLOGY.get(group.number, '')}" if isinstance(group, RunSetGroup)
                             else group.name)
            else:
                ax.set_xlabel("generation")
            ax.legend(loc="upper left", fontsize=8, frameon=False)
    fig.tight_layout()
    return save_figure(fig, out)
