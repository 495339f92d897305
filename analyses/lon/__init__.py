"""Local optima networks: basin-hopping samples, traces in the shared format, LON metrics and figures (issue 14).

Empty for now: the place for this analysis, as ``tests/README.md`` says how to add one.
"""

__all__: list[str] = []
