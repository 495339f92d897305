"""Figures and GraphML of local optima networks.

A network is drawn with a force-directed layout (networkx's spring layout, seeded, so the same
network gives the same picture): node area by in-strength (how often the search arrived there),
colour by fitness, sinks as squares, global sinks outlined in red. Improving edges are solid,
neutral ones dashed, worsening ones (only in the LON) faint.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx
import numpy as np

from analyses.lon.metrics import sinks
from analyses.output.figures import save_figure


def write_graphml(graph: nx.DiGraph, out: str | Path) -> Path:
    """The network as GraphML (node fitness, count, size; edge weight), for Gephi, igraph or R."""
    p = Path(out)
    nx.write_graphml(graph, p)
    return p


def plot_network(graph: nx.DiGraph, out: str | Path, *, title: str = "", maximize: bool = True,
                 best: float | None = None, seed: int = 0) -> Path:
    """Draws one network (a LON or a CMLON) as the module docstring says."""
    fig, ax = plt.subplots(figsize=(7, 6))
    if graph.number_of_nodes() == 0:
        ax.text(0.5, 0.5, "no optima", ha="center", va="center")
        ax.set_axis_off()
        return save_figure(fig, out)
    pos = nx.spring_layout(graph, seed=seed, weight="weight")
    fitness = np.array([graph.nodes[n]["fitness"] for n in graph], dtype=float)
    top = (fitness.max() if maximize else fitness.min()) if best is None else best
    strength = np.array([graph.in_degree(n, weight="weight") for n in graph], dtype=float)
    size = 20 + 280 * strength / strength.max() if strength.max() > 0 else np.full(len(fitness), 40.0)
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
    norm = plt.Normalize(float(fitness.min()), float(fitness.max()) if np.ptp(fitness) else float(fitness.min()) + 1)
    nodes = list(graph)
    xy = np.array([pos[n] for n in nodes])
    is_sink = np.array([n in bottoms for n in nodes])
    is_global = np.array([n in bottoms and graph.nodes[n]["fitness"] == top for n in nodes])
    sc = ax.scatter(xy[~is_sink, 0], xy[~is_sink, 1], s=size[~is_sink], c=fitness[~is_sink], cmap="viridis",
                    norm=norm, edgecolors="k", linewidths=0.3, zorder=3)
    ax.scatter(xy[is_sink, 0], xy[is_sink, 1], s=size[is_sink], c=fitness[is_sink], cmap="viridis", norm=norm,
               marker="s", edgecolors=np.where(is_global[is_sink], "red", "k"),
               linewidths=np.where(is_global[is_sink], 2.0, 0.5), zorder=4)
    fig.colorbar(sc, ax=ax, label="fitness")
    marks = [plt.Line2D([], [], marker="o", ls="", mfc="w", mec="k", label="optimum"),
             plt.Line2D([], [], marker="s", ls="", mfc="w", mec="k", label="sink (funnel bottom)"),
             plt.Line2D([], [], marker="s", ls="", mfc="w", mec="red", mew=2, label="global sink")]
    ax.legend(handles=marks, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=3, fontsize=8, frameon=False,
              title="node area: in-strength", title_fontsize=8)  # below the network: it hides no node
    ax.set_title(title or f"{graph.number_of_nodes()} optima, {len(bottoms)} sinks (squares; global in red)",
                 fontsize=10)
    ax.set_axis_off()
    return save_figure(fig, out)
