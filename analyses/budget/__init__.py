"""The budget advisor: before a study starts, what it will spend, how long that should take, and what it can show.

Each study command, once its input is checked and before any work, prints (stderr, so stdout and
``--json`` stay clean) one line with its planned evaluations and an estimated time from a short
timing of the problem at hand divided by its workers, and one line for each budget below the one
its analysis was validated at: the bypass power curve (:func:`analyses.bypass.validated.budget_warning`,
``docs/bypass.md``), the LON pilot (:mod:`analyses.lon.pilot`, ``docs/lon.md``), and the smallest p
of the rank tests (:mod:`analyses.budget.power`, ``docs/statistics.md``). ``docs/budget.md`` says
what each line means and where each number comes from.

- :mod:`.plan`: ``Part``, ``Plan``, ``time_problem``, ``make_plan``, ``render``, ``advise``;
- :mod:`.power`: ``pairs_warning``, ``groups_warning``, ``least_pairs``, ``least_group``;
- :mod:`.counts`: ``walk_evaluations``, ``lon_evaluations``, ``ga_evaluations``,
  ``smoothing_evaluations`` (a bypass detection's, beside its path settings:
  :func:`analyses.bypass.path.detection_evaluations`).

Every study plans itself with these (:meth:`analyses.walks.walks_study.WalksStudy.plan`,
:mod:`analyses.evolution.plan`, :meth:`analyses.lon.sampling.LonSampling.plan`,
:meth:`analyses.projection.plane_study.PlaneStudy.plan`,
:meth:`analyses.report.landscape_study.LandscapeReportStudy.plan`,
:meth:`analyses.report.networks.NetworkReportStudy.plan`, the knockout's and the bypass studies').
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    **dict.fromkeys(("Part", "Plan", "time_problem", "workers_of", "make_plan", "render", "advise", "TIMED",
                     "TIMING_SECONDS", "BOUNDS", "TRIAL_EVALUATIONS", "evaluator_trial",
                     "time_overhead"), "plan"),
    "FreeProblem": "free",
    **dict.fromkeys(("ALPHA", "pairs_warning", "groups_warning", "least_pairs", "least_group"), "power"),
    **dict.fromkeys(("walk_evaluations", "lon_evaluations", "ga_evaluations", "smoothing_evaluations"), "counts"),
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
