"""CMA-ES on a box of genes, in arithmetic whose bits depend on nothing but its inputs.

The body's searches (:mod:`analyses.bypass.body_curve`, :mod:`analyses.bypass.follow`) decide which
genomes are evaluated with CMA-ES, so its arithmetic must not change with the machine. ``cma``'s
main class hands its products to BLAS (the weighted mean, the covariance updates, the sampling),
and OpenBLAS's kernels round them differently: the same seed drew other bodies under
``OPENBLAS_CORETYPE=Prescott`` than under Haswell. ``cma.purecma`` is the same package's reference
CMA-ES (Hansen's, positive recombination weights, rank-one and rank-mu updates, cumulative step
size) in plain Python floats and loops, one fixed order, its eigendecomposition included; with its
normal draws from the caller's generator, it is the same bits on every kernel. Its sums are
Python's ``sum``, which Python 3.12 made compensated; :data:`purecma.sum` is pinned here to the left
fold of 3.11, so that the bits do not change with the interpreter either.

Its step size follows ``cma``'s main class rather than the reference's simplifications: the step
is adapted by the length of the evolution path (``purecma`` uses its squared length, the main
class's ``CSA_squared``), and the path's time constant, the step's damping and the rank-mu rate
are the main class's. An ablation on the widened family measured what this buys (``docs/bypass.md``,
"What in the fixed-order CMA-ES costs the power"): 19 of 20 on 8 body loci and 16 of 20 on a bend
of 3 widths, where the reference gave 14 and 12 and the main class 20 and 16.

Bounds: CMA-ES searches the unbounded space, and a candidate is evaluated at its reflection into
the box (folded back at each face, as a mirror would). Like ``cma``'s own ``BoundTransform``
(which smooths the fold near a face), this keeps a body off the faces unless the fitness pulls it
there; clipping put the body of a narrow ridge on a face where the search then stayed.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import numpy as np
from cma import purecma

from landscape.genome import GENE_HIGH, GENE_LOW


def _left_fold(values: Iterable[float], start: float = 0) -> float:
    """``sum`` as Python 3.11 computes it for floats: one addition after another, left to right."""
    total = start
    for v in values:
        total = total + v
    return total


purecma.sum = _left_fold  # its module global shadows the builtin; see the module's docstring


class _CMAES(purecma.CMAES):
    """``purecma``'s CMA-ES with the step-size rule and constants of ``cma``'s main class (same bits everywhere)."""

    def __init__(self, xstart: list[float], sigma: float, **kwargs: object) -> None:
        super().__init__(xstart, sigma, **kwargs)
        p = self.params
        n, mueff = p.dimension, p.mueff
        p.cs = min(0.5, (mueff + 2) / (n + mueff + 3))
        p.damps = 1 + 2 * max(0.0, ((mueff - 1) / (n + 1)) ** 0.5 - 1) + p.cs
        p.cmu = min(1 - p.c1, 2 * (0.25 + mueff + 1 / mueff - 2) / ((n + 2) ** 2 + mueff))

    def tell(self, arx: list[list[float]], fitvals: list[float]) -> None:
        """The reference's update, then the step adapted by the path's length instead of its square."""
        sigma = self.sigma
        super().tell(arx, fitvals)
        p = self.params
        length = math.sqrt(_left_fold(x * x for x in self.ps))
        self.sigma = sigma * math.exp(min(1.0, p.cs / p.damps * (length / p.chiN - 1)))


def reflect(x: np.ndarray) -> np.ndarray:
    """Points folded into the box of genes at its faces, as a mirror folds them (elementwise, so exact)."""
    width = GENE_HIGH - GENE_LOW
    t = np.mod(x - GENE_LOW, 2 * width)
    return np.clip(GENE_LOW + np.where(t <= width, t, 2 * width - t), GENE_LOW, GENE_HIGH)


def maximise(f: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, sigma: float, budget: int,
             rng: np.random.Generator, *, popsize: int | None = None) -> tuple[float, np.ndarray, int]:
    """CMA-ES on a box of genes from ``x0``: the highest value seen (``x0``'s included), where, and the evaluations.

    Stops when the budget would be overrun by a whole generation, or when the step has shrunk
    below 1e-4 of the first (the old ``tolx``: a body that precise is past what the fitness tells).

    Args:
        f: Values of a batch of points (rows), evaluated in order.
        x0: The start, inside [-1, 1].
        sigma: The first step, in gene units.
        budget: Evaluations at most (whole generations only).
        rng: The source of CMA-ES's normal draws.
        popsize: Candidates a generation (CMA-ES's default for the dimension if ``None``).
    """
    x0 = np.clip(np.asarray(x0, dtype=float), GENE_LOW, GENE_HIGH)
    es = _CMAES([float(v) for v in x0], float(sigma),
                       popsize=popsize or purecma.CMAESParameters.default_popsize, maxfevals=max(int(budget), 1),
                       randn=lambda _mean, _sd: float(rng.standard_normal()))
    where = x0.copy()
    best, used = float(f(where[None, :])[0]), 1  # the start is a candidate too
    lam = es.params.lam
    while used + lam <= budget and es.sigma * max(es.C.eigenvalues) ** 0.5 >= 1e-4 * sigma:
        asked = es.ask()
        xs = reflect(np.array(asked, dtype=float))
        values = np.asarray(f(xs), dtype=float)
        used += len(xs)
        es.tell(asked, [float(-v) for v in values])
        k = int(np.argmax(values))
        if values[k] > best:
            best, where = float(values[k]), xs[k].copy()
    return best, where, used
