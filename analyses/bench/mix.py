"""The genome mix the fidelity bench evaluates: random genomes, and evolved ones from stores.

Random genomes mostly fall within a few hundred steps, where settings rarely disagree; evolved
ones last, step and turn, where a chaotic gait lets small differences grow. The bench needs both,
and reports them apart.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from analyses.bench.fidelity import Genome
from evolve.lineage import Lineage
from landscape.biped.problem import make_problem


def random_genomes(per_set: int, *, seed: int, run_sets: Sequence[int] = (1, 2, 3, 4)) -> list[Genome]:
    """``per_set`` uniform random genomes of each run set, from one seed."""
    rng = np.random.default_rng(seed)
    out = []
    for s in run_sets:
        layout = make_problem(s).layout
        out += [Genome("random", s, layout.random(rng), f"random, seed {seed}") for _ in range(per_set)]
    return out


def evolved_genomes(stores: Sequence[str], *, per_run: int = 5, walkers: int = 2) -> list[Genome]:
    """Evolved genomes of every biped run of the stores, each genome once.

    From each run: the best of ``per_run`` generations spread evenly from the first to the last
    completed (the last included), and its ``walkers`` fittest real walkers, if it has any.

    Raises:
        InputError: If a store is not a lineage store.
    """
    out: list[Genome] = []
    seen: set[bytes] = set()
    for path in stores:
        with Lineage(path) as lin:
            runs = lin.runs()
            for row in runs.itertuples():
                run_set = lin.run_set(int(row.run))
                if run_set is None or row.generations_completed < 0:
                    continue
                last = int(row.generations_completed)
                spread = np.unique(np.linspace(last, 0, per_run).round())  # from the last: 1 is the last
                picks = [lin.best(int(row.run), int(g)) for g in spread]
                picks += [lin.individual(int(i)) for i in lin.real_walkers(int(row.run))["id"][:walkers]]
                for ind in picks:
                    key = ind.genome.tobytes()
                    if key not in seen:
                        seen.add(key)
                        out.append(Genome("evolved", run_set, ind.genome,
                                          f"{path} run {ind.run} id {ind.id} (gen {ind.generation})"))
    return out
