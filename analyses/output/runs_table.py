"""The table of a store's runs: each with its settings, status and final best, in the problem's unit and columns."""

from __future__ import annotations

from typing import Any

from evolve.lineage import Lineage
from landscape.problem import SUMMARY_COLUMNS
from landscape.registry import reported_of


def run_rows(lineage: Lineage, runs: list[int] | None = None) -> list[dict[str, Any]]:
    """One dict per run (of ``runs``, if given): its settings, status and final best.

    The best's steps, halt and gait come only for a problem whose evaluations fill them (the
    biped's), and its unit only where the problem names one.
    """
    out = []
    for r in lineage.runs().itertuples():
        if runs is not None and r.run not in runs:
            continue
        got = reported_of(lineage.problem(int(r.run)))
        unit, columns = ("", ()) if got is None else got
        row: dict[str, Any] = {"run": r.run, "run_set": lineage.group(r.run), "seed": r.seed, "status": r.status,
                               "generations_completed": r.generations_completed, "seconds": r.seconds,
                               "best_individual": None, "best_fitness": None}
        if unit:
            row["fitness_unit"] = unit
        if r.generations_completed >= 0:
            best = lineage.best(r.run)
            gait = best.gait
            row.update(best_individual=best.id, best_fitness=best.fitness)
            if "steps" in columns:
                row["best_steps"] = best.steps
            if "halt" in columns:
                row["best_halt"] = best.halt
            if "gait" in columns:
                row.update(best_alternating_touchdowns=None if gait is None else gait["alternating_touchdowns"],
                           best_steps_upright=None if gait is None else gait["steps_upright"])
        out.append(row)
    return out


def reported(lineage: Lineage, runs: list[int] | None = None) -> tuple[str, tuple[str, ...]]:
    """The fitness unit the runs share (``""`` if none or they differ) and the summary columns any of them fills.

    Each run's problem says them (:func:`landscape.registry.reported_of`); one that cannot be
    rebuilt here says nothing, and its runs get fitness alone.
    """
    units, columns = set(), set()
    for r in lineage.runs()["run"]:
        if runs is None or int(r) in runs:
            got = reported_of(lineage.problem(int(r)))
            units.add("" if got is None else got[0])
            columns.update(() if got is None else got[1])
    return (units.pop() if len(units) == 1 else ""), tuple(c for c in SUMMARY_COLUMNS if c in columns)


def runs_table(lineage: Lineage, runs: list[int] | None = None) -> str:
    """:func:`run_rows` as a table: the steps, halt and gait columns only for a problem that has them."""
    unit, columns = reported(lineage, runs)
    best = f"best ({unit})" if unit else "best"
    tail = "".join(t for c, t in (("steps", "  steps"), ("halt", "  halt            "), ("gait", "  alt  upright"))
                   if c in columns)
    lines = [f"run  set  seed  status      gens  best id   {best:<9}{tail}".rstrip()]
    for r in run_rows(lineage, runs):
        head = (f"{r['run']:<4} {r['run_set']!s:<4} {r['seed']:<5} {r['status']:<11} "
                f"{r['generations_completed']:<5}")
        if r["best_individual"] is None:
            lines.append(head)
            continue
        cells = {"steps": f"  {r.get('best_steps', ''):<5}", "halt": f"  {r.get('best_halt', ''):<16}",
                 "gait": f"  {r.get('best_alternating_touchdowns', '')!s:<4} {r.get('best_steps_upright', '')}"}
        lines.append((f"{head} {r['best_individual']:<9} {r['best_fitness']:<9.3f}"
                      + "".join(cells[c] for c in columns)).rstrip())
    return "\n".join(lines)
