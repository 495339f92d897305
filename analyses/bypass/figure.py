"""The bypass detector's figures: fitness along the paths and the paths in a PCA plane; the power curve."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path as FilePath

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes

from analyses.bypass.detector import Detection
from analyses.bypass.power import PowerPoint
from analyses.output.figures import save_figure
from analyses.projection.pca import fit_pca


def summary_line(detection: Detection) -> str:
    """The verdict in one line: the rule's barriers, the relative difference and its interval."""
    d = detection.decision
    if d is None:
        return (f"{detection.verdict}: median barrier frozen {detection.frozen_median:.3g}, free "
                f"{detection.free_median:.3g} (spread {detection.spread:.3g}, tolerance {detection.tolerance:.3g})")
    interval = "" if d.interval is None else f" [{d.interval[0]:.2f}, {d.interval[1]:.2f}]"
    return (f"{d.verdict}: {d.rule} barrier frozen {d.frozen:.3g}, free {d.free:.3g}; difference {d.relative:.2f}"
            f"{interval} of the lower end (tolerance {d.tolerance:.3g})")


_CURVES = (("straight", "black", 1.1, (0, (4, 2))), ("frozen", "tab:blue", 2.2, "-"), ("free", "tab:red", 3.6, "-"))
"""Each profile's colour, width and dashes. The widest is drawn first and the straight line, thin and
dashed, last: a path equal to another (the free path that kept the body, the straight line the
search never left) shows beneath it."""


