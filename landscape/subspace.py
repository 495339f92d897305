"""A subspace of a problem: some loci held at given genes, the rest free.

:func:`freeze` gives the same problem with the chosen loci fixed, as a problem of its own over
the remaining loci (in their order), so every analysis that takes a problem takes a subspace too,
and it round-trips through a store like any other. :func:`freeze_morphology` is the
fixed-morphology side of every comparison the landscape analyses make: the controller's space
with the body held at the range midpoints (gene 0, the paper's fixed body) or at the body of a
given genome.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout
from landscape.problem import Problem
from landscape.registry import normalize, rebuild, register_problem


class Subspace:
    """A problem with some loci held fixed; see :func:`freeze`.

    Attributes:
        problem: The whole problem.
        loci: The held loci, ascending.
        values: The gene each is held at.
        free: The free loci of the whole genome, ascending: locus ``i`` of this problem is locus
            ``free[i]`` of the whole one.
        layout: The free loci's layout.
        config: The whole problem's config.
        name: ``<whole problem's name>/<label>``.
    """

    def __init__(self, problem: Problem, loci: Sequence[int], values: Sequence[float], *, label: str | None = None):
        n = len(problem.layout)
        idx = [int(i) for i in loci]
        if len(idx) != len(values):
            raise ValueError(f"{len(idx)} loci but {len(values)} values; give one value per locus")
        if len(set(idx)) != len(idx) or any(not 0 <= i < n for i in idx):
            raise ValueError(f"loci {idx}: expected distinct loci of the genome, 0 to {n - 1}")
        if len(idx) >= n:
            raise ValueError(f"freezing all {n} loci leaves nothing free; leave at least one locus free")
        order = np.argsort(idx)
        self.problem = problem
        self.loci = np.array(idx, dtype=np.intp)[order]
        whole = np.zeros(n)
        whole[self.loci] = np.asarray(values, dtype=np.float64)[order]
        self._template = problem.layout.validate(whole).copy()  # the held genes, checked once
        self.values = self._template[self.loci]
        self.free = np.setdiff1d(np.arange(n), self.loci)
        for a in (self.loci, self.values, self.free):
            a.setflags(write=False)
        self.layout = GenomeLayout(tuple(problem.layout.loci[i] for i in self.free))
        self.config = problem.config
        self.label = label if label is not None else f"{len(idx)}-frozen"
        self.name = f"{problem.name}/{self.label}"

    def __repr__(self) -> str:
        return f"Subspace({self.problem!r}, {len(self.loci)} loci held, genome_length={len(self.layout)})"

    def embed(self, genome: object) -> np.ndarray:
        """The whole problem's genome: the free genes where they go, the held genes elsewhere.

        Raises:
            ValueError: On a genome this subspace's layout refuses.
        """
        g = self.layout.validate(genome)
        whole = self._template.copy()
        whole[self.free] = g
        return whole

    def project(self, genome: object) -> np.ndarray:
        """The free genes of a whole genome (the inverse of :meth:`embed` on this subspace)."""
        return self.problem.layout.validate(genome)[self.free].copy()

    def evaluate(self, genome: object, *, trajectory: bool = False, **kwargs: Any) -> Evaluation:
        """Evaluates the embedded genome on the whole problem (extra keywords are passed on)."""
        return self.problem.evaluate(self.embed(genome), trajectory=trajectory, **kwargs)

    def describe(self) -> dict[str, Any]:
        """The whole problem's description, the held loci and their genes (exact: JSON floats round-trip)."""
        inner = self.problem.describe()
        rebuildable = normalize(inner).get("factory") is not None  # a subspace of what cannot be rebuilt cannot be
        return {"factory": "subspace" if rebuildable else None,
                "args": {"problem": inner, "loci": [int(i) for i in self.loci],
                         "values": [float(v) for v in self.values], "label": self.label},
                "name": self.name, "genome_length": len(self.layout)}


def freeze(problem: Problem, loci: Sequence[int], values: Sequence[float], *, label: str | None = None) -> Subspace:
    """The problem with ``loci`` held at the genes ``values``, over the other loci.

    Args:
        problem: Any problem.
        loci: Loci of its genome to hold.
        values: The gene, in [-1, 1], to hold each at.
        label: A short name for the subspace (its name is ``<problem>/<label>``).

    Raises:
        ValueError: On repeated or out-of-range loci, genes outside [-1, 1], or nothing left free.
    """
    return Subspace(problem, loci, values, label=label)


def freeze_morphology(problem: Problem, genome: object | None = None) -> Subspace:
    """The control-only space: every morphological locus held, at a genome's body or the midpoints.

    Args:
        problem: A problem with morphological loci.
        genome: A whole genome whose body to hold; ``None`` holds every body parameter at the
            midpoint of its range (gene 0: the paper's fixed morphology).

    Raises:
        ValueError: If the problem has no morphological locus, or on a bad genome.
    """
    morph = problem.layout.morphology_loci
    if morph.size == 0:
        raise ValueError(f"{problem.name} has no morphological locus to freeze; it is control-only already")
    if genome is None:
        return Subspace(problem, morph, np.zeros(morph.size), label="morphology-midpoint")
    g = problem.layout.validate(genome)
    return Subspace(problem, morph, g[morph], label="morphology-held")


@register_problem("subspace")
def _subspace(problem: dict[str, Any], loci: list[int], values: list[float], label: str | None = None) -> Subspace:
    return Subspace(rebuild(problem), loci, values, label=label)
