"""Statistics shared by the landscape analyses: every verdict with its effect size, its multiplicity and its power.

Two groups (final bests of two run sets)::

    compare_groups(x, y, *, names=("x", "y"), alternative="greater", alpha=0.05, confidence=0.95, seed=0,
                   label=None) -> GroupComparison
        Mann-Whitney (exact where :mod:`.exactness` says), A12 with its BCa interval, the sizes, the
        smallest possible p and the smallest A12 detectable with power 0.8 (``detectable``).
    a12(x, y) -> float;  a12_effect(x, y, *, confidence=0.95, seed=0) -> EffectSize

Pairs (after, before; a child and its parent)::

    compare_pairs(after, before, *, names=("after", "before"), alternative="greater", alpha=0.05,
                  confidence=0.95, seed=0, label=None) -> PairedComparison
        Wilcoxon signed-rank, the matched-pairs rank-biserial r_rb with its interval, its power.
    rank_biserial(after, before) -> float

Equivalence ("set 4 no better than set 3")::

    equivalence_test(x, y, *, margin=0.21, alpha=0.05, names=("x", "y"), seed=0, label=None) -> EquivalenceTest
        Two one-sided Brunner-Munzel tests that |A12 - 0.5| < margin; ``p_upper`` alone is non-superiority.
    detectable_margin(m, n, *, alpha=0.05, power=0.8) -> float | None
    equivalence_power(m, n, margin, *, alpha=0.05) -> float     (equal groups shown within margin)

A family of tests::

    holm(tests, *, family, alpha=0.05) -> HolmFamily     (tests: {label: p} or results with .label and .p)
    holm_adjust(p) -> np.ndarray

Power::

    mann_whitney_power(a12, m, n, *, alpha=0.05, alternative="greater", draws=2000, seed=0) -> float
    detectable_a12(m, n, *, alpha=0.05, alternative="greater", power=0.8, draws=2000, seed=0) -> float | None
    wilcoxon_power(r_rb, n, ...) -> float;  detectable_rank_biserial(n, ...) -> float | None
    mann_whitney_smallest_p(m, n, *, alternative="greater") -> float;  wilcoxon_smallest_p(n, ...) -> float

Looks at growing data::

    simulate_looks(test, looks, *, a12=0.5, alpha=0.05, margin=0.21, draws=4000, seed=0) -> LookErrors
        The rejection rate at each look, at the final look alone and at any look (``mann-whitney``,
        ``tost``, ``non-superiority``); ``brunner_munzel_p(x, y, value, alternative)`` row by row.

Run sets::

    ecdf(values, *, name="", confidence=0.95) -> ECDF;  ecdfs({name: values}) -> tuple[ECDF, ...]
    expected_running_time(hitting_times, budgets, *, name="", target="", confidence=0.95, seed=0) -> RunningTime
    hitting_time(evaluations, best, target) -> float | None
    draw_ecdfs(ax, ecdfs, *, xlabel="final best") -> None

Text for reports::

    render(result, family=None) -> str     (one line: effect [interval], p, Holm p, verdict, detectable effect)
    render_family(family) -> str

And the median's interval every landscape measure reports: ``median_interval(values, seed=0, confidence=0.95)``.
Every function raises :class:`landscape.errors.InputError` (one line) on fewer than 2 values, a NaN, or a level
out of range. ``docs/statistics.md`` states each definition and choice.
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "median_interval": "bootstrap",
    "EffectSize": "effect_size",
    "a12": "vargha_delaney", "a12_effect": "vargha_delaney",
    "GroupComparison": "two_groups", "compare_groups": "two_groups",
    "PairedComparison": "paired", "compare_pairs": "paired", "rank_biserial": "paired",
    "EquivalenceTest": "equivalence", "equivalence_test": "equivalence", "detectable_margin": "equivalence",
    "equivalence_power": "equivalence",
    "HolmFamily": "multiplicity", "holm": "multiplicity", "holm_adjust": "multiplicity",
    "mann_whitney_power": "power", "detectable_a12": "power", "wilcoxon_power": "power",
    "detectable_rank_biserial": "power", "mann_whitney_smallest_p": "power", "wilcoxon_smallest_p": "power",
    "ECDF": "empirical_cdf", "ecdf": "empirical_cdf", "ecdfs": "empirical_cdf",
    "RunningTime": "running_time", "expected_running_time": "running_time", "hitting_time": "running_time",
    "draw_ecdfs": "figure",
    "render": "text", "render_family": "text",
    "LookErrors": "sequential", "simulate_looks": "sequential", "brunner_munzel_p": "sequential",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
