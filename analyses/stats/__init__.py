"""Statistics shared by the landscape analyses: bootstrap intervals, paired tests, effect sizes.

Empty for now: the place for this analysis, as ``tests/README.md`` says how to add one.
"""

__all__: list[str] = []
