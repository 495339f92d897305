"""The trade-off curve of the fidelity bench: what each solver setting costs against what it gives up."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from analyses.bench.fidelity import FidelityBench
from analyses.output.figures import save_figure


def plot_tradeoff(bench: FidelityBench, out: str | Path) -> Path:
    """Speed (over the base physics) against two distances from the reference, one point per setting.

    Left: the largest deviation of the free-body servo drives (``kick``, ``walk``) from the
    reference's angles, degrees. Right: the median |fitness difference| on the evolved genomes
    (on the random ones if the mix has none), ul, with the reference's own from a leaned start
    drawn as the floor that the chaos of the gaits sets. Lower is closer; further right is faster.
    """
    group = "evolved" if any(a.group == "evolved" for a in bench.results[0].agreement) else "random"
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6))
    floor = None
    for r in bench.results:
        diff = next(a.median_abs_diff for a in r.agreement if a.group == group)
        if not r.tracking:
            floor = diff
            continue
        free = max(t.deviation for t in r.tracking if t.drive in ("kick", "walk"))
        style = {"marker": "s", "color": "tab:red"} if r.base else {"marker": "o", "color": "tab:blue"}
        for ax, y in ((left, free), (right, diff)):
            ax.scatter(r.ratio, max(y, 1e-3), **style)
            ax.annotate(r.name, (r.ratio, max(y, 1e-3)), fontsize=7, xytext=(4, 2), textcoords="offset points")
    if floor is not None:
        right.axhline(max(floor, 1e-3), color="grey", ls="--", lw=1)
        right.annotate("the reference from a start leaned 1e-4 rad", (right.get_xlim()[0], max(floor, 1e-3)),
                       fontsize=7, color="grey", xytext=(2, 3), textcoords="offset points")
    left.set_ylabel("free-body drives: largest deviation from the reference (degrees)")
    right.set_ylabel(f"{group} genomes: median |fitness - reference| (ul)")
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("evaluations per second over the base physics (red square)")
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("Solver settings: cost against fidelity (reference: PGS at 1000 iterations)")
    fig.tight_layout()
    return save_figure(fig, out)
