"""Node identity by basin: optima joined when the segment between them has no barrier beyond a tolerance.

Rounding (:mod:`analyses.lon.identity`) makes two optima one node only when their genes agree to
a precision. In 60 dimensions runs almost never meet that way, so each run is its own funnel and
the funnel count is the run count. Disconnectivity graphs of energy landscapes (Becker & Karplus
1997; Wales, Miller & Walsh 1998; the pele library) group minima by the barriers between them
instead: at a given level, two minima share a basin when a path joins them that stays below that
level. Here, at one level set by a tolerance:

1. Optima are first named by rounding at ``precision`` decimals (optima equal at that precision
   are one node already, represented by the first genome seen).
2. Each node is tested against its ``neighbours`` nearest nodes by genome distance (Euclidean, a
   KD tree), so at most ``neighbours`` pairs a node are tested and the cost grows linearly with
   the number of optima, not with its square.
3. A pair's straight segment is evaluated at ``points`` evenly spaced interior points. Its barrier
   is how far the segment falls below its lower endpoint, ``max(0, min(f_a, f_b) - min f(t))``
   when maximising (the bypass detector's ``below_lower``; mirrored when minimising). The pair
   is joined when the barrier is at most ``tolerance * |f_lower|``, the fitness of the lower
   (worse) endpoint: a barrier is judged against the height it must be climbed back from. An
   optimum of fitness 0 therefore joins only over a segment without any dip.
4. Basins are the connected components of the joined pairs (single linkage, as a
   disconnectivity graph's basins at a level are); each is named by the rounded name of its
   fittest optimum, so an optimum that joined nothing keeps its rounded name.

Both ways of erring are stated: a straight segment misses a barrier-free path that curves, so
optima a better path would join may stay apart; and a dip narrower than the spacing of the
points can fall between them, so a fine barrier may be missed. The segment points are evaluated
through :class:`evolve.Evaluator` (cached, exact on any executor) and counted in the cost.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import networkx as nx
import numpy as np
from scipy.spatial import cKDTree

from analyses.lon.identity import check_precision, node_name, used_optima
from analyses.lon.sample import LonSample
from evolve.cache import MEMORY, EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem

MAX_NEIGHBOURS = 100  # each costs `points` evaluations an optimum
MAX_POINTS = 1000


@dataclass(frozen=True)
class BasinSettings:
    """What counts as no barrier, and how hard it is looked for.

    Attributes:
        tolerance: The barrier allowed, as a share of the lower endpoint's |fitness| (0 to 1).
        neighbours: Nearest optima each optimum is tested against.
        points: Interior points evaluated on each segment.
    """

    tolerance: float = 0.05
    neighbours: int = 5
    points: int = 9

    def __post_init__(self) -> None:
        if isinstance(self.tolerance, bool) or not (np.isfinite(self.tolerance) and 0 <= self.tolerance <= 1):
            raise InputError(f"a basin tolerance of {self.tolerance!r}: expected a share of the lower optimum's "
                             "fitness from 0 to 1")
        for name, value, top in (("neighbours", self.neighbours, MAX_NEIGHBOURS), ("points", self.points, MAX_POINTS)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 1 <= value <= top:
                raise InputError(f"basin {name} {value!r}: expected a whole number from 1 to {top}")


@dataclass(frozen=True)
class Basins:
    """The basin identity of one sample, and what it cost.

    Attributes:
        precision: Decimals of the rounded names it starts from.
        settings: Tolerance, neighbours, points.
        maximize: Whether higher fitness is better.
        basin: Each rounded node tested -> its basin's name.
        nodes: Rounded nodes tested.
        basins: Basins they form.
        pairs: Segments evaluated.
        joined: Segments within the tolerance.
        evaluations: Segment points evaluated (``pairs * points``).
        simulated: Of those, the ones the cache lacked.
    """

    precision: int
    settings: BasinSettings
    maximize: bool
    basin: dict[str, str] = field(repr=False)
    nodes: int
    basins: int
    pairs: int
    joined: int
    evaluations: int
    simulated: int

    def names(self, sample: LonSample) -> list[list[str]]:
        """Each optimum's node, run by run: its basin, or its rounded name if it was not tested."""
        out = []
        for run in sample.runs:
            rounded = [node_name(g, self.precision) for g in run.optima]
            out.append([self.basin.get(n, n) for n in rounded])
        return out

    def to_dict(self) -> dict[str, Any]:
        """The settings and the cost, JSON-ready (without the map)."""
        return {"precision": self.precision, "tolerance": self.settings.tolerance,
                "neighbours": self.settings.neighbours, "points": self.settings.points, "nodes": self.nodes,
                "basins": self.basins, "pairs": self.pairs, "joined": self.joined,
                "evaluations": self.evaluations, "simulated": self.simulated}


