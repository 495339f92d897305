"""Knockouts (the paper's Fig. 5): a child's edits undone, its gain decomposed, over whole stores.

Modules: :mod:`~analyses.knockout.edits` (edits, the plan of subsets, the decomposition),
:mod:`~analyses.knockout.epistasis` (Moebius terms, sign-epistasis labels),
:mod:`~analyses.knockout.study` (knockouts over stores, in one cached batch),
:mod:`~analyses.knockout.knockout_study` (the command's study: settings, its own plan, each store read once, a result),
:mod:`~analyses.knockout.summary` (a result in words and as JSON),
:mod:`~analyses.knockout.report` (the report as a result, Fig. 5's paths evaluated; it writes nothing),
:mod:`~analyses.knockout.figure` (Fig. 5), :mod:`~analyses.knockout.table` (the events table),
:mod:`~analyses.knockout.render` (the report folder and the command's outputs, written from the result).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "Child": "study",
    "Edit": "edits",
    "EditEffect": "edits",
    "Fig5Path": "report",
    "Fig5Paths": "report",
    "Knockout": "edits",
    "KnockoutEvent": "study",
    "KnockoutReport": "report",
    "KnockoutResult": "knockout_study",
    "KnockoutSettings": "knockout_study",
    "KnockoutStudy": "knockout_study",
    "KnockoutSummary": "study",
    "StoreFacts": "report",
    "apply": "edits",
    "child_paths": "report",
    "decompose": "edits",
    "edits_of": "study",
    "fig5_focus": "study",
    "fig5_paths": "report",
    "improvements": "study",
    "knock": "study",
    "knockout_events": "study",
    "knockout_json": "summary",
    "knockout_lines": "summary",
    "knockout_report": "report",
    "moebius": "epistasis",
    "mutants": "study",
    "mutation_edits": "edits",
    "plan": "edits",
    "plot_paths": "figure",
    "read_children": "study",
    "segment_edits": "edits",
    "sign_label": "epistasis",
    "store_facts": "report",
    "summarize": "study",
    "write_events_csv": "table",
    "write_fig5": "render",
    "write_knockout": "render",
    "write_knockout_report": "render",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
