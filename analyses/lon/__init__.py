"""Local optima networks: iterated-local-search samples, traces in the shared format, metrics, figures (issue 14).

Modules: :mod:`~analyses.lon.sample` (basin hopping by the GA's move, runs in lockstep, exact for
any batch or executor), :mod:`~analyses.lon.identity` (nodes by rounding, the precision
sensitivity), :mod:`~analyses.lon.basin` (nodes by basin: optima joined by barrier-free segments),
:mod:`~analyses.lon.pilot` (will the runs reach an optimum at the budget?),
:mod:`~analyses.lon.trace` (the five-column trace, ours and other tools'),
:mod:`~analyses.lon.network` (LON, MLON, CMLON), :mod:`~analyses.lon.metrics` (funnels, global
funnel proportion, strength...), :mod:`~analyses.lon.bootstrap` (their uncertainty over runs),
:mod:`~analyses.lon.figure` (figures, GraphML), :mod:`~analyses.lon.study` (spaces side by side),
:mod:`~analyses.lon.render` (a study's files),
:mod:`~analyses.lon.validation` (the basin identity on planted funnels).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "BasinSettings": "basin",
    "Basins": "basin",
    "LonMetrics": "metrics",
    "LonSample": "sample",
    "LonSettings": "sample",
    "LonStudy": "study",
    "Trace": "trace",
    "basin_identity": "basin",
    "bootstrap_metrics": "bootstrap",
    "funnel_case": "validation",
    "lon_metrics": "metrics",
    "lon_study": "study",
    "networks": "metrics",
    "pilot_climb": "pilot",
    "precision_sensitivity": "identity",
    "read_trace": "trace",
    "sample_lon": "sample",
    "trace_of": "identity",
    "write_graphml": "figure",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
