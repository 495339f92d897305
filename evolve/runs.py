"""The runs of a store: adding them, raising their last generation, and evolving them in turn.

:func:`create_runs` adds runs of a problem (none evaluated yet); :func:`resume_targets` gives the
runs a ``--resume`` continues, after :func:`extend_runs` if the last generation is raised;
:func:`evolve_runs` evolves them one after another, on one executor for consecutive runs of the
same problem, each run's generations asked of the GA (:mod:`evolve.ga`) and fed into the store
(:class:`evolve.lineage_sink.LineageSink`), and on Ctrl-C marks every running run stopped before
passing the interrupt on.
"""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Callable
from typing import Any

from evolve.config import GAConfig
from evolve.executors import Executor
from evolve.ga import GenerationStats, evolve_into
from evolve.lineage_sink import LineageSink
from evolve.provenance import mujoco_version_of, versions
from evolve.store import checkpoint, now
from landscape.errors import InputError
from landscape.numerics import floor_of
from landscape.registry import rebuild


def create_runs(con: sqlite3.Connection, n: int, *, seed: int, problem: dict[str, Any], ga: GAConfig) -> list[int]:
    """Adds ``n`` runs of a problem (its description) to a store, none evaluated yet; returns their numbers."""
    with con:
        (top,) = con.execute("SELECT COALESCE(MAX(run), -1) FROM runs").fetchone()
        runs = list(range(top + 1, top + 1 + n))
        stamp = now()
        con.executemany(
            "INSERT INTO runs (run, seed, problem, ga, versions, status, generations_completed, created, updated, "
            "seconds) VALUES (?, ?, ?, ?, ?, 'stopped', -1, ?, ?, 0.0)",
            [(r, seed, json.dumps(problem), json.dumps(ga.to_dict()), json.dumps(versions()), stamp, stamp)
             for r in runs],
        )
    checkpoint(con)
    return runs


def extend_runs(con: sqlite3.Connection, runs: list[int], generations: int) -> list[int]:
    """Raises the last generation of runs to ``generations``; returns the runs left to evolve.

    Exact: generation ``g`` draws only from ``(seed, run, g)`` and the population before it, so
    a run extended from 120 to 300 generations equals a run configured for 300 from the start.

    Raises:
        InputError: If a run has already completed more generations than asked for.
    """
    with con:
        for r in runs:
            ga_json, done = con.execute("SELECT ga, generations_completed FROM runs WHERE run = ?", (r,)).fetchone()
            ga = json.loads(ga_json)
            if generations < done:
                raise InputError(f"run {r} has completed {done} generations; --generations {generations} would "
                                 "cut it short (a store is never truncated)")
            if generations < ga["generations"]:
                raise InputError(f"run {r} is set to {ga['generations']} generations; --generations {generations} "
                                 "would lower it (it only raises)")
            if generations != ga["generations"]:
                ga["generations"] = generations
                GAConfig.from_dict(ga)  # still a valid config
                status = "completed" if done == generations else "stopped"
                con.execute("UPDATE runs SET ga = ?, status = ? WHERE run = ?", (json.dumps(ga), status, r))
    return unfinished_runs(con)


def unfinished_runs(con: sqlite3.Connection) -> list[int]:
    """The runs of a store that have not completed, in order."""
    return [r for (r,) in con.execute("SELECT run FROM runs WHERE status != 'completed' ORDER BY run")]


def resume_targets(con: sqlite3.Connection, generations: int | None = None) -> list[int]:
    """The runs a resume continues, after raising every run's last generation to ``generations`` if given."""
    if generations is not None:
        return extend_runs(con, [r for (r,) in con.execute("SELECT run FROM runs ORDER BY run")], generations)
    return unfinished_runs(con)


def generations_left(con: sqlite3.Connection, runs: list[int]) -> int:
    """Generations still to evolve over the runs (a progress bar's total)."""
    total = 0
    for r in runs:
        ga_json, done = con.execute("SELECT ga, generations_completed FROM runs WHERE run = ?", (r,)).fetchone()
        total += GAConfig.from_dict(json.loads(ga_json)).generations - done
    return total


