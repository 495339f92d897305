"""``landscape evolve``: the paper's GA into a lineage store, with every individual and mutation.

Also what ``landscape compare`` shares with it: the settings from the flags (:func:`evolve_settings`)
and evolving a store's runs with a progress bar (:func:`evolve_with_progress`); the study is
:class:`analyses.evolution.evolve_study.EvolveStudy`.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    add_ga_arguments,
    biped_of,
    ga_of,
    non_negative,
    physics_overrides,
    positive,
    print_json,
    problem_spec,
    run_set,
    synthetic_of,
    where_of,
)
from analyses.cli.bounds import MAX_SEED, check_memory, memory_bytes
from analyses.cli.settings import add_dry_run, default, print_plan
from analyses.evolution.evolve_study import EvolveSettings, EvolveStudy
from analyses.output.progress import progress_bar
from analyses.output.runs_table import run_rows, runs_table
from evolve.config import GAConfig
from evolve.ga import GenerationStats
from evolve.lineage import Lineage
from evolve.resume import ResumeRequest
from landscape.errors import InputError
from landscape.problem import Problem

BYTES_AN_INDIVIDUAL = 4096
"""Memory a generation holds for each individual (genome, evaluation, gait, the row to write;
about 1.9 kB measured for the biped's 68 loci, doubled for distinct evaluations)."""


def check_flag_bounds(args: argparse.Namespace) -> None:
    """Refuses, before any work, a seed or a population beyond what a store and this machine's memory hold.

    Raises:
        InputError: Stating the bound.
    """
    if args.seed is not None and args.seed > MAX_SEED:
        raise InputError(f"--seed {args.seed} is above {MAX_SEED} (2**63 - 1, the largest a store holds); "
                         "expected 0 to 2**63 - 1")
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


def evolve_settings(args: argparse.Namespace, problems: list[Problem] | None) -> EvolveSettings:
    """The settings the flags ask for: ``problems`` for a new store (built from the flags), ``None`` to resume."""
    check_flag_bounds(args)
    if args.resume:
        return EvolveSettings(db=args.db, resume=True, force=args.force, generations=args.generations,
                              request=resume_request(args), command=args.command)
    return EvolveSettings(db=args.db, problems=tuple(problems or ()), runs=args.runs or args.default_runs,
                          seed=args.seed or 0, ga=ga_of(args), force=args.force, command=args.command,
                          mutations_given=args.mutations is not None)


def evolve_with_progress(study: EvolveStudy, args: argparse.Namespace) -> tuple[int, list[int]]:
    """Opens the store, evolves its runs with a progress bar; returns the exit status and the runs.

    On Ctrl-C the running runs are marked stopped (their last committed generation stays) and the
    resume command is printed.
    """
    where = where_of(args)
    con, runs = study.open()
    try:
        if not runs:
            return 0, runs
        plan, total = study.open_plan(con, runs, where)
        print_plan(plan)
        bar = progress_bar(total, "evolve", "gen")
        spent = [0, 0.0]

        def tick(s: GenerationStats) -> None:
            spent[0] += s.evaluations
            spent[1] += s.seconds
            bar.set_postfix_str(f"run {s.run} gen {s.generation} best {s.best:.2f} mean {s.mean:.2f} "
                                f"{spent[0] / max(spent[1], 1e-9):.0f} eval/s")
            bar.update(1)

        try:
            study.run(con, runs, where, tick)
        except KeyboardInterrupt:
            bar.close()
            print(f"stopped; continue with: landscape {args.command} --db {args.db} --resume", file=sys.stderr)
            return 130, runs
        bar.close()
        return 0, runs
    finally:
        con.close()


def evolve_as_asked(args: argparse.Namespace, problems: list[Problem] | None) -> tuple[int, list[int] | None]:
    """The evolution the flags ask for: planned and stopped with ``--dry-run`` (no runs: ``None``), else evolved.

    Returns the exit status and the runs evolved.
    """
    study = EvolveStudy(evolve_settings(args, problems))
    if args.dry_run:
        print_plan(study.plan(where_of(args)))
        return 0, None
    return evolve_with_progress(study, args)


def run(args: argparse.Namespace) -> int:
    """Evolves (or resumes) runs of one run set, or of a synthetic problem, into a lineage store."""
    problems = None
    if not args.resume:
        problems = [synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)]
    code, runs = evolve_as_asked(args, problems)
    if code or runs is None:
        return code
    if not runs and not args.json:
        print(f"{args.db}: every run is completed; nothing to resume")
        return 0
    with Lineage(args.db) as lin:
        print_json(run_rows(lin, runs)) if args.json else print(runs_table(lin, runs))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape evolve``."""
    p = sub.add_parser("evolve",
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
    p.add_argument("--json", action="store_true", help="print the runs evolved as JSON (as 'landscape runs --json')")
    p.set_defaults(func=run, default_runs=1)
