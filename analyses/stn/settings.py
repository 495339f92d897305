"""What an STN study partitions by; ``landscape stn``'s flags take their defaults from these fields."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from analyses.lon.identity import check_precision
from analyses.output.tables import runs_text
from analyses.stn.study import Partition, StnStudy, stn_study
from landscape.errors import InputError


@dataclass(frozen=True)
class StnSettings:
    """The partition of genome space, the sensitivity's other partitions, and where runs are cut.

    Attributes:
        precision: Hypercube partition: decimals (the default partition).
        pca_grid: PCA-plane partition: cells a side (``None``: the hypercube).
        precisions: Also the metrics under hypercubes of these precisions.
        grids: Also the metrics under PCA grids of these sizes.
        budget: Cut every run at this many evaluations (``None``: the whole run).
    """

    precision: int = 1
    pca_grid: int | None = None
    precisions: tuple[int, ...] = ()
    grids: tuple[int, ...] = ()
    budget: int | None = None

    def __post_init__(self) -> None:
        if self.budget is not None and self.budget < 1:
            raise InputError(f"--budget {self.budget}: expected at least 1 evaluation a run")
        if self.pca_grid is not None and self.pca_grid < 2:
            raise InputError(f"--pca-grid {self.pca_grid}: expected at least 2 cells a side")
        for p in (self.precision, *self.precisions):
            check_precision(p)

    @property
    def partition(self) -> Partition:
        """The study's partition: the PCA grid when one is given, else the hypercube."""
        return Partition("pca", self.pca_grid) if self.pca_grid is not None else Partition("hypercube", self.precision)

    @property
    def sensitivity(self) -> list[Partition]:
        """The other partitions the metrics are also given under."""
        return [Partition("hypercube", p) for p in self.precisions] + [Partition("pca", c) for c in self.grids]

    def run(self, stores: list[str], *, run_set: int | None = None,
            progress: Callable[[int], None] | None = None) -> StnStudy:
        """The STNs of the stores' runs (of ``run_set``'s, if given)."""
        return stn_study(stores, self.partition, self.sensitivity, budget=self.budget, progress=progress,
                         run_set=run_set)


def stn_table(summary: dict[str, Any]) -> str:
    """The metrics of each network side by side."""
    names = ["nodes", "edges", "best_nodes", "end_nodes", "components", "best_strength", "mean_path_length",
             "mean_weighted_path_length", "paths", "shared_nodes", "shared_share", "best"]
    nets = summary["networks"]
    lines = [f"{runs_text(summary['runs'])}, {summary['partition']}",
             f"{'metric':26s}" + "".join(f"{n[:14]:>16s}" for n in nets)]
    for m in names:
        cells = ["n/a" if nets[n][m] is None else f"{nets[n][m]:.4g}" for n in nets]
        lines.append(f"{m:26s}" + "".join(f"{c:>16s}" for c in cells))
    return "\n".join(lines)
