"""Fig. 5: which event is drawn, and a figure whose legend hides no path's end."""

import numpy as np

from analyses.knockout.edits import Knockout
from analyses.knockout.study import KnockoutEvent, fig5_choice, fig5_focus


def _event(individual, origin, morphology, control, contribution, part=0.0):
    k = Knockout(parent_fitness=10.0, child_fitness=12.0, gain=2.0, morphology_undone_fitness=12.0 - contribution,
                 control_undone_fitness=10.0, morphology_part=part, control_part=0.0, interaction=0.0, label="none",
                 paper_morphology_contribution=contribution, paper_control_contribution=2.0 - contribution,
                 morphology_edits=morphology, control_edits=control, edits=(), interactions=None, evaluations=4)
    return KnockoutEvent("s.db", 2, 0, 1, individual, origin, individual - 1, None, k)


def test_the_event_drawn_has_a_body_edit_two_control_edits_and_a_positive_morphology_effect():
    events = [
        _event(1, "crossover", 1, 1, 3.0, part=5.0),  # today's old pick: the largest morphology part alone
        _event(2, "mutation", 1, 1, 2.5, part=4.0),    # one control edit
        _event(3, "mutation", 1, 3, -0.5, part=3.0),   # the body's effect negative
        _event(4, "mutation", 1, 2, 0.4),
        _event(5, "mutation", 2, 4, 0.9),              # the one
        _event(6, "crossover", 1, 5, 1.5),             # larger, but a crossover: mutants first
        _event(7, "mutation", 0, 6, 0.0),
    ]
    focus, why = fig5_choice(events)
    assert focus.individual == 5
    k = focus.knockout
    assert k.morphology_edits >= 1 and k.control_edits >= 2 and k.paper_morphology_contribution > 0
    assert why.startswith("a mutant with a body edit, at least two control edits and a positive morphology effect")
    assert fig5_focus(events) is focus


def test_without_such_an_event_the_next_tier_is_said():
    events = [_event(1, "crossover", 1, 1, 3.0), _event(2, "crossover", 1, 3, 0.2), _event(3, "mutation", 0, 4, 0.0)]
    focus, why = fig5_choice(events)
    assert focus.individual == 2  # a crossover with two control edits before a larger one with one
    assert why.startswith("a child with a body edit, at least two control edits")
    focus, why = fig5_choice([_event(3, "mutation", 0, 4, 0.0)])
    assert focus.individual == 3 and why.startswith("any event")
    assert fig5_choice([]) is None


def test_the_legend_sits_off_every_path_and_every_endpoint_shows():
    import matplotlib.pyplot as plt

    from analyses.knockout.figure import draw_paths

    t = np.column_stack([np.linspace(0, -9, 60), np.linspace(0, 17, 60), np.full(60, 9.0)])
    child = t + np.linspace(0, 1, 60)[:, None] * np.array([1.5, 0.4, 0.0])
    fig = draw_paths([("parent", t, 16.3), ("child", child, 16.7), ("child, morphology undone", t.copy(), 16.3)])
    fig.canvas.draw()
    ax = fig.axes[0]
    legend = ax.get_legend().get_window_extent()
    frame = ax.get_window_extent()
    assert legend.y1 <= frame.y0  # below the axes: it can cover no path
    ends = [line for line in ax.get_lines() if len(line.get_xdata()) == 1]
    assert len(ends) == 3 and all(e.get_zorder() > max(x.get_zorder() for x in ax.get_lines()
                                                      if len(x.get_xdata()) > 1) for e in ends)
    sizes = [e.get_markersize() for e in ends]
    assert sizes == sorted(sizes, reverse=True) and sizes[-1] < sizes[0]  # the parent's end shows around the others
    plt.close(fig)
