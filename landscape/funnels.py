"""A rugged landscape with one or two funnels, whose funnel structure is known by construction.

For testing local optima networks: each funnel is a cone (fitness falls linearly with the
distance from its centre), the landscape is the higher of the cones plus small separable bumps
that make many local optima on every cone's flank. Iterated local search with kicks small
against the distance between the cones drains every optimum of a cone's basin to that cone's
top, so the monotonic LON has as many sinks as there are funnels: one global sink for
``funnels=1``, a global and a local one for ``funnels=2`` (the global at ``+centre`` on every
locus, of height 1; the local at ``-centre``, of height ``second``). Like Lunacek's double-funnel
function, but maximised and with its answer known without sampling: :func:`funnel_of` says which
funnel holds a genome.

The two tops differ on every locus. Small bumps (the default) barely dent the straight segments
between the optima a climb finds on one cone; larger ones (``amplitude=0.3``) make each funnel a
cluster of local optima with barriers between them, small against the barrier between the
funnels: the landscape on which node identity by basin is validated (``docs/lon.md`` gives the
barriers measured).
"""

from __future__ import annotations

import math

import numpy as np

from landscape.fixed_order import libm_map
from landscape.function_problem import FunctionConfig, FunctionProblem
from landscape.genome import GenomeLayout, Locus
from landscape.registry import register_problem


def funnel_problem(n_control: int = 2, n_morphology: int = 0, *, funnels: int = 2, centre: float = 0.5,
                   second: float = 0.8, slope: float = 1.0, bumps: int = 5, amplitude: float = 0.05) -> FunctionProblem:
    """One or two cones with bumps on them.

    ``f(g) = max_i (h_i - slope * ||g - c_i|| / sqrt(n)) + amplitude * mean_j (1 - cos(2 pi bumps g_j)) / 2``
    with ``c_1 = +centre`` (``h_1 = 1``) and, for two funnels, ``c_2 = -centre`` (``h_2 = second``).

    Args:
        n_control: Control loci.
        n_morphology: Morphological loci (marked in the layout; the same function).
        funnels: 1 or 2.
        centre: Where the cones' tops are, on every locus (the global at +centre).
        second: Height of the second cone's top (below 1, so the first is global).
        slope: Fall of each cone per unit of distance over sqrt(n).
        bumps: Bumps per unit of gene on each locus.
        amplitude: Height of the bumps (small against the cones, so the funnels stay funnels).
    """
    if funnels not in (1, 2) or n_control + n_morphology < 1 or not 0 < second < 1:
        raise ValueError("funnel_problem needs funnels 1 or 2, at least one locus, and 0 < second < 1")
    n = n_control + n_morphology
    layout = GenomeLayout.interleaved(
        [Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n_control)],
        [Locus(f"m{i}", "morphology", -1.0, 1.0) for i in range(n_morphology)],
    ) if n_morphology else GenomeLayout(tuple(Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n_control)))
    tops = [(np.full(n, centre), 1.0)] + ([(np.full(n, -centre), second)] if funnels == 2 else [])
    scale = math.sqrt(n)

    def fitness(g: np.ndarray) -> float:
        cone = max(h - slope * _distance(g, c) / scale for c, h in tops)
        return cone + amplitude * float(np.mean((1.0 - libm_map(math.cos, 2.0 * math.pi * bumps * g)) / 2.0))

    config = FunctionConfig(
        description=f"{funnels} cone{'s' if funnels == 2 else ''} with bumps: {funnels} funnel"
                    f"{'s' if funnels == 2 else ''} by construction, the global at +{centre:g} on every locus",
        parameters={"funnels": funnels, "centre": centre, "second": second, "slope": slope, "bumps": bumps,
                    "amplitude": amplitude, "n_loci": n},
    )
    recipe = ("funnels", {"n_control": n_control, "n_morphology": n_morphology, "funnels": funnels,
                          "centre": centre, "second": second, "slope": slope, "bumps": bumps,
                          "amplitude": amplitude})
    return FunctionProblem(fitness, layout, name=f"funnels{funnels}-{n}", config=config, recipe=recipe)


register_problem("funnels")(funnel_problem)


def _distance(g: np.ndarray, c: np.ndarray | float) -> float:
    """Euclidean distance in numpy's fixed summation order (``np.linalg.norm`` asks BLAS)."""
    d = g - c
    return math.sqrt(float(np.sum(d * d)))


def funnel_of(problem: FunctionProblem, genome: np.ndarray) -> int:
    """Which planted funnel holds ``genome``: 0 the global (top at ``+centre``), 1 the local.

    The funnel of a genome is the cone that is higher there (the bumps are the same for both),
    so a climb from it rises towards that cone's top.

    Raises:
        ValueError: If ``problem`` is not a funnel problem, or the genome not of its length.
    """
    recipe = getattr(problem, "recipe", None)
    if not recipe or recipe[0] != "funnels":
        raise ValueError(f"{getattr(problem, 'name', problem)!r} is not a funnel problem")
    p = problem.config.parameters
    g = np.asarray(genome, dtype=np.float64)
    if g.shape != (p["n_loci"],):
        raise ValueError(f"a genome of {g.size} loci on a funnel problem of {p['n_loci']}")
    if p["funnels"] == 1:
        return 0
    scale = math.sqrt(p["n_loci"])
    first = 1.0 - p["slope"] * _distance(g, p["centre"]) / scale
    second = p["second"] - p["slope"] * _distance(g, -p["centre"]) / scale
    return 0 if first >= second else 1
