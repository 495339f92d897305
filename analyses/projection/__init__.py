"""PCA projections and fitness on planes through genomes (issue 13).

Genomes of lineages, populations and walks in a PCA plane; fitness sampled on a plane through
genomes (the measured Fig. 6).

Empty for now: the place for this analysis, as ``tests/README.md`` says how to add one.
"""

__all__: list[str] = []
