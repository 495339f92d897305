"""Local optima networks: iterated-local-search samples, traces in the shared format, metrics, figures (issue 14).

Modules: :mod:`~analyses.lon.sample` (basin hopping by the GA's move, runs in lockstep, exact for
any batch or executor), :mod:`~analyses.lon.identity` (nodes by rounding, the precision
sensitivity), :mod:`~analyses.lon.trace` (the five-column trace, ours and other tools'),
:mod:`~analyses.lon.network` (LON, MLON, CMLON), :mod:`~analyses.lon.metrics` (funnels, global
funnel proportion, strength...), :mod:`~analyses.lon.bootstrap` (their uncertainty over runs),
:mod:`~analyses.lon.figure` (figures, GraphML), :mod:`~analyses.lon.study` (spaces side by side).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "LonMetrics": "metrics",
    "LonSample": "sample",
    "LonSettings": "sample",
    "Trace": "trace",
    "bootstrap_metrics": "bootstrap",
    "lon_metrics": "metrics",
    "lon_study": "study",
    "networks": "metrics",
    "plot_network": "figure",
    "precision_sensitivity": "identity",
    "read_trace": "trace",
    "sample_lon": "sample",
    "trace_of": "identity",
    "write_graphml": "figure",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
