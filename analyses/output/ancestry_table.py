"""An individual's ancestry, step by step back to the initial population, and its table.

The line follows ``parent1``; a lineage imported from another EA says its own operators
(:func:`evolve.importer.imported_operators`), which the table gives as that EA made them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from analyses.output.runs_table import reported
from evolve.importer import imported_operators
from evolve.lineage import Individual, Lineage
from landscape.problem import SUMMARY_COLUMNS


def _step(ind: Individual, parent: Individual | None) -> dict[str, Any]:
    """One step of the line: the individual, how it was made, and what it gained over its parent."""
    gait = ind.gait or {}
    return {
        "individual": ind.id,
        "run": ind.run,
        "generation": ind.generation,
        "origin": ind.origin,
        "parent1": ind.parent1,
        "parent2": ind.parent2,
        "crossover_point": ind.crossover_point,
        "fitness": ind.fitness,
        "gain": None if parent is None else ind.fitness - parent.fitness,
        "steps": ind.steps,
        "halt": ind.halt,
        "alternating_touchdowns": gait.get("alternating_touchdowns"),
        "steps_upright": gait.get("steps_upright"),
        "mutations": [{"locus": locus, "kind": kind, "old": old, "new": new}
                      for locus, kind, old, new in ind.mutations],
    }


def ancestry_steps(lineage: Lineage, individual_id: int) -> list[dict[str, Any]]:
    """The ancestry of one individual, oldest first, one dict per step.

    The line follows ``parent1`` (a crossover child's source of the loci before its crossover
    point; a mutant's only parent). ``gain`` is the fitness over the previous step.
    """
    line = lineage.ancestry(individual_id)[::-1]
    return [_step(ind, line[i - 1] if i else None) for i, ind in enumerate(line)]


def _operator(s: dict[str, Any]) -> str:
    if s["origin"] == "initial":
        return "initial"
    made = s.get("imported") or {}
    if s["origin"] == "crossover":
        points = made.get("crossover_points")
        at = (f" at {s['crossover_point']}" if s["crossover_point"] is not None else
              f" at {', '.join(map(str, points))}" if points else "")
        then = ""
        if "mutation" in made.get("operators", ()):
            loci = made.get("mutated_loci")
            then = " then mutation" + ("" if loci is None else f" ({len(loci)} {'locus' if len(loci) == 1 else 'loci'}"
                                       f"{': ' + ', '.join(map(str, loci)) if loci else ''})")
        return f"crossover {s['parent1']} x {s['parent2']}{at}{then}"
    n = len(s["mutations"])
    return f"mutation of {s['parent1']} ({n} {'locus' if n == 1 else 'loci'})"


def format_steps(steps: list[dict[str, Any]], columns: tuple[str, ...] = SUMMARY_COLUMNS) -> str:
    """A readable table of the steps, with each mutation on its own line beneath its step.

    ``columns`` are the summary columns the problem has (the biped's steps, halt and gait; none for a function).
    """
    heads = {"steps": f" {'steps':>5}", "halt": f" {'halt':<16}", "gait": f" {'alt':>3}"}
    lines = [f"{'gen':>4} {'id':>8} {'fitness':>9} {'gain':>8}" + "".join(heads[c] for c in columns) + "  operator"]
    indent = 44 - sum(len(heads[c]) for c in heads if c not in columns)
    for s in steps:
        gain = "" if s["gain"] is None else f"{s['gain']:+.3f}"
        alt = "" if s["alternating_touchdowns"] is None else s["alternating_touchdowns"]
        cells = {"steps": f" {s['steps']:>5}", "halt": f" {s['halt']:<16}", "gait": f" {alt!s:>3}"}
        lines.append(f"{s['generation']:>4} {s['individual']:>8} {s['fitness']:>9.3f} {gain:>8}"
                     + "".join(cells[c] for c in columns) + f"  {_operator(s)}")
        for m in s["mutations"]:
            lines.append(f"{'':>{indent}}locus {m['locus']:>3} {m['kind']:<11} {m['old']:+.4f} -> {m['new']:+.4f}")
    return "\n".join(lines)


def ancestry_of(store: str | Path, lineage: Lineage,
                individual_id: int) -> tuple[list[dict[str, Any]], tuple[str, ...]]:
    """The steps of the individual's line, and the summary columns its problem has.

    A step of a lineage imported from another EA carries what that EA recorded of its making.
    """
    steps = ancestry_steps(lineage, individual_id)
    made = imported_operators(store, [s["individual"] for s in steps])  # a lineage from another EA
    for s in steps:
        if s["individual"] in made:
            s["imported"] = made[s["individual"]]
    return steps, reported(lineage, [lineage.individual(individual_id).run])[1]
