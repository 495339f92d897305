"""What the matched knockout null would cost on a study's archives, from a sample of its events.

The null keeps random children that beat the previous best; on the biped few do, so its cost is
set by that rate. :func:`null_cost` draws ``tries`` random children (as the null draws them) for
``events`` body-editing improvements sampled from each set, counts those that beat their threshold,
and extrapolates the evaluations the full null needs at ``draws`` kept an event and at most
``max_tries`` tried: an event of the sample that kept ``k`` of ``tries`` needs ``draws * tries / k``
tries, rounded up to whole batches as the null draws them (the cap when ``k`` is 0). It also
times each evaluation in CPU seconds of this process.

Run it with ``nice -n 15 python -m analyses.replication.null_cost STUDY.toml [TRIES] [EVENTS]``.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Collection
from dataclasses import dataclass

import numpy as np

from analyses.knockout.edits import apply
from analyses.knockout.matched_null import NullSettings, null_edits
from analyses.knockout.study import edits_of, improvements
from analyses.replication.collect import StudyRuns, collect
from evolve.lineage import Lineage
from evolve.study_file import read_study


@dataclass(frozen=True)
class SetCost:
    """The sample of one set and what the full null would cost there.

    Attributes:
        label: The set.
        events: Its body-editing improvements.
        sampled: Those sampled.
        kept: Random children that beat the previous best, of ``sampled * tries``.
        none_kept: Sampled events that kept none.
        tries_needed: Extrapolated tries over all its events.
        parts_needed: The kept children's body and control parts (2 a kept child of an event with both kinds).
    """

    label: str
    events: int
    sampled: int
    kept: int
    none_kept: int
    tries_needed: float
    parts_needed: float


@dataclass(frozen=True)
class NullCost:
    """The matched null's cost, estimated.

    Attributes:
        tries: Random children drawn an event of the sample.
        settings: The null whose cost is estimated (``draws``, ``max_tries``).
        sets: One a set with body-editing events.
        evaluations: Evaluations the sample took.
        cpu_seconds: CPU seconds they took in this process.
    """

    tries: int
    settings: NullSettings
    sets: tuple[SetCost, ...]
    evaluations: int
    cpu_seconds: float

    @property
    def needed(self) -> float:
        """Evaluations the full null would need."""
        return sum(s.tries_needed + s.parts_needed for s in self.sets)


def null_cost(runs: StudyRuns, *, labels: tuple[str, ...] = ("2", "4"), tries: int = 40, events: int = 12,
              settings: NullSettings | None = None, seed: int = 1, journaled: Collection[str] = ()) -> NullCost:
    """Samples ``events`` body-editing improvements of each set, ``tries`` random children each (see the module).

    ``journaled``: archive file names whose null a journal holds; they are neither sampled nor counted.
    """
    settings = settings or NullSettings()
    rng = np.random.default_rng(seed)
    out, evaluations, cpu = [], 0, 0.0
    for label in labels:
        found = []
        for run in runs.of(label):
            if run.path.name in journaled:
                continue
            with Lineage(run.path) as lin:
                problem = lin.rebuild(0)
                for i in improvements(lin):
                    child, parent = lin.individual(i), lin.individual(lin.individual(i).parent1)
                    edits = edits_of(child, parent, problem.layout)
                    if any(e.kind == "morphology" for e in edits):
                        both = any(e.kind == "control" for e in edits)
                        found.append((problem, parent.genome, edits, run.best_curve[child.generation - 1], both))
        if not found:
            continue
        picks = rng.choice(len(found), size=min(events, len(found)), replace=False)
        kept, needed = [], []
        for k in picks:
            problem, parent, edits, threshold, _ = found[k]
            genomes = [apply(parent, e, (1 << len(e)) - 1)
                       for e in (null_edits(edits, parent, problem.layout, rng) for _ in range(tries))]
            t0 = time.process_time()
            f = np.array([problem.evaluate(g).fitness for g in genomes])
            cpu += time.process_time() - t0
            evaluations += len(genomes)
            kept.append(int(np.sum(f > threshold)))
            rounds = 0 if kept[-1] == 0 else np.ceil(settings.draws * tries / kept[-1] / settings.batch)
            needed.append(settings.max_tries if kept[-1] == 0 else min(settings.max_tries, rounds * settings.batch))
        share_both = np.mean([x[4] for x in found])
        out.append(SetCost(label=label, events=len(found), sampled=len(picks), kept=sum(kept),
                           none_kept=sum(k == 0 for k in kept), tries_needed=float(np.mean(needed) * len(found)),
                           parts_needed=float(2 * settings.draws * share_both * len(found))))
    return NullCost(tries=tries, settings=settings, sets=tuple(out), evaluations=evaluations, cpu_seconds=cpu)


def cost_lines(cost: NullCost) -> list[str]:
    """The estimate in words."""
    lines = [f"set {s.label}: {s.kept} of {s.sampled * cost.tries} random children beat the previous best "
             f"({s.kept / (s.sampled * cost.tries):.3f}; {s.none_kept} of {s.sampled} events kept none); "
             f"{s.events} body-editing events need about {s.tries_needed:,.0f} tries and {s.parts_needed:,.0f} parts"
             for s in cost.sets]
    if not cost.evaluations:
        return [*lines, "nothing to sample: no body-editing event left to draw"]
    per = cost.cpu_seconds / cost.evaluations
    lines.append(f"in all about {cost.needed:,.0f} evaluations for {cost.settings.draws} kept an event (at most "
                 f"{cost.settings.max_tries} tried); the sample's {cost.evaluations} took {per * 1000:.1f} ms of CPU "
                 f"each here: {cost.needed * per / 60:,.0f} min of one core")
    return lines


if __name__ == "__main__":  # pragma: no cover
    args = sys.argv[1:]
    found = collect(read_study(args[0]))
    print("\n".join(cost_lines(null_cost(found, tries=int(args[1]) if len(args) > 1 else 40,
                                         events=int(args[2]) if len(args) > 2 else 12))))
