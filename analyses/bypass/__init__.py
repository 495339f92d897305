"""The bypass detector: frozen-body against free-body paths between two genomes (issue 13).

Modules: :mod:`~analyses.bypass.align` (B's hidden neurons relabelled to A's),
:mod:`~analyses.bypass.path` (the random-step path search, body frozen or free),
:mod:`~analyses.bypass.body_curve` (the body's curve along a frozen path, by CMA-ES; issue 20),
:mod:`~analyses.bypass.follow` (the same with the controller corrected, and the guard; issue 29),
:mod:`~analyses.bypass.verdict` (the verdict, the difference and its interval over replicates),
:mod:`~analyses.bypass.detector` (barriers over replicates, and the verdict),
:mod:`~analyses.bypass.power` (detection and false-bypass rates against the budget, on the bypass
family), :mod:`~analyses.bypass.pairs` (many pairs) and :mod:`~analyses.bypass.figure`; the studies of
``landscape bypass`` (:mod:`~analyses.bypass.bypass_study`) and ``bypass-power``
(:mod:`~analyses.bypass.power_study`, earlier curves collected: :mod:`~analyses.bypass.power_cases`); one verdict a run
set (``landscape test-bypass``, issue 29): :mod:`~analyses.bypass.run_set_pairs` (its pairs from stores),
:mod:`~analyses.bypass.share` (the share holding a bypass at a joint confidence),
:mod:`~analyses.bypass.run_set_plan` (settings and plan), :mod:`~analyses.bypass.run_set_test` (run),
:mod:`~analyses.bypass.run_set_report` and :mod:`~analyses.bypass.run_set_figure`.
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "DETECTORS": "power",
    "BypassSettings": "bypass_study",
    "BypassStudy": "bypass_study",
    "PowerSettings": "power_study",
    "PowerStudy": "power_study",
    "read_cases": "power_cases",
    "BypassTestSettings": "run_set_plan",
    "ShareBound": "share",
    "plan_bypass_test": "run_set_plan",
    "plot_verdicts": "run_set_figure",
    "read_run_sets": "run_set_pairs",
    "run_bypass_test": "run_set_test",
    "share_bound": "share",
    "write_bypass_test": "run_set_report",
    "Alignment": "align",
    "Barrier": "detector",
    "CurveSettings": "body_curve",
    "Detection": "detector",
    "FollowSettings": "follow_settings",
    "Path": "path",
    "PathSettings": "path",
    "PowerCurve": "power",
    "Verdict": "verdict",
    "align_hidden": "align",
    "barrier": "detector",
    "best_path": "path",
    "body_curve": "body_curve",
    "budget_warning": "validated",
    "decide": "verdict",
    "detect": "detector",
    "follow": "follow",
    "frozen_projection": "follow",
    "plot_power": "figure",
    "power_curve": "power",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
