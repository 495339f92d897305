"""ECDFs of several groups on one matplotlib axes (final bests per run set), with their DKW bands.

Draws on the axes it is given and saves nothing, so one figure serves a report, a page or a notebook.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from analyses.stats.empirical_cdf import ECDF


def draw_ecdfs(ax: Any, ecdfs: Sequence[ECDF], *, xlabel: str = "final best", band: bool = True,
               colours: Sequence[str] | None = None) -> None:
    """Each ECDF as a step curve (with its simultaneous band shaded), labelled with its group and n.

    Args:
        ax: A matplotlib axes.
        ecdfs: The groups' ECDFs.
        xlabel: The measure's name.
        band: Shade each curve's DKW band.
        colours: One colour a group, so a group keeps its colour across figures (default: matplotlib's cycle).
    """
    for i, e in enumerate(ecdfs):
        x = np.concatenate([[e.values[0]], e.values])
        y = np.concatenate([[0.0], e.probabilities])
        colour = {"color": colours[i]} if colours is not None else {}
        (line,) = ax.step(x, y, where="post", label=f"{e.name} (n = {e.n})", **colour)
        if band:
            ax.fill_between(x, np.clip(y - e.band, 0, 1), np.clip(y + e.band, 0, 1), step="post",
                            color=line.get_color(), alpha=0.12, lw=0)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("share of runs at or below")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
