"""STNs on hand-made trajectories whose every metric is worked out by hand (in the comments)."""

import numpy as np
import pytest

from analyses.stn.network import Trajectory, for_graphml, hypercube, pca_grid, stn_graph, stn_metrics
from landscape.errors import InputError


def t(label, group, points, fitness):
    return Trajectory(label, group, np.array(points, dtype=float), np.array(fitness, dtype=float))


# A (set 1): (0,0) -> (1,0) -> (1,0) -> (2,0); B (set 2): (0,1) -> (1,0) -> (2,0); C (set 2): (5,5) -> (6,6)
A = t("a", "1", [(0, 0), (1, 0), (1, 0), (2, 0)], [1, 2, 2, 5])
B = t("b", "2", [(0, 1), (1, 0), (2, 0)], [0, 3, 4])
C = t("c", "2", [(5, 5), (6, 6)], [1, 1])


def test_the_merged_network_and_its_metrics():
    g = stn_graph([A, B, C], hypercube(0))
    m = stn_metrics(g)
    # 6 locations; moves 00->10, 10->20 (twice), 01->10, 55->66; the repeat at (1,0) is no move
    assert (m.nodes, m.edges, m.components) == (6, 4, 2)
    # best 5 at (2,0), where A and B end; C ends at (6,6)
    assert (m.best, m.best_nodes, m.end_nodes) == (5.0, 1, 2)
    assert m.best_strength == pytest.approx(2 / 3)  # 2 arrivals at the best, 3 trajectories
    # starts (0,0) and (0,1) reach the best in 2 moves; (5,5) never does; weighted: 1 + 2 and 1 + 2
    assert (m.paths, m.mean_path_length, m.mean_weighted_path_length) == (2, 2.0, 3.0)
    # (1,0) and (2,0) are visited by both run sets
    assert (m.shared_nodes, m.shared_share) == (2, pytest.approx(2 / 6))
    node = g.nodes[hypercube(0)(np.array([[1.0, 0.0]]))[0]]
    assert node["fitness"] == 3.0 and node["visits"] == 3 and node["groups"] == {"1", "2"}
    assert for_graphml(g).nodes[hypercube(0)(np.array([[1.0, 0.0]]))[0]]["groups"] == "1,2"


def test_one_group_alone_and_a_best_it_never_reached():
    m = stn_metrics(stn_graph([A], hypercube(0)))
    assert (m.nodes, m.edges, m.shared_nodes, m.paths, m.mean_path_length, m.best_strength) == (3, 2, 0, 1, 2.0, 1.0)
    c = stn_metrics(stn_graph([C], hypercube(0)), best=5.0)  # the study's best, from A
    assert (c.best_nodes, c.paths, c.mean_path_length, c.best_strength) == (0, 0, None, 0.0)


def test_the_pca_grid_partition():
    locate = pca_grid([A, B, C], 4)
    names = locate(np.vstack([A.genomes, B.genomes, C.genomes]))
    cells = [tuple(map(int, n.split(","))) for n in names]
    # the grid spans the trajectories: their extremes fall in the first and the last cell of each axis
    assert {min(i for i, _ in cells), max(i for i, _ in cells)} == {0, 3}
    assert {min(j for _, j in cells), max(j for _, j in cells)} == {0, 3}
    assert locate(C.genomes)[0] != locate(A.genomes)[0]  # far apart, in other cells
    with pytest.raises(InputError, match="at least 2"):
        pca_grid([A], 1)
