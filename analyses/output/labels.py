"""Labels beside points that overlap neither each other, nor the other points, nor the axes' edges.

adjustText would do this, but it is not a dependency: for the few labels a figure of ours carries
(the settings of a bench, the runs of a PCA) a greedy search is enough. Each label, in turn, tries
offsets around its point (the four diagonals, then the sides, at growing distances) and keeps the
first whose box, measured by the figure's renderer, is inside the axes and clear of every label
already placed and of every other point. Call it once the figure's layout is final (after
``tight_layout``): boxes are measured in the figure's pixels.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.text import Annotation

DIRECTIONS = (45, 135, -45, -135, 0, 180, 90, -90)
"""Angles tried around a point, degrees: the diagonals first (a label there leaves the point clear)."""
DISTANCES = (5.0, 10.0, 16.0, 23.0, 31.0)
"""Distances from the point tried, points (1/72 inch)."""


def place_labels(ax: Axes, xy: Sequence[tuple[float, float]], labels: Sequence[str], *,
                 colors: Sequence[Any] | None = None, fontsize: float = 8, point_radius: float = 4.0,
                 **text: Any) -> list[Annotation]:
    """Annotates each point with its label where it overlaps nothing (see the module docstring).

    Args:
        ax: The axes, its limits and layout final.
        xy: The points, in data coordinates.
        labels: One label a point.
        colors: One colour a label (default black).
        fontsize: The labels' size.
        point_radius: Half the side of the box kept clear around each point, points.
        text: More keywords for each annotation (``bbox``, ``zorder``...).

    Returns:
        The annotations, in the points' order. A label that finds no clear place keeps the first
        place tried that is inside the axes (or the very first).
    """
    from matplotlib.transforms import Bbox

    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    pixels = ax.transData.transform(list(xy)) if len(xy) else []
    r = point_radius * fig.dpi / 72
    points = [Bbox.from_bounds(px - r, py - r, 2 * r, 2 * r) for px, py in pixels]
    placed: list[Bbox] = []
    out: list[Annotation] = []
    for i, (label, at) in enumerate(zip(labels, xy, strict=True)):
        color = "black" if colors is None else colors[i]
        fallback: tuple[float, float, str, str] | None = None
        chosen = None
        for distance in DISTANCES:
            for angle in DIRECTIONS:
                dx, dy = distance * math.cos(math.radians(angle)), distance * math.sin(math.radians(angle))
                ha = "left" if dx > 0.5 else "right" if dx < -0.5 else "center"
                va = "bottom" if dy > 0.5 else "top" if dy < -0.5 else "center"
                t = ax.annotate(label, at, xytext=(dx, dy), textcoords="offset points", ha=ha, va=va,
                                fontsize=fontsize, color=color, **text)
                box = t.get_window_extent(renderer)
                t.remove()
                inside = frame.containsx(box.x0) and frame.containsx(box.x1) and \
                    frame.containsy(box.y0) and frame.containsy(box.y1)
                if inside and fallback is None:
                    fallback = (dx, dy, ha, va)
                if inside and not any(box.overlaps(b) for b in placed) and \
                        not any(box.overlaps(b) for j, b in enumerate(points) if j != i):
                    chosen = (dx, dy, ha, va)
                    break
            if chosen is not None:
                break
        dx, dy, ha, va = chosen or fallback or (4.0, 4.0, "left", "bottom")
        t = ax.annotate(label, at, xytext=(dx, dy), textcoords="offset points", ha=ha, va=va, fontsize=fontsize,
                        color=color, **text)
        placed.append(t.get_window_extent(renderer))
        out.append(t)
    return out
