"""The plans of the commands that read stores: knockouts and the two reports.

Each reads what its command will read (no evaluation), counts with :mod:`analyses.budget.counts`,
times with :func:`analyses.budget.plan.advise`, and adds the warnings of its analysis.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from analyses.budget.counts import (
    detection_evaluations,
    knockout_evaluations,
    lon_evaluations,
    walk_evaluations,
)
from analyses.budget.plan import Part, Plan, advise
from analyses.budget.power import pairs_warning
from evolve.executors import Where
from landscape.problem import Problem


def advise_knockout(stores: Sequence[str], ids_of: Callable[[Any], list[int]], max_subset_edits: int,
                    where: Where) -> Plan:
    """The knockout's plan over every store (the stores are read once more for it: no evaluation)."""
    from evolve.lineage import Lineage

    parts = []
    for db in stores:
        with Lineage(db) as lin:
            problems: dict[str, list[Any]] = {}  # one part per problem: its runs' counts and children
            for run, (n, children) in knockout_evaluations(lin, ids_of(lin), max_subset_edits).items():
                part = problems.setdefault(json.dumps(lin.problem(run), sort_keys=True), [run, 0, []])
                part[1] += n
                part[2] += children
            parts += [Part(lin.rebuild(run), n, children) for run, n, children in problems.values()]
    return advise("knockout", parts, where, bound="at most", timed_on="the stored children")


def advise_landscape_report(stores: Sequence[str], settings: Any, where: Where,
                            run_set: int | None = None) -> Plan | None:
    """The landscape report's plan: walks, planes, bypass verdicts and the smoothing study of every group.

    Nothing when the report will refuse its landscapes (K > 1 starts of a problem without starts).

    Counted in single-start evaluations (one scored over K starts counts K, as the report's cost
    table counts simulations), timed on each group's final bests. Warns when the bypass budget is
    below the validated one, and when a group has too few pairs for its Wilcoxon test.
    """
    from analyses.bypass.power import budget_warning
    from analyses.output.tables import group_name
    from analyses.projection.plane import axis, grid_for, plane_along
    from analyses.report.landscape_study import read_groups  # the groups the report itself reads
    from analyses.walks.study import WalkSettings
    from landscape.problem import Smoothable

    s = settings
    parts, warnings = [], [budget_warning(s.budget, s.replicates, "body")]
    for group, g in read_groups(stores, run_set).items():
        problem, finals = g.problem, g.finals
        if max(s.starts) > 1 and not isinstance(problem, Smoothable):
            return None  # the report refuses a landscape over starts of a problem without any, in one line
        body = problem.layout.morphology_loci.size > 0
        spaces = 2 if body else 1
        budget, patience = WalkSettings.budget, WalkSettings.patience  # the report's walks take a walk's own
        n = (s.walks + len(finals)) * spaces * walk_evaluations("random", s.length, budget, patience, s.batch)
        n += len(finals) * spaces * walk_evaluations("ridge", s.length, budget, patience, s.batch)
        if body and len(finals) >= 2:
            a, b = sorted(finals, key=lambda f: -f.fitness)[:2]
            xs, ys = grid_for(plane_along(a.genome, b.genome, axis(len(problem.layout),
                                                                   int(problem.layout.morphology_loci[0]))), s.grid)
            n += len(xs) * len(ys)
        pairs = min(s.improvements, len(g.steps)) if body else 0  # one pair an event, within runs
        n += pairs * sum(detection_evaluations(s.budget, s.replicates))
        smoothing = len(finals) * (s.smoothing_neighbours + 1) * sum(sorted({1, *s.choose})) \
            if s.choose and isinstance(problem, Smoothable) else 0
        parts.append(Part(problem, n * sum(s.starts) + smoothing, [f.genome for f in finals]))
        if body:
            warnings.append(pairs_warning(pairs, f" of bypass verdicts in {group_name(group)}"))
            loci = int(problem.layout.morphology_loci.size)
            if pairs and budget_warning(s.budget, s.replicates, "body", loci) != warnings[0]:
                line = budget_warning(s.budget, s.replicates, "body", loci)
                warnings.append(None if line is None else
                                f"warning: {group_name(group)}: {line.removeprefix('warning: ')}")
    return advise("report-landscape", parts, where, bound="about", warnings=warnings,
                  timed_on="the final bests (an evaluation over K starts counted as K)")


def check_moves(spaces: Sequence[Any], *steps: Any) -> None:
    """Tries each move once on a genome of each space, so a move a space cannot take is refused before any work.

    Raises:
        InputError: The move's own refusal (a replacement of more loci than the space has).
    """
    rng = np.random.default_rng(0)
    for problem in spaces:
        for step in steps:
            step(rng, np.zeros(len(problem.layout)))


def advise_network_report(problem: Problem, lon: Any, body: tuple[str, Any] | None, starts: Sequence[int], basin: Any,
                          where: Where) -> Plan | None:
    """The network report's plan (its STNs evaluate nothing), and the LON pilot's warning on the full space.

    The pilot (:func:`analyses.lon.pilot.pilot_climb`) climbs run 0's first climb through a cache of
    its own, so the report's counts stay as they were: it costs at most one climb, or one run's budget.
    """
    from analyses.lon.pilot import pilot_climb
    from analyses.report.networks import spaces_of
    from landscape.problem import Smoothable

    spaces = spaces_of(problem, body)  # the report's own refusal of a problem without a body
    if max(starts) > 1 and not isinstance(problem, Smoothable):
        return None  # the report refuses a landscape over starts of a problem without any, in one line
    check_moves(spaces.values(), lon.climb, lon.kick)
    n = sum(starts) * len(spaces) * lon_evaluations(lon.runs, lon.budget, lon.patience, basin)
    plan = advise("report-networks", [Part(problem, n)], where, bound="at most")
    line = pilot_climb(problem, lon, where=where).warning()
    if line is not None:
        print(f"landscape report-networks: warning: full: {line}", file=sys.stderr)
        plan = replace(plan, warnings=(*plan.warnings, f"full: {line}"))
    return plan
