"""Any Python function of a genome, as a :class:`~landscape.problem.Problem`."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout, Locus
from landscape.registry import function_key, is_registered, register_problem, registered_function


@dataclass(frozen=True)
class FunctionConfig:
    """What a function problem is, for stores and reports.

    Attributes:
        description: A sentence on the landscape and its known structure.
        parameters: The function's parameters, JSON-ready.
    """

    description: str = ""
    parameters: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The config as a JSON-ready dict."""
        return {"description": self.description, "parameters": dict(self.parameters)}


class FunctionProblem:
    """A landscape given by a function, so analyses can be run where the answer is known.

    Args:
        function: Maps a validated genome (a read-only float64 array) to its fitness.
        layout: The genome layout, marking which loci are morphological.
        name: A short identifier.
        config: What the function is; see :class:`FunctionConfig`.
        recipe: ``(factory, args)`` of a registered factory that builds this problem (the
            synthetic landscapes give theirs); ``None`` describes it by its function, which must
            then be registered (:func:`landscape.register_function`) for the problem to be
            rebuilt in another process or from a store.
        unit: The fitness unit tables print (``""``: a number without a unit). A function's
            evaluation has no steps, halt or gait: its summary columns are none.

    Example:
        >>> from landscape.genome import GenomeLayout, Locus
        >>> layout = GenomeLayout((Locus("c", "control", -1, 1), Locus("m", "morphology", -1, 1)))
        >>> p = FunctionProblem(lambda g: -float(g @ g), layout, name="bowl")
        >>> p.evaluate([0.5, 0.0]).fitness
        -0.25
    """

    def __init__(
        self,
        function: Callable[[np.ndarray], float],
        layout: GenomeLayout,
        *,
        name: str,
        config: FunctionConfig | None = None,
        recipe: tuple[str, dict[str, Any]] | None = None,
        unit: str = "",
    ) -> None:
        self.function = function
        self.fitness_unit = unit
        self.summary_columns: tuple[str, ...] = ()
        self.layout = layout
        self.name = name
        self.config = config if config is not None else FunctionConfig()
        self.recipe = recipe

    def __repr__(self) -> str:
        return f"FunctionProblem(name={self.name!r}, genome_length={len(self.layout)})"

    def evaluate(self, genome: object, *, trajectory: bool = False) -> Evaluation:
        """Evaluates the function on one genome.

        Args:
            genome: ``len(self.layout)`` genes in [-1, 1].
            trajectory: Ignored (a function has no body to follow); accepted for the protocol.

        Raises:
            ValueError: On a bad genome, or if the function returns something that is not a
                finite number.
        """
        g = self.layout.validate(genome)
        value = self.function(g)
        try:
            fitness = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{self.name}: the function returned {value!r}, not a number") from None
        if not math.isfinite(fitness):
            raise ValueError(f"{self.name}: the function returned {fitness}, not a finite number")
        return Evaluation(fitness=fitness, steps=0, halt="none")

    def describe(self) -> dict[str, Any]:
        """The recipe (:func:`landscape.rebuild`), JSON-ready, for stores.

        ``factory`` is ``None`` when the problem cannot be rebuilt (its function is a lambda or
        was not registered): such a problem runs in this process only, and is never cached.
        """
        if self.recipe is not None:
            factory, args = self.recipe
        else:
            factory = "function" if is_registered(self.function) else None
            args = {"function": function_key(self.function),
                    "layout": [[x.name, x.kind, x.low, x.high] for x in self.layout.loci],
                    "name": self.name, "config": self.config.to_dict()}
        return {"factory": factory, "args": args, "name": self.name, "genome_length": len(self.layout)}


@register_problem("function")
def _function(function: str, layout: list[list[Any]], name: str, config: dict[str, Any]) -> FunctionProblem:
    return FunctionProblem(registered_function(function), GenomeLayout(tuple(Locus(*x) for x in layout)), name=name,
                           config=FunctionConfig(**config))
