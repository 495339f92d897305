"""The paper's other claims as pre-specified tests, fixed before the planned counts (issue 28 section 4).

* **Stagnation** (Fig. 2c-d: "more fixed morphology populations do not realize any fitness
  improvement over evolutionary time"): a run stagnates when its best-so-far does not rise after
  the middle generation (150 of 0-299); set 1 against set 2, one-sided Fisher's exact test (set 1
  stagnates more). Sets 3 and 4 are given beside it, two-sided.
* **Mass blocks make walking harder** (the Fig. 3 text): the final bests of sets 1 and 2 pooled
  above those of sets 3 and 4, one-sided Mann-Whitney; real walkers counted beside (two-sided Fisher).
* **The centre of mass** (the paper's 0.52-0.57 of body height) against its reference: the same
  ratio of uniformly random bodies of each variable set's problem (its 95 % range), and the final
  bests' ratios against that sample, two-sided Mann-Whitney.
* **H2 as a test**: each body locus of a variable set's final bests against uniform genes
  (Kolmogorov-Smirnov, Holm over the loci: generation 0 is uniform genes, so this is the test against
  generation 0's population) and against generation 0's bests, the first bodies selection kept
  (two-sample Kolmogorov-Smirnov, Holm over the loci), and the final populations' spread within a
  run against between runs (Kruskal-Wallis of each locus over the runs' final populations; the median SDs).

Each is a family of its own, tested at alpha 0.05; like the main claims, a test gets a verdict
only when its sets are at their planned counts (the renderer's ``verdict``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

from analyses.replication.collect import ArchivedRun, StudyRuns, biped_of
from analyses.stats import GroupComparison, compare_groups, holm, render
from landscape.registry import rebuild

ALPHA = 0.05
COM_SAMPLES = 1000
"""Uniformly random bodies a variable set's centre-of-mass reference is drawn from (7 ms each on the biped)."""


@dataclass(frozen=True)
class CountTest:
    """Fisher's exact test of a count in two groups.

    Attributes:
        label: What was tested.
        counts: ``(hits, runs)`` of the first group, then of the second.
        alternative: scipy's alternative for the first group's odds over the second's.
        p: The test's p.
    """

    label: str
    counts: tuple[tuple[int, int], tuple[int, int]]
    alternative: str
    p: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def fisher(label: str, first: tuple[int, int], second: tuple[int, int], alternative: str) -> CountTest:
    """Fisher's exact test of ``hits`` of ``runs`` in two groups."""
    table = [[first[0], first[1] - first[0]], [second[0], second[1] - second[0]]]
    return CountTest(label, (first, second), alternative, float(stats.fisher_exact(table, alternative=alternative)[1]))


