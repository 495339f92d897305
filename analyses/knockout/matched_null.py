"""A knockout null that matches selection: random children of the same parent that, like the real ones, were kept.

A best-so-far improvement is a child that beat the best of the generation before it. Scoring its
body edits against random edits of as many loci on the same parent (the null of
:mod:`analyses.replication.knockouts`) compares a selected child with unselected ones: an event
that edits only the body has a Moebius body part equal to its gain, always positive, and a random
one has not, so "higher than random" mostly shows that selection happened (issue 28 section 3).

Here the null is selected as the real children were: each draw gives the real child's parent
random edits of the same kinds and sizes (:func:`null_edits`: distinct loci of each kind, fresh
uniform genes, as the GA's mutation draws them), and is kept only if the child it makes beats the
same threshold the real child beat. Draws go in fixed batches per event, each event from its own
seeded stream, until ``draws`` are kept or ``max_tries`` are spent, so the same seed gives the same
null on any executor. Each kept child is then decomposed as the real one was: its body edits alone
on the parent (the Moebius body part), its control edits alone (the control part, the yardstick),
and the paper's measure, the child minus the child with its body edits undone, which is the
Moebius body part plus the interaction.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from analyses.knockout.edits import Edit, Knockout, apply
from landscape.errors import InputError
from landscape.genome import GenomeLayout

MEASURES = ("body", "paper", "control")
"""The Moebius body part, the paper's measure (body part plus interaction), and the control part."""


def null_edits(edits: Sequence[Edit], parent: np.ndarray, layout: GenomeLayout, rng: np.random.Generator
               ) -> list[Edit]:
    """Random edits of the same kinds and sizes as ``edits``, at distinct loci of each kind, on ``parent``."""
    pools = {"morphology": list(layout.morphology_loci), "control": list(layout.control_loci)}
    out = []
    for e in edits:
        pool = pools[e.kind]
        picks = sorted(int(x) for x in rng.choice(pool, size=len(e.loci), replace=False))
        for x in picks:
            pool.remove(x)
        new = tuple(float(v) for v in rng.uniform(-1.0, 1.0, len(picks)))
        out.append(Edit(e.kind, tuple(picks), tuple(float(parent[i]) for i in picks), new, f"random {e.kind}"))
    return out


@dataclass(frozen=True)
class Improvement:
    """A real improvement, in the terms the null needs.

    Attributes:
        run: The run it belongs to (events are tested per run: a run's events are not independent).
        key: Integers naming it for its null's stream (the run's seed and the child's id, say).
        parent: The parent's genome.
        edits: The child's edits over its parent.
        threshold: The fitness the child beat to be kept (the previous generation's best).
        knockout: The real child's decomposition.
    """

    run: str
    key: tuple[int, ...]
    parent: np.ndarray
    edits: tuple[Edit, ...]
    threshold: float
    knockout: Knockout

    @property
    def kind(self) -> str:
        """``body`` (only body edits), ``both`` (body and control) or ``control`` (no body edit)."""
        k = self.knockout
        return "control" if not k.morphology_edits else ("both" if k.control_edits else "body")


@dataclass(frozen=True)
class NullSettings:
    """How the matched null is drawn.

    Attributes:
        draws: Kept random children wanted per event (at least 20: the statistic's spread over them is reported).
        max_tries: Random children evaluated per event at most; an event that keeps fewer than
            ``draws`` is tested on those it kept, and counted.
        batch: Random children drawn per event per round (the unit of the stream: fixed, so the null
            does not depend on the executor).
        seed: The null's seed.
    """

    draws: int = 20
    max_tries: int = 2000
    batch: int = 50
    seed: int = 0

    def __post_init__(self) -> None:
        for name, low in (("draws", 1), ("max_tries", 1), ("batch", 1)):
            v = getattr(self, name)
            if not isinstance(v, int) or v < low:
                raise InputError(f"the matched null's {name} must be a whole number of at least {low}, not {v!r}")


