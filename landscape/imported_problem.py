"""A problem made by a factory outside the tree, describing itself by how to import that factory.

A researcher's problem comes from their own module (``--problem ridge:make:n_body=2``) or an
installed package's entry point (``landscape.problems``). Whatever the problem's own
``describe()`` says, the store must say how to make it again in another process: the module and
the factory (and the package that holds it, when one does). :class:`ImportedProblem` wraps the
factory's problem with that recipe and passes everything else through, so its capabilities
(:class:`~landscape.problem.Smoothable`, :class:`~landscape.problem.Simulated`, a fitness unit)
stay the problem's own, and its own ``describe()`` is never needed.
"""

from __future__ import annotations

from typing import Any

from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout


class ImportedProblem:
    """A factory's problem under the recipe ``{"factory": "module:factory", "args": ...}``.

    Args:
        problem: What the factory returned (a name, a layout and ``evaluate`` are all it needs).
        factory: ``module:qualname`` of the factory (or of a fitness function).
        args: The factory's keyword arguments, JSON values.
        package: The distribution that provides the module, when it came from an entry point
            (what a reader without it should install).
        starts: For a smoothed problem (``with_starts``), its number of starts.
    """

    def __init__(self, problem: Any, factory: str, args: dict[str, Any], *, package: str | None = None,
                 starts: int | None = None) -> None:
        self.problem = problem
        self.factory = factory
        self.args = dict(args)
        self.package = package
        self.starts = starts
        self.name: str = problem.name
        self.layout: GenomeLayout = problem.layout
        self.config: Any = getattr(problem, "config", None)

    def __repr__(self) -> str:
        return f"ImportedProblem({self.factory}, name={self.name!r}, genome_length={len(self.layout)})"

    def evaluate(self, genome: object, *, trajectory: bool = False) -> Evaluation:
        """The factory's problem's evaluation."""
        return self.problem.evaluate(genome, trajectory=trajectory)

    def describe(self) -> dict[str, Any]:
        """How to import the factory and call it again, JSON-ready."""
        d: dict[str, Any] = {"factory": self.factory, "args": dict(self.args), "name": self.name,
                             "genome_length": len(self.layout)}
        if self.package is not None:
            d["package"] = self.package
        if self.starts is not None:
            d["starts"] = self.starts
        return d

    def __getattr__(self, attr: str) -> Any:
        """Any other attribute is the problem's (``physics``, ``fitness_unit``, ...), so capabilities pass through."""
        if attr.startswith("__") or attr in ("problem", "factory", "args", "package", "starts"):
            raise AttributeError(attr)  # unpickling and copying ask before __init__ has run
        value = getattr(self.problem, attr)
        if attr == "with_starts":
            def with_starts(starts: int) -> ImportedProblem:
                return ImportedProblem(value(starts), self.factory, self.args, package=self.package, starts=starts)
            return with_starts
        return value
