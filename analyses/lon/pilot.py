"""Budget advice for a LON sample: will its runs reach a local optimum at all?

A climb ends at a local optimum only after ``patience`` failed candidates in a row, and how many
candidates it takes before that depends on the space: in 60 dimensions a climb by small Gaussian
steps keeps improving for thousands of evaluations. A run whose budget ends inside its first
climb reaches no optimum, and a run that reaches one optimum but has no budget left for a kick
and a second climb (at least ``patience`` evaluations) makes no move: its LON is its start, one
funnel per run.

The pilot measures this on the problem at hand: it climbs run 0's first climb exactly as the
sample will (the same seed, the same candidates), up to the budget, through the sample's cache,
so none of its evaluations is lost: the sample finds them all in the cache. It costs at most one
run's budget, and one climb when the climb is short.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from analyses.lon.sample import LonSettings, climb_run
from evolve.cache import MEMORY, EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.problem import Problem


@dataclass(frozen=True)
class Pilot:
    """What run 0's first climb took.

    Attributes:
        climb: Evaluations its first climb took to reach an optimum, start included (None: it
            reached none within the budget).
        budget: Evaluations per run.
        patience: Failed candidates that end a climb (the least a second climb takes).
        dimensions: Loci of the space.
    """

    climb: int | None
    budget: int
    patience: int
    dimensions: int

    def warning(self) -> str | None:
        """One line when runs are likely to reach no optimum, or no second one; None otherwise."""
        if self.climb is None:
            return (f"one climb in this {self.dimensions}-dimensional space reached no local optimum within the "
                    f"budget of {self.budget} evaluations a run: the runs are likely to reach none; raise --budget, "
                    "or take larger climb steps or a smaller --patience")
        move = self.climb + 1 + self.patience  # the first climb, a kick, the shortest second climb
        if self.budget < move:
            return (f"one climb in this {self.dimensions}-dimensional space took {self.climb} evaluations of the "
                    f"{self.budget} a run: the runs are likely to reach one optimum and make no move (one funnel "
                    f"per run); give --budget at least {move}, and several times that for a network")
        return None


def pilot_climb(problem: Problem, settings: LonSettings, *, where: Where | None = None,
                cache: EvaluationCache | str = MEMORY) -> Pilot:
    """Climbs run 0's first climb, as the sample will, until an optimum or the budget (module docstring)."""
    run = climb_run(0, problem, settings)
    with Evaluator(problem, cache, where=where) as ev:
        while not run.done and not run.optima:
            asked = run.ask()
            run.tell(asked, np.array([e.fitness for e in ev.evaluate(asked)], dtype=float))
    return Pilot(run.consumed if run.optima else None, settings.budget, settings.patience, len(problem.layout))
