"""Random walks in a problem's space, and what they measure (issue 13).

Autocorrelation, information content, neutrality, fitness-distance correlation, adaptive and
ridge walks.

Empty for now: the place for this analysis, as ``tests/README.md`` says how to add one.
"""

__all__: list[str] = []
