"""Search trajectory networks of lineage stores: one per run set, and merged (issue 14).

Modules: :mod:`~analyses.stn.network` (partitions, the STN of trajectories, its metrics) and
:mod:`~analyses.stn.study` (from stores: per run set and merged, sensitivity, layout),
:mod:`~analyses.stn.figure` (the figure) and :mod:`~analyses.stn.render` (GraphML, figure, summary).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "Partition": "study",
    "StnMetrics": "network",
    "StnStudy": "study",
    "Trajectory": "network",
    "hypercube": "network",
    "pca_grid": "network",
    "stn_graph": "network",
    "stn_metrics": "network",
    "stn_study": "study",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
