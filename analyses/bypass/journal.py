"""A journal of the pairs a bypass test has finished, so that a test of many hours resumes on any machine.

``landscape test-bypass`` on the smoothed biped takes longer than a session of the project's machine
(docs/test-bypass.md), and its evaluation cache is scratch, lost with the machine. So each finished
pair is appended as one JSON line to a journal (``--journal FILE``), small enough to commit as it
grows: its run set, its label, a key, and the detector's numbers. A test started again with the
same journal reads the pairs it holds instead of searching them, and loses at most the pair in
progress. The numbers are written with ``repr``'s shortest round-trip digits, so a resumed test
gives the same bits as one run through.

A line is used only for the pair it was made for under the settings that decide its detection:
the key is a SHA-256 of both problems' cache keys (their descriptions and the versions that decide
a fitness, :func:`evolve.cache.problem_key`), A's and B's genome bits (B as aligned to A), and the
budget, replicates, search, quantile, seed and alpha, with every field of the path, body-curve and
follow searches' settings (their defaults decide a detection too, and change with the code: the
follow search's ``futile`` and ``means``). A pair whose key is not in the journal is searched
afresh, so changing a setting never reuses a line made under another. The best paths' genomes are
kept only for the pairs the report draws (``figure``, its first :data:`FIGURES` of a run set, as
exact float64 bytes): the others carry their paths' evaluations, pivots and lowest point, which is
all the report reads of them, so that a journal of the biped's pairs stays small.
"""

from __future__ import annotations

import base64
import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from analyses.bypass.detector import Barrier, Detection
from analyses.bypass.path import Path as SearchPath
from analyses.bypass.verdict import Verdict
from analyses.output.line_journal import LineJournal
from evolve.cache import problem_key
from landscape.bypass_family import BypassVerdict
from landscape.problem import Problem

VERSION = 3
"""The journal's line format, and of the detection it records: bumped whenever the same pair and
settings would be searched differently (2: CMA-ES in fixed-order arithmetic,
:mod:`analyses.bypass.maximise`; 3: its step size by the main class's rule), so that an older line
is refused rather than served."""
FIGURES = 2
"""Pairs a run set whose profile figure the test-bypass report draws (its first), whose paths a line keeps whole."""


def pair_key(searched: Problem, measured: Problem | None, a: np.ndarray, b: np.ndarray,
             settings: dict[str, Any]) -> str:
    """What decides a pair's detection, as one SHA-256: the problems, the genomes' bits and the settings."""
    blob = {"searched": problem_key(searched.describe()),
            "measured": None if measured is None else problem_key(measured.describe()),
            "a": hashlib.sha256(np.ascontiguousarray(a, dtype="<f8").tobytes()).hexdigest(),
            "b": hashlib.sha256(np.ascontiguousarray(b, dtype="<f8").tobytes()).hexdigest(),
            "settings": settings}
    return hashlib.sha256(json.dumps(blob, sort_keys=True).encode()).hexdigest()


def _array(x: np.ndarray) -> dict[str, Any]:
    """An array as its shape and little-endian float64 bytes (base64): exact, and smaller than decimal text."""
    a = np.ascontiguousarray(x, dtype="<f8")
    return {"shape": list(a.shape), "f8": base64.b64encode(a.tobytes()).decode("ascii")}


def _unarray(r: dict[str, Any]) -> np.ndarray:
    return np.frombuffer(base64.b64decode(r["f8"]), dtype="<f8").reshape(r["shape"]).astype(float)


def _figure(d: Detection) -> dict[str, Any]:
    """What the pair's figure draws: the straight profile and each best path whole."""
    return {"line": [_array(d.line[0]), _array(d.line[1])],
            "paths": {s: {"space": p.space, "pivots": _array(p.pivots), "points": _array(p.points),
                          "fitness": _array(p.fitness), "evaluations": p.evaluations, "proposals": p.proposals,
                          "accepted": p.accepted} for s, p in d.paths.items()}}