@dataclass(frozen=True)
class NullEvent:
    """One real improvement beside its selected random children.

    Attributes:
        run: Its run.
        kind: ``body`` or ``both``.
        gain: The real child's gain over its parent.
        threshold_gain: The threshold over the parent's fitness: every kept child's gain exceeds it.
        real: The real child's ``body``, ``paper`` and ``control`` measures.
        null: The kept random children's measures, one tuple each, in the order drawn.
        tries: Random children evaluated.
    """

    run: str
    kind: str
    gain: float
    threshold_gain: float
    real: dict[str, float]
    null: dict[str, tuple[float, ...]]
    tries: int

    @property
    def kept(self) -> int:
        """Random children kept."""
        return len(self.null["body"])

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


@dataclass(frozen=True)
class MatchedNull:
    """The matched null of every body-editing improvement.

    Attributes:
        settings: How it was drawn.
        events: One a body-editing improvement, in the order given.
        evaluations: Genomes asked for (tries, then the kept children's body and control parts).
    """

    settings: NullSettings
    events: tuple[NullEvent, ...]
    evaluations: int

    @property
    def tries(self) -> int:
        """Random children evaluated over all events."""
        return sum(e.tries for e in self.events)

    @property
    def short(self) -> int:
        """Events that kept fewer than ``settings.draws`` children within ``max_tries``."""
        return sum(e.kept < self.settings.draws for e in self.events)


def _real(k: Knockout) -> dict[str, float]:
    return {"body": k.morphology_part, "paper": k.paper_morphology_contribution, "control": k.control_part}


def matched_null(improvements: Sequence[Improvement], layout: GenomeLayout,
                 fitness: Callable[[list[np.ndarray]], list[float]], settings: NullSettings = NullSettings()
                 ) -> MatchedNull:
    """Draws the selection-matched null of every improvement that edits the body.

    Args:
        improvements: The real improvements (those without a body edit are left out).
        layout: Their problem's genome layout (which loci are body, which control).
        fitness: The fitness of each genome of a batch (a cached evaluator's, say).
        settings: Draws wanted, tries allowed, batch size and seed.
    """
    body = [imp for imp in improvements if imp.kind != "control"]
    rngs = [np.random.default_rng(np.random.SeedSequence(settings.seed, spawn_key=imp.key)) for imp in body]
    kept: list[list[tuple[list[Edit], float]]] = [[] for _ in body]
    tries = [0] * len(body)
    evaluations = 0
    while True:
        batch = []
        for i, imp in enumerate(body):
            if len(kept[i]) >= settings.draws or tries[i] >= settings.max_tries:
                continue
            for _ in range(min(settings.batch, settings.max_tries - tries[i])):
                batch.append((i, null_edits(imp.edits, imp.parent, layout, rngs[i])))
        if not batch:
            break
        got = fitness([apply(body[i].parent, edits, (1 << len(edits)) - 1) for i, edits in batch])
        evaluations += len(batch)
        for (i, edits), f in zip(batch, got, strict=True):
            tries[i] += 1
            if f > body[i].threshold and len(kept[i]) < settings.draws:
                kept[i].append((edits, float(f)))
    parts = []  # the body alone and the control alone of each kept child (the child itself when one kind is empty)
    for i, imp in enumerate(body):
        for edits, _ in kept[i]:
            morph = sum(1 << j for j, e in enumerate(edits) if e.kind == "morphology")
            control = ((1 << len(edits)) - 1) & ~morph
            if control:
                parts.append(apply(imp.parent, edits, morph))
                parts.append(apply(imp.parent, edits, control))
    values = iter(fitness(parts) if parts else [])
    evaluations += len(parts)
    events = []
    for i, imp in enumerate(body):
        f00 = imp.knockout.parent_fitness
        null: dict[str, list[float]] = {m: [] for m in MEASURES}
        for _edits, f11 in kept[i]:
            if imp.kind == "both":
                f10, f01 = next(values), next(values)
            else:
                f10, f01 = f11, f00  # body edits only: the body alone is the child, the control alone the parent
            null["body"].append(f10 - f00)
            null["paper"].append(f11 - f01)
            null["control"].append(f01 - f00)
        events.append(NullEvent(run=imp.run, kind=imp.kind, gain=imp.knockout.gain, threshold_gain=imp.threshold - f00,
                                real=_real(imp.knockout), null={m: tuple(v) for m, v in null.items()},
                                tries=tries[i]))
    return MatchedNull(settings=settings, events=tuple(events), evaluations=evaluations)
