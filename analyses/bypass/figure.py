"""The bypass detector's figure: fitness along the paths, and the paths in a PCA plane."""

from __future__ import annotations

from pathlib import Path as FilePath

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from analyses.bypass.detector import Detection
from analyses.output.figures import save_figure
from analyses.projection.pca import fit_pca


def plot_detection(detection: Detection, out: str | FilePath, *, title: str = "") -> FilePath:
    """Fitness along the straight, best frozen and best free paths, and the paths in a PCA plane.

    Left: fitness against the share of each path's length. Right: the three paths in the PCA
    plane of all their points, A and B marked.

    Args:
        detection: The detector's answer (its straight profile and best path of each space).
        out: The figure's path (PNG or SVG).
        title: Overrides the title (the verdict and the median barriers).
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    curves = [("straight", detection.line[0], detection.line[1], "grey")]
    for space, color in (("frozen", "tab:blue"), ("free", "tab:red")):
        if space in detection.paths:
            p = detection.paths[space]
            curves.append((f"best {space} path", p.points, p.fitness, color))
    for label, points, fitness, color in curves:
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        left.plot(s / s[-1], fitness, color=color, label=f"{label} (lowest {np.min(fitness):.3g})")
    left.axhline(min(detection.fitness_a, detection.fitness_b), color="k", ls=":", lw=1, label="lower endpoint")
    left.set_xlabel("share of the path's length, A to B")
    left.set_ylabel("fitness")
    left.legend(fontsize=8)
    left.grid(True, alpha=0.3)
    every = np.vstack([c[1] for c in curves])
    proj = fit_pca(every) if len(np.unique(every, axis=0)) > 2 else None
    if proj is not None:
        for label, points, _, color in curves:
            xy = proj.project(points)
            right.plot(xy[:, 0], xy[:, 1], color=color, label=label, marker=".", ms=3)
        for name, g in (("A", curves[0][1][0]), ("B", curves[0][1][-1])):
            x, y = proj.project(g)[0]
            right.scatter(x, y, marker="X", s=90, color="k", zorder=4)
            right.annotate(name, (x, y), xytext=(5, 5), textcoords="offset points")
        right.set_xlabel(f"PC1 ({proj.explained[0]:.0%})")
        right.set_ylabel(f"PC2 ({proj.explained[1]:.0%})")
        right.legend(fontsize=8)
        right.grid(True, alpha=0.3)
    fig.suptitle(title or f"{detection.verdict}: median barrier frozen {detection.frozen_median:.3g}, free "
                 f"{detection.free_median:.3g} (spread {detection.spread:.3g}, tolerance {detection.tolerance:.3g})")
    fig.tight_layout()
    return save_figure(fig, out)
