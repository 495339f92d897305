"""A Fig. 5 analogue, described: each variable set's most Fig.-5-like improvement, and how common such events are.

The paper's Fig. 5 shows one improvement: a mutant with one body edit and several control edits,
whose body edit, undone, costs it 2.3 ul. Over every archived run, :func:`fig5_lines` counts each
set's events of that kind (the first tier of :data:`analyses.knockout.study.FIG5_TIERS`: a mutant
with a body edit, at least two control edits and a positive body effect by the paper's measure) and
names the most Fig.-5-like one (:func:`analyses.knockout.study.fig5_choice`) with its numbers. It is a
description, not a test: picking the largest of many events is the winner's curse again.
"""

from __future__ import annotations

from pathlib import Path

from analyses.knockout.study import FIG5_TIERS, fig5_choice
from analyses.replication.knockouts import Knockouts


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
