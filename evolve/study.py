"""A study that outlives its machine: evolve whatever the study file names and its archives lack.

Each run of a study (:mod:`evolve.study_file`) is a store of one run in the study's work folder,
``set<label>-seed<seed>.db``, evolved from its seed (run 0: generation ``g`` draws from
``SeedSequence(seed, spawn_key=(0, g))``); once completed it is archived (:mod:`evolve.archive`)
as ``set<label>-seed<seed>.lineage`` in the archive folder, which is committed. A run is done
when its archive exists; a stopped or killed run resumes from its store; on a fresh machine,
where only the archives came along, an unfinished run starts again from its seed and ends the
same, bit for bit. Runs go in rounds, the i-th seed of every set in turn, so a study stopped at
any point holds sets of nearly equal size; a transplant run waits for the run whose body it takes.
"""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Callable
from contextlib import closing, suppress
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from evolve.archive import ArchiveInfo, archive_run, sweep
from evolve.archive_check import record_digest, recorded
from evolve.executors import Executor
from evolve.ga import GenerationStats
from evolve.lineage import Lineage
from evolve.runs import create_runs, evolve_runs
from evolve.store import is_archive, open_store
from evolve.study_file import StudyFile
from evolve.study_numerics import check_floor
from landscape.biped.problem import make_problem
from landscape.errors import InputError
from landscape.numerics import floor_of
from landscape.problem import Problem
from landscape.registry import normalize, rebuild
from landscape.subspace import freeze_morphology


@dataclass(frozen=True)
class PlannedRun:
    """One run of a study.

    Attributes:
        label: Its set.
        index: Its place in the set (0 for the set's first seed).
        seed: Its seed.
        stage: 1 for the first ``[stages] first`` runs of each set, else 2 (1 if the study has one stage).
    """

    label: str
    index: int
    seed: int
    stage: int

    @property
    def name(self) -> str:
        """The file name of its store and archive, without suffix."""
        return f"set{self.label}-seed{self.seed}"


def planned_runs(study: StudyFile, *, stage: int | None = None) -> list[PlannedRun]:
    """The study's runs in the order they are evolved: the i-th seed of every set in turn."""
    out = []
    for i in range(max(len(s.seeds) for s in study.sets)):
        for s in study.sets:
            if i < len(s.seeds):
                st = 1 if study.first_stage is None or i < study.first_stage else 2
                if stage is None or st <= stage:
                    out.append(PlannedRun(s.label, i, s.seeds[i], st))
    return out


def archive_path(study: StudyFile, run: PlannedRun) -> Path:
    """Where the run's archive goes."""
    return study.archive / f"{run.name}.lineage"


def store_path(study: StudyFile, run: PlannedRun) -> Path:
    """Where the run's full store goes."""
    return study.work / f"{run.name}.db"


def problem_of(study: StudyFile, run: PlannedRun) -> dict[str, Any] | None:
    """The description of the run's problem; ``None`` for a transplant whose body's run is not archived."""
    plan = study.set(run.label)
    if plan.run_set is not None:
        return make_problem(plan.run_set, study.physics).describe()
    if plan.problem is not None:
        try:
            return normalize(rebuild(plan.problem).describe())
        except Exception as exc:  # a user's module, imported here (its function's), may fail in any way
            raise InputError(f"{study.path}: sets.{plan.label}.problem cannot be built ({type(exc).__name__}: "
                             f"{str(exc).splitlines()[0] if str(exc) else 'no message'})") from None
    assert plan.transplant is not None
    source = study.set(plan.transplant)
    donor = PlannedRun(source.label, run.index, source.seeds[run.index], run.stage)
    path = archive_path(study, donor)
    if not path.exists():
        return None
    with Lineage(path) as lin:
        body = lin.best(0).genome
        problem = lin.rebuild(0)
    return freeze_morphology(problem, body).describe()


def _differences(stored: dict[str, Any], planned: dict[str, Any], prefix: str) -> list[str]:
    out = []
    for key in sorted(set(stored) | set(planned)):
        a, b = stored.get(key), planned.get(key)
        if isinstance(a, dict) and isinstance(b, dict):
            out += _differences(a, b, f"{prefix}{key}.")
        elif a != b:
            out.append(f"{prefix}{key} is {json.dumps(a)} there and {json.dumps(b)} in the study file")
    return out


