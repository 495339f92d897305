"""``landscape evolve``: the paper's GA into a lineage store, with every individual and mutation.

Also what ``landscape compare`` shares with it: opening a store as ``--resume`` / ``--force`` ask
(:func:`start_runs`) and evolving its runs with a progress bar (:func:`evolve_with_progress`).
"""

from __future__ import annotations

import argparse
import sqlite3
import sys
from pathlib import Path
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    add_ga_arguments,
    biped_of,
    ga_of,
    non_negative,
    physics_overrides,
    positive,
    problem_spec,
    run_set,
    synthetic_of,
    where_of,
)
from analyses.cli.bounds import MAX_SEED, check_memory, memory_bytes
from analyses.cli.runs import print_runs
from analyses.cli.settings import add_dry_run, default, print_plan
from analyses.output.progress import progress_bar
from evolve.config import GAConfig
from evolve.ga import GenerationStats
from evolve.lineage import Lineage
from evolve.lock import check_no_writer
from evolve.resume import ResumeRequest, resume_conflicts
from evolve.runs import create_runs, evolve_runs, generations_left, resume_targets, runs_to_resume
from evolve.store import LINEAGE_STORE, check_not_archive, open_store
from landscape.errors import InputError
from landscape.problem import Problem


def start_runs(args: argparse.Namespace, problems: list[Problem] | None) -> tuple[sqlite3.Connection, list[int]]:
    """Opens the store as ``--resume``/``--force`` ask and returns it with the runs to evolve.

    A new store gets ``--runs`` runs of each problem, written as part of its creation (a kill
    leaves no store or one with every run); a resumed one, its unfinished runs (raised to
    ``--generations`` if given). ``problems`` are built from the flags before the store is touched
    (``None`` when resuming). The store is closed again if anything fails.
    """
    path = Path(args.db)
    if args.resume:  # every flag is checked before the store is touched
        probe, todo = probe_resume(args)
        if not todo:
            return probe, []  # a reader: closing it writes nothing
        probe.close()
        con = open_store(path, mode="append")
        try:
            return con, resume_targets(con, args.generations)
        except BaseException:
            con.close()
            raise
    ga = new_ga(args, problems or [])
    runs: list[int] = []

    def add_runs(con: sqlite3.Connection) -> None:
        for problem in problems or []:
            runs.extend(create_runs(con, args.runs or args.default_runs, seed=args.seed or 0,
                                    problem=problem.describe(), ga=ga))

    return open_store(path, mode="overwrite" if args.force else "create", setup=add_runs), runs


def probe_resume(args: argparse.Namespace) -> tuple[sqlite3.Connection, list[int]]:
    """The store opened as a reader, checked against the flags, and the runs a resume would evolve or raise.

    Raises:
        InputError: If ``--force`` is given too, the store is an archive or damaged, a flag contradicts
            it, it holds no runs, or a run to continue was evolved on another numerics floor.
    """
    if args.force:
        raise InputError("--resume continues a store and --force replaces it; pass one of them")
    path = Path(args.db)
    check_no_writer(path)  # before the reader opens: a store being written is not "completed"
    probe = open_store(path, mode="read")
    try:
        check_not_archive(probe, path)
        LINEAGE_STORE.check_intact(probe, path)  # a damaged store is refused, not found finished
        check_resume_flags(args, path)
        return probe, runs_to_resume(probe, path, args.generations)
    except BaseException:
        probe.close()
        raise


def new_ga(args: argparse.Namespace, problems: list[Problem]) -> GAConfig:
    """The GA of a new store's runs, refused before any work when the flags ask for what cannot be.

    Raises:
        InputError: On a seed, runs or population beyond a store's or memory's bound, or more mean
            mutations than a problem has loci.
    """
    ga = ga_of(args)
    check_scale(args)
    for problem in problems:
        n = len(problem.layout)
        if args.mutations is not None and ga.mutations_mean > n:
            raise InputError(f"--mutations {ga.mutations_mean:g} is more than the {n} loci of {problem.name}; "
                             f"expected at most {n}")
    return ga


def dry_run(args: argparse.Namespace, problems: list[Problem] | None) -> int:
    """``--dry-run``: the plan of what the command would evolve, printed; nothing is written."""
    from analyses.evolution.plan import new_evolution_plan, store_evolution_plan

    if problems is None:
        probe, todo = probe_resume(args)
        try:
            plan = store_evolution_plan(probe, todo, args.db, args.command, where_of(args), args.generations)
        finally:
            probe.close()
    else:
        if Path(args.db).exists() and not args.force:  # the refusal the run would make, before the plan
            raise InputError(f"{args.db} already exists; pass --resume to continue it or --force to replace it")
        plan = new_evolution_plan(problems, args.runs or args.default_runs, new_ga(args, problems), where_of(args),
                                  args.command)
    print_plan(plan)
    return 0


MAX_RUNS = 100_000
"""The most runs a store is created with (each run is an evolution of its own: split larger studies)."""

BYTES_AN_INDIVIDUAL = 4096
"""Memory a generation holds for each individual (genome, evaluation, gait, the row to write;
about 1.9 kB measured for the biped's 68 loci, doubled for distinct evaluations)."""


