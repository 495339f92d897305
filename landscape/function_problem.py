"""Any Python function of a genome, as a :class:`~landscape.problem.Problem`."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout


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
    ) -> None:
        self.function = function
        self.layout = layout
        self.name = name
        self.config = config if config is not None else FunctionConfig()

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
        """Name, genome length and config, JSON-ready, for stores."""
        return {"name": self.name, "genome_length": len(self.layout), "config": self.config.to_dict()}
