"""Knockouts (the paper's Fig. 5): a child's edits undone, its gain decomposed, over whole stores.

Modules: :mod:`~analyses.knockout.edits` (edits, the plan of subsets, the decomposition),
:mod:`~analyses.knockout.epistasis` (Moebius terms, sign-epistasis labels),
:mod:`~analyses.knockout.study` (knockouts over stores, in one cached batch),
:mod:`~analyses.knockout.figure` (Fig. 5), :mod:`~analyses.knockout.report` (the report folder).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "Edit": "edits",
    "EditEffect": "edits",
    "Knockout": "edits",
    "KnockoutEvent": "study",
    "KnockoutSummary": "study",
    "apply": "edits",
    "decompose": "edits",
    "edits_of": "study",
    "fig5_focus": "study",
    "fig5_paths": "report",
    "improvements": "study",
    "knockout_events": "study",
    "moebius": "epistasis",
    "mutants": "study",
    "mutation_edits": "edits",
    "paper_kind": "study",
    "plan": "edits",
    "plot_paths": "figure",
    "segment_edits": "edits",
    "sign_label": "epistasis",
    "summarize": "study",
    "write_events_csv": "study",
    "write_knockout_report": "report",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
