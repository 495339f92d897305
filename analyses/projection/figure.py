"""Figures of projections: lineages in the PCA plane, and fitness on a plane through genomes."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle
from matplotlib.transforms import ScaledTranslation

from analyses.output.figures import save_figure
from analyses.output.labels import place_labels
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
    first point is a circle and its last a star, named beside it on the side that faces into the
    panel. ``clouds`` (whole populations, say) are drawn beneath as faint points in the same
    colours, one marker per distinct label (a generation), so where a population spreads and where
    its best goes read off one frame.
    """
    return save_figure(draw_chains(projection, chains, title=title, clouds=clouds), out)


def draw_chains(projection: Projection, chains: Sequence[Chain], *, title: str = "",
                clouds: Sequence[Chain] = ()) -> Figure:
    """The figure of :func:`plot_chains`, not yet saved (constrained layout: title and colour bar fit)."""
    groups = list(dict.fromkeys([c.group for c in chains] + [c.group for c in clouds]))
    text = title or f"PCA of {projection.fitted_on} genomes: circle first, star last"
    fig, axes = plt.subplots(1, len(groups), figsize=(4.8 * len(groups) + 1.2, 4.6 + 0.25 * text.count("\n")),
                             squeeze=False, sharex=True, sharey=True, layout="constrained")
    every = np.concatenate([c.fitness for c in [*chains, *clouds]])
    norm = plt.Normalize(float(np.nanmin(every)), float(np.nanmax(every)))
    markers = {label: _CLOUD_MARKERS[k % len(_CLOUD_MARKERS)]
               for k, label in enumerate(dict.fromkeys(c.label for c in clouds))}
    for ax, group in zip(axes[0], groups, strict=True):
        draw_chains_on(projection, [c for c in chains if c.group == group], ax, norm=norm,
                       clouds=[c for c in clouds if c.group == group], markers=markers)
        ax.set_title(group)
        ax.set_xlabel(f"PC1 ({projection.explained[0]:.0%} of the variance)")
    axes[0][0].set_ylabel(f"PC2 ({projection.explained[1]:.0%})")
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=axes[0].tolist(), label="fitness",
                 shrink=0.9)
    fig.suptitle(text, fontsize=11)
    fig.get_layout_engine().execute(fig)  # the layout final, each run's name where it overlaps nothing
    fig.set_layout_engine("none")
    for ax, group in zip(axes[0], groups, strict=True):
        mine = [c for c in chains if c.group == group]
        place_labels(ax, [tuple(projection.project(c.genomes)[-1]) for c in mine], [c.label for c in mine],
                     fontsize=7, zorder=5, bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none",
                                                 "alpha": 0.7})
    return fig


def draw_chains_on(projection: Projection, chains: Sequence[Chain], ax: Axes, *, norm: Normalize,
                   clouds: Sequence[Chain] = (), markers: Mapping[str, str] | None = None) -> Axes:
    """One panel of :func:`plot_chains` on a given axes: its clouds beneath, its chains over them.

    The runs' names are not drawn here: :func:`analyses.output.labels.place_labels` places them
    once the figure's layout is final.
    """
    markers = markers or {}
    for c in clouds:
        xy = projection.project(c.genomes)
        ax.scatter(xy[:, 0], xy[:, 1], c=c.fitness, cmap="viridis", norm=norm, s=6, alpha=0.35,
                   marker=markers.get(c.label, "o"), linewidths=0, zorder=1)
    for label in dict.fromkeys(c.label for c in clouds):
        ax.scatter([], [], marker=markers.get(label, "o"), color="0.5", s=20, label=label)
    if clouds:
        ax.legend(fontsize=7, loc="best")
    for c in chains:
        xy = projection.project(c.genomes)
        ax.plot(xy[:, 0], xy[:, 1], lw=0.8, alpha=0.6)
        ax.scatter(xy[:, 0], xy[:, 1], c=c.fitness, cmap="viridis", norm=norm, s=10, zorder=3)
        ax.scatter(*xy[0], marker="o", facecolors="none", edgecolors="k", s=50, zorder=4)
        ax.scatter(*xy[-1], marker="*", color="k", s=90, zorder=4)
    ax.grid(True, alpha=0.3)
    return ax


CLIP_PERCENTILE = 98.0
"""The colour scale runs from the 100 - this to this percentile of the plane's fitness (each taken as
the nearest value inward, so a plane of a few dozen cells still puts one spike beyond the scale), so
that one spike does not wash out the rest; the colour bar's arrows say when a value lies beyond."""
OUTSIDE = {"facecolor": "0.93", "edgecolor": "0.7", "hatch": "///", "lw": 0}
"""How grid points outside the genome box (not genomes, so not evaluated) are drawn: grey, hatched."""


def plot_plane(sample: PlaneSample, out: str | Path, *, points: Mapping[str, np.ndarray] | None = None,
               paths: Sequence[Chain] = (), title: str = "", v_label: str = "second axis",
               fitness_label: str = "fitness") -> Path:
    """Fitness on the plane as a heatmap, with genomes marked and paths drawn by their projection.

    The view is the part of the grid inside the genome box (with the marked genomes and paths);
    grid points outside the box within it are grey and hatched, and the legend says so. The colour
    scale is clipped at the percentiles of :data:`CLIP_PERCENTILE`, with an arrow on the colour bar
    when values lie beyond. A path off the plane is drawn where it projects; its largest distance
    from the plane is given in the legend, so a reader knows how far the picture is a shadow.
    """
    view = view_limits(sample, points, paths)
    tall = 0.6 if view is None else (view[3] - view[2]) / max(view[1] - view[0], 1e-12)
    fig, ax = plt.subplots(figsize=(9, float(np.clip(6.4 * tall + 1.9, 3.2, 8.5))), layout="constrained")
    draw_plane_on(sample, ax, points=points, paths=paths, title=title, v_label=v_label, fitness_label=fitness_label)
    return save_figure(fig, out)


