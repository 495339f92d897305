"""A journal of the matched null, one line a run, so that the replication's hours of null resume on any machine.

The replication's matched null (:mod:`analyses.knockout.matched_null`) is some 440,000 biped
evaluations, two hours of the project's machine, and its evaluation cache is scratch. With a
journal (``report-replication --null-journal FILE``) each run's null is appended as one line once
drawn: its events' measures, tries and evaluations. A report started again reads the runs the
journal holds and draws only the rest, losing at most the run in progress, to the same bits (each
event's draws come from a stream of its own, whatever else is drawn).

A line serves only the run it was drawn for under the settings that decide it: its key is a
SHA-256 of the problem's cache key (its description and the versions that decide a fitness), the
null's settings, and each improvement's key, parent genome bits, edits, threshold and real
decomposition. A changed archive, setting or version draws the run afresh.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path

import numpy as np

from analyses.knockout.matched_null import Improvement, MatchedNull, NullEvent, NullSettings
from analyses.output.line_journal import LineJournal
from evolve.cache import problem_key
from landscape.problem import Problem

VERSION = 1
"""The journal's line format, and of the null it records: bump it whenever a run's null would be
drawn differently for the same key (:func:`~analyses.knockout.matched_null.null_edits`, the kept
children's parts), so that every older line is refused rather than served."""


def null_key(problem: Problem, improvements: Sequence[Improvement], settings: NullSettings) -> str:
    """What decides a run's null, as one SHA-256: the problem, the settings and every improvement."""
    imps = [{"run": imp.run, "key": list(imp.key), "threshold": imp.threshold, "kind": imp.kind,
             "parent": hashlib.sha256(np.ascontiguousarray(imp.parent, dtype="<f8").tobytes()).hexdigest(),
             "edits": [[e.kind, list(e.loci), list(e.old), list(e.new)] for e in imp.edits],
             "real": [imp.knockout.parent_fitness, imp.knockout.gain, imp.knockout.morphology_part,
                      imp.knockout.paper_morphology_contribution, imp.knockout.control_part]}
            for imp in improvements]
    blob = {"problem": problem_key(problem.describe()), "settings": asdict(settings), "improvements": imps}
    return hashlib.sha256(json.dumps(blob, sort_keys=True).encode()).hexdigest()


class NullJournal(LineJournal):
    """The runs whose null a journal file holds, read once; each new run appended as it is drawn.

    Raises:
        InputError: When the file holds a line that is not a null journal line of this version.
    """

    def __init__(self, path: str | Path) -> None:
        super().__init__(path, version=VERSION, what="a matched-null journal", fields={"events", "evaluations"},
                         flag="--null-journal")
        self.restored = 0

    @property
    def runs(self) -> frozenset[str]:
        """The runs (archive file names) whose null the journal holds, under some key (for a plan)."""
        return frozenset(str(r["run"]) for r in self.lines.values() if "run" in r)

    def get(self, key: str, settings: NullSettings) -> MatchedNull | None:
        """The run's null, if the journal holds it."""
        record = self.lines.get(key)
        if record is None:
            return None
        self.restored += 1
        events = tuple(NullEvent(**{**e, "null": {m: tuple(v) for m, v in e["null"].items()}})
                       for e in record["events"])
        return MatchedNull(settings=settings, events=events, evaluations=int(record["evaluations"]))

    def add(self, key: str, run: str, null: MatchedNull) -> None:
        """Appends a run's null, durable before the next run is drawn."""
        self.append(key, {"run": run, "events": [e.to_dict() for e in null.events], "evaluations": null.evaluations})
