"""The fidelity bench's frontier: the settings no other beats on speed and on both distances at once.

The two distances are those the trade-off figure draws: the free drives' largest deviation from the
reference's angles (the servos and contacts under load) and the median |fitness difference| on the
evolved genomes (the random ones if the mix has none). A setting off the frontier is at least
matched on all three by another, so a choice between settings is a choice among the frontier's.
"""

from __future__ import annotations

from analyses.bench.fidelity import CandidateResult, FidelityBench


def _measures(r: CandidateResult, group: str) -> tuple[float, float, float]:
    free = max(t.deviation for t in r.tracking if t.drive in ("kick", "walk"))
    diff = next(a.median_abs_diff for a in r.agreement if a.group == group)
    return -r.ratio, free, diff  # all three: lower is better


def frontier(bench: FidelityBench) -> tuple[str, ...]:
    """The names of the settings (the reference and the chaos row left out) that no other dominates."""
    group = "evolved" if any(a.group == "evolved" for a in bench.results[0].agreement) else "random"
    rows = [(r.name, _measures(r, group)) for r in bench.results[1:] if r.tracking]

    def beaten(m: tuple[float, float, float]) -> bool:
        return any(all(x <= y for x, y in zip(o, m, strict=True)) and o != m for _, o in rows)

    return tuple(name for name, m in rows if not beaten(m))


def frontier_line(bench: FidelityBench) -> str:
    """One sentence naming the frontier, for the CLI and the report."""
    names = frontier(bench)
    return ("Frontier (no other setting is at least as fast and at least as close on both the free drives and the "
            f"genomes of the figure): {', '.join(names) if names else 'none'}.")
