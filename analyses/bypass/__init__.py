"""The extradimensional-bypass detector (issue 13).

The best path between two genomes with morphology frozen against free, and its verdict.

Empty for now: the place for this analysis, as ``tests/README.md`` says how to add one.
"""

__all__: list[str] = []
