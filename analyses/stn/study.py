"""STNs of stored runs: one per run set and one merged, their metrics, sensitivity and figures.

Trajectories are the runs' best-of-generation chains (:func:`analyses.projection.lineages.read_lineages`:
run set 1's genomes embedded in run set 2's layout, body at the midpoints, so both share one
space). The study's partition gives the networks written (GraphML, figure); the sensitivity
gives the metrics under every other partition asked for, so a reader sees how much of a result
is the partition's.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx
import numpy as np
from matplotlib.axes import Axes

from analyses.lon.figure import write_graphml
from analyses.output.figures import save_figure
from analyses.output.report_folder import ReportFolder
from analyses.projection.lineages import read_lineages
from analyses.projection.pca import fit_pca
from analyses.selection import open_lineage
from analyses.stn.network import Trajectory, for_graphml, hypercube, pca_grid, stn_graph, stn_metrics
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


def plot_stn(g: nx.DiGraph, trajectories: Sequence[Trajectory], partition: Partition, out: Any, *,
             title: str) -> Any:
    """The STN drawn in the PCA plane of every trajectory: each node at the mean of its genomes.

    Colour by group (a node both groups visited is black), starts as triangles, ends as squares,
    best nodes as red-edged stars drawn over every other node; node area by visits.
    """
    every = np.vstack([t.genomes for t in trajectories])
    projection = fit_pca(every)
    locate = partition.locate(trajectories)
    names = locate(every)
    xy = projection.project(every)
    rows: dict[str, list[int]] = {}
    for k, name in enumerate(names):
        rows.setdefault(name, []).append(k)
    pos = {n: xy[rows[n]].mean(axis=0) for n in g}
    groups = sorted({grp for _, gs in g.nodes(data="groups") for grp in gs})
    best = max(max(float(t.fitness.max()) for t in trajectories), max(f for _, f in g.nodes(data="fitness")))
    fig, ax = plt.subplots(figsize=(8, 6.5))
    draw_stn(g, pos, groups, best, projection.explained, ax, title=title)
    return save_figure(fig, out)


def draw_stn(g: nx.DiGraph, pos: dict[Any, np.ndarray], groups: Sequence[str], best: float, explained: np.ndarray,
             ax: Axes, *, title: str) -> Axes:
    """The STN of :func:`plot_stn` on a given axes, its nodes at ``pos`` (their PCA coordinates)."""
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


def stn_study(stores: Sequence[str], folder: ReportFolder | str | Path, partition: Partition,
              sensitivity: Sequence[Partition] = (), *, budget: int | None = None,
              progress: Callable[[int], None] | None = None, run_set: int | None = None) -> dict[str, Any]:
    """Writes each STN (GraphML, figure of the merged one or the only one) and returns the numbers.

    ``budget`` cuts every run at that many evaluations (:func:`trajectories_of`); ``progress`` is
    told of each partition done (1 + ``len(sensitivity)`` in all). ``folder`` given as a path
    is created only once the stores are read, so bad input leaves nothing behind. ``run_set`` keeps
    that run set's runs only.
    """
    trajectories = trajectories_of(stores, budget, run_set)
    if not isinstance(folder, ReportFolder):
        folder = ReportFolder(folder)  # made only once the stores are read: bad input leaves no folder
    best = max(float(t.fitness.max()) for t in trajectories)  # the study's best, as the STN scripts pool it
    nets = networks_of(trajectories, partition)
    summary: dict[str, Any] = {"partition": partition.label, "runs": len(trajectories), "best": best,
                               "budget": budget, "networks": {}}
    for name, g in nets.items():
        tag = name.replace(" ", "-")
        write_graphml(for_graphml(g), folder.file(f"stn-{tag}.graphml"))
        summary["networks"][name] = stn_metrics(g, best).to_dict()
    shown = "merged" if "merged" in nets else next(iter(nets))
    m = summary["networks"][shown]
    plot_stn(nets[shown], trajectories, partition, folder.file("stn.png"),
             title=f"STN ({shown}), {partition.label}: {m['nodes']} locations, {m['shared_nodes']} shared, "
                   f"{m['best_nodes']} best")
    tick = progress or (lambda n: None)
    tick(1)
    summary["sensitivity"] = []
    for p in sensitivity:
        summary["sensitivity"].append({"partition": p.label, **{n: stn_metrics(g, best).to_dict() for n, g in
                                                               networks_of(trajectories, p).items()}})
        tick(1)
    return summary