def _check_run_row(path: Path, con: sqlite3.Connection, study: StudyFile, run: PlannedRun,
                   problem: dict[str, Any] | None) -> None:
    """Refuses a store or archive whose run is not the one the study file plans."""
    row = con.execute("SELECT seed, problem, ga, versions FROM runs WHERE run = 0").fetchone()
    if row is None:
        raise InputError(f"{path} holds no run 0; it is not a run of this study (move it away)")
    diffs = [] if row[0] == run.seed else [f"seed is {row[0]} there and {run.seed} in the study file"]
    floor = floor_of(json.loads(row[3]))
    if study.numerics is not None and floor != study.numerics:
        diffs.append(f"numerics is {floor!r} there and {study.numerics!r} in the study file")
    diffs += _differences(json.loads(row[2]), study.ga.to_dict(), "protocol.")
    if problem is not None:
        diffs += _differences(normalize(json.loads(row[1])), normalize(problem), "problem.")
    if diffs:
        raise InputError(f"{path} contradicts {study.path.name}: {diffs[0]}"
                         + (f" (and {len(diffs) - 1} more)" if len(diffs) > 1 else "")
                         + "; a study file may add runs but not change those it holds")


def check_archives(study: StudyFile) -> dict[str, Path]:
    """The archives the study holds, each checked against the study file.

    Each is read through :func:`evolve.store.open_store`, which refuses a damaged archive
    (:mod:`evolve.archive_check`).

    Raises:
        InputError: If an archive is of no planned run, is damaged, or contradicts the file's
            protocol, physics or seed.
    """
    planned = {r.name: r for r in planned_runs(study)}
    found: dict[str, Path] = {}
    if not study.archive.exists():
        return found
    for path in sorted(study.archive.glob("*.lineage")):
        run = planned.get(path.stem)
        if run is None:
            raise InputError(f"{path} is a run the study file does not name; add its seed back to "
                             f"{study.path.name}, or move the archive out of {study.archive}")
        with closing(open_store(path, mode="read")) as con:
            if not is_archive(con):
                raise InputError(f"{path} is a full store, not an archive; archives are written by 'landscape "
                                 "study run'")
            _check_run_row(path, con, study, run, problem_of(study, run))
        found[run.name] = path
    return found


def check_study(study: StudyFile) -> dict[str, Path]:
    """The archives the study holds, checked against the study file and this machine; nothing is written.

    Raises:
        InputError: As :func:`check_archives` and :func:`evolve.study_numerics.check_floor`.
    """
    archives = check_archives(study)
    check_floor(study, archives)
    return archives


def record_digests(study: StudyFile, archives: dict[str, Path] | None = None) -> list[Path]:
    """Records in ``DIGESTS`` the SHA-256 of each archive that has none; returns those recorded.

    Archives written before digests existed (or by an older version still running a study) get
    theirs here, once :func:`check_archives` has found each whole (SQLite's check of every page and
    its size) and of the study (``archives``, if the caller has just done so); an archive is never
    rewritten, and a recorded digest never changed.
    """
    archives = check_archives(study) if archives is None else archives
    have = recorded(study.archive) if archives else {}
    return [path for path in archives.values() if path.name not in have and record_digest(path)]


def _evolve_one(study: StudyFile, run: PlannedRun, problem: dict[str, Any], start: Callable[[Any], Executor],
                on_generation: Callable[[PlannedRun, GenerationStats], None] | None) -> ArchiveInfo:
    store = store_path(study, run)
    study.work.mkdir(parents=True, exist_ok=True)
    if store.exists():
        con = open_store(store, mode="append")
        try:
            _check_run_row(store, con, study, run, problem)
        except BaseException:
            con.close()
            raise
    else:  # the store appears with its run, or not at all
        con = open_store(store, mode="create",
                         setup=lambda c: create_runs(c, 1, seed=run.seed, problem=problem, ga=study.ga))
    try:
        (status,) = con.execute("SELECT status FROM runs WHERE run = 0").fetchone()
        if status != "completed":
            evolve_runs(con, [0], start,
                        on_generation=None if on_generation is None else (lambda s: on_generation(run, s)))
    finally:
        con.close()
    return archive_run(store, archive_path(study, run))


