"""Stored lineages as chains and clouds for a PCA: bests of each generation, and whole populations.

The runs of several stores may be of different run sets; when one layout holds every other's
loci (run set 1's in run set 2's) all are drawn in the widest, so fixed and variable bodies share
one PCA frame and their runs sit side by side.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from analyses.output.groups import group_of
from analyses.projection.figure import Chain
from analyses.selection import open_lineage
from landscape.errors import InputError


def read_lineages(stores: list[str], generations: tuple[int, ...] = (),
                  run_set: int | None = None) -> tuple[list[Chain], list[Chain]]:
    """Each run's best of every generation as a chain, and its populations at ``generations`` as clouds.

    ``run_set`` keeps the runs of that run set only (:func:`analyses.selection.open_lineage`).

    Runs of one problem family with different layouts share one frame when one layout holds all
    the others' loci (run set 1 in run set 2's, say): the others' genomes are embedded in it by locus name, their
    missing loci at the midpoint where the fixed-body run sets hold them.
    """
    read = []
    for path in stores:
        with open_lineage(path, run_set) as lin:
            table = lin.runs().set_index("run")
            runs, seeds = table["generations_completed"], table["seed"]
            for run in lin.evaluated_runs():
                last = int(runs[run])
                panel = group_of(lin.group(run)).label
                best = [lin.best(run, g) for g in range(last + 1)]
                name = f"run {run} (seed {int(seeds[run])})"  # the panel names the run set
                if any(c.group == panel and c.label == name for _, c, _, _ in read):  # two stores' run 0, say
                    name = f"{Path(path).name} {name}"
                chain = Chain(name, panel, np.array([b.genome for b in best]),
                              np.array([b.fitness for b in best]))
                clouds = [Chain(f"generation {g}", panel, *lin.population(run, g)) for g in generations]
                problem = lin.rebuild(run)
                read.append((problem.layout, chain, clouds, problem.describe().get("factory")))
    if not read:
        raise InputError(f"{', '.join(stores)}: no run holds an evaluated generation; evolve first")
    factories = sorted({str(f) for *_, f in read})
    if len(factories) > 1:
        raise InputError(f"the stores' runs are of different problems ({', '.join(factories)}); project one problem "
                         "at a time")
    widest = max((layout for layout, *_ in read), key=len)

    def into(c: Any, layout: Any) -> Any:
        if layout == widest:
            return c
        try:
            return replace(c, genomes=np.array([widest.embed(g, layout) for g in c.genomes]))
        except ValueError:
            raise InputError("the stores' runs have layouts that do not embed in one another (different "
                             "problems); project one problem at a time") from None

    chains = [into(chain, layout) for layout, chain, _, _ in read]
    clouds = [into(c, layout) for layout, _, more, _ in read for c in more]
    return chains, clouds
