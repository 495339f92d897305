"""The figure of an STN: its nodes in the PCA plane of every trajectory, coloured by group.

Colour by group (a node both groups visited is black), starts as triangles, ends as squares,
best nodes as red-edged stars drawn over every other node; node area by visits. The positions
come with the study (:class:`analyses.stn.study.StnLayout`), so drawing computes nothing.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx
import numpy as np
from matplotlib.axes import Axes


def draw_stn(g: nx.DiGraph, pos: dict[Any, np.ndarray], groups: Sequence[str], best: float, explained: np.ndarray,
             ax: Axes, *, title: str) -> Axes:
    """The STN on a given axes (see the module docstring), its nodes at ``pos`` (their PCA coordinates)."""
    colours = {grp: matplotlib.colors.to_hex(plt.cm.tab10(i % 10)) for i, grp in enumerate(groups)}
    nx.draw_networkx_edges(g, pos, ax=ax, alpha=0.25, arrowsize=6, width=0.6)
    for n, d in g.nodes(data=True):
        colour = "k" if len(d["groups"]) > 1 else colours[next(iter(d["groups"]))]
        marker = "*" if d["fitness"] == best else "^" if d["start"] else "s" if d["end"] else "o"
        ax.scatter(*pos[n], s=(260 if marker == "*" else 8 + 6 * min(d["visits"], 20)), c=colour, marker=marker,
                   edgecolors="red" if marker == "*" else "none", linewidths=1.5 if marker == "*" else 0,
                   zorder=6 if marker == "*" else 3, alpha=1.0 if marker == "*" else 0.75)  # the best over all
    for grp in groups:
        ax.scatter([], [], c=colours[grp], label=grp)
    ax.scatter([], [], c="k", label="shared")
    for m, lab in (("^", "start"), ("s", "end"), ("*", "best")):
        ax.scatter([], [], c="0.6", marker=m, label=lab)
    ax.legend(fontsize=8, loc="best")
    ax.set_xlabel(f"PC1 ({explained[0]:.0%})")
    ax.set_ylabel(f"PC2 ({explained[1]:.0%})" if len(explained) > 1 else "PC2 (none)")
    ax.set_title(title, fontsize=10)
    return ax
