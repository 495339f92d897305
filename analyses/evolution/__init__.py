"""Evolution studies over lineage stores: final bests compared, Fig. 2, start robustness, the report.

Modules: :mod:`~analyses.evolution.compare` (final bests, medians, Mann-Whitney),
:mod:`~analyses.evolution.figure` (Fig. 2), :mod:`~analyses.evolution.robustness` (what a final best
keeps from leaned starts), :mod:`~analyses.evolution.report` (``landscape report-evolution``'s numbers, as a
result) and :mod:`~analyses.evolution.render` (its folder, written from the result).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "EvolutionReport": "report",
    "LEANS": "robustness",
    "RunBest": "compare",
    "RunCost": "report",
    "RunSetComparison": "compare",
    "StartRobustness": "robustness",
    "TimeEstimate": "report",
    "compare_runs": "compare",
    "estimate_time": "report",
    "evolution_curves": "figure",
    "evolution_report": "report",
    "final_best_robustness": "robustness",
    "final_bests": "compare",
    "format_comparison": "compare",
    "format_robustness": "robustness",
    "leaned_evaluations": "robustness",
    "plot_evolution": "figure",
    "run_costs": "report",
    "start_robustness": "robustness",
    "write_report": "render",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
