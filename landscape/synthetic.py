"""Synthetic landscapes whose answer is known, for testing analyses in milliseconds.

* :func:`bypass_problem` has the structure of the paper's Fig. 6: with the morphology held at its
  fixed setting (gene 0), the control locus sees two peaks, A (fitness 1) and B (fitness 2),
  separated by a gulf of fitness near 0; once the morphological locus may move, a ridge
  (the extradimensional bypass) climbs monotonically from A to B.
* :func:`rugged_problem` is a separable sum of bumps with exactly ``k`` local optima per locus,
  so ``k ** n`` local optima in all, at known places, and one global optimum.
* :func:`multilinear_problem` is a polynomial with planted additive and epistatic terms, so the
  effect of any set of mutations, and every interaction among them, is known exactly
  (:meth:`Multilinear.interaction`).
* :func:`bypass_family_problem` (from :mod:`landscape.bypass_family`) is the bypass in the biped's
  dimensions: peaks apart on every one of 60 control loci, a ridge that opens only when a
  morphological locus moves half its range, and its control-ridge and no-ridge twins, for
  measuring a bypass detector's power.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from landscape.fixed_order import libm_map
from landscape.function_problem import FunctionConfig, FunctionProblem
from landscape.genome import GenomeLayout, Locus
from landscape.registry import register_problem


@dataclass(frozen=True)
class Bypass:
    """The two-peak landscape of Fig. 6 over a control trait ``c`` and a body trait ``m``.

    Peak A sits at ``(c, m) = (-radius, 0)`` with height ``height_a``, peak B at
    ``(radius, 0)`` with height ``height_b``. The ridge follows the half circle of radius
    ``radius`` about the origin through ``|m| > 0``; at angle ``theta`` from A (``theta`` from 0
    at A to pi at B) its crest has height ``height_a + (height_b - height_a) theta / pi``, so it
    rises all the way from A to B. Off the crest it falls off as a Gaussian of width
    ``ridge_width``; the peaks are Gaussians of width ``peak_width``. The fitness is the largest
    of the three. On the line ``m = 0`` the ridge is only the two peaks' flanks, and the gulf at
    ``c = 0`` has fitness below 1e-3 (the tails of the two peaks).

    Attributes:
        radius: Half the distance between the peaks, in gene units.
        height_a: Fitness of the lower peak A.
        height_b: Fitness of the higher peak B.
        peak_width: Standard deviation of each peak.
        ridge_width: Standard deviation of the ridge across its crest.
        ridge: Whether the ridge is there; without it the landscape is the two peaks alone, which
            no body change joins (the "no bypass" control of a bypass detector).
    """

    radius: float = 0.5
    height_a: float = 1.0
    height_b: float = 2.0
    peak_width: float = 0.12
    ridge_width: float = 0.08
    ridge: bool = True

    def value(self, c: np.ndarray | float, m: np.ndarray | float) -> np.ndarray:
        """Fitness at control trait ``c`` and body trait ``m`` (broadcasting)."""
        c, m = np.asarray(c, dtype=float), np.abs(np.asarray(m, dtype=float))
        s2, w2 = 2 * self.peak_width**2, 2 * self.ridge_width**2
        a = self.height_a * libm_map(math.exp, -((c + self.radius) ** 2 + m**2) / s2)
        b = self.height_b * libm_map(math.exp, -((c - self.radius) ** 2 + m**2) / s2)
        if not self.ridge:
            return np.maximum(a, b)
        theta = libm_map(math.atan2, m, -c)
        crest = self.height_a + (self.height_b - self.height_a) * theta / math.pi
        ridge = crest * libm_map(math.exp, -((libm_map(math.hypot, c, m) - self.radius) ** 2) / w2)
        return np.maximum(np.maximum(a, b), ridge)

    def ridge_path(self, n: int = 101) -> np.ndarray:
        """``n`` points ``(c, m)`` along the crest from A to B (through ``m > 0``)."""
        theta = np.linspace(0.0, math.pi, n)
        return np.column_stack([-self.radius * np.cos(theta), self.radius * np.sin(theta)])


def bypass_problem(n_control: int = 2, n_morphology: int = 1, *, bypass: Bypass | None = None,
                   penalty: float = 0.05) -> FunctionProblem:
    """The Fig. 6 landscape as a problem.

    The first control locus carries ``c`` and the first morphological locus carries ``m``; every
    other locus adds ``-penalty * gene**2``, so its best value is 0 and the structure above is
    the whole story. The morphological loci are spread over the genome as in the biped.

    Args:
        n_control: Control loci (at least 1).
        n_morphology: Morphological loci (at least 1).
        bypass: The two-peak landscape; the defaults of :class:`Bypass` if ``None``.
        penalty: Weight of the quadratic term on the other loci.
    """
    if n_control < 1 or n_morphology < 1:
        raise ValueError("bypass_problem needs at least one control and one morphological locus")
    shape = bypass if bypass is not None else Bypass()
    layout = GenomeLayout.interleaved(
        [Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n_control)],
        [Locus(f"m{i}", "morphology", -1.0, 1.0) for i in range(n_morphology)],
    )
    ci, mi = int(layout.control_loci[0]), int(layout.morphology_loci[0])
    others = np.array([i for i in range(len(layout)) if i not in (ci, mi)], dtype=np.intp)

    def fitness(g: np.ndarray) -> float:
        rest = g[others]
        return float(shape.value(g[ci], g[mi])) - penalty * float(np.sum(rest * rest))

    config = FunctionConfig(
        description=(
            "Fig. 6: peaks A (c=-r, m=0, fitness height_a) and B (c=+r, m=0, fitness height_b), "
            "separated on m=0 and joined by a ridge through |m|>0 rising from A to B"
        ),
        parameters={
            "control_locus": ci,
            "morphology_locus": mi,
            "penalty": penalty,
            "radius": shape.radius,
            "height_a": shape.height_a,
            "height_b": shape.height_b,
            "peak_width": shape.peak_width,
            "ridge_width": shape.ridge_width,
            "ridge": shape.ridge,
        },
    )
    recipe = ("bypass", {"n_control": n_control, "n_morphology": n_morphology, "bypass": asdict(shape),
                         "penalty": penalty})
    return FunctionProblem(fitness, layout, name=f"bypass-{n_control}c{n_morphology}m", config=config, recipe=recipe)


@register_problem("bypass")
def _bypass(n_control: int = 2, n_morphology: int = 1, bypass: dict[str, Any] | None = None,
            penalty: float = 0.05) -> FunctionProblem:
    return bypass_problem(n_control, n_morphology, bypass=None if bypass is None else Bypass(**bypass),
                          penalty=penalty)


@dataclass(frozen=True)
class Bumps:
    """One locus of the rugged landscape: ``k`` bumps of rising height on [-1, 1].

    With ``u = (x + 1) / 2`` in [0, 1], ``g(u) = (1 + slope * u) * (1 - cos(2 pi k u)) / 2``.
    ``g`` is 0 at ``u = j / k`` (the minima, both ends included) and positive between, with
    exactly one maximum in each of the ``k`` stretches (the weight ``1 + slope * u`` is positive
    and gentle), so the ``j``-th bump is a little higher than the one before.

    Attributes:
        k: Bumps (local optima) per locus.
        slope: How much higher the last bump is than the first, relatively.
    """

    k: int = 3
    slope: float = 0.5

    def value(self, x: np.ndarray | float) -> np.ndarray:
        """``g`` at genes ``x`` in [-1, 1]."""
        u = (np.asarray(x, dtype=float) + 1.0) / 2.0
        return (1.0 + self.slope * u) * (1.0 - libm_map(math.cos, 2.0 * math.pi * self.k * u)) / 2.0

    def optima(self) -> np.ndarray:
        """The ``k`` local maxima of one locus, as genes, ascending (found numerically)."""
        from scipy.optimize import minimize_scalar  # here: importing ``landscape`` (every command) skips scipy

        out = []
        for j in range(self.k):
            lo, hi = 2.0 * j / self.k - 1.0, 2.0 * (j + 1) / self.k - 1.0
            res = minimize_scalar(lambda x: -float(self.value(x)), bounds=(lo, hi), method="bounded",
                                  options={"xatol": 1e-12})
            out.append(float(res.x))
        return np.array(out)


def rugged_problem(n_control: int = 3, n_morphology: int = 1, *, k: int = 3, slope: float = 0.5) -> FunctionProblem:
    """A separable rugged landscape with exactly ``k ** n`` local optima.

    Fitness is the sum over loci of :class:`Bumps` ``g``. A point is a local optimum of a
    separable sum exactly when each coordinate is a local optimum of its term, so the optima are
    the Cartesian product of each locus's ``k`` maxima (:func:`rugged_optima`), and the global
    optimum takes the last bump everywhere.

    Args:
        n_control: Control loci.
        n_morphology: Morphological loci (marked in the layout; same function).
        k: Local optima per locus (at least 1).
        slope: Relative height difference between the first and the last bump.
    """
    if k < 1 or n_control + n_morphology < 1:
        raise ValueError("rugged_problem needs k >= 1 and at least one locus")
    bumps = Bumps(k=k, slope=slope)
    layout = GenomeLayout.interleaved(
        [Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n_control)],
        [Locus(f"m{i}", "morphology", -1.0, 1.0) for i in range(n_morphology)],
    ) if n_morphology else GenomeLayout(tuple(Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n_control)))

    def fitness(g: np.ndarray) -> float:
        return float(np.sum(bumps.value(g)))

    n = n_control + n_morphology
    config = FunctionConfig(
        description=f"separable sum of {k} rising bumps per locus: exactly {k}**{n} = {k**n} local optima",
        parameters={"k": k, "slope": slope, "n_loci": n, "n_optima": k**n},
    )
    recipe = ("rugged", {"n_control": n_control, "n_morphology": n_morphology, "k": k, "slope": slope})
    return FunctionProblem(fitness, layout, name=f"rugged-{n}x{k}", config=config, recipe=recipe)


register_problem("rugged")(rugged_problem)


def rugged_optima(problem: FunctionProblem) -> np.ndarray:
    """Every local optimum of a :func:`rugged_problem`, one genome per row."""
    params = problem.config.parameters
    one = Bumps(k=params["k"], slope=params["slope"]).optima()
    return np.array(list(itertools.product(one, repeat=params["n_loci"])))


@dataclass(frozen=True)
class Multilinear:
    """``f(g) = sum over terms T of c_T * prod over i in T of g_i``: planted additive and epistatic terms.

    Attributes:
        terms: ``(loci, coefficient)`` pairs; the loci of a term are distinct. A one-locus term
            is additive, a longer one epistatic.
    """

    terms: tuple[tuple[tuple[int, ...], float], ...]

    def __call__(self, g: np.ndarray) -> float:
        """The polynomial at ``g``."""
        return float(sum(c * np.prod([g[i] for i in loci]) for loci, c in self.terms))

    def interaction(self, parent: np.ndarray, edits: dict[int, float], subset: tuple[int, ...]) -> float:
        """The exact interaction term of a subset of point edits, measured from the parent.

        With edits ``i -> parent[i] + d_i``, expanding each product shows that the Moebius term
        of a subset ``S`` of the edited loci is the sum, over the polynomial's terms ``T`` that
        contain ``S``, of ``c_T * prod over S of d_i * prod over T - S of parent[j]``.

        Args:
            parent: The parent genome.
            edits: The new gene at each edited locus.
            subset: The edited loci whose joint interaction is wanted.
        """
        s = set(subset)
        total = 0.0
        for loci, c in self.terms:
            t = set(loci)
            if s <= t:
                total += c * float(np.prod([edits[i] - parent[i] for i in s])) * float(
                    np.prod([parent[j] for j in t - s]))
        return total


def multilinear_problem(n_control: int = 6, n_morphology: int = 2, *, seed: int = 0, order: int = 3,
                        terms: int = 24) -> FunctionProblem:
    """A random multilinear polynomial over the genome, with terms up to ``order`` loci.

    Every locus has an additive term; ``terms`` further terms of 2 to ``order`` loci, each mixing
    loci at random (so some pair a morphological locus with control loci), carry the epistasis.
    The polynomial is in ``problem.config.parameters["terms"]`` and is rebuilt by
    :func:`multilinear_of`.

    Args:
        n_control: Control loci.
        n_morphology: Morphological loci.
        seed: Seed of the coefficients and of which loci interact.
        order: The longest term.
        terms: Epistatic terms.
    """
    layout = GenomeLayout.interleaved(
        [Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n_control)],
        [Locus(f"m{i}", "morphology", -1.0, 1.0) for i in range(n_morphology)],
    )
    n = len(layout)
    rng = np.random.default_rng(seed)
    planted: list[tuple[tuple[int, ...], float]] = [((i,), float(rng.normal())) for i in range(n)]
    for _ in range(terms):
        k = int(rng.integers(2, order + 1))
        loci = tuple(sorted(int(i) for i in rng.choice(n, size=min(k, n), replace=False)))
        planted.append((loci, float(rng.normal())))
    poly = Multilinear(tuple(planted))
    config = FunctionConfig(description="a multilinear polynomial with planted additive and epistatic terms",
                            parameters={"terms": [[list(t), c] for t, c in poly.terms], "seed": seed})
    recipe = ("multilinear", {"n_control": n_control, "n_morphology": n_morphology, "seed": seed, "order": order,
                              "terms": terms})
    return FunctionProblem(poly, layout, name=f"multilinear-{n}-seed{seed}", config=config, recipe=recipe)


register_problem("multilinear")(multilinear_problem)


def multilinear_of(problem: FunctionProblem) -> Multilinear:
    """The polynomial of a :func:`multilinear_problem`."""
    return Multilinear(tuple((tuple(t), float(c)) for t, c in problem.config.parameters["terms"]))


from landscape.bypass_family import (  # noqa: E402  (the family in the biped's dimensions, registered on import)
    KINDS,
    RIGHT_VERDICT,
    BypassShape,
    BypassVerdict,
    bypass_family_peaks,
    bypass_family_problem,
)

__all__ = ["KINDS", "RIGHT_VERDICT", "Bumps", "Bypass", "BypassShape", "BypassVerdict", "Multilinear",
           "bypass_family_peaks", "bypass_family_problem", "bypass_problem", "multilinear_of", "multilinear_problem",
           "rugged_optima", "rugged_problem"]
