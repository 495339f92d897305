"""The landscape report: every landscape analysis of a study, fixed against variable morphology, in one folder.

Module: :mod:`~analyses.report.landscape` (random and ridge walks in both spaces, a Fig. 6 plane,
bypass verdicts over pairs taken within runs, one per body-editing best-so-far improvement, costs).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {"LandscapeSettings": "landscape", "write_landscape_report": "landscape"}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
