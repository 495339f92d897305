"""The replication's looks at its data, and the error rates of its tests over them (issue 28 section 2).

The report was remade at every stage, and until this scheme its headlines gave verdicts at each:
read that way, the chance of a false "shown" is that of any look rejecting. The scheme chosen
(``docs/statistics.md``): **verdicts only at the planned counts**. A claim whose two sets are short
of their planned counts is an interim look: the report gives its estimate and intervals, labelled
interim, and no verdict words. Its error is then the final look's alone, which this module
simulates over the real sequence of looks beside the error of a verdict at every look.

The looks are every committed report's sizes (``git log -- reports/replication/summary.json``),
those of the same sizes counted once (the same data), and the planned counts last. Run it with
``python -m analyses.replication.looks`` (about 10 s).
"""

from __future__ import annotations

from dataclasses import dataclass

from analyses.stats.sequential import LookErrors, simulate_looks

H1_LOOKS = ((2, 2), (2, 3), (3, 3), (3, 4), (4, 4), (8, 8), (10, 10), (11, 11), (12, 12), (13, 13), (14, 14),
            (16, 16), (30, 30))
"""(set 2, set 1) at every committed report that tested H1 (first 2, 2 at e948d26; 16, 16 at 6d26be1), then the plan."""
H4_LOOKS = ((2, 2), (2, 3), (3, 3), (4, 4), (8, 8), (10, 10), (12, 12), (13, 14), (16, 16), (20, 20))
"""(set 4, set 3) at every committed report that tested H4 (first 2, 2 at e948d26), then the plan."""
H1_NAMED = ((10, 10), (12, 12), (13, 13), (14, 14), (16, 16), (30, 30))
"""The looks issue 28 names for H1 (stage 1 complete onwards), then the plan."""
H4_NAMED = ((10, 10), (12, 12), (13, 14), (16, 16), (20, 20))
"""The same for H4."""
HOLM_STEP = 3
"""H1's family holds 3 claims (H1, H1 smoothed, H3): Holm's strictest step is alpha / 3."""


@dataclass(frozen=True)
class ReplicationLooks:
    """The replication's tests over its looks, and H4's power at its planned counts, simulated.

    Attributes:
        rows: ``(what, errors)``: H1 over every look and over the named looks, at alpha and at alpha / 3;
            H4's TOST and its non-superiority half at the margin's edge (their level); and the power at
            the planned 20/20 of both when sets 3 and 4 are equal (a one-look simulation).
    """

    rows: tuple[tuple[str, LookErrors], ...]


def replication_looks(*, draws: int = 20000, seed: int = 0, alpha: float = 0.05, margin: float = 0.21
                      ) -> ReplicationLooks:
    """Simulates the replication's tests over its real sequence of looks (see the module docstring)."""
    rows = []
    for looks, which in ((H1_LOOKS, "every look"), (H1_NAMED, "the looks issue 28 names")):
        for level, name in ((alpha, f"alpha {alpha:g}"), (alpha / HOLM_STEP, f"alpha {alpha:g}/{HOLM_STEP}")):
            rows.append((f"H1, exact Mann-Whitney, {which}, {name}",
                         simulate_looks("mann-whitney", looks, alpha=level, draws=draws, seed=seed)))
    for looks, which in ((H4_LOOKS, "every look"), (H4_NAMED, "the looks issue 28 names")):
        for test in ("tost", "non-superiority"):
            rows.append((f"H4, {test} at A12 = {0.5 + margin:g}, {which}",
                         simulate_looks(test, looks, a12=0.5 + margin, alpha=alpha, margin=margin, draws=draws,
                                        seed=seed)))
    for test in ("tost", "non-superiority"):
        rows.append((f"H4's power: {test} at the planned 20/20, sets equal",
                     simulate_looks(test, (H4_LOOKS[-1],), a12=0.5, alpha=alpha, margin=margin, draws=draws,
                                    seed=seed)))
    return ReplicationLooks(tuple(rows))


def looks_table(result: ReplicationLooks) -> list[str]:
    """The markdown table ``docs/statistics.md`` gives."""
    lines = ["| test, looks, level | looks | rejected at the planned counts (the verdict given only there) | "
             "rejected at any look (a verdict at every look) | draws |", "|---|---|---|---|---|"]
    for what, e in result.rows:
        lines.append(f"| {what} | {len(e.looks)} | {e.final:.4f} | {e.any_look:.4f} +- {e.stderr:.4f} | "
                     f"{e.draws:,} |")
    return lines


if __name__ == "__main__":  # pragma: no cover
    print("\n".join(looks_table(replication_looks())))
