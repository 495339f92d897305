"""A Fig. 5 analogue, described: each variable set's most Fig.-5-like improvement, and how common such events are.

The paper's Fig. 5 shows one improvement: a mutant with one body edit and several control edits,
whose body edit, undone, costs it 2.3 ul. Over every archived run, :func:`fig5_lines` counts each
set's events of that kind (the first tier of :data:`analyses.knockout.study.FIG5_TIERS`: a mutant
with a body edit, at least two control edits and a positive body effect by the paper's measure) and
names the most Fig.-5-like one (:func:`analyses.knockout.study.fig5_choice`) with its numbers. It is a
description, not a test: picking the largest of many events is the winner's curse again.
:func:`fig5_trajectories` evaluates that event's parent, child and child with its body edits undone
with their centre-of-mass paths (3 simulations a set), and :func:`write_fig5_figure` draws them as
the paper's Fig. 5, one panel a variable set.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from analyses.knockout.report import Fig5Paths, fig5_paths
from analyses.knockout.study import FIG5_TIERS, fig5_choice
from analyses.replication.knockouts import Knockouts

FIG5_FILE = "fig5.png"


def fig5_trajectories(knocked: Knockouts, cache: Any) -> tuple[tuple[str, Fig5Paths], ...]:
    """``(set, paths)`` of each variable set's most Fig.-5-like event (a problem without paths gives none)."""
    out = []
    for s in knocked.sets:
        if not any(e.knockout.morphology_edits for e in s.events):
            continue
        choice = fig5_choice(s.events)
        assert choice is not None  # a set with body-editing events has an event of some tier
        paths = fig5_paths(choice[0], cache)
        if paths.paths:
            out.append((s.label, paths))
    return tuple(out)


def write_fig5_figure(paths: Sequence[tuple[str, Fig5Paths]], out: Path) -> bool:
    """Draws each set's paths side by side into ``out``; returns whether there were any."""
    if not paths:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from analyses.knockout.figure import draw_paths_on
    from analyses.output.figures import save_figure

    fig, axes = plt.subplots(1, len(paths), figsize=(5.2 * len(paths), 6.8), squeeze=False)
    for ax, (label, p) in zip(axes[0], paths, strict=True):
        e = p.event
        k = e.knockout
        title = (f"set {label}: {Path(e.store).name}, generation {e.generation}\n{k.morphology_edits} body and "
                 f"{k.control_edits} control edits; undoing the body's: {-k.paper_morphology_contribution:+.2f} ul")
        draw_paths_on([(x.label, x.trajectory, x.fitness) for x in p.paths], ax, title=title)
    fig.suptitle("Each variable set's most Fig.-5-like improvement:\ncentre-of-mass paths (cf. the paper's Fig. 5)",
                 fontsize=10)
    fig.tight_layout()
    save_figure(fig, out)  # it closes the figure
    return True


def fig5_lines(knocked: Knockouts) -> list[str]:
    """One line a set with body-editing events: the rate of Fig.-5-like events and the most Fig.-5-like one."""
    text, meets = FIG5_TIERS[0]
    lines = []
    for s in knocked.sets:
        if not any(e.knockout.morphology_edits for e in s.events):
            continue
        like = [e for e in s.events if meets(e.knockout, e.origin)]
        choice = fig5_choice(s.events)
        assert choice is not None  # a set with body-editing events has an event of some tier
        e, tier = choice
        k = e.knockout
        lines.append(f"- set {s.label}: {len(like)} of {len(s.events)} improvements are {text} "
                     f"({len(like) / len(s.events):.1%}); the most Fig.-5-like ({tier}): {Path(e.store).name}, "
                     f"generation {e.generation}, a {e.origin} child with {k.morphology_edits} body and "
                     f"{k.control_edits} control edits, gain {k.gain:+.2f} ul, body edits undone costing "
                     f"{k.paper_morphology_contribution:+.2f} ul (Moebius part {k.morphology_part:+.2f}, interaction "
                     f"{k.interaction:+.2f}).")
    if not lines:
        return []
    return ["A Fig. 5 analogue, described (the largest of many events, so not a test):", "", *lines, ""]
