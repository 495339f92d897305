"""Search trajectory networks of lineage stores: one per run set, and merged (issue 14).

Empty for now: the place for this analysis, as ``tests/README.md`` says how to add one.
"""

__all__: list[str] = []
