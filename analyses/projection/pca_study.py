"""The lineages of stores in a PCA plane, as a result and a writer (``landscape project`` without ``--plane``).

It evaluates nothing, so it has no plan: the PCA is fitted on every run's best of each generation
(or on the whole populations of chosen generations) and each run's chain drawn in its plane.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.output.report_folder import ReportFolder
from analyses.projection.pca import Projection, fit_pca


@dataclass(frozen=True)
class PcaResult:
    """The projection and what it was fitted on and draws.

    Attributes:
        projection: The fitted PCA.
        chains: Every run's best of each generation.
        clouds: The populations of the chosen generations (empty: fitted on the chains).
        generations: The chosen generations.
    """

    projection: Projection
    chains: list[Any]
    clouds: list[Any]
    generations: tuple[int, ...]

    @property
    def fitted(self) -> str:
        """What the PCA was fitted on, in words."""
        return ("the populations of generations " + ",".join(map(str, self.generations)) if self.clouds
                else "the best of each generation")


def lineage_pca(stores: Sequence[str], generations: Sequence[int] = (), *, run_set: int | None = None) -> PcaResult:
    """The PCA of the stores' lineages (of ``run_set``'s runs, if given)."""
    from analyses.projection.lineages import read_lineages

    chains, clouds = read_lineages(list(stores), tuple(generations), run_set=run_set)
    projection = fit_pca(np.vstack([c.genomes for c in clouds or chains]))
    return PcaResult(projection, chains, clouds, tuple(generations))


def write_pca(result: PcaResult, folder: ReportFolder) -> dict[str, Any]:
    """``pca.png`` and ``pca.csv`` into the folder; returns the summary (``summary.json``'s)."""
    from analyses.projection.figure import plot_chains

    projection, chains = result.projection, result.chains
    plot_chains(projection, chains, folder.file("pca.png"), clouds=result.clouds,
                title=f"best of each generation, {len(chains)} runs\nPCA of {projection.fitted_on} genomes "
                      f"({result.fitted})")
    rows = []
    for c in chains:
        xy = projection.project(c.genomes)
        rows += [[c.label, c.group, "best", g, float(f), float(x), float(y)] for g, (f, (x, y)) in
                 enumerate(zip(c.fitness, xy, strict=True))]
    for c in result.clouds:
        xy = projection.project(c.genomes)
        g = int(c.label.split()[-1])
        rows += [[c.label, c.group, "population", g, float(f), float(x), float(y)] for f, (x, y) in
                 zip(c.fitness, xy, strict=True)]
    folder.write_csv("pca.csv", ["chain", "group", "kind", "generation", "fitness", "pc1", "pc2"], rows)
    return {"kind": "pca", "runs": len(chains), "genomes": projection.fitted_on, "fitted": result.fitted,
            "explained": projection.explained.tolist(), "evaluations": 0}
