"""stn.png: the best node's star is drawn over every other node."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx
import numpy as np

from analyses.stn.figure import draw_stn


def test_the_best_star_is_above_every_node_at_its_place():
    g = nx.DiGraph()
    for n, fitness, start in (("best", 9.0, False), ("a", 1.0, True), ("b", 2.0, False)):
        g.add_node(n, fitness=fitness, start=start, end=False, visits=20, groups={"run set 2"})
    g.add_edge("a", "b")
    g.add_edge("b", "best")
    pos = {"best": np.zeros(2), "a": np.zeros(2), "b": np.zeros(2)}  # all at one place: the star must show
    fig, ax = plt.subplots()
    draw_stn(g, pos, ["run set 2"], 9.0, np.array([0.6, 0.3]), ax, title="t")
    nodes = [c for c in ax.collections if len(c.get_offsets()) == 1]
    star = max(nodes, key=lambda c: c.get_zorder())
    assert star.get_zorder() > max(c.get_zorder() for c in nodes if c is not star)
    assert star.get_sizes()[0] > max(c.get_sizes()[0] for c in nodes if c is not star)
    assert tuple(star.get_edgecolor()[0][:3]) == (1.0, 0.0, 0.0)  # the red-edged star, not another node
    plt.close(fig)