def run_problem(con: sqlite3.Connection, run: int) -> dict[str, Any]:
    """The stored description of a run's problem."""
    (text,) = con.execute("SELECT problem FROM runs WHERE run = ?", (run,)).fetchone()
    return json.loads(text)


def runs_to_resume(con: sqlite3.Connection, path: Any, generations: int | None) -> list[int]:
    """The runs a resume would evolve or raise, asked of a reader: a store is opened to write only then.

    The refusals a writer would make are made here first (no runs; a run on another numerics
    floor; a problem that cannot be built here, as a MuJoCo run without mujoco), so a refused or
    idle resume writes not a byte, and leaves no file beside the store.

    Raises:
        InputError: If the store holds no runs, a run to continue was evolved on another floor, or
            its problem cannot be rebuilt on this machine.
    """
    if con.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 0:
        raise InputError(f"{path} holds no runs (its creation stopped before they were added); pass "
                         "--force to make it again")
    rows = con.execute("SELECT run, status, ga FROM runs ORDER BY run").fetchall()
    todo = [r for r, status, ga in rows if status != "completed"
            or (generations is not None and generations != json.loads(ga)["generations"])]
    check_floors(con, todo)
    for r in todo:  # before generations are raised: the writer rebuilds each run's problem to evolve it
        rebuild(run_problem(con, r))
    return todo


def check_floors(con: sqlite3.Connection, runs: list[int]) -> None:
    """Refuses to continue a run on another numerics floor, or another MuJoCo, than its own.

    Either would evolve other bits: continued, it would not be the run it is.

    Raises:
        InputError: Naming the run, what it was evolved on, and this machine's.
    """
    here = versions()
    for r in runs:
        text, problem = con.execute("SELECT versions, problem FROM runs WHERE run = ?", (r,)).fetchone()
        recorded = json.loads(text)
        floor = floor_of(recorded)
        if floor != here["numerics"]:
            raise InputError(f"run {r} was evolved on numerics {floor!r} and this machine evaluates on "
                             f"{here['numerics']!r}; continued here it would not be the run it is: resume it on a "
                             "machine of its floor")
        made = mujoco_version_of(recorded, json.loads(problem))
        if made is not None and "mujoco" in here and made != here["mujoco"]:  # no MuJoCo here: the rebuild says
            raise InputError(f"run {r} was evolved under MuJoCo {made} and this machine has "
                             f"{here['mujoco']}; continued here it would not be the run it is: "
                             f"pip install mujoco=={made} to resume it")


def evolve_runs(con: sqlite3.Connection, runs: list[int], start: Callable[[Any], Executor], *,
                on_generation: Callable[[GenerationStats], None] | None = None) -> None:
    """Evolves runs of a store one after another, each to its last generation.

    Args:
        con: The store, writable.
        runs: The runs, in the order to evolve them.
        start: Starts an executor for a problem (``Where.start``); one executor serves consecutive
            runs of the same problem, and every executor is closed at the end.
        on_generation: Called after each generation is committed.

    Raises:
        KeyboardInterrupt: After marking every running run stopped (its last committed generation
            stays, and ``--resume`` continues it exactly).
    """
    check_floors(con, runs)
    executor: Executor | None = None
    current: dict[str, Any] | None = None
    try:
        for r in runs:
            description = run_problem(con, r)
            problem = rebuild(description)
            if executor is None or description != current:
                if executor is not None:
                    executor.close()
                executor, current = start(problem), description
            evolve_into(LineageSink(con, r), r, problem.layout, executor, on_generation=on_generation)
    except KeyboardInterrupt:
        if executor is not None:  # the workers stop now, not after their tasks
            executor.terminate()
            executor = None
        with con:
            con.execute("UPDATE runs SET status = 'stopped' WHERE status = 'running'")
        raise
    finally:
        if executor is not None:
            executor.close()
