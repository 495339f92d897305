"""Aligning two controllers before a path is drawn between them.

A network's hidden neurons can be relabelled in 3! ways without changing what it computes, so two
genomes that are the same controller up to labels can sit far apart in genome space, with a
barrier between them that is an artefact of the labelling. Before a path is searched, B's hidden
neurons are relabelled to the permutation that brings its control genes nearest to A's
(Euclidean). The relabelled network gives the same outputs up to rounding (a few changed sums);
for a chaotic gait that rounding can move fitness, so the detector reports B's fitness after the
relabelling beside the stored one.

The relabelling applies to a problem whose control loci are the biped network's
(:data:`landscape.biped.controller.WEIGHT_NAMES`, in order); for any other problem B is left as it is.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from landscape.biped.controller import HIDDEN_PERMUTATIONS, WEIGHT_NAMES, permuted_weight_order
from landscape.fixed_order import norm
from landscape.genome import GenomeLayout


@dataclass(frozen=True)
class Alignment:
    """B relabelled to A.

    Attributes:
        genome: B with its hidden neurons relabelled (B itself if nothing applies).
        permutation: The relabelling (hidden neuron ``j`` of B becomes ``permutation[j]``).
        applies: Whether the problem's control genes are the biped network's.
        distance_before: ``|B - A|`` over the control genes.
        distance_after: The same after the relabelling.
    """

    genome: np.ndarray
    permutation: tuple[int, ...]
    applies: bool
    distance_before: float
    distance_after: float


def network_loci(layout: GenomeLayout) -> np.ndarray | None:
    """The genome indices of the 60 network weights in :data:`WEIGHT_NAMES` order, or ``None``."""
    ctrl = layout.control_loci
    if tuple(layout.loci[i].name for i in ctrl) != WEIGHT_NAMES:
        return None
    return ctrl


def align_hidden(layout: GenomeLayout, a: np.ndarray, b: np.ndarray) -> Alignment:
    """The relabelling of B's hidden neurons nearest to A (ties go to the identity, tried first)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    loci = network_loci(layout)
    ctrl = layout.control_loci
    before = norm(a[ctrl] - b[ctrl])
    if loci is None:
        return Alignment(b, tuple(range(3)), False, before, before)
    best = None
    for perm in HIDDEN_PERMUTATIONS:
        moved = b.copy()
        moved[loci] = b[loci][permuted_weight_order(perm)]
        d = norm(a[loci] - moved[loci])
        if best is None or d < best[0]:
            best = (d, perm, moved)
    assert best is not None
    return Alignment(best[2], best[1], True, before, best[0])
