"""The metrics of a local optima network, as Ochoa's R scripts and lonkit define them.

Given a trace, its LON, MLON and CMLON (:mod:`analyses.lon.network`) and the best fitness (the
best in the network, or a known global optimum):

- ``optima``, ``edges``: nodes and edges of the LON (self-loops dropped).
- ``neutral_share``: the share of optima merged into plateaus, ``1 - |CMLON| / |LON|``
  (lonkit's CMLON ``neutral``).
- ``funnels``: sinks of the CMLON, the plateaus no monotonic edge leaves (the bottoms of funnels
  when minimising; the tops here, where fitness is maximised).
- ``global_sinks``: the funnels at the best fitness (there may be several: plateaus of equal
  best fitness that no neutral edge joins).
- ``local_funnels``: the funnels below the best fitness, where a search can be trapped; a
  single-funnel landscape has none.
- ``global_funnel_proportion``: the share of CMLON nodes with a monotonic path to a global sink
  (a global sink itself included), lonkit's definition.
- ``sink_strength``: the in-strength (summed weights of incoming edges) of the global sinks
  over that of all sinks, in the CMLON (the R scripts' ``gstrength``, lonkit's
  ``sink_strength``); 0 when no sink has an incoming edge.
- ``global_strength``: the in-strength of the global sinks over that of every CMLON node
  (lonkit's ``global_strength``).
- ``mean_out_degree``: LON edges over LON nodes.
- ``success``: the share of runs that reached the best fitness anywhere in their rows: a run is
  scored by its best, as Ochoa's R scripts count it.
- ``deviation``: the mean over runs of |run's best - best| (the R scripts' ``deviation``).
- ``final_success``, ``final_deviation``: the same, a run scored by its last row's ``fitness2``,
  as lonkit scores it (``final_run_values``). On our own traces (accepted moves only, never
  worse) the last row is the run's best and the two agree; on a trace that logs worsening moves
  they differ, and the R scripts' and lonkit's numbers are then each one of the two.
- ``sink_fitness``: the mean fitness of the funnels.

Beside these, computed on the CMLON, the LON-level metrics of lonkit's ``LON.compute_metrics``,
on the LON itself (every edge, worsening ones too, no plateau contracted):

- ``lon_funnels``: sinks of the LON (nodes no edge leaves); ``lon_global_sinks``: those at the
  best fitness.
- ``lon_neutral``: the share of LON nodes with an edge of equal fitness (lonkit's LON ``neutral``).
- ``lon_global_strength``: the in-strength of the nodes at the best fitness over that of every node.
- ``lon_sink_strength``: the in-strength of the global sinks over that of every sink; 0 when no
  sink is global.

Where a LON's edges all worsen (a minimisation trace read as a maximisation, say), its sinks are
its starting optima and the CMLON has no edge: :func:`edge_kinds` counts each kind so that a
reader can say so.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import networkx as nx
import numpy as np

from analyses.lon.network import compress, lon_graph, monotonic
from analyses.lon.trace import Trace


@dataclass(frozen=True)
class LonMetrics:
    """A LON's metrics (the module docstring defines each)."""

    optima: int
    edges: int
    neutral_share: float
    funnels: int
    global_sinks: int
    local_funnels: int
    global_funnel_proportion: float
    sink_strength: float
    global_strength: float
    mean_out_degree: float
    success: float
    deviation: float
    final_success: float
    final_deviation: float
    sink_fitness: float
    best: float
    runs: int
    lon_funnels: int
    lon_global_sinks: int
    lon_neutral: float
    lon_global_strength: float
    lon_sink_strength: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


@dataclass(frozen=True)
class Networks:
    """The three networks of one trace.

    Attributes:
        lon: The LON.
        mlon: Its monotonic edges.
        cmlon: Its plateaus contracted.
        member: Each optimum's CMLON node.
    """

    lon: nx.DiGraph
    mlon: nx.DiGraph
    cmlon: nx.DiGraph
    member: dict[str, str]


def networks(trace: Trace, *, maximize: bool = True) -> Networks:
    """The LON, MLON and CMLON of a trace."""
    lon = lon_graph(trace)
    mlon = monotonic(lon, maximize=maximize)
    cmlon, member = compress(mlon)
    return Networks(lon, mlon, cmlon, member)


