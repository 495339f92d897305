"""A knockout study's result in words and as JSON: what ``landscape knockout`` prints.

One child gets its decomposition and its edits, edit by edit; many get one line a run set (both
morphology shares, the events with both kinds of edit, their labels). Each store's cache says what
was simulated into it and what was found there.
"""

from __future__ import annotations

from typing import Any

from analyses.knockout.knockout_study import KnockoutResult
from analyses.knockout.study import KnockoutEvent, summarize
from analyses.output.groups import group_of
from analyses.output.tables import group_name, plural


def event_lines(e: KnockoutEvent) -> list[str]:
    """One child's knockout: where it is, its decomposition, and each edit alone and undone."""
    k = e.knockout
    where = group_of(e.run_set).short
    lines = [f"individual {e.individual} (run {e.run}, {where}, generation {e.generation}, {e.origin} of "
             f"{e.parent1}{'' if e.parent2 is None else ' x ' + str(e.parent2)}): "
             f"{k.morphology_edits} morphological and {k.control_edits} control edits",
             f"  parent {k.parent_fitness:.3f}  child {k.child_fitness:.3f}  gain {k.gain:+.3f}",
             f"  morphology undone {k.morphology_undone_fitness:.3f}  control undone {k.control_undone_fitness:.3f}",
             f"  gain = morphology {k.morphology_part:+.3f} + control {k.control_part:+.3f} "
             f"+ interaction {k.interaction:+.3f}  ({k.label} epistasis)",
             f"  as in the paper: morphology contributed {k.paper_morphology_contribution:+.3f}, "
             f"control {k.paper_control_contribution:+.3f}",
             f"  {'edit':<34} {'kind':<11} {'alone':>9} {'undone':>9} {'additive':>9} {'in child':>9}"]
    for x in k.edits:
        lines.append(f"  {x.name[:34]:<34} {x.kind:<11} {x.alone_fitness:>9.3f} {x.undone_fitness:>9.3f} "
                     f"{x.additive:>+9.3f} {x.in_child:>+9.3f}")
    return lines


def summary_line(s: dict[str, Any], *, unit: str = "ul") -> str:
    """One run set's knockouts in words: both morphology shares, the events with both kinds, their labels."""
    def share(x: float | None, fmt: str) -> str:
        return "n/a (no total gain)" if x is None else format(x, fmt)

    n, both = s["events"], s["events_with_both"]
    gain = f"{s['total_gain']:.2f}" + (f" {unit}" if unit else "")
    head = (f"{group_name(s['run_set'])}: {n} event{'' if n == 1 else 's'}, total gain {gain}, "
            f"morphology share {share(s['morphology_share'], '.1%')} (the paper's, child minus morphology undone: "
            f"{share(s['paper_morphology_share'], '.1%')})")
    if not both:
        return f"{head}; none with both kinds of edit"
    labels = ", ".join(f"{k} {v}" for k, v in sorted(s["labels"].items()))
    return (f"{head}; {both} with both kinds, a positive morphology x control interaction in "
            f"{s['positive_interaction_share']:.0%} of them; epistasis: {labels}")


def knockout_lines(result: KnockoutResult) -> list[str]:
    """The result in words: one child's knockout, or one line a run set (the unit stated if the stores share one)."""
    if result.settings.individual is not None:
        return event_lines(result.events[0])
    unit = result.units[0] if len(result.units) == 1 else ""
    return [summary_line(s.__dict__, unit=unit) for s in summarize(result.events)]


def cache_lines(result: KnockoutResult) -> list[str]:
    """Each store's cache: genomes simulated (or evaluated) into it, and found in it."""
    return [f"cache {c.path}: {plural(c.simulated, 'genome')} {c.verb}, {c.from_cache} found in the cache"
            for c in result.caches]


def knockout_json(result: KnockoutResult) -> dict[str, Any]:
    """JSON-ready: one child's event, or every event and the run sets' summaries; and the caches."""
    events = result.events
    data: dict[str, Any] = events[0].to_dict() if result.settings.individual is not None else {
        "events": [e.to_dict() for e in events], "summary": [s.__dict__ for s in summarize(events)]}
    caches = [{"path": c.path, "simulated": c.simulated, "from_cache": c.from_cache} for c in result.caches]
    data["cache"] = caches[0] if len(caches) == 1 else caches
    return data
