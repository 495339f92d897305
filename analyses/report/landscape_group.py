"""One group of runs (a run set, a problem) on one landscape: walks, a Fig. 6 plane, bypass verdicts.

:mod:`analyses.report.landscape` calls this once per group and landscape (single start, and
each smoothed one) and assembles the README; this module does the analyses, writes their CSVs
and figures, and returns the README's lines for the group with the findings the landscapes are
compared on (:mod:`analyses.report.conclusions`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.bypass.align import align_hidden
from analyses.bypass.detector import Detection, detect
from analyses.bypass.figure import plot_detection
from analyses.bypass.pairs import pairs_test
from analyses.bypass.path import PathSettings
from analyses.output.report_folder import ReportFolder
from analyses.output.tables import plural
from analyses.projection.figure import CLIP_PERCENTILE, plot_plane
from analyses.projection.plane import axis, grid_for, plane_along, sample_plane
from analyses.report.conclusions import Finding, bypass_finding, paired_finding
from analyses.stats.text import render
from analyses.walks.steps import GaussianStep, ReplaceStep
from analyses.walks.study import WalkSettings, run_walks, spread
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.problem import Problem, Simulated

RANDOM_MEASURES = ("r1", "correlation_length", "h_max", "neutral_share")
RIDGE_MEASURES = ("steps", "acceptance", "max_distance", "plane_spread", "best_fitness")
FIGURES = 3  # bypass profile figures drawn per group and landscape


@dataclass(frozen=True)
class GroupResult:
    """What one group gave on one landscape.

    Attributes:
        lines: The README's lines for it.
        record: Its numbers, for summary.json.
        findings: Full against control-only, for the comparison of landscapes.
    """

    lines: list[str]
    record: dict[str, Any]
    findings: list[Finding]


def fmt(x: Any) -> str:
    """A table cell: 3 significant digits, ``n/a`` for nothing."""
    return "n/a" if x is None else f"{x:.3g}" if isinstance(x, float) else str(x)


def _spread_table(title: str, by: dict[str, dict[str, Any]], names: Sequence[str]) -> list[str]:
    lines = [f"**{title}** (median over walks [95 % bootstrap interval])", "",
             "| walks | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for label, measures in by.items():
        cells = []
        for n in names:
            m = measures[n]
            ci = "" if m["low"] is None else f" [{m['low']:.3g}, {m['high']:.3g}]"
            cells.append(f"{fmt(m['median'])}{ci}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return [*lines, ""]


def analyse_group(problem: Problem, name: str, tag: str, finals: Sequence[Any], steps: Sequence[tuple[Any, Any, float]],
                  folder: ReportFolder, *, settings: Any, cache: EvaluationCache, where: Where | None = None,
                  progress: Callable[[str], None] | None = None) -> GroupResult:
    """Runs the walks, the plane and the bypass verdicts of one group on one landscape.

    Args:
        problem: The landscape (the group's problem, or its smoothed version).
        name: The group's name in the README.
        tag: Prefix of its files.
        finals: The runs' final bests (:class:`evolve.lineage.Individual`).
        steps: ``(parent, child, gain)`` of the lineages' morphological improvements.
        folder: Where files go.
        settings: The report's :class:`analyses.report.landscape.LandscapeSettings`.
        cache: The evaluation cache every analysis shares (keyed by problem, so landscapes do not mix).
        where: Where evaluations run.
        progress: Called with the name of each analysis as it starts.
    """
    s = settings
    has_body = problem.layout.morphology_loci.size > 0
    spaces = ("full", "control") if has_body else ("full",)
    lines: list[str] = []
    costs: list[tuple[str, int, float]] = []
    record: dict[str, Any] = {}
    findings: list[Finding] = []
    rng = np.random.default_rng(s.seed)
    starts = [(f"random {r}", problem.layout.random(rng)) for r in range(s.walks)]
    from_finals = [(f"final best id {f.id}", f.genome) for f in finals]
    for label, step, kind, from_ in (("random walks", ReplaceStep(1), "random", starts + from_finals),
                                    ("ridge walks", GaussianStep(s.ridge_sigma), "ridge", from_finals)):
        if progress is not None:
            progress(f"{name}: {label}")
        t = time.perf_counter()
        done = run_walks(problem, from_, WalkSettings(kind, step, length=s.length, seed=s.seed, batch=s.batch),
                         spaces=spaces, where=where, cache=cache)
        walks = [w for w, _ in done]
        costs.append((label, sum(w.evaluations for w in walks), (time.perf_counter() - t) / 60))
        by = {}
        for space in spaces:
            for origin in ("random", "final best"):
                chosen = [w for w in walks if w.space == space and w.start.startswith(origin)]
                if chosen:
                    by[f"{space}, from {origin}s ({len(chosen)})"] = spread(chosen, seed=s.seed)
        names = RANDOM_MEASURES if kind == "random" else RIDGE_MEASURES
        move = f"replace:{step.k}" if isinstance(step, ReplaceStep) else f"gaussian:{step.sigma:g}"
        lines += _spread_table(f"{label} ({move}, {s.length} steps)", by, names)
        folder.write_csv(f"{tag}-{kind}-walks.csv", list(walks[0].to_dict()), [list(w.to_dict().values())
                                                                                for w in walks])
        record[kind] = by
        if has_body:
            origins = ("random", "final best") if kind == "random" else ("final best",)
            for origin in origins:
                for measure in (("correlation_length", "h_max") if kind == "random" else
                                ("max_distance", "plane_spread", "acceptance")):
                    findings.append(paired_finding(f"{label} from {origin}s: {measure}", walks, measure, origin,
                                                   seed=s.seed))
    if has_body and len(finals) >= 2:
        if progress is not None:
            progress(f"{name}: plane")
        a, b = sorted(finals, key=lambda f: -f.fitness)[:2]
        locus = int(problem.layout.morphology_loci[0])
        t = time.perf_counter()
        plane = plane_along(a.genome, b.genome, axis(len(problem.layout), locus))
        with Evaluator(problem, cache, where=where) as ev:
            sample = sample_plane(ev, plane, *grid_for(plane, s.grid))
        costs.append(("Fig. 6 plane", sample.evaluations, (time.perf_counter() - t) / 60))
        starts = problem.physics().get("starts", 1) if isinstance(problem, Simulated) else 1
        plot_plane(sample, folder.file(f"{tag}-plane.png"),
                   points={f"A (id {a.id})": a.genome, f"B (id {b.id})": b.genome},
                   v_label=f"along {problem.layout.loci[locus].name} (gene units)",
                   fitness_label="fitness (ul)" if starts == 1 else f"fitness over {starts} starts (ul, lower median)"
                   if isinstance(problem, Simulated) else "fitness",
                   title=f"{name}: the two fittest final bests (as evolved, from one start) and a body axis"
                   + ("" if starts == 1 else f",\nscored over {starts} starts"))
        lines += [f"Fitness on the plane through final bests {a.id} and {b.id} (the two fittest as evolved) and the "
                  f"{problem.layout.loci[locus].name} axis, {sample.evaluations} grid points evaluated. Grid points "
                  "outside the genome box are not genomes and are not evaluated: hatched grey, the view cut to the "
                  f"box; colours clipped at percentiles {100 - CLIP_PERCENTILE:g} and {CLIP_PERCENTILE:g} of the "
                  "plane's fitness (arrows on the colour bar when values lie beyond).", "",
                  f"![Fig. 6 plane]({tag}-plane.png)", ""]
        record["plane"] = {"a": a.id, "b": b.id, "axis": problem.layout.loci[locus].name,
                           "evaluations": sample.evaluations,
                           "fitness_max": float(np.nanmax(sample.fitness)) if sample.evaluations else None}
    if has_body:
        pairs = [(p, c, "improvement") for p, c, _ in sorted(steps, key=lambda x: (-x[2], x[1].id))[:s.improvements]]
        if pairs:
            lines += _bypass(problem, name, tag, pairs, folder, s, cache, where, progress, costs, record, findings)
    lines += ["**Cost**", "", "| analysis | evaluations | minutes |", "|---|---|---|"]
    lines += [f"| {label} | {n} | {m:.1f} |" for label, n, m in costs] + [""]
    record["costs"] = [{"analysis": label, "evaluations": n, "minutes": m} for label, n, m in costs]
    return GroupResult(lines, record, findings)


def _bypass(problem: Problem, name: str, tag: str, pairs: Sequence[tuple[Any, Any, str]], folder: ReportFolder, s: Any,
            cache: EvaluationCache, where: Where | None, progress: Callable[[str], None] | None,
            costs: list[tuple[str, int, float]], record: dict[str, Any], findings: list[Finding]) -> list[str]:
    if progress is not None:
        progress(f"{name}: bypass verdicts over {len(pairs)} pairs")
    t = time.perf_counter()
    found: list[Detection] = []
    rows = []
    with Evaluator(problem, cache, where=where) as ev:
        for k, (pa, pb, kind) in enumerate(pairs):
            genome_b = align_hidden(problem.layout, pa.genome, pb.genome).genome
            d = detect(ev, pa.genome, genome_b, replicates=s.replicates, settings=PathSettings(budget=s.budget),
                       seed=s.seed)
            found.append(d)
            rows.append([pa.id, pb.id, kind, d.fitness_a, d.fitness_b, d.straight.below_lower, d.frozen_median,
                         d.free_median, d.spread, d.verdict])
            if k < FIGURES:
                plot_detection(d, folder.file(f"{tag}-pair-{pa.id}-{pb.id}.png"),
                               unit="ul" if isinstance(problem, Simulated) else None)
    costs.append(("bypass verdicts", sum(d.evaluations for d in found), (time.perf_counter() - t) / 60))
    cols = ["A", "B", "pair", "f(A)", "f(B)", "straight", "frozen", "free", "spread", "verdict"]
    folder.write_csv(f"{tag}-bypass.csv", cols, rows)
    lines = ["**Bypass verdicts** on pairs taken within runs, one per event: the parent and child of each best-so-far "
             "improvement that edits the body, largest gains first (barriers: how far the path dips below the lower "
             f"endpoint, ul, median over {plural(s.replicates, 'search', 'searches')})", "",
             "| " + " | ".join(cols) + " |",
             "|---" * len(cols) + "|"]
    lines += ["| " + " | ".join(fmt(x) for x in r) + " |" for r in rows]
    lines.append("")
    record["bypass"] = {}
    for label, chosen in (("best-so-far improvements that edit the body", found),):
        test = pairs_test(chosen)
        diffs = [d.frozen_median - d.free_median for d in chosen]
        finding = bypass_finding(f"bypass verdicts, {label}: frozen minus free barrier", test, diffs, seed=s.seed)
        findings.append(finding)
        p = test.wilcoxon_p
        said = ("evidence that freeing the body lowers the barriers (one-sided Wilcoxon p < 0.05)"
                if finding.verdict == "free barriers lower" else "no evidence that freeing the body lowers the "
                "barriers at the 5 % level")
        lines.append(f"- {label}: bypass in {test.bypasses} of {test.pairs}; frozen minus free barrier, median "
                     f"{test.median_difference:.3g}; one-sided Wilcoxon p = {fmt(p)}: {said}.")
        if test.comparison is not None:
            lines.append(f"- {render(test.comparison)}")
        record["bypass"][label] = test.to_dict()
    lines.append("")
    lines += [f"![pair {r[0]}-{r[1]}]({tag}-pair-{r[0]}-{r[1]}.png)" for r in rows[:FIGURES]] + [""]
    return lines
