"""``landscape knockout``: Fig. 5 on any logged child, or over every improvement of every run."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    check_cache,
    check_output,
    check_stores,
    command_line,
    run_set,
    where_of,
)
from analyses.cli.bounds import count
from analyses.cli.runs import reported
from analyses.knockout.study import (
    KnockoutEvent,
    fig5_focus,
    improvements,
    knockout_events,
    mutants,
    summarize,
)
from analyses.knockout.table import write_events_csv
from analyses.output.groups import group_of
from analyses.output.progress import progress_bar
from analyses.output.staging import staged_file, staged_folder
from analyses.output.tables import group_name, plural
from analyses.selection import in_run_set
from evolve.cache import EvaluationCache, cache_path_for
from evolve.evaluator import Evaluator
from evolve.lineage import Lineage
from landscape.errors import InputError
from landscape.problem import Problem, Simulated


class _Evaluators:
    """One cached evaluator per problem, with one progress bar over all; all close together."""

    def __init__(self, args: argparse.Namespace, cache: EvaluationCache) -> None:
        self.where, self.cache = where_of(args), cache
        self.evaluators: list[Evaluator] = []
        self.bar = progress_bar(None, "knockout", "genome")

    def __call__(self, problem: Problem) -> Evaluator:
        ev = Evaluator(problem, self.cache, where=self.where, progress=self.bar.update, announce=self._grow)
        self.evaluators.append(ev)
        return ev

    def _grow(self, n: int) -> None:
        self.bar.total = (self.bar.total or 0) + n
        self.bar.refresh()

    @property
    def verb(self) -> str:
        """What was done to the genomes not in the cache: simulated (a physics problem) or evaluated."""
        return "simulated" if any(isinstance(e.problem, Simulated) for e in self.evaluators) else "evaluated"

    @property
    def counts(self) -> tuple[int, int]:
        return sum(e.simulated for e in self.evaluators), sum(e.from_cache for e in self.evaluators)

    def close(self, *, now: bool = False) -> None:
        self.bar.close()
        for ev in self.evaluators:
            ev.close(now=now)


def _print_single(e: KnockoutEvent) -> None:
    k = e.knockout
    where = group_of(e.run_set).short
    print(f"individual {e.individual} (run {e.run}, {where}, generation {e.generation}, {e.origin} of "
          f"{e.parent1}{'' if e.parent2 is None else ' x ' + str(e.parent2)}): "
          f"{k.morphology_edits} morphological and {k.control_edits} control edits")
    print(f"  parent {k.parent_fitness:.3f}  child {k.child_fitness:.3f}  gain {k.gain:+.3f}")
    print(f"  morphology undone {k.morphology_undone_fitness:.3f}  control undone {k.control_undone_fitness:.3f}")
    print(f"  gain = morphology {k.morphology_part:+.3f} + control {k.control_part:+.3f} "
          f"+ interaction {k.interaction:+.3f}  ({k.label} epistasis)")
    print(f"  as in the paper: morphology contributed {k.paper_morphology_contribution:+.3f}, "
          f"control {k.paper_control_contribution:+.3f}")
    print(f"  {'edit':<34} {'kind':<11} {'alone':>9} {'undone':>9} {'additive':>9} {'in child':>9}")
    for x in k.edits:
        print(f"  {x.name[:34]:<34} {x.kind:<11} {x.alone_fitness:>9.3f} {x.undone_fitness:>9.3f} "
              f"{x.additive:>+9.3f} {x.in_child:>+9.3f}")


def _knock_store(args: argparse.Namespace, db: str) -> tuple[list[KnockoutEvent], int, int, Path, str]:
    cache_path = Path(args.cache) if args.cache else cache_path_for(db)
    with Lineage(db) as lin:
        if args.individual is not None:
            ids = [args.individual]
        elif args.improvements:
            ids = improvements(lin, args.run_set)
        else:
            ids = mutants(lin, args.run_set)
        cache = EvaluationCache(cache_path)
        evaluators = _Evaluators(args, cache)
        try:
            events = knockout_events(lin, ids, evaluators, max_subset_edits=args.max_subset_edits)
        except BaseException:  # Ctrl-C or an error: the workers stop now, not after their tasks
            evaluators.close(now=True)
            raise
        else:
            evaluators.close()
        finally:
            cache.close()
    simulated, found = evaluators.counts
    return events, simulated, found, cache_path, evaluators.verb


def run(args: argparse.Namespace) -> int:
    """Knocks out one child, every improvement, or every mutant of one or more stores."""
    if args.individual is not None and len(args.db) != 1:
        raise InputError("--individual takes one store; pass a single DB")
    check_stores(args.db, run_set=args.run_set)  # every input, before anything is simulated
    for db in args.db:
        with Lineage(db) as lin:
            if lin.individuals().empty:
                raise InputError(f"{db} holds no individuals; evolve into it first")
            if args.individual is not None:
                ind = in_run_set(lin, lin.individual(args.individual), args.run_set)
                if ind.origin == "initial":
                    raise InputError(f"individual {ind.id} of {db} is of the initial population: it has no parent "
                                     "to knock out against; pick a mutant or a crossover child (landscape lineage)")
    for out, is_dir, flag in ((args.report, True, "--report"), (args.plot, False, "--plot"),
                              (args.out, False, "--out")):
        if out is not None:
            check_output(out, directory=is_dir, flag=flag)
    check_cache(args.cache)
    with contextlib.ExitStack() as stack:
        return _knock(args, stack)


def _knock(args: argparse.Namespace, stack: contextlib.ExitStack) -> int:
    """The knockouts, their outputs staged (written whole only once everything is done), and what they say."""
    from analyses.budget import advise_knockout

    advise_knockout(args.db, lambda lin: [args.individual] if args.individual is not None else (
        improvements(lin, args.run_set) if args.improvements else mutants(lin, args.run_set)), args.max_subset_edits,
        where_of(args))
    events: list[KnockoutEvent] = []
    caches: list[dict[str, Any]] = []
    verbs, units = [], set()
    for db in args.db:
        ev, simulated, found, cache_path, verb = _knock_store(args, db)
        events += ev
        caches.append({"path": str(cache_path), "simulated": simulated, "from_cache": found})
        verbs.append(verb)
        with Lineage(db) as lin:
            units.add(reported(lin)[0])
    focus = fig5_focus(events)
    if focus is None and (args.plot is not None or args.report is not None):
        raise InputError("no events to plot or report (no run improved, or no mutant matched); nothing written")
    if focus is not None and (args.plot is not None or args.report is not None):
        from analyses.knockout.render import write_fig5, write_knockout_report  # matplotlib, only when drawing
        from analyses.knockout.report import fig5_paths, knockout_report

        cache = EvaluationCache(Path(args.cache) if args.cache else cache_path_for(focus.store))
        try:  # everything evaluated first; the files are written from the results
            report = None if args.report is None else knockout_report(
                events, cache, focus=focus, selection="individual" if args.individual is not None else (
                    "improvements" if args.improvements else "mutants"))
            paths = fig5_paths(focus, cache) if report is None else report.fig5
        finally:
            cache.close()
        if report is not None:
            write_knockout_report(report, stack.enter_context(staged_folder(args.report, flag="--report")),
                                  command=command_line())
        if args.plot is not None:
            write_fig5(paths, stack.enter_context(staged_file(args.plot)))
    if args.out is not None:
        write_events_csv(stack.enter_context(staged_file(args.out)), events)
    written = [f"{what} written to {path}" for what, path in (("report", args.report), ("Fig. 5", args.plot),
                                                                ("events", args.out)) if path is not None]
    summary = [s.__dict__ for s in summarize(events)]
    lines = [f"cache {c['path']}: {plural(c['simulated'], 'genome')} {verb}, {c['from_cache']} found in the cache"
             for c, verb in zip(caches, verbs, strict=True)]
    if args.json:
        data: dict[str, Any] = events[0].to_dict() if args.individual is not None else {
            "events": [e.to_dict() for e in events], "summary": summary}
        data["cache"] = caches[0] if len(caches) == 1 else caches
        print(json.dumps(data, indent=2, allow_nan=False))
        for line in lines + written:
            print(line, file=sys.stderr)
        return 0
    if args.individual is not None:
        _print_single(events[0])
    else:
        for s in summary:
            print(summary_line(s, unit=units.pop() if len(units) == 1 else ""))
    for line in lines + written:
        print(line)
    return 0


def summary_line(s: dict[str, Any], *, unit: str = "ul") -> str:
    """One run set's knockouts in words: both morphology shares, the events with both kinds, their labels."""
    def share(x: float | None, fmt: str) -> str:
        return "n/a (no total gain)" if x is None else format(x, fmt)

    n, both = s["events"], s["events_with_both"]
    gain = f"{s['total_gain']:.2f}" + (f" {unit}" if unit else "")
    head = (f"{group_name(s['run_set'])}: {n} event{'' if n == 1 else 's'}, total gain {gain}, "
            f"morphology share {share(s['morphology_share'], '.1%')} (the paper's, child minus morphology undone: "
            f"{share(s['paper_morphology_share'], '.1%')})")
    if not both:
        return f"{head}; none with both kinds of edit"
    labels = ", ".join(f"{k} {v}" for k, v in sorted(s["labels"].items()))
    return (f"{head}; {both} with both kinds, a positive morphology x control interaction in "
            f"{s['positive_interaction_share']:.0%} of them; epistasis: {labels}")