def check_scale(args: argparse.Namespace) -> None:
    """Refuses, before any work, a seed, a number of runs or a population beyond what a store and memory hold.

    Raises:
        InputError: Stating the bound.
    """
    if args.seed is not None and args.seed > MAX_SEED:
        raise InputError(f"--seed {args.seed} is above {MAX_SEED} (2**63 - 1, the largest a store holds); "
                         "expected 0 to 2**63 - 1")
    runs = args.runs or args.default_runs
    if runs > MAX_RUNS:
        raise InputError(f"--runs {runs} is above {MAX_RUNS:,} runs a store; split the study over several stores")
    if args.population is not None:
        most = (memory_bytes() or 0) // 2 // BYTES_AN_INDIVIDUAL
        check_memory(f"--population {args.population}", args.population * BYTES_AN_INDIVIDUAL,
                     f"about {BYTES_AN_INDIVIDUAL // 1024} kB an individual a generation: expected at most {most:,}")


_GA_FLAGS = (("population", "--population", "population"), ("elites", "--elites", "elites"),
             ("crossover_pairs", "--crossover-pairs", "crossover_pairs"), ("tournament", "--tournament", "tournament"),
             ("mutations", "--mutations", "mutations_mean"))


def resume_request(args: argparse.Namespace) -> ResumeRequest:
    """What the flags given with ``--resume`` ask of the store (:mod:`evolve.resume` compares them)."""
    problem = None
    if getattr(args, "problem", None) is not None:
        given = ",".join(f"{k}={v}" for k, v in args.problem[1].items())
        problem = (synthetic_of(args).describe(), f"{args.problem[0]}{':' + given if given else ''}")
    overrides = physics_overrides(args)
    physics = {("--steps" if key == "max_steps" and args.steps == value else f"--physics {key}"): (key, value)
               for key, value in overrides.items()}
    run_sets = getattr(args, "run_sets", None)
    return ResumeRequest(
        run_set=getattr(args, "run_set", None), run_sets=None if run_sets is None else tuple(run_sets),
        problem=problem, seed=args.seed, runs=args.runs,
        ga={flag: (name, getattr(args, attr)) for attr, flag, name in _GA_FLAGS if getattr(args, attr) is not None},
        generations=args.generations, physics=physics)


def check_resume_flags(args: argparse.Namespace, path: Path) -> None:
    """Refuses a ``--resume`` whose flags contradict the store, naming each one.

    Raises:
        InputError: Listing every flag that differs (a resumed run is the run the store began).
    """
    if not path.exists():
        return  # open_store says it is missing
    conflicts = resume_conflicts(path, resume_request(args))
    if conflicts:
        raise InputError(f"--resume continues {path} as it was made, but {'; '.join(conflicts)}; drop these flags "
                         "to continue it, or evolve a new store")


def evolve_with_progress(con: sqlite3.Connection, runs: list[int], args: argparse.Namespace, path: Path) -> int:
    """Evolves runs of a store one after another with a progress bar; returns the exit status.

    On Ctrl-C the running runs are marked stopped (their last committed generation stays) and the
    resume command is printed.
    """
    from analyses.evolution.plan import store_evolution_plan

    print_plan(store_evolution_plan(con, runs, path, args.command, where_of(args)))
    bar = progress_bar(generations_left(con, runs), "evolve", "gen")
    spent = [0, 0.0]

    def tick(s: GenerationStats) -> None:
        spent[0] += s.evaluations
        spent[1] += s.seconds
        bar.set_postfix_str(f"run {s.run} gen {s.generation} best {s.best:.2f} mean {s.mean:.2f} "
                            f"{spent[0] / max(spent[1], 1e-9):.0f} eval/s")
        bar.update(1)

    try:
        evolve_runs(con, runs, where_of(args).start, on_generation=tick)
    except KeyboardInterrupt:
        bar.close()
        print(f"stopped; continue with: landscape {args.command} --db {path} --resume", file=sys.stderr)
        return 130
    bar.close()
    return 0


def run(args: argparse.Namespace) -> int:
    """Evolves (or resumes) runs of one run set, or of a synthetic problem, into a lineage store."""
    path = Path(args.db)
    problems = None
    if not args.resume:
        problems = [synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)]
    if args.dry_run:
        return dry_run(args, problems)
    con, runs = start_runs(args, problems)
    try:
        if not runs:
            print(f"{path}: every run is completed; nothing to resume")
            return 0
        code = evolve_with_progress(con, runs, args, path)
    finally:
        con.close()
    if code:
        return code
    with Lineage(path) as lin:
        print_runs(lin, runs)
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape evolve``."""
    p = sub.add_parser("evolve", help="evolve runs of a run set into a lineage store",
                       description="The paper's GA; every individual and mutation goes to an SQLite store.")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--run-set", type=run_set, help="1-4 (default 2)")
    what.add_argument("--problem", type=problem_spec, metavar="SPEC",
                      help="a problem instead of the biped: a synthetic one (bypass:n_control=60,n_morphology=3), "
                           "your own factory or fitness function (MODULE:FACTORY[:KEY=VALUE,...]), or an installed "
                           "package's (its NAME); see docs/your-own-problem.md")
    p.add_argument("--runs", type=positive, help="independent runs (seeds derived from --seed; default 1)")
    add_ga_arguments(p, population=default(GAConfig, "population"), generations=default(GAConfig, "generations"))
    p.add_argument("--seed", type=non_negative, help="experiment seed (default 0)")
    add_executor_arguments(p)
    p.add_argument("--db", required=True, metavar="FILE", help="the lineage store (SQLite)")
    p.add_argument("--resume", action="store_true", help="continue the unfinished runs of an existing store")
    p.add_argument("--force", action="store_true", help="replace an existing store")
    add_dry_run(p)
    p.set_defaults(func=run, default_runs=1)
