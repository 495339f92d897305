"""Search trajectory networks (Ochoa, Malan & Blum 2021) from the runs' best-of-generation chains.

A run's trajectory is its best genome of every generation. Genome space is partitioned into
locations, and the STN has one node per location any trajectory visited and one edge per
move between consecutive different locations, weighted by how often a trajectory made it. Two
partitions:

- ``hypercube``: coordinates rounded to ``precision`` decimals (the node name as in
  :func:`analyses.lon.identity.node_name`);
- ``pca``: a grid of ``cells`` x ``cells`` over the PC1-PC2 plane of a PCA fitted on every
  trajectory's genomes (so two run sets of different layouts, embedded in one, share it).

A node carries the best fitness seen there, the groups (run sets) whose trajectories visited it,
its visits, and whether it started or ended a trajectory. Best nodes are the nodes at (or above)
the best fitness: a known optimum, or as the STN scripts do, the best over every trajectory of
the study, so a run set that never reached it has no best node. Fitness is maximised.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import networkx as nx
import numpy as np

from analyses.lon.identity import check_precision, node_name
from analyses.projection.pca import fit_pca
from landscape.errors import InputError


@dataclass(frozen=True)
class Trajectory:
    """One run's path: its genomes in order, their fitness, its group (run set)."""

    label: str
    group: str
    genomes: np.ndarray
    fitness: np.ndarray


def hypercube(precision: int) -> Callable[[np.ndarray], list[str]]:
    """Locations by rounding every coordinate to ``precision`` decimals."""
    check_precision(precision)
    return lambda genomes: [node_name(g, precision) for g in genomes]


def pca_grid(trajectories: Sequence[Trajectory], cells: int) -> Callable[[np.ndarray], list[str]]:
    """Locations as cells of a ``cells`` x ``cells`` grid over the PCA plane of every trajectory.

    Raises:
        InputError: For fewer than 2 cells a side.
    """
    if cells < 2:
        raise InputError(f"a PCA grid of {cells} cells a side: expected at least 2")
    every = np.vstack([t.genomes for t in trajectories])
    projection = fit_pca(every)
    xy = projection.project(every)
    low, high = xy.min(axis=0), xy.max(axis=0)
    span = np.where(high > low, high - low, 1.0)

    def locate(genomes: np.ndarray) -> list[str]:
        ij = np.clip(((projection.project(genomes) - low) / span * cells).astype(int), 0, cells - 1)
        return [f"{i},{j}" for i, j in ij]

    return locate


def stn_graph(trajectories: Sequence[Trajectory], locate: Callable[[np.ndarray], list[str]]) -> nx.DiGraph:
    """The STN of the trajectories under a partition (see the module docstring)."""
    g = nx.DiGraph(trajectories=len(trajectories))
    for t in trajectories:
        names = locate(t.genomes)
        for k, (name, f) in enumerate(zip(names, t.fitness, strict=True)):
            if name not in g:
                g.add_node(name, fitness=float(f), groups=set(), visits=0, start=False, end=False)
            node = g.nodes[name]
            node["fitness"] = max(node["fitness"], float(f))
            node["groups"].add(t.group)
            node["visits"] += 1
            node["start"] |= k == 0
            node["end"] |= k == len(names) - 1
        for a, b in itertools.pairwise(names):
            if a != b:
                g.add_edge(a, b, weight=g.edges[a, b]["weight"] + 1 if g.has_edge(a, b) else 1)
    return g


@dataclass(frozen=True)
class StnMetrics:
    """The STN literature's metrics of one network.

    Attributes:
        nodes: Locations visited.
        edges: Distinct moves between locations.
        best_nodes: Nodes at the best fitness (0 when the network never reached it).
        end_nodes: Nodes where a trajectory ended (all of them: the STN scripts count only those
            that are neither a start nor a best node).
        components: Weakly connected components.
        best_strength: In-strength (summed incoming weights) of the best nodes over the number
            of trajectories, as the STN scripts give it (it can exceed 1).
        mean_path_length: Mean shortest-path length in moves from start nodes to best nodes,
            over the (start, best) pairs that have a path (None when none has).
        mean_weighted_path_length: The same with each move weighted by how often it was made
            (igraph's ``distances`` with the weights, which the STN scripts report).
        paths: How many (start, best) pairs have a path.
        shared_nodes: Nodes visited by more than one group (0 for one group).
        shared_share: Their share of the nodes.
        best: The best fitness.
    """

    nodes: int
    edges: int
    best_nodes: int
    end_nodes: int
    components: int
    best_strength: float
    mean_path_length: float | None
    mean_weighted_path_length: float | None
    paths: int
    shared_nodes: int
    shared_share: float
    best: float

    def to_dict(self) -> dict[str, object]:
        """JSON-ready."""
        return asdict(self)


def stn_metrics(g: nx.DiGraph, best: float | None = None) -> StnMetrics:
    """Every metric of :class:`StnMetrics` for one STN (single or merged).

    Args:
        g: The STN.
        best: The best fitness (a known optimum, or the best of the whole study); the network's
            own best by default.
    """
    if g.number_of_nodes() == 0:
        raise InputError("an STN without nodes: no trajectory to analyse")
    top = max(f for _, f in g.nodes(data="fitness")) if best is None else float(best)
    bests = [n for n, f in g.nodes(data="fitness") if f >= top]
    starts = [n for n, s in g.nodes(data="start") if s]
    best_in = sum(g.in_degree(n, weight="weight") for n in bests)
    hops, weighted = [], []
    for s in starts:
        reach = nx.single_source_shortest_path_length(g, s)
        cost = nx.single_source_dijkstra_path_length(g, s, weight="weight")
        hops += [reach[b] for b in bests if b in reach]
        weighted += [cost[b] for b in bests if b in cost]
    shared = sum(len(groups) > 1 for _, groups in g.nodes(data="groups"))
    return StnMetrics(
        nodes=g.number_of_nodes(), edges=g.number_of_edges(), best_nodes=len(bests),
        end_nodes=sum(bool(e) for _, e in g.nodes(data="end")), components=nx.number_weakly_connected_components(g),
        best_strength=best_in / max(1, int(g.graph.get("trajectories", 1))),
        mean_path_length=float(np.mean(hops)) if hops else None,
        mean_weighted_path_length=float(np.mean(weighted)) if weighted else None, paths=len(hops),
        shared_nodes=shared, shared_share=shared / g.number_of_nodes(), best=float(top))


def for_graphml(g: nx.DiGraph) -> nx.DiGraph:
    """A copy GraphML can hold: the set of groups as one comma-separated string."""
    h = g.copy()
    for _, data in h.nodes(data=True):
        data["groups"] = ",".join(sorted(data["groups"]))
    return h
