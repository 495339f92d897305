"""The trade-off curve of the fidelity bench: what each solver setting costs against what it gives up."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.ticker import NullFormatter

from analyses.bench.fidelity import CHAOS_LEAN, FidelityBench
from analyses.output.figures import save_figure
from analyses.output.labels import place_labels


@dataclass(frozen=True)
class Numbered:
    """What :func:`draw_tradeoff` drew: the settings' names in number order, and the numbers still to place.

    The numbers are placed by :meth:`place` once the figure's layout is final (their boxes are
    measured in its pixels), so a figure that holds the two panels among others places them last.
    """

    names: tuple[str, ...]
    marks: tuple[tuple[Axes, tuple[tuple[float, float], ...], tuple[str, ...], tuple[str, ...]], ...]

    def place(self) -> None:
        """Each number beside its point, where it overlaps no other number nor point."""
        for ax, xy, labels, colors in self.marks:
            place_labels(ax, list(xy), list(labels), colors=list(colors))


def plot_tradeoff(bench: FidelityBench, out: str | Path) -> Path:
    """Speed (over the base physics) against two distances from the reference, one point per setting.

    The two panels of :func:`draw_tradeoff`, the settings' names beside them. Points are numbered,
    with their names beside the plots: the settings crowd too closely for names at the points; each
    number sits where it overlaps no other number nor point (:func:`analyses.output.labels.place_labels`).
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.2))
    numbered = draw_tradeoff(bench, left, right)
    fig.text(0.835, 0.5, "\n".join(f"{i}  {n}" for i, n in enumerate(numbered.names, start=1)), fontsize=8,
             va="center", family="monospace")
    first = bench.results[0]
    reference = "PGS at 1000 iterations" if (getattr(first, "config", None) or {}).get("engine", "pybullet") == \
        "pybullet" else "MuJoCo " + first.name.removesuffix(" (reference)")
    fig.suptitle(f"Solver settings: cost against fidelity (reference: {reference}, at zero on both axes)")
    fig.tight_layout(rect=(0, 0, 0.83, 1))
    numbered.place()  # once the layout is final
    return save_figure(fig, out)


def draw_tradeoff(bench: FidelityBench, left: Axes, right: Axes) -> Numbered:
    """The two panels of :func:`plot_tradeoff` on given axes, numbers to place after the layout (:class:`Numbered`).

    Left: the largest deviation of the free-body servo drives (``kick``, ``walk``) from the
    reference's angles, degrees. Right: the median |fitness difference| on the evolved genomes
    (on the random ones if the mix has none), ul, with the reference's own from a leaned start
    drawn as the floor that the chaos of the gaits sets. Lower is closer; further right is faster.
    """
    group = "evolved" if any(a.group == "evolved" for a in bench.results[0].agreement) else "random"
    floor = None
    names = []
    marks: dict[Axes, list[tuple[tuple[float, float], str, str]]] = {}
    for r in bench.results[1:]:  # the reference is at zero on both axes by definition
        diff = next(a.median_abs_diff for a in r.agreement if a.group == group)
        if not r.tracking:
            floor = diff
            continue
        names.append(r.name + (" (base)" if r.base else ""))
        label = str(len(names))
        free = max(t.deviation for t in r.tracking if t.drive in ("kick", "walk"))
        color = "tab:red" if r.base else "tab:blue"
        for ax, y in ((left, max(free, 1e-4)), (right, max(diff, 1e-4))):  # log axes: 0 drawn at 1e-4
            ax.scatter(r.ratio, y, color=color, s=22, zorder=3)
            marks.setdefault(ax, []).append(((r.ratio, y), label, color))
    if floor is not None:
        right.axhline(floor, color="grey", ls="--", lw=1,
                      label=f"the reference itself from a start leaned {CHAOS_LEAN:g} rad")
        right.legend(loc="lower right", fontsize=8)
    left.set_ylabel("free drives (kick, walk): largest deviation, degrees")
    right.set_ylabel(f"{group} genomes: median |fitness difference|, ul")
    ticks = [0.25, 0.5, 1, 2, 4, 8]
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(ticks, [f"{t:g}x" for t in ticks])
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("evaluations per second over the base physics (red)")
        ax.grid(True, which="both", alpha=0.3)
    return Numbered(names=tuple(names), marks=tuple(
        (ax, tuple(m[0] for m in shown), tuple(m[1] for m in shown), tuple(m[2] for m in shown))
        for ax, shown in marks.items()))
