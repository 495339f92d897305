"""Statistics shared by the landscape analyses: the bootstrap interval of a median (:mod:`analyses.stats.bootstrap`)."""

from analyses.output.lazy import lazy_exports

_WHERE = {"median_interval": "bootstrap"}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
