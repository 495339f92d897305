"""LON metrics on a hand-made trace whose every value is worked out by hand (in the comments)."""

import networkx as nx
import pytest

from analyses.lon.metrics import lon_metrics, networks
from analyses.lon.trace import Trace

# run 0: A(1) -> B(2) -> C(2) -> D(5); run 1: E(1) -> F(3) -> F(3) -> B(2); run 2: A(1) -> B(2) -> D(5)
ROWS = [(0, 1, "A", 2, "B"), (0, 2, "B", 2, "C"), (0, 2, "C", 5, "D"),
        (1, 1, "E", 3, "F"), (1, 3, "F", 3, "F"), (1, 3, "F", 2, "B"),
        (2, 1, "A", 2, "B"), (2, 2, "B", 5, "D")]


def test_the_three_networks():
    nets = networks(Trace.from_rows(ROWS))
    # LON: the self-loop F->F dropped, A->B seen twice
    assert sorted(nets.lon.edges(data="weight")) == [("A", "B", 2), ("B", "C", 1), ("B", "D", 1), ("C", "D", 1),
                                                      ("E", "F", 1), ("F", "B", 1)]
    assert dict(nets.lon.nodes(data="count")) == {"A": 2, "B": 5, "C": 2, "D": 2, "E": 1, "F": 4}
    # MLON: F(3) -> B(2) worsens
    assert not nets.mlon.has_edge("F", "B") and nets.mlon.number_of_nodes() == 6
    # CMLON: B and C (fitness 2, a neutral edge) are one plateau; B->D and C->D merge into weight 2
    assert nets.member["C"] == "B" and nets.cmlon.nodes["B"]["size"] == 2 and nets.cmlon.nodes["B"]["count"] == 7
    assert sorted(nets.cmlon.edges(data="weight")) == [("A", "B", 2), ("B", "D", 2), ("E", "F", 1)]


def test_the_metrics_when_maximising():
    m = lon_metrics(Trace.from_rows(ROWS))
    assert (m.optima, m.edges, m.funnels, m.global_sinks, m.local_funnels, m.runs) == (6, 6, 2, 1, 1, 3)  # sinks D, F
    assert m.neutral_share == pytest.approx(1 / 6)  # 6 optima, 5 plateaus
    assert m.global_funnel_proportion == pytest.approx(3 / 5)  # A, B reach D; E, F do not
    assert m.sink_strength == pytest.approx(2 / 3)  # in-strength D 2, F 1
    assert m.global_strength == pytest.approx(2 / 5)  # D's 2 of the CMLON's 5
    assert m.mean_out_degree == 1.0 and m.sink_fitness == 4.0
    # runs 0 and 2 reach 5, run 1 at best 3
    assert m.success == pytest.approx(2 / 3) and m.deviation == pytest.approx(2 / 3)
    assert m.best == 5.0


def test_the_metrics_when_minimising_and_with_a_known_best():
    m = lon_metrics(Trace.from_rows(ROWS), maximize=False)
    # monotonic edges: B->C (neutral) and F->B only; sinks A, B, D, E; global (fitness 1) A and E
    assert (m.funnels, m.global_sinks) == (4, 2)
    assert m.global_funnel_proportion == pytest.approx(2 / 5) and m.sink_strength == m.global_strength == 0.0
    # every run stood on fitness 1 at its start (A, E, A): all reached the best
    assert m.success == 1.0 and m.deviation == 0.0 and m.sink_fitness == pytest.approx((1 + 2 + 5 + 1) / 4)
    known = lon_metrics(Trace.from_rows(ROWS), best=10.0)  # nobody reached it
    assert known.global_sinks == 0 and known.global_funnel_proportion == 0.0 and known.success == 0.0
    assert known.deviation == pytest.approx((5 + 7 + 5) / 3)


def test_a_node_with_two_fitnesses_is_refused():
    with pytest.raises(ValueError, match="appears with fitness"):
        networks(Trace.from_rows([(0, 1, "A", 2, "B"), (0, 3, "B", 4, "C")]))


def test_graphs_are_networkx_digraphs():
    nets = networks(Trace.from_rows(ROWS))
    assert all(isinstance(g, nx.DiGraph) for g in (nets.lon, nets.mlon, nets.cmlon))


def test_the_lon_level_metrics_beside_the_cmlons():
    m = lon_metrics(Trace.from_rows(ROWS))
    # on the LON itself: only D has no outgoing edge (F -> B worsens but is an edge)
    assert (m.lon_funnels, m.lon_global_sinks) == (1, 1)
    assert m.lon_neutral == pytest.approx(2 / 6)  # B and C share the neutral edge B -> C
    assert m.lon_global_strength == pytest.approx(2 / 7)  # D's in-strength 2 of the LON's 7
    assert m.lon_sink_strength == 1.0  # the one sink is global
    low = lon_metrics(Trace.from_rows(ROWS), maximize=False)  # best 1 (A, E): no sink there, no edge into them
    assert (low.lon_funnels, low.lon_global_sinks, low.lon_global_strength, low.lon_sink_strength) == (1, 0, 0.0, 0.0)


def test_success_by_the_best_row_and_by_the_last():
    m = lon_metrics(Trace.from_rows(ROWS))
    # run 1 was at 3 (F) and ended at 2 (B): its best counts 3, its last row 2
    assert m.success == m.final_success == pytest.approx(2 / 3)
    assert m.deviation == pytest.approx((0 + 2 + 0) / 3) and m.final_deviation == pytest.approx((0 + 3 + 0) / 3)
    low = lon_metrics(Trace.from_rows(ROWS), maximize=False)  # every run started at 1; they ended at 5, 2, 5
    assert (low.success, low.final_success) == (1.0, 0.0) and low.final_deviation == pytest.approx((4 + 1 + 4) / 3)


def test_edge_kinds():
    from analyses.lon.metrics import edge_kinds

    lon = networks(Trace.from_rows(ROWS)).lon
    assert edge_kinds(lon) == {"improving": 4, "neutral": 1, "worsening": 1}
    assert edge_kinds(lon, maximize=False) == {"improving": 1, "neutral": 1, "worsening": 4}