def plot_detection(detection: Detection, out: str | FilePath, *, title: str = "", unit: str | None = None) -> FilePath:
    """Fitness along the straight, best frozen and best free paths, and the paths in a PCA plane.

    Left: fitness against the share of each path's length, each path's barrier (the lower
    endpoint minus its lowest fitness, the quantity the title's verdict compares) in the legend.
    Right: the three paths in the PCA plane of all their points, A and B marked, at equal aspect
    (a PC that explains 1 % is drawn 1 % as tall). Paths are drawn widest first (:data:`_CURVES`),
    and the legend says which path repeats another exactly.

    Args:
        detection: The detector's answer (its straight profile and best path of each space).
        out: The figure's path (PNG or SVG).
        title: Overrides the title (:func:`summary_line`).
        unit: Fitness's unit (``ul`` for the biped), on the fitness axis.
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 6.0), layout="constrained")
    draw_detection(detection, left, right, unit=unit)
    fig.suptitle(title or summary_line(detection), fontsize=10)
    return save_figure(fig, out)


def draw_detection(detection: Detection, left: Axes, right: Axes, *, unit: str | None = None) -> None:
    """The two panels of :func:`plot_detection` on given axes: profiles on ``left``, the paths on ``right``."""
    curves = []
    for space, color, width, dashes in _CURVES:
        if space == "straight":
            curves.append(("straight line", detection.line[0], detection.line[1], color, width, dashes))
        elif space in detection.paths:
            p = detection.paths[space]
            curves.append((f"best {space} path", p.points, p.fitness, color, width, dashes))
    curves.reverse()  # widest first
    lower = min(detection.fitness_a, detection.fitness_b)
    drawn: list[tuple[str, np.ndarray]] = []
    for k, (label, points, fitness, color, width, dashes) in enumerate(curves):
        same = next((o for o, q in drawn if q.shape == points.shape and np.array_equal(q, points)), None)
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        low = float(np.min(fitness))
        text = f"{label}: barrier {max(0.0, lower - low):.3g} (lowest {low:.3g})" + (
            "" if same is None else f", the same as the {same}")
        left.plot(s / s[-1], fitness, color=color, lw=width, ls=dashes, label=text, zorder=2 + k)
        drawn.append((label, points))
    left.axhline(lower, color="0.4", ls=":", lw=1, label=f"lower endpoint {lower:.3g}", zorder=1)
    left.set_xlabel("share of the path's length, A to B")
    left.set_ylabel("fitness" + ("" if unit is None else f" ({unit})"))
    left.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1, frameon=False)
    left.grid(True, alpha=0.3)
    every = np.vstack([c[1] for c in curves])
    proj = fit_pca(every) if len(np.unique(every, axis=0)) > 2 else None
    if proj is None:
        right.set_axis_off()
        return
    for k, (label, points, _, color, width, dashes) in enumerate(curves):
        xy = proj.project(points)
        right.plot(xy[:, 0], xy[:, 1], color=color, lw=width, ls=dashes, label=label.replace("best ", ""),
                   zorder=2 + k)
    for name, g in (("A", curves[0][1][0]), ("B", curves[0][1][-1])):
        x, y = proj.project(g)[0]
        right.scatter(x, y, marker="X", s=90, color="k", zorder=10)
        right.annotate(name, (x, y), xytext=(5, 5), textcoords="offset points")
    right.set_aspect("equal", adjustable="datalim")  # gene units on both: a 1 % PC is drawn 1 % as tall
    right.set_xlabel(f"PC1 ({proj.explained[0]:.0%} of the variance, gene units)")
    right.set_ylabel(f"PC2 ({proj.explained[1]:.0%})" if len(proj.explained) > 1 else "PC2 (none)")
    right.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, frameon=False)
    right.grid(True, alpha=0.3)


DETECTOR_COLOURS = {"old": "tab:blue", "new": "tab:red", "follow": "tab:green"}
"""One colour a detector in every figure of the power curve, so that two figures read alike."""


def plot_power(points: Sequence[PowerPoint], ax: Axes, *, target: float = 0.9, false_max: float = 0.05) -> Axes:
    """The power curve on a given axes: detection and false-bypass rates against evaluations a detection.

    Each detector has a colour; its detection rate (right verdicts on the bypass landscape) is the
    solid line, its false-bypass rate (``bypass`` on the control-ridge and no-ridge landscapes) the
    dashed one with open markers (set 3 % to the right, so that it does not hide a detection rate at
    0), both against the mean evaluations a detection really took, with their 95 % Clopper-Pearson
    intervals as bars. The targets are dotted.

    Args:
        points: The curve's points (:attr:`analyses.bypass.power.PowerCurve.points`).
        ax: Where to draw.
        target: The detection rate to reach.
        false_max: The false-bypass rate not to exceed.
    """
    for i, name in enumerate(sorted({p.detector for p in points})):
        mine = sorted((p for p in points if p.detector == name), key=lambda p: p.mean_evaluations)
        x = np.array([p.mean_evaluations for p in mine])
        colour = DETECTOR_COLOURS.get(name, f"C{i + 3}")
        for key, interval, style, shift, face, what in (
                ("detection", "detection_interval", "-o", 1.0, colour, "detection"),
                ("false_bypass", "false_interval", "--s", 1.03, "white", "false bypass")):
            shown = [i for i, p in enumerate(mine) if getattr(p, key) is not None]
            if not shown:
                continue
            y = np.array([getattr(mine[i], key) for i in shown])
            ci = np.array([getattr(mine[i], interval) for i in shown])
            ax.errorbar(x[shown] * shift, y, yerr=np.abs(np.vstack([y - ci[:, 0], ci[:, 1] - y])), fmt=style,
                        color=colour, markerfacecolor=face, capsize=3, label=f"{name}: {what}")
    ax.axhline(target, color="k", ls=":", lw=1, label=f"target: right in {target:.0%}")
    ax.axhline(false_max, color="grey", ls=":", lw=1, label=f"limit: false bypass {false_max:.0%}")
    ax.set_xscale("log")
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel("evaluations a detection (both spaces, every replicate)")
    ax.set_ylabel("share of seeds")
    seeds = sorted({p.seeds for p in points})  # a collected curve may pool more seeds at one budget than at another
    over = f"{seeds[0]}" if len(seeds) == 1 else f"{seeds[0]}-{seeds[-1]}" if seeds else "0"
    ax.set_title(f"bypass detectors' power over {over} seeds" + (" a point" if len(seeds) > 1 else ""))
    ax.grid(True, alpha=0.3, which="both")
    # below the axes: inside, it hid the climb of a curve that rises late (width 0.05)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, frameon=False)
    return ax


def plot_cases(rows: Sequence[dict], detection: Axes, false: Axes, *, target: float = 0.9,
               false_max: float = 0.05) -> None:
    """Per case of a widened family, the detection rate (left) and the false-bypass rate (right), per detector.

    Each row is one case, detector and budget: ``case`` (the family's arguments), ``kind``,
    ``detector``, ``rate``, ``low`` and ``high`` (its 95 % Clopper-Pearson interval) and ``n``.
    Rows of the bypass kind are drawn on ``detection``, the twins' on ``false``, as horizontal
    bars with their intervals, one colour a detector; the targets are dotted. A rate of 0 gets a tick
    of its detector's colour at 0, so that an empty bar still says whose it is.
    """
    for ax, mine, limit, what in ((detection, [r for r in rows if r["kind"] == "ridge"], target,
                                   "detection (right on the bypass)"),
                                  (false, [r for r in rows if r["kind"] != "ridge"], false_max,
                                   "false bypass (on the twin)")):
        cases = list(dict.fromkeys(f"{r['case']}: {r['kind']}" if ax is false else r["case"] for r in mine))
        order = ["old", "new", "follow"]
        detectors = sorted(dict.fromkeys(r["detector"] for r in mine), key=lambda d: [*order, d].index(d))
        height = 0.8 / max(len(detectors), 1)
        labelled: set[str] = set()
        for j, name in enumerate(detectors):
            budgets = ", ".join(f"{b:,}" for b in sorted({r["budget"] for r in mine if r["detector"] == name}))
            for r in (r for r in mine if r["detector"] == name):
                label = f"{r['case']}: {r['kind']}" if ax is false else r["case"]
                y = cases.index(label) + (j - (len(detectors) - 1) / 2) * height
                colour = DETECTOR_COLOURS.get(name, "grey")
                ax.barh(y, r["rate"], height=height * 0.9, color=colour,
                        label=None if name in labelled else f"{name} ({budgets} a detection)")
                ax.plot([0, 0.012], [y, y], color=colour, lw=4, solid_capstyle="butt")
                labelled.add(name)
                ax.errorbar(r["rate"], y, xerr=[[r["rate"] - r["low"]], [r["high"] - r["rate"]]], fmt="none",
                            color="k", capsize=2, lw=0.8)
                ax.annotate(f"{round(r['rate'] * r['n'])}/{r['n']}", (1.03, y), fontsize=7, va="center")
        ax.axvline(limit, color="k", ls=":", lw=1)
        ax.set_yticks(range(len(cases)), cases, fontsize=8)
        ax.set_xlim(0, 1.16)
        ax.invert_yaxis()
        ax.set_xlabel(f"{what}, share of seeds (95 % CI)")
        ax.grid(True, axis="x", alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=len(detectors), frameon=False)
