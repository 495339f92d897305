"""Statistics shared by the landscape analyses: bootstrap intervals (:mod:`analyses.stats.bootstrap`)."""

__all__: list[str] = []
