"""The Problem protocol, and the optional capabilities a problem may add to it.

Every analysis in this toolkit sees only a :class:`Problem`: a genome layout, an ``evaluate``
method, a name, its config and the description that rebuilds it. What only some problems can do
is asked of the problem as a capability (:class:`Smoothable`, :class:`Simulated`), never by the
name of the factory that made it, so a new problem with starts or physics needs no analysis
changed. :func:`landscape.make_problem` gives the paper's four bipeds (:mod:`landscape.biped`);
:class:`landscape.FunctionProblem` wraps any function of a genome.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout


@runtime_checkable
class Problem(Protocol):
    """A fitness landscape over genomes in [-1, 1]^n.

    Attributes:
        name: A short identifier, e.g. ``"biped-set2"``.
        layout: What each locus means; ``len(layout)`` is the genome length.
        config: A frozen dataclass of everything besides the genome that decides fitness.
    """

    name: str
    layout: GenomeLayout
    config: Any

    def evaluate(self, genome: object, *, trajectory: bool = False) -> Evaluation:
        """Evaluates one genome; raises ``ValueError`` on a genome the layout refuses."""

    def describe(self) -> dict[str, Any]:
        """The JSON-ready recipe :func:`landscape.rebuild` turns back into this problem."""


@runtime_checkable
class Smoothable(Protocol):
    """A problem whose fitness can be scored over several starts: a smoothed landscape of it."""

    def with_starts(self, starts: int) -> Problem:
        """The same problem with each genome scored over ``starts`` starts (rebuildable, as any)."""


@runtime_checkable
class Simulated(Protocol):
    """A problem evaluated by a physics simulation, whose settings a report states."""

    def physics(self) -> dict[str, Any]:
        """The physics settings it simulates under, JSON-ready (as stores keep them)."""


SUMMARY_COLUMNS = ("steps", "halt", "gait")
"""What an evaluation may say besides its fitness: the steps simulated, why it halted, and its gait
(alternating touchdowns, steps upright). A problem declares which of them its evaluations fill."""


@runtime_checkable
class Reported(Protocol):
    """A problem that says how its fitness reads: its unit, and which summary columns mean something.

    Attributes:
        fitness_unit: The unit of fitness, as tables print it (``"ul"``, the biped's body lengths); ``""``
            for a number without one.
        summary_columns: Those of :data:`SUMMARY_COLUMNS` its evaluations fill (the biped: all three).
    """

    fitness_unit: str
    summary_columns: tuple[str, ...]


def _underneath(problem: object) -> object:
    """The problem under any wrappers (a subspace, an imported factory's recipe) that do not say for themselves."""
    seen = 0
    while not isinstance(problem, Reported) and hasattr(problem, "problem") and seen < 32:
        problem, seen = problem.problem, seen + 1
    return problem


def fitness_unit(problem: object) -> str:
    """A problem's fitness unit; ``""`` when it declares none (a number without a unit)."""
    return str(getattr(_underneath(problem), "fitness_unit", ""))


def summary_columns(problem: object) -> tuple[str, ...]:
    """The summary columns a problem's evaluations fill; none when it declares none."""
    columns = tuple(getattr(_underneath(problem), "summary_columns", ()))
    return tuple(c for c in SUMMARY_COLUMNS if c in columns)
