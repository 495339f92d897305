"""STNs of stored runs: one per run set and one merged, their metrics, sensitivity and figures.

Trajectories are the runs' best-of-generation chains (:func:`analyses.projection.lineages.read_lineages`:
run set 1's genomes embedded in run set 2's layout, body at the midpoints, so both share one
space). The study's partition gives the networks (written as GraphML and a figure by
:mod:`analyses.stn.render`); the sensitivity gives the metrics under every other partition asked
for, so a reader sees how much of a result is the partition's.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import networkx as nx
import numpy as np

from analyses.projection.lineages import read_lineages
from analyses.projection.pca import fit_pca
from analyses.selection import open_lineage
from analyses.stn.network import Trajectory, hypercube, pca_grid, stn_graph, stn_metrics
from landscape.errors import InputError


@dataclass(frozen=True)
class Partition:
    """``hypercube`` at ``size`` decimals, or ``pca`` with ``size`` cells a side."""

    kind: str
    size: int

    @property
    def label(self) -> str:
        """How the partition is named in tables."""
        return (f"hypercube, {self.size} decimal{'' if self.size == 1 else 's'}" if self.kind == "hypercube"
                else f"PCA grid {self.size}x{self.size}")

    def locate(self, trajectories: Sequence[Trajectory]) -> Any:
        """The function from genomes to location names (a PCA grid is fitted on ``trajectories``)."""
        if self.kind == "hypercube":
            return hypercube(self.size)
        if self.kind == "pca":
            return pca_grid(trajectories, self.size)
        raise InputError(f"partition {self.kind!r}: expected hypercube or pca")


def trajectories_of(stores: Sequence[str], budget: int | None = None,
                    run_set: int | None = None) -> list[Trajectory]:
    """Every run's best-of-generation chain of the stores, grouped by run set.

    With ``budget``, each chain stops at the last generation by which its run had spent at most
    ``budget`` evaluations (every individual stored is one), so that run sets are compared on
    the same budget, as the STN literature compares algorithms.

    Raises:
        InputError: If the budget does not cover a run's first generation.
    """
    chains, _ = read_lineages(list(stores), run_set=run_set)
    out = [Trajectory(c.label, c.group, c.genomes, c.fitness) for c in chains]
    if budget is None:
        return out
    spent: list[np.ndarray] = []  # in the chains' order: store by store, run by run
    for path in stores:
        with open_lineage(path, run_set) as lin:
            for run in lin.evaluated_runs():
                per = lin.individuals(run).groupby("generation").size().sort_index()
                spent.append(per.cumsum().to_numpy())
    cut = []
    for t, used in zip(out, spent, strict=True):
        keep = int(np.searchsorted(used, budget, side="right"))
        if keep == 0:
            raise InputError(f"--budget {budget}: {t.group}, {t.label} spent {used[0]} evaluations on its first "
                             "generation; give at least that")
        cut.append(Trajectory(t.label, t.group, t.genomes[:keep], t.fitness[:keep]))
    return cut


def _groups(trajectories: Sequence[Trajectory]) -> dict[str, list[Trajectory]]:
    out: dict[str, list[Trajectory]] = {}
    for t in trajectories:
        out.setdefault(t.group, []).append(t)
    return out


def networks_of(trajectories: Sequence[Trajectory], partition: Partition) -> dict[str, nx.DiGraph]:
    """One STN per group and, with two groups or more, the merged one (``merged``)."""
    locate = partition.locate(trajectories)
    groups = _groups(trajectories)
    out = {name: stn_graph(ts, locate) for name, ts in groups.items()}
    if len(groups) > 1:
        out["merged"] = stn_graph(trajectories, locate)
    return out


@dataclass(frozen=True)
class StnLayout:
    """Where the figure puts an STN's nodes: each at the mean of its genomes in the PCA plane of every trajectory.

    Attributes:
        pos: Each node's PCA coordinates.
        groups: The groups of its nodes, sorted (one colour each).
        best: The best fitness over the trajectories and the nodes (drawn as red-edged stars).
        explained: The variance share of each principal component.
    """

    pos: dict[str, np.ndarray] = field(repr=False)
    groups: tuple[str, ...]
    best: float
    explained: np.ndarray = field(repr=False)


def stn_layout(g: nx.DiGraph, trajectories: Sequence[Trajectory], partition: Partition) -> StnLayout:
    """The layout of ``g`` (an STN of ``trajectories`` under ``partition``) for :func:`analyses.stn.figure.draw_stn`."""
    every = np.vstack([t.genomes for t in trajectories])
    projection = fit_pca(every)
    locate = partition.locate(trajectories)
    names = locate(every)
    xy = projection.project(every)
    rows: dict[str, list[int]] = {}
    for k, name in enumerate(names):
        rows.setdefault(name, []).append(k)
    pos = {n: xy[rows[n]].mean(axis=0) for n in g}
    groups = tuple(sorted({grp for _, gs in g.nodes(data="groups") for grp in gs}))
    best = max(max(float(t.fitness.max()) for t in trajectories), max(f for _, f in g.nodes(data="fitness")))
    return StnLayout(pos, groups, best, projection.explained)


@dataclass(frozen=True)
class StnStudy:
    """The STNs of some stores under one partition, and their metrics under others.

    Attributes:
        partition: The study's partition (the networks and the figure).
        runs: Trajectories (runs) read.
        best: The study's best fitness, pooled over every run.
        budget: Evaluations each run was cut at (None: whole runs).
        networks: ``{group or "merged": STN}`` under the partition.
        metrics: ``{name: StnMetrics.to_dict()}`` of those networks.
        sensitivity: ``[{"partition": label, name: metrics, ...}]``, one per other partition.
        shown: The network drawn (the merged one, or the only one).
        layout: Its layout.
    """

    partition: Partition
    runs: int
    best: float
    budget: int | None
    networks: dict[str, nx.DiGraph] = field(repr=False, compare=False)
    metrics: dict[str, dict[str, Any]]
    sensitivity: list[dict[str, Any]]
    shown: str
    layout: StnLayout = field(repr=False, compare=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the numbers, as ``summary.json`` holds them."""
        return {"partition": self.partition.label, "runs": self.runs, "best": self.best, "budget": self.budget,
                "networks": self.metrics, "sensitivity": self.sensitivity}


def stn_study(stores: Sequence[str], partition: Partition, sensitivity: Sequence[Partition] = (), *,
              budget: int | None = None, progress: Callable[[int], None] | None = None,
              run_set: int | None = None) -> StnStudy:
    """Each STN of the stores and its metrics, under the partition and the sensitivity's; writes nothing.

    ``budget`` cuts every run at that many evaluations (:func:`trajectories_of`); ``progress`` is
    told of each partition done (1 + ``len(sensitivity)`` in all). ``run_set`` keeps that run
    set's runs only. :mod:`analyses.stn.render` writes the result.
    """
    trajectories = trajectories_of(stores, budget, run_set)
    best = max(float(t.fitness.max()) for t in trajectories)  # the study's best, as the STN scripts pool it
    nets = networks_of(trajectories, partition)
    metrics = {name: stn_metrics(g, best).to_dict() for name, g in nets.items()}
    shown = "merged" if "merged" in nets else next(iter(nets))
    layout = stn_layout(nets[shown], trajectories, partition)
    tick = progress or (lambda n: None)
    tick(1)
    rows = []
    for p in sensitivity:
        rows.append({"partition": p.label, **{n: stn_metrics(g, best).to_dict() for n, g in
                                              networks_of(trajectories, p).items()}})
        tick(1)
    return StnStudy(partition, len(trajectories), best, budget, nets, metrics, rows, shown, layout)
