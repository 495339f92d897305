"""The plan of the knockout, the last command whose plan is not yet its study's own.

It reads what its command will read (no evaluation), counts with :mod:`analyses.budget.counts`,
and times with :func:`analyses.budget.plan.advise`.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from typing import Any

from analyses.budget.counts import knockout_evaluations
from analyses.budget.plan import Part, Plan, advise
from evolve.executors import Where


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
