"""The moves of a walk: the GA's random replacement of loci, a Gaussian step, or a uniform one.

A step maps a generator and a genome to a new genome in [-1, 1]^n. Walks draw each candidate
from its own generator, seeded by ``(seed, step, try)``, so that a walk is the same walk however
many candidates are evaluated at once (:mod:`analyses.walks.walk`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from landscape.errors import InputError
from landscape.genome import GENE_HIGH, GENE_LOW


class Step(Protocol):
    """A move from one genome to the next."""

    def __call__(self, rng: np.random.Generator, genome: np.ndarray) -> np.ndarray:
        """A new genome near ``genome``; ``genome`` itself is left as it is."""

    def describe(self) -> dict[str, Any]:
        """The step as JSON-ready settings, for a walk's record."""


@dataclass(frozen=True)
class ReplaceStep:
    """The GA's mutation operator at a fixed rate: ``k`` distinct loci get new uniform genes.

    Attributes:
        k: Loci replaced per step (the GA replaces 5 on average).
    """

    k: int = 1

    def __post_init__(self) -> None:
        if self.k < 1:
            raise InputError(f"a replacement step of {self.k} loci: expected at least 1")

    def __call__(self, rng: np.random.Generator, genome: np.ndarray) -> np.ndarray:
        """``genome`` with ``k`` distinct loci, drawn uniformly, given uniform genes."""
        if self.k > genome.size:
            raise InputError(f"a replacement step of {self.k} loci on a genome of {genome.size}: expected at most "
                             f"{genome.size}")
        out = genome.copy()
        loci = rng.choice(genome.size, size=self.k, replace=False)
        out[loci] = rng.uniform(GENE_LOW, GENE_HIGH, size=self.k)
        return out

    def describe(self) -> dict[str, Any]:
        """``{"kind": "replace", "k": k}``."""
        return {"kind": "replace", "k": self.k}


@dataclass(frozen=True)
class GaussianStep:
    """Every locus moves by a Gaussian of standard deviation ``sigma``, clipped to [-1, 1].

    Attributes:
        sigma: Standard deviation per locus, in gene units.
    """

    sigma: float = 0.01

    def __post_init__(self) -> None:
        if not (np.isfinite(self.sigma) and self.sigma > 0):
            raise InputError(f"a Gaussian step of sigma {self.sigma}: expected a positive number")

    def __call__(self, rng: np.random.Generator, genome: np.ndarray) -> np.ndarray:
        """``genome`` plus a Gaussian of ``sigma`` on every locus, clipped to [-1, 1]."""
        return np.clip(genome + rng.normal(0.0, self.sigma, size=genome.size), GENE_LOW, GENE_HIGH)

    def describe(self) -> dict[str, Any]:
        """``{"kind": "gaussian", "sigma": sigma}``."""
        return {"kind": "gaussian", "sigma": self.sigma}


@dataclass(frozen=True)
class UniformStep:
    """Every locus moves by a uniform draw within ``share`` of the gene range, clipped to [-1, 1].

    The perturbation of basin-hopping in the continuous-LON literature (a step bounded by a share
    of the domain, the same on every locus) as opposed to the GA's replacement of a few loci.

    Attributes:
        share: Half-width of the uniform move as a share of the range [-1, 1] (0.1: up to +-0.2).
    """

    share: float = 0.1

    def __post_init__(self) -> None:
        if not (np.isfinite(self.share) and 0 < self.share <= 1):
            raise InputError(f"a uniform step of share {self.share}: expected a share of the range in (0, 1]")

    def __call__(self, rng: np.random.Generator, genome: np.ndarray) -> np.ndarray:
        """``genome`` plus a uniform draw in +-``share`` of the range on every locus, clipped."""
        half = self.share * (GENE_HIGH - GENE_LOW)
        return np.clip(genome + rng.uniform(-half, half, size=genome.size), GENE_LOW, GENE_HIGH)

    def describe(self) -> dict[str, Any]:
        """``{"kind": "uniform", "share": share}``."""
        return {"kind": "uniform", "share": self.share}


def step_of(text: str) -> ReplaceStep | GaussianStep | UniformStep:
    """A step from its command-line form: ``replace:K``, ``gaussian:SIGMA`` or ``uniform:SHARE``.

    Raises:
        InputError: On any other form.
    """
    kind, _, value = text.partition(":")
    if kind in ("gaussian", "uniform") and not value:
        example = "gaussian:0.01" if kind == "gaussian" else "uniform:0.1"
        raise InputError(f"step {text!r}: a {kind} step needs its size, e.g. {example}")
    try:
        if kind == "replace":
            return ReplaceStep(int(value or 1))
        if kind == "gaussian":
            return GaussianStep(float(value))
        if kind == "uniform":
            return UniformStep(float(value))
    except ValueError:
        pass
    raise InputError(f"step {text!r}: expected replace:K (K loci replaced), gaussian:SIGMA (e.g. gaussian:0.01) "
                     "or uniform:SHARE (every locus within SHARE of the range, e.g. uniform:0.1)")
