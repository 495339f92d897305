"""A stand-in problem whose evaluation costs nothing: what a study's own work costs, timed apart.

On a cheap problem most of a study's time is its own (steps proposed, genomes checked, the cache,
the measures), not the evaluations: the plan's timing of ``problem.evaluate`` alone said "about 2 s"
for a walk study that took 10 (``docs/budget.md``). A study timed on :class:`FreeProblem` costs
only that own work, so the plan adds it to the evaluations' time.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout


@dataclass(frozen=True)
class FreeProblem:
    """The problem's genome layout, with an evaluation that is the genome's first gene (so walks still move).

    Attributes:
        name: The problem's name, marked ``free``.
        layout: The problem's layout.
        config: None (nothing decides this fitness but the genome).
    """

    name: str
    layout: GenomeLayout
    config: Any = None

    @classmethod
    def of(cls, problem: Any) -> FreeProblem:
        """The stand-in of ``problem``."""
        return cls(f"{getattr(problem, 'name', 'problem')} (free)", problem.layout)

    def evaluate(self, genome: object, *, trajectory: bool = False) -> Evaluation:
        """The first gene as fitness, at once."""
        g = np.asarray(genome, dtype=np.float64)
        return Evaluation(fitness=float(g[0]), steps=0, halt="none",
                          trajectory=np.zeros((1, 3)) if trajectory else None)

    def describe(self) -> dict[str, Any]:
        """A description no real problem shares (a key for the trial's in-memory cache; never rebuilt)."""
        return {"factory": "free (a plan's stand-in)", "name": self.name, "genome_length": len(self.layout)}
