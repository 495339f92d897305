"""Evolution studies over lineage stores: final bests compared, Fig. 2, start robustness, the report.

Modules: :mod:`~analyses.evolution.compare` (final bests, medians, Mann-Whitney),
:mod:`~analyses.evolution.figure` (Fig. 2), :mod:`~analyses.evolution.robustness` (what a final best
keeps from leaned starts), :mod:`~analyses.evolution.report` (``landscape report-evolution``).
"""

from analyses.evolution.compare import RunBest, RunSetComparison, compare_runs, final_bests, format_comparison
from analyses.evolution.figure import evolution_curves, plot_evolution
from analyses.evolution.report import RunCost, TimeEstimate, estimate_time, run_costs, write_report
from analyses.evolution.robustness import (
    LEANS,
    StartRobustness,
    final_best_robustness,
    format_robustness,
    leaned_evaluations,
    start_robustness,
)

__all__ = [
    "LEANS",
    "RunBest",
    "RunCost",
    "RunSetComparison",
    "StartRobustness",
    "TimeEstimate",
    "compare_runs",
    "estimate_time",
    "evolution_curves",
    "final_best_robustness",
    "final_bests",
    "format_comparison",
    "format_robustness",
    "leaned_evaluations",
    "plot_evolution",
    "run_costs",
    "start_robustness",
    "write_report",
]
