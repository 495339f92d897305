"""PCA projections and fitness on planes through genomes (issue 13).

Modules: :mod:`~analyses.projection.pca` (scikit-learn's PCA of any genomes),
:mod:`~analyses.projection.plane` (planes through three genomes, or two and a direction; fitness
sampled on a grid of one, cached and on any executor), :mod:`~analyses.projection.figure`
(lineages in the PC1-PC2 plane, the measured Fig. 6).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "Chain": "figure",
    "Plane": "plane",
    "PlaneSample": "plane",
    "Projection": "pca",
    "axis": "plane",
    "fit_pca": "pca",
    "grid_for": "plane",
    "plane_along": "plane",
    "plane_through": "plane",
    "plot_chains": "figure",
    "plot_plane": "figure",
    "sample_plane": "plane",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
