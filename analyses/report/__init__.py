"""The landscape report: every landscape analysis of a study, fixed against variable morphology, in one folder.

Empty for now: the place for this analysis, as ``tests/README.md`` says how to add one.
"""

__all__: list[str] = []
