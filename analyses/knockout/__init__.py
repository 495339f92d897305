"""Knockouts (the paper's Fig. 5): a child's edits undone, its gain decomposed, over whole stores.

Modules: :mod:`~analyses.knockout.edits` (edits, the plan of subsets, the decomposition),
:mod:`~analyses.knockout.epistasis` (Moebius terms, sign-epistasis labels),
:mod:`~analyses.knockout.study` (knockouts over stores, in one cached batch),
:mod:`~analyses.knockout.figure` (Fig. 5), :mod:`~analyses.knockout.report` (the report folder).
"""

from analyses.knockout.edits import Edit, EditEffect, Knockout, apply, decompose, mutation_edits, plan, segment_edits
from analyses.knockout.epistasis import moebius, sign_label
from analyses.knockout.figure import plot_paths
from analyses.knockout.report import fig5_paths, write_knockout_report
from analyses.knockout.study import (
    KnockoutEvent,
    KnockoutSummary,
    edits_of,
    improvements,
    knockout_events,
    mutants,
    summarize,
    write_events_csv,
)

__all__ = [
    "Edit",
    "EditEffect",
    "Knockout",
    "KnockoutEvent",
    "KnockoutSummary",
    "apply",
    "decompose",
    "edits_of",
    "fig5_paths",
    "improvements",
    "knockout_events",
    "moebius",
    "mutants",
    "mutation_edits",
    "plan",
    "plot_paths",
    "segment_edits",
    "sign_label",
    "summarize",
    "write_events_csv",
    "write_knockout_report",
]
