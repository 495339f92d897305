"""Knockouts: what each of a child's edits, and morphology against control, contributed (Fig. 5).

A child differs from its parent by *edits*. A mutant's edits are its point mutations, one locus
each. A crossover child's edits are the two segments it took from its second parent: the
morphological loci and the control loci among them (the parent is the first parent).

The work comes in two halves, so that many knockouts can share one batch of evaluations:

1. :func:`plan` lists the genomes to evaluate: the parent with every subset of the edits applied
   when there are at most ``max_subset_edits`` of them (default 10: 1024 genomes), else the
   parent with each edit alone, the child with each edit undone, and the four morphology x
   control combinations.
2. :func:`decompose` turns their fitnesses into a :class:`Knockout`: the paper's Fig. 5 numbers
   (morphology undone, control undone), the 2 x 2 decomposition ``gain = morphology_part +
   control_part + interaction`` with its sign-epistasis label, each edit's effects, and, from a
   full set of subsets, every interaction term (see :mod:`analyses.epistasis`).

``morphology_part`` is the morphological edits applied alone to the parent, ``control_part``
the control edits alone, and ``interaction`` the rest. The paper's own split (Fig. 5: 2.3 and
5.84) is ``paper_morphology_contribution = child - morphology undone`` and
``paper_control_contribution = morphology undone - parent``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from analyses.knockout.epistasis import moebius, sign_label
from landscape.genome import GenomeLayout


@dataclass(frozen=True)
class Edit:
    """A set of loci the child took a new value at.

    Attributes:
        kind: ``control`` or ``morphology``.
        loci: The loci, ascending.
        old: The parent's genes there.
        new: The child's genes there.
        name: A readable name (``locus 10 (lower_leg_radius)``, ``control segment``).
    """

    kind: str
    loci: tuple[int, ...]
    old: tuple[float, ...]
    new: tuple[float, ...]
    name: str


def mutation_edits(parent: np.ndarray, child: np.ndarray, layout: GenomeLayout) -> list[Edit]:
    """One edit per locus where a mutant differs from its parent."""
    return [Edit(layout.kinds[i], (int(i),), (float(parent[i]),), (float(child[i]),),
                 f"locus {int(i)} ({layout.names[i]})") for i in np.flatnonzero(parent != child)]


def segment_edits(parent1: np.ndarray, child: np.ndarray, layout: GenomeLayout) -> list[Edit]:
    """The morphological and the control loci a crossover child took from its second parent.

    Only loci whose value differs from ``parent1`` count; an empty segment gives no edit.
    """
    out = []
    differ = parent1 != child
    for kind, idx in (("morphology", layout.morphology_loci), ("control", layout.control_loci)):
        loci = [int(i) for i in idx if differ[i]]
        if loci:
            out.append(Edit(kind, tuple(loci), tuple(float(parent1[i]) for i in loci),
                            tuple(float(child[i]) for i in loci), _segment_name(kind, len(loci))))
    return out


def _segment_name(kind: str, n: int) -> str:
    return f"{kind} segment ({n} {'locus' if n == 1 else 'loci'})"


def apply(parent: np.ndarray, edits: Sequence[Edit], mask: int) -> np.ndarray:
    """The parent with the edits whose bits are set in ``mask`` applied."""
    g = np.array(parent, dtype=np.float64)
    for i, e in enumerate(edits):
        if mask >> i & 1:
            g[list(e.loci)] = e.new
    return g


def _group_masks(edits: Sequence[Edit]) -> tuple[int, int]:
    morph = sum(1 << i for i, e in enumerate(edits) if e.kind == "morphology")
    return morph, ((1 << len(edits)) - 1) & ~morph


def plan(edits: Sequence[Edit], *, max_subset_edits: int = 10) -> list[int]:
    """The subsets of edits (as bit masks) whose fitness a knockout needs, without repeats."""
    n = len(edits)
    full = (1 << n) - 1
    if n <= max_subset_edits:
        return list(range(1 << n))
    morph, control = _group_masks(edits)
    masks = [0, full, morph, control, *[1 << i for i in range(n)], *[full ^ (1 << i) for i in range(n)]]
    return list(dict.fromkeys(masks))


@dataclass(frozen=True)
class EditEffect:
    """One edit's effects.

    Attributes:
        kind: ``control`` or ``morphology``.
        loci: Its loci.
        name: Its readable name.
        old: The parent's genes.
        new: The child's genes.
        alone_fitness: The parent with only this edit.
        undone_fitness: The child with only this edit undone.
        additive: ``alone_fitness - parent``: its effect on the parent.
        in_child: ``child - undone_fitness``: its effect in the child.
    """

    kind: str
    loci: tuple[int, ...]
    name: str
    old: tuple[float, ...]
    new: tuple[float, ...]
    alone_fitness: float
    undone_fitness: float
    additive: float
    in_child: float


@dataclass(frozen=True)
class Knockout:
    """The decomposition of one child's gain over its parent.

    Attributes:
        parent_fitness: The parent's fitness.
        child_fitness: The child's fitness.
        gain: ``child - parent``.
        morphology_undone_fitness: The child with its morphological edits undone (Fig. 5's third agent).
        control_undone_fitness: The child with its control edits undone.
        morphology_part: The morphological edits alone, on the parent.
        control_part: The control edits alone, on the parent.
        interaction: ``gain - morphology_part - control_part``.
        label: Sign epistasis of the morphology x control pair; ``none`` when either is empty.
        paper_morphology_contribution: ``child - morphology undone`` (Fig. 5's 2.3).
        paper_control_contribution: ``morphology undone - parent`` (Fig. 5's 5.84).
        morphology_edits: How many edits are morphological.
        control_edits: How many are control.
        edits: Each edit's effects.
        interactions: Every interaction term of order 2 or more as ``(edit indices, value)``,
            when every subset was evaluated; else ``None``.
        evaluations: Distinct genomes the knockout needed (parent and child included).
    """

    parent_fitness: float
    child_fitness: float
    gain: float
    morphology_undone_fitness: float
    control_undone_fitness: float
    morphology_part: float
    control_part: float
    interaction: float
    label: str
    paper_morphology_contribution: float
    paper_control_contribution: float
    morphology_edits: int
    control_edits: int
    edits: tuple[EditEffect, ...]
    interactions: tuple[tuple[tuple[int, ...], float], ...] | None
    evaluations: int

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)


def decompose(edits: Sequence[Edit], fitness: dict[int, float], *, tol: float = 1e-9) -> Knockout:
    """Decomposes a child's gain from the fitnesses of the subsets :func:`plan` listed.

    Args:
        edits: The child's edits.
        fitness: Fitness by subset bit mask; must cover ``plan(edits, ...)``.
        tol: Interactions no larger than this count as none in the label.
    """
    n = len(edits)
    full = (1 << n) - 1
    morph, control = _group_masks(edits)
    f00, f11 = fitness[0], fitness[full]
    f10, f01 = fitness[morph], fitness[control]  # morphology alone = control undone, and vice versa
    effects = tuple(EditEffect(
        kind=e.kind, loci=e.loci, name=e.name, old=e.old, new=e.new, alone_fitness=fitness[1 << i],
        undone_fitness=fitness[full ^ (1 << i)], additive=fitness[1 << i] - f00,
        in_child=f11 - fitness[full ^ (1 << i)]) for i, e in enumerate(edits))
    interactions = None
    if len(fitness) >= 1 << n and all(m in fitness for m in range(1 << n)):
        terms = moebius([fitness[m] for m in range(1 << n)])
        interactions = tuple((tuple(i for i in range(n) if m >> i & 1), float(terms[m]))
                             for m in range(1 << n) if m.bit_count() >= 2)
    both = morph != 0 and control != 0
    return Knockout(
        parent_fitness=f00, child_fitness=f11, gain=f11 - f00,
        morphology_undone_fitness=f01, control_undone_fitness=f10,
        morphology_part=f10 - f00, control_part=f01 - f00, interaction=f11 - f10 - f01 + f00,
        label=sign_label(f00, f10, f01, f11, tol=tol) if both else "none",
        paper_morphology_contribution=f11 - f01, paper_control_contribution=f01 - f00,
        morphology_edits=bin(morph).count("1"), control_edits=bin(control).count("1"),
        edits=effects, interactions=interactions, evaluations=len(fitness))
