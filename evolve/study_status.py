"""How far a study has come: its sets' runs archived and in progress, and the time left at the recent pace.

Read from the study's archives and work stores without writing either, so that ``landscape study
status`` can run beside the study it reports on, on any machine the archives came to.
"""

from __future__ import annotations

import math
import statistics
from contextlib import closing
from dataclasses import dataclass
from pathlib import Path

from evolve.archive_check import recorded
from evolve.store import open_store
from evolve.study import check_archives, planned_runs, store_path
from evolve.study_file import StudyFile
from landscape.errors import InputError


@dataclass(frozen=True)
class SetStatus:
    """How far one set of a study has come.

    Attributes:
        label: The set.
        planned: Its runs (up to the stage asked for).
        archived: Its runs archived.
        in_progress: Its runs with a store but no archive, as (seed, generations completed).
    """

    label: str
    planned: int
    archived: int
    in_progress: tuple[tuple[int, int], ...]


@dataclass(frozen=True)
class StudyStatus:
    """What a study holds and what is left.

    Attributes:
        sets: One row a set.
        generations_left: Generations still to evolve (a run's initial population counts as one).
        seconds_per_generation: The median evaluation time a generation took over the ``paced_on``
            runs archived last, or ``None`` before any run is archived. The runs archived last tell
            the pace of the machine and load now: a mean over every run would carry the pace of a
            run that shared its cores with other work (measured: 1.1-9.6 s a generation over one
            study's archives, 1.1-1.6 on quiet cores).
        paced_on: How many runs that pace was taken over.
        undigested: Archives without a line in ``DIGESTS`` (written by an older version;
            :func:`record_digests` records them).
        stage: The stage the study has reached: every run of stage 1 archived gives 1, of all gives 2.
    """

    sets: tuple[SetStatus, ...]
    generations_left: int
    seconds_per_generation: float | None
    stage: int
    paced_on: int = 0
    undigested: int = 0

    @property
    def seconds_left(self) -> float | None:
        """The estimated time left at the pace of the runs archived last (``None`` if unknown)."""
        if self.seconds_per_generation is None:
            return None
        return self.generations_left * self.seconds_per_generation


PACE_RUNS = 5
"""Runs archived last whose median pace estimates the time left."""


def _progress(path: Path) -> int:
    """Generations a run's store has completed (-1 if none), read without changing it."""
    try:
        with closing(open_store(path, mode="read")) as con:
            row = con.execute("SELECT generations_completed FROM runs WHERE run = 0").fetchone()
    except InputError:
        return -1
    return -1 if row is None else int(row[0])


def study_status(study: StudyFile, *, stage: int | None = None) -> StudyStatus:
    """The study's status from its archives and work stores (nothing is written)."""
    archives = check_archives(study)
    rows, left, paces = [], 0, []
    per_run = study.ga.generations + 1
    for path in archives.values():
        with closing(open_store(path, mode="read")) as con:
            seconds, updated = con.execute("SELECT seconds, updated FROM runs WHERE run = 0").fetchone()
        paces.append((str(updated), seconds / per_run))
    recent = [pace for _, pace in sorted(paces)[-PACE_RUNS:]]
    runs = planned_runs(study, stage=stage)
    for plan in study.sets:
        mine = [r for r in runs if r.label == plan.label]
        done = [r for r in mine if r.name in archives]
        going = []
        for r in mine:
            if r.name in archives:
                continue
            store = store_path(study, r)
            g = _progress(store) if store.exists() else -1
            if store.exists():
                going.append((r.seed, g))
            left += per_run - (g + 1)
        rows.append(SetStatus(plan.label, len(mine), len(done), tuple(going)))
    first = planned_runs(study, stage=1)
    reached = 2 if all(r.name in archives for r in planned_runs(study)) else (
        1 if all(r.name in archives for r in first) else 0)
    have = recorded(study.archive) if archives else {}
    return StudyStatus(tuple(rows), left, statistics.median(recent) if recent else None, reached, len(recent),
                       sum(path.name not in have for path in archives.values()))


def format_seconds(seconds: float | None) -> str:
    """``3 h 12 min``, ``4 min``, or ``unknown``."""
    if seconds is None or not math.isfinite(seconds):
        return "unknown"
    minutes = round(seconds / 60)
    return f"{minutes // 60} h {minutes % 60} min" if minutes >= 60 else f"{minutes} min"