class _Kept:
    """An executor kept open across the study's runs of one problem (``evolve_runs`` closes only this handle)."""

    def __init__(self, executor: Executor) -> None:
        self.executor = executor

    def map(self, genomes: Any) -> Any:
        return self.executor.map(genomes)

    def close(self) -> None:
        pass

    def terminate(self) -> None:
        self.executor.terminate()


KEPT_EXECUTORS = 5
"""Executors a study keeps open at once: one for each of the paper's four sets and one more. A
transplant run's problem is its own (its fixed body), so without a bound its pool would be kept
for the rest of the study, 2 idle workers of about 145 MB a run, measured."""


class _Executors:
    """One executor a problem, kept across the study's runs: runs go in rounds over the sets, so each set's comes back.

    At most :data:`KEPT_EXECUTORS` are open; starting another closes the one used least recently
    (the same bits on any executor, so this changes no result).
    """

    def __init__(self, start: Callable[[Any], Executor], keep: int = KEPT_EXECUTORS) -> None:
        self._start = start
        self._keep = keep
        self._open: dict[str, Executor] = {}

    def start(self, problem: Problem) -> Executor:
        key = json.dumps(problem.describe(), sort_keys=True)
        if key not in self._open:
            while len(self._open) >= self._keep:
                oldest = next(iter(self._open))
                with suppress(Exception):
                    self._open.pop(oldest).close()
            self._open[key] = self._start(problem)
        self._open[key] = self._open.pop(key)  # the most recently used last
        return _Kept(self._open[key])

    def close(self, *, terminate: bool = False) -> None:
        for executor in self._open.values():
            with suppress(Exception):  # one that failed to stop must not keep the others running
                executor.terminate() if terminate else executor.close()
        self._open.clear()


def run_study(study: StudyFile, start: Callable[[Any], Executor], *, stage: int | None = None,
              max_runs: int | None = None, on_generation: Callable[[PlannedRun, GenerationStats], None] | None = None,
              on_archived: Callable[[PlannedRun, ArchiveInfo], None] | None = None) -> list[PlannedRun]:
    """Evolves and archives the study's runs that have no archive yet, in order; returns those archived.

    Args:
        study: The study.
        start: Starts an executor for a problem (``Where.start``); the same bits on any.
        stage: Only the runs of stages up to this one (``None``: all).
        max_runs: Archive at most this many runs, then return (a piece that fits a sitting).
        on_generation: Called after each committed generation.
        on_archived: Called after each archive is written.

    Raises:
        InputError: If an archive is damaged, or an archive or a work store contradicts the study
            file (nothing is written then).
        KeyboardInterrupt: After the running run is marked stopped (it resumes exactly).
    """
    archives = check_study(study)
    sweep(study.archive)  # what an archive writer killed before left
    record_digests(study, archives)
    executors = _Executors(start)
    try:
        return _run_all(study, archives, executors.start, stage, max_runs, on_generation, on_archived)
    except BaseException:
        executors.close(terminate=True)
        raise
    finally:
        executors.close()


def _run_all(study: StudyFile, archives: dict[str, Path], start: Callable[[Any], Executor], stage: int | None,
             max_runs: int | None, on_generation: Callable[[PlannedRun, GenerationStats], None] | None,
             on_archived: Callable[[PlannedRun, ArchiveInfo], None] | None) -> list[PlannedRun]:
    done: list[PlannedRun] = []
    waiting = True
    while waiting:
        waiting = False
        for run in planned_runs(study, stage=stage):
            if run.name in archives or (max_runs is not None and len(done) >= max_runs):
                continue
            problem = problem_of(study, run)
            if problem is None:  # its body's run is not archived yet; it may be after this round
                waiting = True
                continue
            info = _evolve_one(study, run, problem, start, on_generation)
            archives[run.name] = info.path
            done.append(run)
            if on_archived is not None:
                on_archived(run, info)
        if max_runs is not None and len(done) >= max_runs:
            break
        if waiting and not any(problem_of(study, r) is not None for r in planned_runs(study, stage=stage)
                               if r.name not in archives):
            break
    return done
