"""The landscape report: walks, a Fig. 6 plane and bypass verdicts of stored runs, in one folder.

For each group of runs (a biped run set, or a synthetic problem) of the given stores, on the
problem the runs evolved on (or its smoothed version, ``starts``):

1. **Random walks** by the GA's own move (one locus replaced a step), from random genomes and
   from each run's final best, in the full space and with the body frozen at the start's body.
2. **Ridge walks** (Gaussian steps, threshold 90 % of the start's fitness) from each final best,
   in both spaces: how far a walk that keeps its fitness gets, and how widely it roams.
3. **A Fig. 6 plane** through the group's two fittest final bests and its first morphological
   axis.
4. **Bypass verdicts** for every pair of final bests and for the largest morphological
   improvements of the lineages, with the share of bypasses and the one-sided Wilcoxon test.

Every analysis states its cost in evaluations and minutes. The README gives the numbers, and
the one conclusion the statistics allow on the paper's claim; it says "no evidence" when that
is what they show.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from analyses.bypass.align import align_hidden
from analyses.bypass.detector import detect
from analyses.bypass.figure import plot_detection
from analyses.bypass.pairs import pairs_test
from analyses.bypass.path import PathSettings
from analyses.output.report_folder import ReportFolder
from analyses.output.settings import physics_text
from analyses.output.tables import group_name, group_order
from analyses.projection.figure import plot_plane
from analyses.projection.plane import axis, grid_for, plane_along, sample_plane
from analyses.walks.steps import GaussianStep, ReplaceStep
from analyses.walks.study import WalkSettings, run_walks, spread
from evolve.evaluator import Evaluator
from evolve.executors import Where
from evolve.lineage import Lineage
from landscape.errors import InputError


@dataclass(frozen=True)
class LandscapeSettings:
    """The budgets of a landscape report.

    Attributes:
        walks: Random starts per group.
        length: Steps of each random and ridge walk.
        ridge_sigma: Gaussian step of the ridge walks, gene units.
        grid: Plane grid points from A's side to B's.
        budget: Evaluations per path search of the detector.
        replicates: Path searches per space and pair.
        improvements: Largest morphological improvements tested per group.
        seed: Seed of the random starts, walks and searches.
        batch: Candidates of a ridge walk evaluated at once (the walks are the same for any batch).
    """

    walks: int = 4
    length: int = 100
    ridge_sigma: float = 0.01
    grid: int = 31
    budget: int = 1000
    replicates: int = 3
    improvements: int = 5
    seed: int = 0
    batch: int = 1


def _groups(stores: Sequence[str]) -> dict[Any, dict[str, Any]]:
    groups: dict[Any, dict[str, Any]] = {}
    for path in stores:
        with Lineage(path) as lin:
            for row in lin.runs().itertuples():
                run = int(row.run)
                if int(row.generations_completed) < 0:
                    continue
                g = groups.setdefault(lin.group(run), {"problem": lin.rebuild(run), "finals": [], "steps": []})
                g["finals"].append(lin.best(run))
                g["steps"] += [(lin.individual(int(r.parent)), lin.individual(int(r.child)), float(r.gain))
                               for r in lin.morphological_improvements(run).itertuples()]
    if not groups:
        raise InputError(f"{', '.join(stores)}: no run holds an evaluated generation; evolve first")
    return groups


def _fmt(x: Any) -> str:
    return "n/a" if x is None else f"{x:.3g}" if isinstance(x, float) else str(x)


def _spread_table(title: str, by: dict[str, dict[str, Any]], names: Sequence[str]) -> list[str]:
    lines = [f"**{title}** (median over walks [95 % bootstrap interval])", "",
             "| walks | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for label, measures in by.items():
        cells = []
        for n in names:
            m = measures[n]
            ci = "" if m["low"] is None else f" [{m['low']:.3g}, {m['high']:.3g}]"
            cells.append(f"{_fmt(m['median'])}{ci}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return [*lines, ""]


def write_landscape_report(stores: Sequence[str], out: str | Path, *, settings: LandscapeSettings, command: str,
                           where: Where | None = None, smooth: Callable[[Any], Any] = lambda p: p,
                           progress: Callable[[str], None] | None = None) -> Path:
    """Runs every analysis on every group of the stores and writes the report folder.

    Args:
        stores: Lineage stores.
        out: The report's folder.
        settings: Budgets.
        command: The command line, for the README.
        where: Where evaluations run.
        smooth: Maps each group's problem to the one analysed (the biped over K starts, say).
        progress: Called with the name of each analysis as it starts.

    Raises:
        InputError: If no run has an evaluated generation, or the folder cannot be written.
    """
    s = settings
    folder = ReportFolder(out)
    groups = _groups(stores)
    lines = ["# The landscape around the evolved genomes: walks, a Fig. 6 plane, bypass verdicts", "",
             "Generated by:", "", "```sh", command, "```", "",
             f"Settings: {s.walks} random starts a group; walks of {s.length} steps; ridge walks by Gaussian steps "
             f"of {s.ridge_sigma:g} keeping 90 % of the start's fitness; a {s.grid}-point plane; {s.replicates} path "
             f"searches of {s.budget} evaluations per space and pair; the {s.improvements} largest morphological "
             f"improvements; seed {s.seed}. Both spaces: full, and the body frozen at each start's body.", ""]
    summary: dict[str, Any] = {"stores": list(stores), "settings": s.__dict__, "groups": {}}
    for group in sorted(groups, key=group_order):
        g = groups[group]
        problem = smooth(g["problem"])
        has_body = problem.layout.morphology_loci.size > 0
        spaces = ("full", "control") if has_body else ("full",)
        name = group_name(group)
        tag = str(group).replace(" ", "-")
        title = name if problem.name in name else f"{name} ({problem.name})"
        lines += [f"## {title}: {len(g['finals'])} runs", ""]
        if isinstance(group, int):
            lines += [f"Physics: {physics_text(problem.config.to_dict())}.", ""]
        costs: list[tuple[str, int, float]] = []
        record: dict[str, Any] = {}
        rng = np.random.default_rng(s.seed)
        starts = [(f"random {r}", problem.layout.random(rng)) for r in range(s.walks)]
        finals = [(f"final best id {f.id}", f.genome) for f in g["finals"]]
        for label, step, kind, from_ in (("random walks", ReplaceStep(1), "random", starts + finals),
                                        ("ridge walks", GaussianStep(s.ridge_sigma), "ridge", finals)):
            if progress is not None:
                progress(f"{name}: {label}")
            t = time.perf_counter()
            done = run_walks(problem, from_, WalkSettings(kind, step, length=s.length, seed=s.seed, batch=s.batch),
                             spaces=spaces, where=where)
            walks = [w for w, _ in done]
            costs.append((label, sum(w.evaluations for w in walks), (time.perf_counter() - t) / 60))
            by = {}
            for space in spaces:
                for origin in ("random", "final best"):
                    chosen = [w for w in walks if w.space == space and w.start.startswith(origin)]
                    if chosen:
                        by[f"{space}, from {origin}s ({len(chosen)})"] = spread(chosen, seed=s.seed)
            names = ["r1", "correlation_length", "h_max", "neutral_share"] if kind == "random" else \
                ["steps", "acceptance", "max_distance", "plane_spread", "best_fitness"]
            move = f"replace:{step.k}" if isinstance(step, ReplaceStep) else f"gaussian:{step.sigma:g}"
            lines += _spread_table(f"{label} ({move}, {s.length} steps)", by, names)
            folder.write_csv(f"{tag}-{kind}-walks.csv", list(walks[0].to_dict()), [list(w.to_dict().values())
                                                                                    for w in walks])
            record[kind] = by
        if has_body and len(g["finals"]) >= 2:
            if progress is not None:
                progress(f"{name}: plane")
            a, b = sorted(g["finals"], key=lambda f: -f.fitness)[:2]
            locus = int(problem.layout.morphology_loci[0])
            t = time.perf_counter()
            plane = plane_along(a.genome, b.genome, axis(len(problem.layout), locus))
            with Evaluator(problem, where=where) as ev:
                sample = sample_plane(ev, plane, *grid_for(plane, s.grid))
            costs.append(("Fig. 6 plane", sample.evaluations, (time.perf_counter() - t) / 60))
            plot_plane(sample, folder.file(f"{tag}-plane.png"),
                       points={f"A (id {a.id})": a.genome, f"B (id {b.id})": b.genome},
                       v_label=f"along {problem.layout.loci[locus].name} (gene units)",
                       title=f"{name}: the two fittest final bests and a body axis")
            lines += [f"![Fig. 6 plane]({tag}-plane.png)", ""]
        if has_body:
            pairs = list(itertools.combinations(g["finals"], 2))
            n_finals = len(pairs)
            pairs += [(p, c) for p, c, _ in sorted(g["steps"], key=lambda x: (-x[2], x[1].id))[:s.improvements]]
            if pairs:
                if progress is not None:
                    progress(f"{name}: bypass verdicts over {len(pairs)} pairs")
                t = time.perf_counter()
                found, rows = [], []
                with Evaluator(problem, where=where) as ev:
                    for k, (pa, pb) in enumerate(pairs):
                        genome_b = align_hidden(problem.layout, pa.genome, pb.genome).genome
                        d = detect(ev, pa.genome, genome_b, replicates=s.replicates,
                                   settings=PathSettings(budget=s.budget), seed=s.seed)
                        found.append(d)
                        kind = "final bests" if k < n_finals else "improvement"
                        rows.append([pa.id, pb.id, kind, d.fitness_a, d.fitness_b, d.straight.below_lower,
                                     d.frozen_median, d.free_median, d.spread, d.verdict])
                        if k < 3:
                            plot_detection(d, folder.file(f"{tag}-pair-{pa.id}-{pb.id}.png"))
                costs.append(("bypass verdicts", sum(d.evaluations for d in found), (time.perf_counter() - t) / 60))
                test = pairs_test(found)
                cols = ["A", "B", "pair", "f(A)", "f(B)", "straight", "frozen", "free", "spread", "verdict"]
                folder.write_csv(f"{tag}-bypass.csv", cols, rows)
                lines += ["**Bypass verdicts**", "", "| " + " | ".join(cols) + " |", "|---" * len(cols) + "|"]
                lines += ["| " + " | ".join(_fmt(x) for x in r) + " |" for r in rows]
                p = test.wilcoxon_p
                said = ("evidence that freeing the body lowers the barriers (one-sided Wilcoxon p < 0.05)"
                        if p is not None and p < 0.05 else "no evidence that freeing the body lowers the barriers "
                        "at the 5 % level")
                lines += ["", f"Bypass in {test.bypasses} of {test.pairs} pairs; frozen minus free barrier, median "
                          f"{test.median_difference:.3g}; one-sided Wilcoxon p = {_fmt(p)}: {said}.", ""]
                lines += [f"![pair {r[0]}-{r[1]}]({tag}-pair-{r[0]}-{r[1]}.png)" for r in rows[:3]] + [""]
                record["bypass"] = test.to_dict()
        lines += ["**Cost**", "", "| analysis | evaluations | minutes |", "|---|---|---|"]
        lines += [f"| {label} | {n} | {m:.1f} |" for label, n, m in costs] + [""]
        record["costs"] = [{"analysis": label, "evaluations": n, "minutes": m} for label, n, m in costs]
        summary["groups"][name] = record
    folder.write_json("summary.json", summary)
    return folder.write_readme(lines)
