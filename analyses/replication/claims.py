"""The paper's claims as tests over a study's archived runs, one family for Holm's correction per experiment.

* **H1** set 2 (variable body) finds fitter gaits than set 1 (fixed): one-sided Mann-Whitney on the
  final bests, and again on the final bests scored on the smoothed landscape (the winner's curse);
* **H3** set 2 above set 1t (the body of each set-2 final best, fixed, evolved again from a new
  seed): the search through the body mattered, beyond the body it found;
* **H4** set 4 (variable body, blocks) no better than set 3 (fixed, blocks): the paper's claim is
  one-sided, so its primary is the non-superiority test (set 4 not above set 3 by the margin, A12
  0.71: the smallest effect of interest, Vargha and Delaney's "large", the effect H1 is judged by);
  the two one-sided tests of equivalence ("a large effect is excluded either way") stand beside it.
  Declared at 16 runs a set, before the planned 20 (issue 28 section 4); its power at 20/20 for
  equal sets, simulated, is 0.71 (TOST: 0.41; ``docs/statistics.md``).

The paper ran two experiments, bodies without mass blocks (sets 1 and 2, Fig. 2) and with them
(sets 3 and 4, Fig. 3), and each claim belongs to one; so Holm's correction runs over each
experiment's claims (H1, H1 smoothed and H3; H4), as two families. In one family of four, H4 could
not be shown at the paper's counts: at Holm's strictest step (0.05 / 4) a TOST of 20 runs against 20
showed equal sets equivalent within 0.21 in 0 of 1000 simulated pairs (0.40 at 0.05;
``docs/statistics.md``). A claim whose sets are not yet archived (2 runs at least each) is left out
of its family, and the report says so. Each test carries A12 with its interval and, when it does
not reject, the smallest effect it could have detected at its sizes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from analyses.replication.collect import StudyRuns
from analyses.replication.rescore import Rescores
from analyses.stats import (
    EquivalenceTest,
    GroupComparison,
    HolmFamily,
    PairedComparison,
    compare_groups,
    compare_pairs,
    equivalence_test,
    holm,
)
from landscape.registry import rebuild

FAMILY = "the claims without mass blocks (H1, H1 smoothed, H3)"
BLOCKS_FAMILY = "the claims with mass blocks (H4)"
H4_MARGIN = 0.21
"""Set 4 counts as no better than set 3 when A12 is within 0.5 +- 0.21 (0.29-0.71): 0.71 is Vargha and
Delaney's 'large' effect, the size H1 is judged by. A narrower margin cannot be shown at the study's
sizes: at 20 runs against 20 this one is shown for truly equal sets 39 % of the time, at 30 against 30
75 % (``docs/statistics.md``)."""


@dataclass(frozen=True)
class Claims:
    """The tests of the paper's claims on a study, with Holm's correction over each experiment's.

    Attributes:
        h1: Set 2 > set 1 on the final bests (``None`` until both have 2 runs).
        h1_smoothed: The same on the final bests scored on the smoothed landscape.
        h3: Set 2 > set 1t.
        h4: Set 4 ~ set 3 within ``H4_MARGIN``, its primary the non-superiority half (``p_upper``).
        families: Holm's correction over each experiment's tests present (without mass blocks, then
            with them; an experiment with none is left out).
        missing: Claims left out, each with why.
        h3_paired: H3 again, each set-2 run paired with the set-1t run that holds its body (one-sided
            Wilcoxon signed-rank): a check on the unpaired test, outside the families.
    """

    h1: GroupComparison | None
    h1_smoothed: GroupComparison | None
    h3: GroupComparison | None
    h4: EquivalenceTest | None
    families: tuple[HolmFamily, ...]
    missing: tuple[str, ...]
    h3_paired: PairedComparison | None = None

    def family_of(self, label: str) -> HolmFamily | None:
        """The family that holds the test ``label`` (None when none does)."""
        return next((f for f in self.families if label in f.labels), None)


def _enough(*groups: np.ndarray) -> bool:
    return all(g.size >= 2 for g in groups)


def transplant_pairs(runs: StudyRuns) -> tuple[np.ndarray, np.ndarray]:
    """The final bests of set 2 and of set 1t, paired by body: run i of set 1t holds set 2's run i's body."""
    mine = runs.of("2")
    if not mine:
        return np.zeros(0), np.zeros(0)
    loci = rebuild(mine[0].problem).layout.morphology_loci
    pairs = [(r.fitness, t.fitness) for t in runs.of("1t") for r in mine
             if np.array_equal(t.full_genome[loci], r.body_genes)]
    return np.array([a for a, _ in pairs], dtype=float), np.array([b for _, b in pairs], dtype=float)


def assess_claims(runs: StudyRuns, rescores: Rescores | None, *, alpha: float = 0.05, seed: int = 0) -> Claims:
    """Tests H1 (also smoothed), H3 and H4 on whatever the study holds so far."""
    missing = []
    s1, s2, s3, s4, s1t = (runs.fitness(x) for x in ("1", "2", "3", "4", "1t"))
    h1 = h1s = h3 = h4 = h3p = None
    if _enough(s1, s2):
        h1 = compare_groups(s2, s1, names=("set 2", "set 1"), alpha=alpha, seed=seed)
    else:
        missing.append("H1: sets 1 and 2 need 2 archived runs each")
    if rescores is not None and _enough(rescores.of("1", "smoothed"), rescores.of("2", "smoothed")):
        h1s = compare_groups(rescores.of("2", "smoothed"), rescores.of("1", "smoothed"),
                             names=("set 2 smoothed", "set 1 smoothed"), alpha=alpha, seed=seed)
    else:
        missing.append("H1 smoothed: needs the rescoring, and 2 archived runs in sets 1 and 2")
    if _enough(s2, s1t):
        h3 = compare_groups(s2, s1t, names=("set 2", "set 1t"), alpha=alpha, seed=seed)
        paired = transplant_pairs(runs)
        if paired[0].size >= 2:
            h3p = compare_pairs(*paired, names=("set 2", "set 1t with its body"), alpha=alpha, seed=seed)
    else:
        missing.append("H3: sets 2 and 1t need 2 archived runs each")
    if _enough(s3, s4):
        h4 = equivalence_test(s4, s3, margin=H4_MARGIN, alpha=alpha, names=("set 4", "set 3"), seed=seed,
                              primary="non-superiority")
    else:
        missing.append("H4: sets 3 and 4 need 2 archived runs each")
    families = []
    for name, tests in ((FAMILY, (h1, h1s, h3)), (BLOCKS_FAMILY, (h4,))):
        present = [t for t in tests if t is not None]
        if present:
            families.append(holm(present, family=name, alpha=alpha))
    return Claims(h1=h1, h1_smoothed=h1s, h3=h3, h4=h4, families=tuple(families), missing=tuple(missing),
                  h3_paired=h3p)
