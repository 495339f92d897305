"""Node identity: which sampled optima are the same node of the LON, at a chosen precision.

As in the continuous-LON literature (Adair, Ochoa & Malan 2019; lonkit), two optima are one node
when their coordinates agree after rounding to ``precision`` decimals. The node is named by a
short hash of the rounded coordinates. Its fitness is the best fitness of the optima it holds
(rounded to ``fitness_precision`` decimals when given): a chaotic fitness can give two genomes
that round alike different values, and a node needs one. Every node of a sample is named over
all its runs at once, so runs that reach the same optimum meet in the network.

The biped's optima rarely coincide (steps of 1e-4 a locus move its fitness), so a study reports
how the network's size and metrics change with the precision
(:func:`precision_sensitivity`) and chooses its precision by that measurement, or names nodes by
basin (:mod:`analyses.lon.basin`): any object with a ``names(sample)`` method, passed to
:func:`trace_of` in place of the precision, names the optima instead.
"""

from __future__ import annotations

import hashlib
from collections import Counter
from collections.abc import Sequence
from typing import Protocol

import numpy as np

from analyses.lon.metrics import LonMetrics, lon_metrics
from analyses.lon.sample import LonRun, LonSample
from analyses.lon.trace import Trace
from landscape.errors import InputError

MAX_PRECISION = 15  # decimals: beyond, float64 rounding does nothing


def check_precision(precision: int, name: str = "precision") -> int:
    """``precision`` if it is a number of decimals 0-15.

    Raises:
        InputError: Otherwise.
    """
    if isinstance(precision, bool) or not isinstance(precision, (int, np.integer)) or \
            not 0 <= int(precision) <= MAX_PRECISION:
        raise InputError(f"{name} {precision!r}: expected a whole number of decimals from 0 to {MAX_PRECISION}")
    return int(precision)


def node_name(genome: np.ndarray, precision: int) -> str:
    """The node of a genome at ``precision`` decimals: a 16-hex-digit hash of its rounded coordinates."""
    rounded = np.round(np.asarray(genome, dtype=np.float64), precision) + 0.0  # + 0.0: -0.0 is 0.0
    return hashlib.sha256(rounded.tobytes()).hexdigest()[:16]


class Naming(Protocol):
    """A node identity other than rounding (the basins of :mod:`analyses.lon.basin`)."""

    def names(self, sample: LonSample) -> list[list[str]]:
        """Each optimum's node, run by run."""


def used_optima(run: LonRun, *, rejected: bool = False) -> list[int]:
    """The optima of a run that its trace names, sorted.

    Those of its accepted moves (of every move, if ``rejected``), or its first optimum if it
    never moved.
    """
    used = {i for a, b, accepted in run.transitions if accepted or rejected for i in (a, b)}
    if not used and len(run.optima):
        used = {0}
    return sorted(used)


def names_of(sample: LonSample, identity: int | Naming) -> list[list[str]]:
    """Each optimum's node, run by run: rounded at ``identity`` decimals, or named by a :class:`Naming`.

    Raises:
        InputError: On a precision out of range.
    """
    if isinstance(identity, (int, np.integer)) or not hasattr(identity, "names"):
        precision = check_precision(identity)  # type: ignore[arg-type]
        return [[node_name(g, precision) for g in run.optima] for run in sample.runs]
    return identity.names(sample)


def trace_of(sample: LonSample, identity: int | Naming, *, fitness_precision: int | None = None,
             maximize: bool = True, rejected: bool = False, draw: Sequence[int] | None = None) -> Trace:
    """The sample's moves as a trace, nodes identified at ``identity`` decimals (or by a :class:`Naming`).

    By default only the accepted moves are written, the search's own path from optimum to
    optimum (lonkit's convention: a row per accepted transition, so a run's last row is where it
    ended); ``rejected=True`` adds every escape attempt that was refused, for a LON of all
    attempts (whose refused optima, reached only by worsening edges, become sinks of the MLON).
    A run that never moved is written as one self-loop on its first optimum, so it still counts.
    A node's fitness is the best of the optima it holds: under the basin identity, a run that
    reached a basin scores the basin's best.

    ``draw`` (a bootstrap resample: indices of runs, repeats allowed) gives the trace of those
    runs in that order. A run drawn again stands for a fresh run of the same kind, so the nodes
    only it reached in the whole sample are renamed for each further copy, while the nodes it
    shares with other runs keep their names (where runs met, its copies meet them too). Drawn
    as plain copies, a repeated run would add no optimum where a fresh run adds its own, and
    every count (optima, edges, funnels) would come out biased low: ten runs that never meet
    would give 10 funnels and a resampled interval of about [5, 8].

    Raises:
        InputError: On a precision out of range, or a sample in which no run reached an optimum.
    """
    if fitness_precision is not None:
        check_precision(fitness_precision, "fitness precision")
    names = names_of(sample, identity)
    runs: Sequence[LonRun] = sample.runs
    if draw is not None:
        names, runs = _drawn(names, [int(i) for i in draw]), [sample.runs[int(i)] for i in draw]
    best: dict[str, float] = {}
    pick = max if maximize else min
    for run, run_names in zip(runs, names, strict=True):
        for name, f in zip(run_names, run.fitness, strict=True):
            best[name] = pick(best.get(name, float(f)), float(f))
    if fitness_precision is not None:
        best = {n: round(f, fitness_precision) for n, f in best.items()}
    rows = []
    for r, (run, run_names) in enumerate(zip(runs, names, strict=True)):
        moves = [(a, b) for a, b, accepted in run.transitions if accepted or rejected]
        if not moves and run_names:
            moves = [(0, 0)]
        rows += [(r, best[run_names[a]], run_names[a], best[run_names[b]], run_names[b]) for a, b in moves]
    if not rows:
        raise InputError("no run of the sample reached a local optimum: give its runs a larger budget")
    return Trace.from_rows(rows)


def _drawn(names: list[list[str]], draw: list[int]) -> list[list[str]]:
    """The node names of the drawn runs, a repeated run's private nodes renamed per copy."""
    owners: dict[str, set[int]] = {}
    for i, run_names in enumerate(names):
        for name in run_names:
            owners.setdefault(name, set()).add(i)
    copies: Counter[int] = Counter()
    out = []
    for i in draw:
        c = copies[i]
        copies[i] += 1
        out.append([n if c == 0 or len(owners[n]) > 1 else f"{n}-{c}" for n in names[i]])
    return out


def precision_sensitivity(sample: LonSample, precisions: Sequence[int], *, fitness_precision: int | None = None,
                          maximize: bool = True) -> list[tuple[int, LonMetrics]]:
    """The LON's metrics at each precision, coarse to fine."""
    return [(p, lon_metrics(trace_of(sample, p, fitness_precision=fitness_precision, maximize=maximize),
                            maximize=maximize)) for p in sorted(set(precisions))]
