"""The figure of ``landscape test-bypass``: each pair's relative difference, and each run set's bounds."""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.axes import Axes

from analyses.bypass.run_set_test import RunSetVerdict
from analyses.output.figures import save_figure
from landscape.bypass_family import BypassVerdict

COLOURS = {BypassVerdict.BYPASS: "tab:red", BypassVerdict.CONTROL_HIGH: "tab:green",
           BypassVerdict.BARRIER_BOTH: "tab:blue"}
MARKERS = {"improvement": "o", "final bests": "s"}


def _name(name: str) -> str:
    """A run set's name wrapped for a tick label."""
    return textwrap.fill(name, 24)


def draw_differences(ax: Axes, verdicts: Sequence[RunSetVerdict]) -> None:
    """Each pair's frozen minus free barrier over its lower endpoint, with its interval over replicates, by run set."""
    for x, v in enumerate(verdicts):
        for j, r in enumerate(v.pairs):
            d = r.detection.decision
            if d is None:
                continue
            at = x + (j - (len(v.pairs) - 1) / 2) * min(0.6 / max(len(v.pairs), 1), 0.08)
            if d.interval is not None:
                ax.plot([at, at], d.interval, color=COLOURS[d.verdict], lw=1, alpha=0.6)
            ax.scatter([at], [d.relative], color=COLOURS[d.verdict], marker=MARKERS[r.choice.kind], s=22, zorder=3)
        if v.interval is not None:
            ax.plot([x - 0.35, x + 0.35], [v.median_relative] * 2, color="black", lw=1.6)
            ax.fill_between([x - 0.35, x + 0.35], *v.interval, color="grey", alpha=0.2, lw=0)
    ax.axhline(0, color="black", lw=0.6, ls=":")
    ax.set_xticks(range(len(verdicts)), [f"{_name(v.name)}\n({len(v.pairs)} pairs)" for v in verdicts], fontsize=8)
    ax.set_xlim(-0.6, len(verdicts) - 0.4)
    ax.set_ylabel("frozen minus free barrier / f(lower end)")
    ax.set_title("pairs: difference and its interval over replicates;\nblack: median over pairs, grey: its interval",
                 fontsize=9)
    for verdict, colour in COLOURS.items():
        ax.scatter([], [], color=colour, label=str(verdict), s=22)
    for kind, marker in MARKERS.items():
        ax.scatter([], [], color="grey", marker=marker, label=kind, s=22)
    ax.legend(fontsize=7, loc="best")


def draw_bounds(ax: Axes, verdicts: Sequence[RunSetVerdict]) -> None:
    """Each run set's share of bypass verdicts, the bound on that rate, and the bound on the share holding one."""
    for x, v in enumerate(verdicts):
        b = v.bound
        ax.bar(x - 0.18, b.verdict_upper, width=0.34, color="tab:grey", alpha=0.5,
               label=f"verdict rate, bound at {b.each:.4g}" if x == 0 else None)
        if b.share_upper is not None:
            ax.bar(x + 0.18, b.share_upper, width=0.34, color="tab:purple", alpha=0.6,
                   label=f"share holding a bypass, joint bound at {b.confidence:g}" if x == 0 else None)
        else:
            ax.text(x + 0.18, 0.02, "no rate:\nno bound", ha="center", fontsize=7)
        ax.scatter([x - 0.18], [b.bypasses / b.pairs], color="black", zorder=3, s=18,
                   label="share of bypass verdicts" if x == 0 else None)
        if b.detectable is not None:
            ax.plot([x + 0.01, x + 0.35], [b.detectable] * 2, color="tab:orange", lw=2,
                    label="detectable share (power 0.8)" if x == 0 else None)
    ax.set_xticks(range(len(verdicts)), [_name(v.name) for v in verdicts], fontsize=8)
    ax.set_xlim(-0.6, len(verdicts) - 0.4)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("share of pairs")
    ax.set_title("upper bounds (one-sided)", fontsize=9)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)


def plot_verdicts(verdicts: Sequence[RunSetVerdict], out: str | Path, *, title: str = "") -> Path:
    """Both panels side by side, written to ``out``."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.8), layout="constrained",
                                      gridspec_kw={"width_ratios": [3, 2]})
    draw_differences(left, verdicts)
    draw_bounds(right, verdicts)
    if title:
        fig.suptitle(title, fontsize=10)
    return save_figure(fig, out)
