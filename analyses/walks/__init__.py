"""Random walks in a problem's space, and what they measure (issue 13).

Modules: :mod:`~analyses.walks.steps` (the GA's replacement of loci, Gaussian and uniform steps),
:mod:`~analyses.walks.walk` (random, adaptive and ridge walks, exact for any batch or executor),
:mod:`~analyses.walks.measures` (autocorrelation, correlation length, neutrality,
fitness-distance correlation), :mod:`~analyses.walks.information` (flacco's information content,
on a walk's order or on a nearest-neighbour tour of any sample).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "EPSILONS": "information",
    "GaussianStep": "steps",
    "InformationContent": "information",
    "Neutrality": "measures",
    "ReplaceStep": "steps",
    "UniformStep": "steps",
    "Walk": "walk",
    "adaptive_walk": "walk",
    "autocorrelation": "measures",
    "correlation_length": "measures",
    "fitness_distance_correlation": "measures",
    "information_content": "information",
    "nearest_neighbour_order": "information",
    "neutrality": "measures",
    "random_walk": "walk",
    "ridge_walk": "walk",
    "sample_information": "information",
    "step_of": "steps",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