def add_command(sub: Any) -> None:
    """Registers ``landscape knockout``."""
    p = sub.add_parser(
        "knockout", help="what each mutation, and morphology, contributed to a child (Fig. 5)",
        description="Re-evaluate a child with its morphological edits undone, its control edits undone, each "
                    "edit undone and each alone, and every subset of up to --max-subset-edits edits; "
                    "decompose its gain into morphology, control and their interaction. Evaluations are "
                    "cached beside the store.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (only read); --individual takes one")
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--individual", type=int, metavar="ID", help="one mutant or crossover child")
    what.add_argument("--improvements", action="store_true", help="every new best-so-far of every run")
    what.add_argument("--mutants", action="store_true", help="every mutant")
    p.add_argument("--run-set", type=run_set, help="only runs of this run set")
    p.add_argument("--max-subset-edits", type=count("edits", 16, minimum=0), default=10, metavar="N",
                   help="evaluate every subset of a child's edits when it has at most N (default 10; at most 16, "
                        "2**N evaluations a child)")
    p.add_argument("--plot", metavar="OUT.png", help="Fig. 5: paths of parent, child and child with morphology "
                   "undone (for many events: of the paper's kind, a mutant with both kinds of edit, if any is, the "
                   "one with the largest morphology part)")
    p.add_argument("--out", metavar="TABLE.csv", help="write the events as CSV")
    p.add_argument("--report", metavar="DIR", help="write README.md, fig5.png, events.csv and summary.json")
    p.add_argument("--cache", metavar="FILE", help="the evaluation cache (default: DB's stem + .cache.db)")
    add_executor_arguments(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
