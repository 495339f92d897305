"""Whether a study's tests can reject at all at its sizes: the smallest p of each rank test, from analyses.stats.

A one-sided Wilcoxon signed-rank test of n pairs cannot go below ``2**-n`` (n = 5 is the first at
which p <= 0.05), and a one-sided Mann-Whitney test of m against n values not below
``1 / C(m + n, m)`` (3 against 3 gives 0.05). Both are computed by :mod:`analyses.stats.power`, not
written here.
"""

from __future__ import annotations

from analyses.output.tables import plural

ALPHA = 0.05
"""The level the commands' tests are judged at (``p <= alpha`` rejects)."""


def least_pairs(alpha: float = ALPHA) -> int:
    """The fewest pairs at which a one-sided Wilcoxon signed-rank test can reach ``p <= alpha``."""
    from analyses.stats.power import wilcoxon_smallest_p

    n = 2
    while wilcoxon_smallest_p(n) > alpha:
        n += 1
    return n


def least_group(alpha: float = ALPHA) -> int:
    """The fewest values a group (as many in each) at which a one-sided Mann-Whitney test can reach ``p <= alpha``."""
    from analyses.stats.power import mann_whitney_smallest_p

    n = 2
    while mann_whitney_smallest_p(n, n) > alpha:
        n += 1
    return n


def pairs_warning(n: int, of: str = "", alpha: float = ALPHA) -> str | None:
    """One line when ``n`` pairs (``of`` says whose) are too few for a one-sided Wilcoxon test to reject, else None.

    Under 2 pairs no test is run (the command says so in its result), so there is nothing to warn of.
    """
    from analyses.stats.power import wilcoxon_smallest_p

    need = least_pairs(alpha)
    if n < 2 or n >= need:
        return None
    return (f"{plural(n, 'pair')}{of}: a one-sided Wilcoxon signed-rank test cannot reach p <= {alpha:g} below "
            f"{need} pairs (its smallest p is {wilcoxon_smallest_p(n):.3g}; analyses.stats, docs/statistics.md), so "
            "no effect can show")


def groups_warning(m: int, n: int, what: str = "runs a set", alpha: float = ALPHA) -> str | None:
    """One line when m against n values are too few for a one-sided Mann-Whitney test to reject, else None.

    Under 2 in a group no test is run, so there is nothing to warn of.
    """
    from analyses.stats.power import mann_whitney_smallest_p

    if min(m, n) < 2 or mann_whitney_smallest_p(m, n) <= alpha:
        return None
    need = least_group(alpha)
    return (f"{m} against {n} {what}: a one-sided Mann-Whitney test cannot reach p <= {alpha:g} (its smallest p is "
            f"{mann_whitney_smallest_p(m, n):.3g}; it needs {need} against {need}; analyses.stats, "
            "docs/statistics.md), so no difference can show")
