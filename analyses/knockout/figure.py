"""Fig. 5 of the paper for any knockout: centre-of-mass paths seen from above, north up.

The parent in light grey, the child in dark grey and the child with its morphology undone in
black, as in the paper, with their fitnesses in the legend. Each is drawn in its own dash pattern,
so paths that coincide (a child whose morphology undone is its parent, say) stay visible, and the
legend says which path another one repeats exactly. The widest path is drawn first and the
endpoints over every line, the first path's largest, so an endpoint shared by two paths shows both;
the legend sits below the axes, where it hides no path.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from analyses.output.figures import save_figure

_STYLES = {"parent": ("0.72", 3.2, "-"), "child": ("0.38", 2.0, "--"), "child, morphology undone": ("black", 1.4, ":"),
           "child, control undone": ("tab:blue", 1.2, "-.")}


def plot_paths(paths: Sequence[tuple[str, np.ndarray, float]], out: str | Path, *, title: str = "") -> Path:
    """Draws the paths (east on x, north on y, ul) and saves the figure (PNG or SVG by suffix).

    Args:
        paths: ``(label, trajectory, fitness)``; a trajectory is ``(steps + 1, 3)`` (east, north, up).
        out: The figure's path.
        title: A title.

    Returns:
        The path written.
    """
    return save_figure(draw_paths(paths, title=title), out)


def draw_paths(paths: Sequence[tuple[str, np.ndarray, float]], *, title: str = "") -> Figure:
    """The figure of :func:`plot_paths`, not yet saved."""
    fig, ax = plt.subplots(figsize=(5.2, 6.8))
    draw_paths_on(paths, ax, title=title)
    fig.tight_layout()
    return fig


def draw_paths_on(paths: Sequence[tuple[str, np.ndarray, float]], ax: Axes, *, title: str = "") -> Axes:
    """The paths on a given axes, widest first, the legend below the axes (it can hide no endpoint)."""
    drawn: list[tuple[str, np.ndarray]] = []
    for k, (label, traj, fitness) in enumerate(paths):
        color, width, dashes = _STYLES.get(label, (None, 1.2, "-"))
        t = np.asarray(traj)
        same = next((other for other, u in drawn if u.shape == t.shape and np.array_equal(u, t)), None)
        text = f"{label}: {fitness:.2f} ul" + ("" if same is None else f" (the same path as the {same})")
        ax.plot(t[:, 0], t[:, 1], color=color, lw=width, ls=dashes, label=text, zorder=2 + k)
        drawn.append((label, t))
    for k, (label, traj, _) in enumerate(paths):  # endpoints above every line, the earlier ones larger
        color = _STYLES.get(label, (None,))[0]
        ax.plot(traj[-1, 0], traj[-1, 1], "o", color=color, ms=7.5 - 1.5 * min(k, 3), mec="white", mew=0.6,
                zorder=10 + k)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east (ul)")
    ax.set_ylabel("north (ul)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=8, frameon=False)
    if title:
        ax.set_title(title, fontsize=9)
    return ax
