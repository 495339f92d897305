"""CMLON figures: one colour scale for the spaces a study compares; no node hidden under a larger one."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx

from analyses.lon import render, study
from analyses.lon.figure import draw_network
from analyses.lon.sample import LonSettings
from analyses.output.report_folder import ReportFolder
from analyses.walks.steps import GaussianStep
from landscape.subspace import freeze_morphology
from landscape.synthetic import bypass_problem


def test_the_spaces_of_a_study_share_one_colour_scale(tmp_path, monkeypatch):
    drawn = {}

    def record(graph, ax, **kw):
        drawn[kw["title"].split(":")[0]] = kw["limits"]

    monkeypatch.setattr(render, "draw_network", record)
    p = bypass_problem()
    settings = LonSettings(runs=3, budget=120, climb=GaussianStep(0.01), kick=GaussianStep(0.1), patience=10)
    result = study.lon_study({"full": p, "control": freeze_morphology(p)}, settings, precision=1, resamples=5)
    render.write_lon_study(result, ReportFolder(tmp_path / "l"))
    assert set(drawn) == {"full", "control"}
    assert drawn["full"] == drawn["control"] == result.limits
    reached = [f for r in result.spaces for run in r.sample.runs for f in run.fitness]
    assert result.limits == (min(reached), max(reached))
    assert (tmp_path / "l" / "full-cmlon.png").exists() and (tmp_path / "l" / "control-trace.csv").exists()


def test_the_colour_scale_is_the_one_given_and_small_nodes_are_drawn_last():
    g = nx.DiGraph()
    g.add_node("a", fitness=1.0)
    g.add_node("b", fitness=2.0)
    g.add_node("c", fitness=3.0)
    g.add_edge("a", "c", weight=5)
    g.add_edge("b", "c", weight=1)
    g.add_edge("a", "b", weight=1)
    fig, ax = plt.subplots()
    draw_network(g, ax, limits=(0.0, 10.0))
    nodes = [c for c in ax.collections if c.get_offsets().shape[0] == 1 and len(c.get_sizes())]
    assert all(c.norm.vmin == 0.0 and c.norm.vmax == 10.0 for c in nodes)
    sizes = [float(c.get_sizes()[0]) for c in nodes]
    assert sizes == sorted(sizes, reverse=True) and sizes[0] > sizes[-1]  # the sink "c" first, under the others
    plt.close(fig)