def colour_limits(values: np.ndarray, percentile: float = CLIP_PERCENTILE) -> tuple[float, float, str]:
    """The colour scale's ends (the percentiles of the finite values) and the colour bar's ``extend``."""
    finite = np.asarray(values, dtype=float)[np.isfinite(values)]
    if finite.size == 0:
        return 0.0, 1.0, "neither"
    # the nearest values inward, so that on a small grid (20 cells) one spike is still beyond the scale
    lo = float(np.percentile(finite, 100 - percentile, method="higher"))
    hi = float(np.percentile(finite, percentile, method="lower"))
    if hi <= lo:
        lo, hi = float(finite.min()), float(finite.max()) if finite.max() > finite.min() else float(finite.min()) + 1
    below, above = bool(finite.min() < lo), bool(finite.max() > hi)
    return lo, hi, "both" if below and above else "min" if below else "max" if above else "neither"


def draw_plane_on(sample: PlaneSample, ax: Axes, *, points: Mapping[str, np.ndarray] | None = None,
                  paths: Sequence[Chain] = (), title: str = "", v_label: str = "second axis",
                  fitness_label: str = "fitness") -> Axes:
    """The figure of :func:`plot_plane` on a given axes (its colour bar taken from the axes' figure)."""
    fitness = np.asarray(sample.fitness, dtype=float)
    inside = np.isfinite(fitness)
    lo, hi, extend = colour_limits(fitness)
    ax.add_patch(Rectangle((0, 0), 1, 1, transform=ax.transAxes, zorder=0, **OUTSIDE))
    masked = np.ma.masked_invalid(fitness)
    mesh = ax.pcolormesh(sample.xs, sample.ys, masked, shading="nearest", cmap="magma", vmin=lo, vmax=hi, zorder=1)
    if min(inside.any(axis=0).sum(), inside.any(axis=1).sum()) > 2:  # contours of fewer rows would mislead
        ax.contour(sample.xs, sample.ys, masked, levels=8, colors="white", linewidths=0.5, alpha=0.6, zorder=2)
    clipped = "" if extend == "neither" else (f"\ncolours clipped at percentiles {100 - CLIP_PERCENTILE:g} and "
                                              f"{CLIP_PERCENTILE:g} (all: {np.nanmin(fitness):.3g} to "
                                              f"{np.nanmax(fitness):.3g})")
    bar = ax.figure.colorbar(mesh, ax=ax, extend=extend)
    bar.set_label(fitness_label + clipped, fontsize=8)
    for label, genome in (points or {}).items():
        x, y = sample.plane.coordinates(genome)[0]
        ax.scatter(x, y, marker="X", color="cyan", s=80, edgecolors="k", zorder=4)
        ax.annotate(label, (x, y), color="cyan", fontsize=9, xytext=(5, 5), textcoords="offset points", zorder=5,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "black", "ec": "none", "alpha": 0.5})
    for c in paths:
        xy = sample.plane.coordinates(c.genomes)
        off = float(sample.plane.off_plane(c.genomes).max())
        ax.plot(xy[:, 0], xy[:, 1], lw=1.2, label=f"{c.label} (at most {off:.2g} off the plane)", zorder=3)
    view = view_limits(sample, points, paths)
    if view is not None:
        ax.set_xlim(*view[:2])
        ax.set_ylim(*view[2:])
    handles, labels = ax.get_legend_handles_labels()
    if not inside.all():
        handles.append(Patch(**OUTSIDE))
        labels.append("outside the genome box: not genomes, not evaluated")
    if handles:  # under the x label, whatever the axes' height
        below = ax.transAxes + ScaledTranslation(0, -0.42, ax.figure.dpi_scale_trans)
        ax.legend(handles, labels, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, 0), bbox_transform=below,
                  ncol=2, frameon=False)
    ax.set_xlabel(f"from A toward B (gene units; B at {sample.plane.length:.3g})")
    ax.set_ylabel(v_label)
    ax.set_aspect("equal", adjustable="box")
    ax.set_title(title or f"fitness on a plane ({sample.evaluations} evaluations)", fontsize=10)
    return ax


def view_limits(sample: PlaneSample, points: Mapping[str, np.ndarray] | None = None,
                paths: Sequence[Chain] = ()) -> tuple[float, float, float, float] | None:
    """The view ``(x0, x1, y0, y1)``: the cells inside the genome box, the genomes and paths, half a cell around.

    ``None`` when there is nothing to show.
    """
    xs, ys = np.asarray(sample.xs, dtype=float), np.asarray(sample.ys, dtype=float)
    inside = np.isfinite(np.asarray(sample.fitness, dtype=float))
    dx = float(np.diff(xs).min()) if xs.size > 1 else 1.0
    dy = float(np.diff(ys).min()) if ys.size > 1 else 1.0
    marked = [sample.plane.coordinates(g)[0] for g in (points or {}).values()]
    marked += [p for c in paths for p in sample.plane.coordinates(c.genomes)]
    x = [*xs[inside.any(axis=0)], *(float(p[0]) for p in marked)]
    y = [*ys[inside.any(axis=1)], *(float(p[1]) for p in marked)]
    if not x or not y:
        return None
    return min(x) - dx / 2, max(x) + dx / 2, min(y) - dy / 2, max(y) + dy / 2
