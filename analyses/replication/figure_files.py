"""The replication report's figure files, composed from :mod:`analyses.replication.figures` and saved.

Fig. 2's curves per set, Fig. 4's means, the final bests' ECDFs and the bodies' distances.

The figures that compare sets have one panel per experiment (Holm's families), and the ECDFs one
per claim, so that every band stays legible and a panel holds only sets that are compared.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from analyses.output.figures import save_figure
from analyses.output.report_folder import ReportFolder
from analyses.replication.figures import colour, draw_body_distances, draw_curves, draw_means
from analyses.replication.study_result import Replication
from analyses.stats import draw_ecdfs, ecdfs
from landscape.registry import rebuild

# the two experiments (Holm's families), one panel each in the figures that compare sets
PANELS = (("a) without mass blocks", ("1", "2", "1t")), ("b) with mass blocks", ("3", "4")))
ECDF_PANELS = (("H1: set 2 against set 1", ("2", "1")), ("H3: set 2 against set 1t", ("2", "1t")),
               ("H4: set 4 against set 3", ("4", "3")))
"""The ECDFs' panels: each claim's two sets, so that no more than two bands overlap."""


def write_figures(result: Replication, folder: ReportFolder) -> list[str]:
    """Writes the figures the sets at hand allow into ``folder``; returns their file names."""
    names = []
    sets = list(result.sets)
    if not sets:
        return names
    fig, axes = plt.subplots(1, len(sets), figsize=(4.0 * len(sets), 4.4), sharey=True, squeeze=False)
    for ax, s in zip(axes[0], sets, strict=True):
        plural = "s" if s.runs != 1 else ""
        draw_curves(ax, result.runs.of(s.label), s.label, title=f"set {s.label} ({s.runs} run{plural})")
    fig.suptitle("Best fitness over generations (cf. the paper's Fig. 2)", y=0.99)
    fig.tight_layout()
    save_figure(fig, folder.file("fitness.png"))
    names.append("fitness.png")
    others = tuple(s.label for s in sets if not any(s.label in labels for _, labels in PANELS))
    panels = [(title, {x: result.runs.of(x) for x in labels if any(s.label == x for s in sets)})
              for title, labels in (*PANELS, ("other sets", others))]
    panels = [(t, by) for t, by in panels if by]
    if panels:
        fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 3.8), squeeze=False)
        for ax, (title, by) in zip(axes[0], panels, strict=True):
            draw_means(ax, by, title=title)
        fig.suptitle("Each generation's population mean fitness: the median over a set's runs (cf. the paper's "
                     "Fig. 4; bands: the interquartile range of the runs' means)", y=0.99, fontsize=10)
        fig.tight_layout()
        save_figure(fig, folder.file("means.png"))
        names.append("means.png")
    # an ECDF (and its band) needs two runs; one panel a claim's two sets, so that two bands at most overlap
    groups = [(t, {x: result.runs.fitness(x) for x in labels if len(result.runs.of(x)) >= 2})
              for t, labels in (*ECDF_PANELS, ("other sets", others))]
    groups = [(t, g) for t, g in groups if g]
    if groups:
        fig, axes = plt.subplots(1, len(groups), figsize=(4.4 * len(groups), 4.0), sharex=True, sharey=True,
                                 squeeze=False)
        for ax, (title, g) in zip(axes[0], groups, strict=True):
            draw_ecdfs(ax, ecdfs({f"set {x}": v for x, v in g.items()}), xlabel="final best fitness (ul)",
                       colours=[colour(x) for x in g])
            ax.set_title(title, fontsize=10)
        fig.suptitle("Final bests: empirical distribution per set, one panel a claim (shaded: each curve's "
                     "simultaneous 95 % DKW band; sets of 2 runs or more)", y=0.99, fontsize=10)
        fig.tight_layout()
        save_figure(fig, folder.file("ecdf.png"))
        names.append("ecdf.png")
    variable = [s for s in sets if result.runs.of(s.label)[0].body_genes.size]
    if variable:
        fig, axes = plt.subplots(1, len(variable), figsize=(5.2 * len(variable), 4.0), squeeze=False)
        for ax, s in zip(axes[0], variable, strict=True):
            runs = result.runs.of(s.label)
            layout = rebuild(runs[0].problem).layout
            names_ = [layout.names[i] for i in layout.morphology_loci]
            draw_body_distances(ax, runs, names_, s.label)
        fig.tight_layout()
        save_figure(fig, folder.file("bodies.png"))
        names.append("bodies.png")
    return names
