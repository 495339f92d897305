"""Registered fitness functions with analytic walk statistics, for the walk tests."""

import numpy as np

from landscape import register_function
from landscape.function_problem import FunctionProblem
from landscape.genome import GenomeLayout, Locus


@register_function
def linear(g: np.ndarray) -> float:
    """The sum of the genes: under random replacement of k of n loci, r(s) = (1 - k/n) ** s."""
    return float(g.sum())


@register_function
def cone(g: np.ndarray) -> float:
    """Minus the distance from the origin: fitness-distance correlation -1 against the origin."""
    return -float(np.linalg.norm(g))


@register_function
def steps_of_ten(g: np.ndarray) -> float:
    """floor(5 (g0 + 1)): ten plateaus of width 0.2 along the first gene, flat along the others."""
    return float(np.floor(5.0 * (g[0] + 1.0)))


def problem(function, n: int) -> FunctionProblem:
    layout = GenomeLayout(tuple(Locus(f"g{i}", "control", -1.0, 1.0) for i in range(n)))
    return FunctionProblem(function, layout, name=function.__name__)
