"""The pairs a run set's bypass verdict rests on, read from stores (or a study's archives), one problem a run set.

Two kinds of pair, each a question the paper asks of a run set:

- ``improvement``: the first parent and the child of a best-so-far improvement whose body differs
  from that parent's (:func:`analyses.selection.within_run_pairs`): the step across which a bypass,
  if the body opened one, would show. Taken run by run in turns (each run's largest gain first),
  so that a cut keeps as many runs as it can and no run fills the sample.
- ``final bests``: the final bests of two different runs, runs paired in store order (1 with 2,
  3 with 4, ...), each final best in one pair only, so these pairs share no genome.

The two kinds are interleaved (improvement, final bests, improvement, ...) while both last, so a
cut to fewer pairs keeps both. Stores are only read (an archive is read-only to every reader).
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Sequence
from dataclasses import dataclass, field

from analyses.output.tables import group_name, group_order
from analyses.selection import within_run_pairs
from evolve.lineage import Individual, Lineage
from landscape.errors import InputError
from landscape.problem import Problem

KINDS = ("improvement", "final bests")


@dataclass(frozen=True)
class PairChoice:
    """One pair to test.

    Attributes:
        kind: ``improvement`` or ``final bests`` (:data:`KINDS`).
        store_a: The store of A.
        a: A (the parent, or the first run's final best).
        store_b: The store of B.
        b: B (the child, or the second run's final best).
    """

    kind: str
    store_a: str
    a: Individual = field(repr=False)
    store_b: str
    b: Individual = field(repr=False)

    def label(self) -> str:
        """``improvement 3611-4069`` (ids are per store: the rows also give the stores)."""
        return f"{self.kind} {self.a.id}-{self.b.id}"


@dataclass(frozen=True)
class RunSet:
    """The runs of one run set (or problem) over the stores, and its candidate pairs.

    Attributes:
        key: What the stores group its runs by (a biped run set's number, another problem's name).
        name: ``run set 2``, ``problem bypass-family-...``.
        problem: Its one problem, rebuilt from the first run's description.
        runs: ``(store, run)`` of each evaluated run, in store order.
        improvements: Its body-editing best-so-far improvements, in the order of the module docstring.
        finals: Its pairs of final bests of different runs.
    """

    key: int | str
    name: str
    problem: Problem = field(repr=False)
    runs: tuple[tuple[str, int], ...]
    improvements: tuple[PairChoice, ...]
    finals: tuple[PairChoice, ...]

    def candidates(self, improvements: int, finals: int) -> tuple[PairChoice, ...]:
        """At most ``improvements`` and ``finals`` of each kind, interleaved (the module docstring)."""
        first, second = list(self.improvements[:improvements]), list(self.finals[:finals])
        out = [p for pair in itertools.zip_longest(first, second) for p in pair if p is not None]
        return tuple(out)


def _turns(per_run: Sequence[Sequence[PairChoice]]) -> list[PairChoice]:
    return [p for row in itertools.zip_longest(*per_run) for p in row if p is not None]


def _held(stores: Sequence[str]) -> list[str]:
    out = []
    for path in map(str, stores):
        with Lineage(path) as lin:
            out += [str(lin.group(r)) for r in lin.evaluated_runs()]
    return out


def read_run_sets(stores: Sequence[str], run_sets: Sequence[int] = ()) -> list[RunSet]:
    """Every run set of the stores (those of ``run_sets`` only, when given), in the project's group order.

    Raises:
        InputError: When a run set's runs are of two problems (a pair of them would join two
            landscapes), or a run set asked for matches no run.
    """
    found: dict[int | str, dict[str, list]] = {}
    for path in map(str, stores):
        with Lineage(path) as lin:
            body = None
            for run in lin.evaluated_runs():
                key = lin.group(run)
                if run_sets and key not in run_sets:
                    continue
                g = found.setdefault(key, {"problems": [], "runs": [], "improvements": [], "finals": []})
                text = json.dumps(lin.problem(run), sort_keys=True)
                if text not in (p for p, _ in g["problems"]):
                    g["problems"].append((text, (path, run)))
                g["runs"].append((path, run))
                g["finals"].append((path, lin.best(run)))
                if body is None:  # read once a store: it walks every run's best-so-far line
                    body = within_run_pairs(lin, "body")
                mine = [(p, c) for p, c in body if c.run == run]
                mine.sort(key=lambda pc: (-(pc[1].fitness - pc[0].fitness), pc[1].id))
                g["improvements"].append([PairChoice("improvement", path, p, path, c) for p, c in mine])
    missing = [r for r in run_sets if r not in found]
    if missing:
        held = sorted({str(k) for k in found} | set(_held(stores)), key=str)
        raise InputError(f"--run-sets {','.join(map(str, missing))}: no evaluated run of {', '.join(map(str, stores))} "
                         f"is of it (they hold: {', '.join(held) or 'none'})")
    out = []
    for key in sorted(found, key=group_order):
        g = found[key]
        if len(g["problems"]) > 1:
            (_, (s1, r1)), (_, (s2, r2)) = g["problems"][:2]
            raise InputError(f"{group_name(key)}: run {r1} of {s1} and run {r2} of {s2} are of two problems (another "
                             "physics or problem setting): a pair between them would join two landscapes; give the "
                             "stores of one problem for each run set (or choose one with --run-sets)")
        store, run = g["problems"][0][1]
        with Lineage(store) as lin:
            problem = lin.rebuild(run)
        finals = g["finals"]
        pairs = tuple(PairChoice("final bests", sa, a, sb, b)
                      for (sa, a), (sb, b) in zip(finals[0::2], finals[1::2], strict=False))
        out.append(RunSet(key, group_name(key), problem, tuple(g["runs"]), tuple(_turns(g["improvements"])), pairs))
    if not out:
        raise InputError(f"{', '.join(map(str, stores))}: no run holds an evaluated generation; evolve first")
    return out