def stagnated(run: ArchivedRun) -> bool:
    """Whether the run's best did not rise after its middle generation (150 of 0-299)."""
    curve = run.best_curve
    return bool(curve[-1] <= curve[len(curve) // 2])


@dataclass(frozen=True)
class ComReference:
    """A variable set's centre-of-mass ratio against uniformly random bodies of its problem.

    Attributes:
        label: The set.
        low: The uniform bodies' 2.5 % quantile.
        high: Their 97.5 % quantile.
        final_median: The final bests' median ratio.
        within_paper: Final bests within the paper's 0.52-0.57, and uniform bodies' share there.
        test: The final bests' ratios against the uniform sample (two-sided Mann-Whitney).
    """

    label: str
    low: float
    high: float
    final_median: float
    within_paper: tuple[int, float]
    test: GroupComparison | None


@dataclass(frozen=True)
class BodyTest:
    """H2 for one variable set: its final bodies against uniform genes, and within-run against between-run spread.

    Attributes:
        label: The set.
        loci: The body loci's names.
        ks_p: Each locus's Kolmogorov-Smirnov p of the final bests against Uniform(-1, 1).
        ks_holm: Those p's, Holm-adjusted over the loci.
        start_p: Each locus's two-sample Kolmogorov-Smirnov p of the final bests against generation 0's bests.
        start_holm: Those p's, Holm-adjusted over the loci.
        within_sd: The median over runs of each locus's SD in a run's final population.
        between_sd: Each locus's SD over the runs' final bests.
        kruskal_p: Each locus's Kruskal-Wallis p over the runs' final populations (runs differ).
    """

    label: str
    loci: tuple[str, ...]
    ks_p: tuple[float, ...]
    ks_holm: tuple[float, ...]
    start_p: tuple[float, ...]
    start_holm: tuple[float, ...]
    within_sd: tuple[float, ...]
    between_sd: tuple[float, ...]
    kruskal_p: tuple[float, ...]


@dataclass(frozen=True)
class SecondaryClaims:
    """The pre-specified secondary tests (None where the sets are not archived, 2 runs each at least)."""

    stagnation: CountTest | None
    stagnation_blocks: CountTest | None
    blocks: GroupComparison | None
    block_walkers: CountTest | None
    com: tuple[ComReference, ...]
    bodies: tuple[BodyTest, ...]


def _com_reference(runs: StudyRuns, label: str, samples: int, seed: int) -> ComReference | None:
    mine = runs.of(label)
    problem = rebuild(mine[0].problem) if mine else None
    biped, _ = biped_of(problem) if problem is not None else (None, None)
    if len(mine) < 2 or not hasattr(biped, "morphology") or not mine[0].body_genes.size:
        return None
    rng = np.random.default_rng([seed, samples])
    loci = biped.layout.morphology_loci
    genome = mine[0].full_genome.copy()
    ratios = []
    for _ in range(samples):
        genome[loci] = rng.uniform(-1.0, 1.0, loci.size)
        ratios.append(biped.morphology(genome).com_height_ratio)
    ref = np.array(ratios)
    final = np.array([r.com_height_ratio for r in mine])
    test = (compare_groups(final, ref, names=(f"set {label} final bests", "uniform bodies"),
                           alternative="two-sided", seed=seed) if final.size >= 2 else None)
    return ComReference(label, float(np.quantile(ref, 0.025)), float(np.quantile(ref, 0.975)), float(np.median(final)),
                        (int(np.sum((final >= 0.52) & (final <= 0.57))), float(np.mean((ref >= 0.52) & (ref <= 0.57)))),
                        test)


def _body_test(runs: StudyRuns, label: str) -> BodyTest | None:
    mine = runs.of(label)
    if len(mine) < 2 or not mine[0].body_genes.size:
        return None
    layout = rebuild(mine[0].problem).layout
    names = tuple(layout.names[i] for i in layout.morphology_loci)
    finals = np.array([r.body_genes for r in mine])
    ks = [float(stats.kstest(finals[:, j], "uniform", args=(-1.0, 2.0)).pvalue) for j in range(len(names))]
    family = holm({n: p for n, p in zip(names, ks, strict=True)}, family=f"H2, set {label}'s body loci")
    starts = np.array([r.start_body_genes for r in mine])
    start = [float(stats.ks_2samp(finals[:, j], starts[:, j]).pvalue) for j in range(len(names))]
    start_family = holm({n: p for n, p in zip(names, start, strict=True)},
                        family=f"H2, set {label}'s body loci against generation 0")
    within = [float(np.median([np.std(r.population_body_genes[:, j], ddof=1) for r in mine]))
              for j in range(len(names))]
    kruskal = []
    for j in range(len(names)):
        groups = [r.population_body_genes[:, j] for r in mine]
        spread = any(np.ptp(g) > 0 for g in groups) or np.ptp(np.concatenate(groups)) > 0
        kruskal.append(float(stats.kruskal(*groups).pvalue) if spread else 1.0)
    return BodyTest(label, names, tuple(ks), family.adjusted, tuple(start), start_family.adjusted, tuple(within),
                    tuple(float(np.std(finals[:, j], ddof=1)) for j in range(len(names))), tuple(kruskal))


def assess_secondary(runs: StudyRuns, *, seed: int = 0, com_samples: int = COM_SAMPLES) -> SecondaryClaims:
    """The pre-specified secondary tests on whatever the study holds so far (see the module docstring)."""
    sets = {x: runs.of(x) for x in ("1", "2", "3", "4")}
    enough = {x: len(v) >= 2 for x, v in sets.items()}

    def count(x: str) -> tuple[int, int]:
        return sum(stagnated(r) for r in sets[x]), len(sets[x])

    stag = fisher("set 1 stagnates more than set 2", count("1"), count("2"), "greater") if (
        enough["1"] and enough["2"]) else None
    stag_blocks = fisher("set 3 vs set 4, stagnation", count("3"), count("4"), "two-sided") if (
        enough["3"] and enough["4"]) else None
    blocks = walkers = None
    if all(enough.values()):
        free = np.concatenate([runs.fitness("1"), runs.fitness("2")])
        held = np.concatenate([runs.fitness("3"), runs.fitness("4")])
        blocks = compare_groups(free, held, names=("sets 1+2", "sets 3+4"), alpha=ALPHA, seed=seed)
        walk = [sum(r.walker for x in pair for r in sets[x]) for pair in (("1", "2"), ("3", "4"))]
        walkers = fisher("sets 1+2 vs sets 3+4, real walkers", (walk[0], len(free)), (walk[1], len(held)), "two-sided")
    com = tuple(c for c in (_com_reference(runs, x, com_samples, seed) for x in ("2", "4")) if c is not None)
    bodies = tuple(b for b in (_body_test(runs, x) for x in ("2", "4")) if b is not None)
    return SecondaryClaims(stag, stag_blocks, blocks, walkers, com, bodies)


def _count(t: CountTest, verdict: bool) -> str:
    (a, n), (b, m) = t.counts
    word = "" if not verdict else ("; rejected" if t.p <= ALPHA else "; not rejected")
    return f"{t.label}: {a} of {n} against {b} of {m}, Fisher's exact p = {t.p:.2g} ({t.alternative}){word}"


def secondary_lines(s: SecondaryClaims, *, verdict: bool) -> list[str]:
    """The report's section on the pre-specified secondary tests (no verdict words with ``verdict=False``)."""
    lines = ["## The paper's other claims, as pre-specified tests", "",
             "Fixed before the planned counts (issue 28), each a family of its own at alpha 0.05"
             + ("." if verdict else "; at this stage interim: estimates and p, no verdicts."), ""]
    if s.stagnation is not None:
        lines.append("- **Stagnation** (Fig. 2c-d; a run stagnates when its best does not rise after generation 150): "
                     + _count(s.stagnation, verdict)
                     + ("" if s.stagnation_blocks is None else f"; beside it, {_count(s.stagnation_blocks, False)}")
                     + ".")
    if s.blocks is not None:
        lines.append(f"- **Mass blocks make walking harder** (Fig. 3's text): {render(s.blocks, verdict=verdict)}; "
                     f"{_count(s.block_walkers, False)}.")
    for c in s.com:
        test = "" if c.test is None else f"; {render(c.test, verdict=verdict)}"
        lines.append(f"- **Centre of mass, set {c.label}** (the paper: 0.52-0.57 of body height): uniformly random "
                     f"bodies of its problem give {c.low:.3f}-{c.high:.3f} (95 %, {COM_SAMPLES} bodies) and lie within "
                     f"0.52-0.57 {c.within_paper[1]:.0%} of the time; its final bests' median {c.final_median:.3f}, "
                     f"{c.within_paper[0]} within 0.52-0.57{test}.")
    for b in s.bodies:
        cells = "; ".join(f"{n}: KS p {p:.2g} (Holm {h:.2g}), against generation 0's bests {q:.2g} (Holm {g:.2g}), "
                          f"SD within a run {w:.2f}, between runs {v:.2f}, "
                          f"Kruskal-Wallis over runs p {'< 1e-300' if k == 0 else f'{k:.2g}'}"
                          for n, p, h, q, g, w, v, k in zip(b.loci, b.ks_p, b.ks_holm, b.start_p, b.start_holm,
                                                            b.within_sd, b.between_sd, b.kruskal_p, strict=True))
        lines.append(f"- **H2, set {b.label}** (final bests' body genes against uniform genes, which generation 0 is "
                     f"drawn from, and against generation 0's bests; each run's final population's spread against "
                     f"the spread between runs; `bodies.png`'s pooled boxes show the spread between runs): {cells}.")
    return [*lines, ""]
