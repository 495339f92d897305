"""Local optima networks from a trace: the LON, the monotonic LON and the compressed monotonic LON.

Definitions (Ochoa, Veerapen, Daolio & Tomassini 2017; Ochoa's LON R scripts; lonkit):

- **LON**: one node per distinct local optimum (``node1``/``node2`` of the trace) with its fitness
  and how often the runs stood on it (``count``); one edge per distinct transition, weighted by
  how often it happened (``weight``). Self-loops (a kick that fell back into the same optimum) are
  dropped, as the R scripts' ``simplify`` does; they still count towards the node's visits.
- **Monotonic LON (MLON)**: only the edges that do not worsen fitness (``fitness2 >= fitness1``
  when maximising, ``<=`` when minimising), on every node of the LON.
- **Compressed MLON (CMLON)**: each weakly connected component of the MLON's *neutral* edges
  (equal fitness) contracted to one node (a plateau of optima), its ``count`` the sum, its
  ``size`` the number of optima it holds; parallel edges merged, weights summed; edges inside a
  component dropped.

Fitness comparisons are exact: round fitness before (``precision`` of the node identity,
:mod:`analyses.lon.identity`) if equal-looking optima should merge.
"""

from __future__ import annotations

import networkx as nx

from analyses.lon.trace import Trace


def lon_graph(trace: Trace) -> nx.DiGraph:
    """The LON of a trace (see the module's definitions).

    A node named in the trace with two fitnesses is refused: node identity must fix fitness.

    Raises:
        ValueError: If a node appears with two different fitnesses.
    """
    g = nx.DiGraph()
    for _, f1, n1, f2, n2 in trace.rows.itertuples(index=False):
        for node, f in ((n1, float(f1)), (n2, float(f2))):
            if node in g:
                if g.nodes[node]["fitness"] != f:
                    raise ValueError(f"node {node!r} appears with fitness {g.nodes[node]['fitness']!r} and {f!r}; "
                                     "round fitness with the node identity")
                g.nodes[node]["count"] += 1
            else:
                g.add_node(node, fitness=f, count=1)
        if n1 != n2:
            if g.has_edge(n1, n2):
                g.edges[n1, n2]["weight"] += 1
            else:
                g.add_edge(n1, n2, weight=1)
    return g


def monotonic(lon: nx.DiGraph, *, maximize: bool = True) -> nx.DiGraph:
    """The MLON: every node of the LON, and only its non-worsening edges."""
    m = nx.DiGraph()
    m.add_nodes_from(lon.nodes(data=True))
    for a, b, data in lon.edges(data=True):
        fa, fb = lon.nodes[a]["fitness"], lon.nodes[b]["fitness"]
        if (fb >= fa) if maximize else (fb <= fa):
            m.add_edge(a, b, **data)
    return m


def compress(mlon: nx.DiGraph) -> tuple[nx.DiGraph, dict[str, str]]:
    """The CMLON of an MLON, and the map from each optimum to its CMLON node.

    A CMLON node is named by the first (sorted) optimum of its plateau, so names are stable.
    """
    neutral = nx.Graph()
    neutral.add_nodes_from(mlon.nodes)
    neutral.add_edges_from((a, b) for a, b in mlon.edges if mlon.nodes[a]["fitness"] == mlon.nodes[b]["fitness"])
    member: dict[str, str] = {}
    c = nx.DiGraph()
    for component in nx.connected_components(neutral):
        name = min(component)
        for node in component:
            member[node] = name
        c.add_node(name, fitness=mlon.nodes[name]["fitness"], count=sum(mlon.nodes[n]["count"] for n in component),
                   size=len(component))
    for a, b, data in mlon.edges(data=True):
        ca, cb = member[a], member[b]
        if ca == cb:
            continue
        if c.has_edge(ca, cb):
            c.edges[ca, cb]["weight"] += data["weight"]
        else:
            c.add_edge(ca, cb, weight=data["weight"])
    return c, member