def sinks(graph: nx.DiGraph) -> list[str]:
    """A network's sinks (no outgoing edge), sorted."""
    return sorted(n for n in graph if graph.out_degree(n) == 0)


def edge_kinds(lon: nx.DiGraph, *, maximize: bool = True) -> dict[str, int]:
    """How many LON edges improve, keep or worsen fitness (self-loops are not edges)."""
    kinds = {"improving": 0, "neutral": 0, "worsening": 0}
    for a, b in lon.edges:
        fa, fb = lon.nodes[a]["fitness"], lon.nodes[b]["fitness"]
        kinds["neutral" if fa == fb else "improving" if (fb > fa) == maximize else "worsening"] += 1
    return kinds


def _lon_level(lon: nx.DiGraph, top: float) -> dict[str, Any]:
    """The LON-level metrics of lonkit (the module docstring), on the LON itself."""
    bottoms = sinks(lon)
    at_top = [n for n in lon if lon.nodes[n]["fitness"] == top]
    global_sinks = [n for n in bottoms if lon.nodes[n]["fitness"] == top]
    neutral = {n for a, b in lon.edges if lon.nodes[a]["fitness"] == lon.nodes[b]["fitness"] for n in (a, b)}
    total = sum(w for _, _, w in lon.edges(data="weight"))
    into_sinks = sum(lon.in_degree(n, weight="weight") for n in bottoms)
    into_global = sum(lon.in_degree(n, weight="weight") for n in global_sinks)
    return {"lon_funnels": len(bottoms), "lon_global_sinks": len(global_sinks),
            "lon_neutral": len(neutral) / lon.number_of_nodes(),
            "lon_global_strength": sum(lon.in_degree(n, weight="weight") for n in at_top) / total if total else 0.0,
            "lon_sink_strength": into_global / into_sinks if global_sinks and into_sinks else 0.0}


def lon_metrics(trace: Trace, *, maximize: bool = True, best: float | None = None) -> LonMetrics:
    """Every metric of the module docstring, from a trace.

    Args:
        trace: The sampled transitions.
        maximize: Whether higher fitness is better (the biped's distance is).
        best: A known global optimum; the network's best by default.
    """
    nets = networks(trace, maximize=maximize)
    lon, cmlon = nets.lon, nets.cmlon
    fitness = nx.get_node_attributes(lon, "fitness")
    top = (max if maximize else min)(fitness.values()) if best is None else float(best)
    bottoms = sinks(cmlon)
    global_sinks = [s for s in bottoms if cmlon.nodes[s]["fitness"] == top]
    reach: set[str] = set()
    for s in global_sinks:
        reach |= nx.ancestors(cmlon, s) | {s}
    strength_sinks = sum(cmlon.in_degree(s, weight="weight") for s in bottoms)
    strength_nodes = sum(w for _, _, w in cmlon.edges(data="weight"))
    strength_global = sum(cmlon.in_degree(s, weight="weight") for s in global_sinks)
    reached = trace.run_best(maximize=maximize)
    final = trace.run_final()
    return LonMetrics(
        optima=lon.number_of_nodes(), edges=lon.number_of_edges(),
        neutral_share=1.0 - cmlon.number_of_nodes() / lon.number_of_nodes(),
        funnels=len(bottoms), global_sinks=len(global_sinks), local_funnels=len(bottoms) - len(global_sinks),
        global_funnel_proportion=len(reach) / cmlon.number_of_nodes(),
        sink_strength=strength_global / strength_sinks if strength_sinks > 0 else 0.0,
        global_strength=strength_global / strength_nodes if strength_nodes > 0 else 0.0,
        mean_out_degree=lon.number_of_edges() / lon.number_of_nodes(),
        success=float(np.mean([f == top for f in reached.values()])),
        deviation=float(np.mean([abs(f - top) for f in reached.values()])),
        final_success=float(np.mean([f == top for f in final.values()])),
        final_deviation=float(np.mean([abs(f - top) for f in final.values()])),
        sink_fitness=float(np.mean([cmlon.nodes[s]["fitness"] for s in bottoms])),
        best=float(top), runs=len(reached), **_lon_level(lon, top))
