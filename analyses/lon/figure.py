"""Figures and GraphML of local optima networks.

A network is drawn with a force-directed layout (networkx's spring layout, seeded, so the same
network gives the same picture): node area by in-strength (how often the search arrived there),
colour by fitness (one scale for the networks a study compares), sinks as squares, global sinks
outlined in red, drawn largest first so that no node hides another. Improving edges are solid,
neutral ones dashed, worsening ones (only in the LON) faint.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx
import numpy as np
from matplotlib.axes import Axes

from analyses.lon.metrics import sinks


def write_graphml(graph: nx.DiGraph, out: str | Path) -> Path:
    """The network as GraphML (node fitness, count, size; edge weight), for Gephi, igraph or R."""
    p = Path(out)
    nx.write_graphml(graph, p)
    return p


def draw_network(graph: nx.DiGraph, ax: Axes, *, title: str = "", maximize: bool = True, best: float | None = None,
                 seed: int = 0, limits: tuple[float, float] | None = None) -> Axes:
    """One network (a LON or a CMLON), as the module docstring says, on the axes given.

    Its colour bar is taken from the axes' figure.

    Nodes are drawn largest first, each over the larger ones, and a little transparent, so a small
    optimum beside a large sink (a circle beside a square) is never hidden under it.
    """
    if graph.number_of_nodes() == 0:
        ax.text(0.5, 0.5, "no optima", ha="center", va="center")
        ax.set_axis_off()
        return ax
    pos = nx.spring_layout(graph, seed=seed, weight="weight", k=2.0 / np.sqrt(graph.number_of_nodes()))
    fitness = np.array([graph.nodes[n]["fitness"] for n in graph], dtype=float)
    top = (fitness.max() if maximize else fitness.min()) if best is None else best
    strength = np.array([graph.in_degree(n, weight="weight") for n in graph], dtype=float)
    size = 16 + 150 * strength / strength.max() if strength.max() > 0 else np.full(len(fitness), 40.0)
    kind = {}
    for a, b in graph.edges:
        fa, fb = graph.nodes[a]["fitness"], graph.nodes[b]["fitness"]
        kind[(a, b)] = "neutral" if fa == fb else "improving" if (fb > fa) == maximize else "worsening"
    for label, style, alpha in (("improving", "solid", 0.6), ("neutral", "dashed", 0.6), ("worsening", "solid", 0.15)):
        edges = [e for e, k in kind.items() if k == label]
        if edges:
            nx.draw_networkx_edges(graph, pos, edgelist=edges, ax=ax, style=style, alpha=alpha, arrowsize=8,
                                   width=0.8, node_size=size.tolist())
    bottoms = set(sinks(graph))
    lo, hi = limits if limits is not None else (float(fitness.min()), float(fitness.max()))
    norm = plt.Normalize(lo, hi if hi > lo else lo + 1)
    nodes = list(graph)
    for k in sorted(range(len(nodes)), key=lambda k: (-size[k], k)):  # largest first: small nodes on top
        n = nodes[k]
        sink = n in bottoms
        is_global = sink and graph.nodes[n]["fitness"] == top
        ax.scatter(*pos[n], s=size[k], c=[fitness[k]], cmap="viridis", norm=norm, marker="s" if sink else "o",
                   edgecolors="red" if is_global else "k", linewidths=2.0 if is_global else 0.4, alpha=0.9,
                   zorder=3)
    ax.figure.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=ax,
                       label="fitness" + ("" if limits is None else " (one scale for the study's networks)"))
    marks = [plt.Line2D([], [], marker="o", ls="", mfc="w", mec="k", label="optimum"),
             plt.Line2D([], [], marker="s", ls="", mfc="w", mec="k", label="sink (funnel bottom)"),
             plt.Line2D([], [], marker="s", ls="", mfc="w", mec="red", mew=2, label="global sink")]
    ax.legend(handles=marks, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=3, fontsize=8, frameon=False,
              title="node area: in-strength", title_fontsize=8)  # below the network: it hides no node
    ax.set_title(title or f"{graph.number_of_nodes()} optima, {len(bottoms)} sinks (squares; global in red)",
                 fontsize=10)
    ax.set_axis_off()
    return ax