def detection_record(d: Detection, *, figure: bool = False) -> dict[str, Any]:
    """The detection's numbers, JSON-ready; its paths' genomes only with ``figure`` (a pair the report draws)."""
    return ({"figure": _figure(d)} if figure else {}) | {
            "verdict": str(d.verdict), "fitness_a": d.fitness_a, "fitness_b": d.fitness_b,
            "straight": d.straight.__dict__, "frozen": list(d.frozen), "free": list(d.free),
            "frozen_median": d.frozen_median, "free_median": d.free_median, "spread": d.spread,
            "tolerance": d.tolerance, "evaluations": d.evaluations, "search": d.search,
            "decision": None if d.decision is None else d.decision.to_dict(), "noise": d.noise, "margin": d.margin,
            "paths": {s: {"evaluations": p.evaluations, "pivots": len(p.pivots), "low": float(p.fitness.min())}
                      for s, p in d.paths.items()}}


def detection_of(r: dict[str, Any]) -> Detection:
    """The detection a record holds (without its figure: its paths' evaluations, pivots and lowest point only)."""
    dec = r["decision"]
    decision = None if dec is None else Verdict(**{**dec, "verdict": BypassVerdict(dec["verdict"]),
                                                   "interval": None if dec["interval"] is None
                                                   else tuple(dec["interval"])})
    fig = r.get("figure")
    if fig is None:
        paths = {s: SearchPath(s, np.empty((p["pivots"], 0)), np.empty((0, 0)), np.array([p["low"]]),
                               p["evaluations"], 0, 0) for s, p in r["paths"].items()}
        line = (np.empty((0, 0)), np.empty(0))
    else:
        paths = {s: SearchPath(p["space"], _unarray(p["pivots"]), _unarray(p["points"]), _unarray(p["fitness"]),
                               p["evaluations"], p["proposals"], p["accepted"]) for s, p in fig["paths"].items()}
        line = (_unarray(fig["line"][0]), _unarray(fig["line"][1]))
    return Detection(BypassVerdict(r["verdict"]), r["fitness_a"], r["fitness_b"], Barrier(**r["straight"]),
                     tuple(r["frozen"]), tuple(r["free"]), r["frozen_median"], r["free_median"], r["spread"],
                     r["tolerance"], r["evaluations"], paths, line, r["search"], decision, r["noise"], r["margin"])


class Journal(LineJournal):
    """The finished pairs of a journal file, read once, and each new one appended as it finishes.

    Raises:
        InputError: When the file holds a line that is not a journal line of this version.
    """

    def __init__(self, path: str | Path, *, flag: str = "--journal") -> None:
        super().__init__(path, version=VERSION, what="a test-bypass journal", fields={"detection", "aligned"},
                         flag=flag)
        self.restored = 0

    def holds(self, key: str, *, figure: bool = False) -> bool:
        """Whether the journal holds the pair (with its figure's paths, when ``figure``)."""
        record = self.lines.get(key)
        return record is not None and (not figure or "figure" in record["detection"])

    def get(self, key: str, *, figure: bool = False) -> tuple[Detection, bool] | None:
        """The pair's detection and whether B was aligned to A, if the journal holds it.

        With ``figure`` (a pair the report draws), a line without the paths whole counts as absent:
        the pair is searched again, to the same bits, and its fuller line added.
        """
        if not self.holds(key, figure=figure):
            return None
        record = self.lines[key]
        self.restored += 1
        return detection_of(record["detection"]), bool(record["aligned"])

    def add(self, key: str, run_set: str, label: str, detection: Detection, aligned: bool, *,
            figure: bool = False) -> None:
        """Appends a finished pair (its paths whole with ``figure``), durable before the next pair starts."""
        self.append(key, {"run_set": run_set, "pair": label, "aligned": aligned,
                          "detection": detection_record(detection, figure=figure)})
