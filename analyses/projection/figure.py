"""Figures of projections: lineages in the PCA plane, and fitness on a plane through genomes."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from analyses.output.figures import save_figure
from analyses.projection.pca import Projection
from analyses.projection.plane import PlaneSample


@dataclass(frozen=True)
class Chain:
    """Genomes in order (a run's best of each generation, a walk), for drawing.

    Attributes:
        label: Its name in the legend.
        group: The panel it is drawn in (a run set, a space).
        genomes: The genomes, in order.
        fitness: Their fitness.
    """

    label: str
    group: str
    genomes: np.ndarray
    fitness: np.ndarray


_CLOUD_MARKERS = "osD^vP<>"


def plot_chains(projection: Projection, chains: Sequence[Chain], out: str | Path, *, title: str = "",
                clouds: Sequence[Chain] = ()) -> Path:
    """Each chain as a line in the PC1-PC2 plane, its points coloured by fitness; one panel per group.

    The colour scale is shared by all panels, so two run sets compare at a glance; each chain's
    first point is a circle and its last a star. ``clouds`` (whole populations, say) are drawn
    beneath as faint points in the same colours, one marker per distinct label (a generation),
    so where a population spreads and where its best goes read off one frame.
    """
    groups = list(dict.fromkeys([c.group for c in chains] + [c.group for c in clouds]))
    fig, axes = plt.subplots(1, len(groups), figsize=(5.5 * len(groups) + 1, 5), squeeze=False, sharex=True,
                             sharey=True)
    text = title or f"PCA of {projection.fitted_on} genomes: circle first, star last"
    fig.subplots_adjust(top=0.86 - 0.05 * text.count("\n"))  # room for every line, clear of the panels' titles
    every = np.concatenate([c.fitness for c in [*chains, *clouds]])
    norm = plt.Normalize(float(np.nanmin(every)), float(np.nanmax(every)))
    markers = {label: _CLOUD_MARKERS[k % len(_CLOUD_MARKERS)]
               for k, label in enumerate(dict.fromkeys(c.label for c in clouds))}
    sc = None
    for ax, group in zip(axes[0], groups, strict=True):
        for c in (c for c in clouds if c.group == group):
            xy = projection.project(c.genomes)
            sc = ax.scatter(xy[:, 0], xy[:, 1], c=c.fitness, cmap="viridis", norm=norm, s=6, alpha=0.35,
                            marker=markers[c.label], linewidths=0, zorder=1)
        for label, marker in markers.items():
            ax.scatter([], [], marker=marker, color="0.5", s=20, label=label)
        if markers:
            ax.legend(fontsize=7, loc="best")
        for c in (c for c in chains if c.group == group):
            xy = projection.project(c.genomes)
            ax.plot(xy[:, 0], xy[:, 1], lw=0.8, alpha=0.6)
            sc = ax.scatter(xy[:, 0], xy[:, 1], c=c.fitness, cmap="viridis", norm=norm, s=10, zorder=3)
            ax.scatter(*xy[0], marker="o", facecolors="none", edgecolors="k", s=50, zorder=4)
            ax.scatter(*xy[-1], marker="*", color="k", s=90, zorder=4)
            ax.annotate(c.label, xy[-1], fontsize=7, xytext=(4, 4), textcoords="offset points")
        ax.set_title(group)
        ax.set_xlabel(f"PC1 ({projection.explained[0]:.0%} of the variance)")
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel(f"PC2 ({projection.explained[1]:.0%})")
    if sc is not None:
        fig.colorbar(sc, ax=axes[0].tolist(), label="fitness")
    fig.suptitle(text)
    return save_figure(fig, out)


def plot_plane(sample: PlaneSample, out: str | Path, *, points: Mapping[str, np.ndarray] | None = None,
               paths: Sequence[Chain] = (), title: str = "", v_label: str = "second axis") -> Path:
    """Fitness on the plane as a heatmap, with genomes marked and paths drawn by their projection.

    Grid points outside the genome box are left blank. A path off the plane is drawn where it
    projects; its largest distance from the plane is given in the legend, so a reader knows how
    far the picture is a shadow.
    """
    fig, ax = plt.subplots(figsize=(9, 6))
    masked = np.ma.masked_invalid(sample.fitness)
    mesh = ax.pcolormesh(sample.xs, sample.ys, masked, shading="nearest", cmap="magma")
    if np.isfinite(sample.fitness).sum() > 3:
        ax.contour(sample.xs, sample.ys, masked, levels=8, colors="white", linewidths=0.5, alpha=0.6)
    fig.colorbar(mesh, ax=ax, label="fitness")
    for label, genome in (points or {}).items():
        x, y = sample.plane.coordinates(genome)[0]
        ax.scatter(x, y, marker="X", color="cyan", s=80, edgecolors="k", zorder=4)
        ax.annotate(label, (x, y), color="cyan", fontsize=9, xytext=(5, 5), textcoords="offset points")
    for c in paths:
        xy = sample.plane.coordinates(c.genomes)
        off = float(sample.plane.off_plane(c.genomes).max())
        ax.plot(xy[:, 0], xy[:, 1], lw=1.2, label=f"{c.label} (at most {off:.2g} off the plane)")
    if paths:
        ax.legend(fontsize=8, loc="upper right")
    ax.set_xlabel(f"from A toward B (gene units; B at {sample.plane.length:.3g})")
    ax.set_ylabel(v_label)
    ax.set_aspect("equal")
    ax.set_title(title or f"fitness on a plane ({sample.evaluations} evaluations)")
    fig.tight_layout()
    return save_figure(fig, out)
