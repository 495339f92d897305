"""The landscape report: every landscape analysis of a study, fixed against variable morphology, in one folder.

Modules: :mod:`~analyses.report.landscape_study` runs the analyses (random and ridge walks in both
spaces, a Fig. 6 plane, bypass verdicts over pairs taken within runs, one per body-editing
best-so-far improvement, costs) and returns results; :mod:`~analyses.report.landscape` writes them.
"""

from analyses.output.lazy import lazy_exports

_WHERE = {"LandscapeSettings": "landscape_study", "LandscapeStudy": "landscape_study",
          "study_landscape": "landscape_study", "write_landscape_report": "landscape"}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