def barrier(ends: tuple[float, float], profile: np.ndarray, *, maximize: bool = True) -> float:
    """How far a segment's interior ``profile`` falls below (above, minimising) its worse endpoint."""
    if maximize:
        return max(0.0, min(ends) - float(np.min(profile)))
    return max(0.0, float(np.max(profile)) - max(ends))


def neighbour_pairs(genomes: np.ndarray, k: int) -> list[tuple[int, int]]:
    """The pairs ``(i, j)``, ``i < j``, where one is among the other's ``k`` nearest, sorted."""
    m = len(genomes)
    if m < 2:
        return []
    _, near = cKDTree(genomes).query(genomes, k=min(k + 1, m))
    pairs = {(min(i, int(j)), max(i, int(j))) for i, row in enumerate(np.atleast_2d(near)) for j in row
             if int(j) != i}
    return sorted(pairs)


def basin_identity(problem: Problem, sample: LonSample, settings: BasinSettings | None = None, *, precision: int,
                   maximize: bool = True, rejected: bool = False, where: Where | None = None,
                   cache: EvaluationCache | str = MEMORY,
                   progress: Callable[[int], None] | None = None) -> Basins:
    """Groups the sample's optima into basins (see the module docstring).

    Args:
        problem: The sample's problem (its segments are evaluated).
        sample: The optima, run by run.
        settings: Tolerance, neighbours, points.
        precision: Decimals of the rounded names the basins start from.
        maximize: Whether higher fitness is better.
        rejected: Also name the optima only refused moves reached (as ``trace_of(rejected=True)``).
        where: Where evaluations run.
        cache: The evaluation cache.
        progress: Called with the segment points evaluated by each batch.

    Raises:
        InputError: On a precision out of range, or a sample of another problem.
    """
    s = settings or BasinSettings()
    check_precision(precision)
    if sample.problem != problem.name:
        raise InputError(f"a sample of {sample.problem} cannot be grouped into basins of {problem.name}")
    names: list[str] = []
    genomes: list[np.ndarray] = []
    fitness: list[float] = []
    seen: set[str] = set()
    for run in sample.runs:
        for i in used_optima(run, rejected=rejected):
            name = node_name(run.optima[i], precision)
            if name not in seen:
                seen.add(name)
                names.append(name)
                genomes.append(np.asarray(run.optima[i], dtype=np.float64))
                fitness.append(float(run.fitness[i]))
    pairs = neighbour_pairs(np.array(genomes), s.neighbours) if genomes else []
    t = np.arange(1, s.points + 1) / (s.points + 1)
    joined = nx.Graph()
    joined.add_nodes_from(range(len(names)))
    chunk = max(1, 256 // s.points)  # pairs a batch: workers stay busy, progress keeps moving
    with Evaluator(problem, cache, where=where) as ev:
        for at in range(0, len(pairs), chunk):
            part = pairs[at:at + chunk]
            points = [genomes[i] + u * (genomes[j] - genomes[i]) for i, j in part for u in t]
            got = np.array([e.fitness for e in ev.evaluate(points)], dtype=float).reshape(len(part), s.points)
            for (i, j), profile in zip(part, got, strict=True):
                lower = min(fitness[i], fitness[j]) if maximize else max(fitness[i], fitness[j])
                if barrier((fitness[i], fitness[j]), profile, maximize=maximize) <= s.tolerance * abs(lower):
                    joined.add_edge(i, j)
            if progress is not None:
                progress(len(points))
        simulated = ev.simulated
    basin: dict[str, str] = {}
    for component in nx.connected_components(joined):
        members = sorted(component)  # the fittest names the basin; ties, the first seen
        head = max(members, key=lambda m: (fitness[m], -m)) if maximize else min(members, key=lambda m: (fitness[m], m))
        for m in members:
            basin[names[m]] = names[head]
    return Basins(precision, s, maximize, basin, len(names), nx.number_connected_components(joined), len(pairs),
                  joined.number_of_edges(), len(pairs) * s.points, simulated)
