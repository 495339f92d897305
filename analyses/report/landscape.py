"""The landscape report: walks, a Fig. 6 plane and bypass verdicts of stored runs, in one folder.

For each group of runs (a biped run set, or a synthetic problem) of the given stores, on each
landscape asked for (the single-start one the GA climbs, and the biped smoothed over K leaned
starts, ``SimConfig.starts``):

1. **Random walks** by the GA's own move (one locus replaced a step), from random genomes and
   from each run's final best, in the full space and with the body frozen at the start's body.
2. **Ridge walks** (Gaussian steps, threshold 90 % of the start's fitness) from each final best,
   in both spaces: how far a walk that keeps its fitness gets, and how widely it roams.
3. **A Fig. 6 plane** through the group's two fittest final bests and its first morphological
   axis.
4. **Bypass verdicts** for pairs taken within runs, one per event: the parent and child of each
   best-so-far improvement that edits the body (the largest gains first, up to ``improvements``),
   with the share of bypasses, the one-sided Wilcoxon signed-rank test, its effect (rank-biserial
   r with an interval) and, beside a non-rejection, the smallest effect those pairs could have
   detected. Pairs of final bests are not tested: among a few runs they share genomes, so they are
   not independent.

Before them, the lineages of every run in one PCA plane (no evaluation), and when asked
(``choose``) the smoothing study (:mod:`analyses.walks.smoothing`) on
every final best of the biped: how the spread of fitness under tiny steps shrinks with K, which
is how K is chosen. After them, with two landscapes or more, the table of which conclusions
(full against control-only, :mod:`analyses.report.conclusions`) hold on all of them.

Every analysis states its cost in evaluations and minutes. The README gives the numbers, and
what the statistics allow on the paper's claim; it says "no evidence" when that is what they show.
All evaluations go through one cache (a file, if given, so that a killed report run again
simulates nothing it had already simulated).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from analyses.output.groups import RunSetGroup, group_of
from analyses.output.report_folder import ReportFolder
from analyses.output.settings import physics_text
from analyses.output.tables import group_name, group_order, plural
from analyses.projection.figure import plot_chains
from analyses.projection.lineages import read_lineages
from analyses.projection.pca import fit_pca
from analyses.report.conclusions import HIGHER_CONTROL, HIGHER_FULL, agreement_table
from analyses.report.landscape_group import analyse_group, fmt
from analyses.selection import open_lineage, within_run_pairs
from analyses.walks.smoothing import smoothed, smoothing_study
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem, Smoothable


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
        improvements: Bypass pairs per group: up to this many best-so-far improvements that edit the
            body (parent and child, one pair an event), largest gains first.
        seed: Seed of the random starts, walks and searches.
        batch: Candidates of a ridge walk evaluated at once (the walks are the same for any batch).
        starts: The landscapes: 1 is the problem as evolved with a single start, K > 1 the biped
            scored over K starts (each evaluation costs K simulations).
        choose: The start counts of the smoothing study (none: no study).
        smoothing_sigma: The smoothing study's Gaussian step.
        smoothing_neighbours: Its steps around each final best.
    """

    walks: int = 4
    length: int = 100
    ridge_sigma: float = 0.01
    grid: int = 31
    budget: int = 1000
    replicates: int = 3
    improvements: int = 10
    seed: int = 0
    batch: int = 1
    starts: tuple[int, ...] = (1,)
    choose: tuple[int, ...] = ()
    smoothing_sigma: float = 1e-4
    smoothing_neighbours: int = 8


def landscape_name(k: int) -> str:
    """How a landscape is called in the README."""
    return "single start" if k == 1 else f"smoothed over {k} starts"


def _landscape(problem: Problem, k: int) -> Problem:
    """The group's problem on landscape ``k`` (a problem without starts only has its own)."""
    if not isinstance(problem, Smoothable):
        if k != 1:
            raise InputError(f"--starts {k}: {problem.name} has no starts to smooth over; use --starts 1")
        return problem
    return smoothed(problem, k)


def _groups(stores: Sequence[str], run_set: int | None = None) -> dict[Any, dict[str, Any]]:
    groups: dict[Any, dict[str, Any]] = {}
    for path in stores:
        with open_lineage(path, run_set) as lin:
            for run in lin.evaluated_runs():
                g = groups.setdefault(lin.group(run), {"problem": lin.rebuild(run), "finals": [], "steps": []})
                g["finals"].append(lin.best(run))
            for parent, child in within_run_pairs(lin, "body"):  # one pair an event: independent pairs
                groups[lin.group(child.run)]["steps"].append((parent, child, child.fitness - parent.fitness))
    if not groups:
        raise InputError(f"{', '.join(stores)}: no run holds an evaluated generation; evolve first")
    return groups


def _runs(n: int) -> str:
    return plural(n, "run")


def _pairs(n: int) -> str:
    return plural(n, "pair")


def _improvements(n: int) -> str:
    what = "best-so-far improvement{} that edit{} the body (one pair an event)"
    return ("no pair tested for a bypass" if n == 0 else "bypass verdicts on the largest " + what.format("", "s")
            if n == 1 else f"bypass verdicts on up to the {n} largest " + what.format("s", ""))


def _smoothing(groups: dict[Any, dict[str, Any]], s: LandscapeSettings, cache: EvaluationCache, where: Where | None,
               costs: list[tuple[str, int, float]]) -> tuple[list[str], dict[str, Any] | None]:
    biped = [g for g in groups.values() if isinstance(g["problem"], Smoothable)]
    if not s.choose or not biped:
        return [], None
    t = time.perf_counter()
    genomes = [(f"final best id {f.id}", g["problem"], f.genome) for g in biped for f in g["finals"]]
    study = smoothing_study(genomes, sorted({1, *s.choose}), sigma=s.smoothing_sigma,
                            neighbours=s.smoothing_neighbours, seed=s.seed, where=where, cache=cache)
    sims = sum(level.simulations for level in study.levels)
    costs.append(("smoothing study", sims, (time.perf_counter() - t) / 60))
    lines = ["## Choosing K: how the spread under tiny steps shrinks with the starts", "",
             f"Each of the {len(genomes)} final bests and {s.smoothing_neighbours} Gaussian steps of "
             f"{s.smoothing_sigma:g} a locus around it (the same steps for every K), scored over K starts; a "
             "genome's spread is its median |f(step) - f(genome)|. Median over the final bests [95 % bootstrap "
             "interval]:", "",
             "| K | spread (ul) | spread / fitness | fitness (ul) | simulations |", "|---|---|---|---|---|"]
    for lv in study.levels:
        ci = "" if lv.low is None else f" [{lv.low:.3g}, {lv.high:.3g}]"
        lines.append(f"| {lv.k} | {lv.median_spread:.3g}{ci} | {lv.relative_spread:.3g} | {lv.median_fitness:.3g} | "
                     f"{lv.simulations} |")
    largest = study.levels[-1].k
    said = (f"the spread stops shrinking at K = {study.suggested} (the smallest K whose relative spread is within "
            f"{study.plateau:g} times that of K = {largest})" if study.plateaued else
            f"the spread may still shrink at the largest K measured ({largest}): measure more to see a plateau"
            if study.suggested else "one K alone shows no plateau")
    used = ", ".join(str(k) for k in s.starts if k > 1) or "none"
    lines += ["", f"Of the K measured, {said}; the smoothed landscapes below use K = {used}. "
              f"Cost: {sims} simulations, {costs[-1][2]:.1f} min.", ""]
    return lines, study.to_dict()


def _pca(stores: Sequence[str], folder: ReportFolder,
         run_set: int | None = None) -> tuple[list[str], dict[str, Any] | None]:
    """The lineages in one PCA frame: fitted on the populations of the first, middle and last generation."""
    done = []
    for path in stores:
        with open_lineage(path, run_set) as lin:
            completed = lin.runs().set_index("run")["generations_completed"]
            done += [int(completed[run]) for run in lin.evaluated_runs()]
    last = min(done)  # every run has its first, middle and last generation
    generations = tuple(dict.fromkeys((0, last // 2, last)))
    try:
        chains, clouds = read_lineages(list(stores), generations, run_set=run_set)
    except InputError as e:
        return [f"No PCA of the lineages: {e}.", ""], None
    projection = fit_pca(np.vstack([c.genomes for c in clouds]))
    listed = ", ".join(map(str, generations))
    plot_chains(projection, chains, folder.file("pca.png"), clouds=clouds,
                title=f"best of each generation, {_runs(len(chains))}\nPCA of the populations of generations {listed}")
    explained = projection.explained.tolist()
    lines = ["## The lineages in a PCA plane", "",
             f"PCA fitted on the whole populations of generations {listed} of every run ({projection.fitted_on} "
             f"genomes; PC1 and PC2 explain {explained[0]:.0%} and {explained[1]:.0%} of the variance); each run's "
             "best of every generation drawn over them (circle first, star last), coloured by fitness. No "
             "evaluation.", "", "![PCA of the lineages](pca.png)", ""]
    return lines, {"generations": list(generations), "genomes": projection.fitted_on, "explained": explained}


def _reading(findings: dict[str, dict[str, list[Any]]]) -> list[str]:
    """What the findings show, one line per landscape and group: only what the statistics allow."""
    lines = ["## What it shows about the paper's claim", ""]
    for landscape, by_group in findings.items():
        for group, fs in by_group.items():
            if not fs:
                continue
            shown = [f for f in fs if f.verdict in (HIGHER_FULL, HIGHER_CONTROL, "free barriers lower")]
            bypass = [f for f in fs if f.kind == "bypass"]
            head = f"- {landscape}, {group}: "
            if bypass:
                b = bypass[0]
                head += ("freeing the body lowered the barriers between the genomes (one-sided Wilcoxon p = "
                         f"{fmt(b.p)}, {_pairs(b.n)}): evidence for an extradimensional bypass. "
                         if b.verdict == "free barriers lower" else
                         f"no evidence that freeing the body lowers the barriers ({_pairs(b.n)}, one-sided Wilcoxon "
                         f"p = {fmt(b.p)}). ")
            others = [f for f in shown if f.kind != "bypass"]
            head += ("Walks: " + "; ".join(f"{f.claim}, {f.verdict} (median difference {f.median:.3g})"
                                           for f in others) + "."
                     if others else "Walks: no difference between the spaces shown (every 95 % interval of the "
                     "paired difference includes 0, or too few walks).")
            lines.append(head)
    return [*lines, ""]


def write_landscape_report(stores: Sequence[str], out: str | Path, *, settings: LandscapeSettings, command: str,
                           where: Where | None = None, cache: str | Path = MEMORY,
                           progress: Callable[[str], None] | None = None, run_set: int | None = None) -> Path:
    """Runs every analysis on every group of the stores and landscape, and writes the report folder.

    Args:
        stores: Lineage stores.
        out: The report's folder.
        settings: Budgets and landscapes.
        command: The command line, for the README.
        where: Where evaluations run.
        cache: The evaluation cache (a file keeps what a killed report simulated).
        progress: Called with the name of each analysis as it starts.
        run_set: Only the stores' runs of this run set.

    Raises:
        InputError: If no run has an evaluated generation, a landscape cannot be made (K > 1 for a
            problem without starts), or the folder cannot be written.
    """
    s = settings
    groups = _groups(stores, run_set)
    problems = {(group, k): _landscape(g["problem"], k) for group, g in groups.items() for k in s.starts}
    folder = ReportFolder(out)
    landscapes = ", ".join(landscape_name(k) for k in s.starts)
    lines = ["# The landscape around the evolved genomes: walks, a Fig. 6 plane, bypass verdicts", "",
             "Generated by:", "", "```sh", command, "```", "",
             f"Settings: {s.walks} random start{'s' if s.walks != 1 else ''} a group; walks of {s.length} steps; "
             f"ridge walks by Gaussian steps "
             f"of {s.ridge_sigma:g} keeping 90 % of the start's fitness; a {s.grid}-point plane; "
             f"{plural(s.replicates, 'path search', 'path searches')} of {s.budget} evaluations per space and pair; "
             f"{_improvements(s.improvements)}; seed {s.seed}. "
             "Both spaces: full, and the body frozen at each start's body. "
             f"Landscapes: {landscapes}.", ""]
    summary: dict[str, Any] = {"stores": list(stores), "settings": asdict(s), "landscapes": {}}
    costs: list[tuple[str, int, float]] = []
    findings: dict[str, dict[str, list[Any]]] = {}
    shared = EvaluationCache(cache)
    try:
        if progress is not None and s.choose:
            progress("smoothing study")
        more, study = _smoothing(groups, s, shared, where, costs)
        lines += more
        if study is not None:
            summary["smoothing"] = study
        more, pca = _pca(stores, folder, run_set)
        lines += more
        if pca is not None:
            summary["pca"] = pca
        for k in s.starts:
            landscape = landscape_name(k)
            lines += [f"## {landscape[0].upper()}{landscape[1:]}", ""]
            record: dict[str, Any] = {"groups": {}}
            findings[landscape] = {}
            for group in sorted(groups, key=group_order):
                g = groups[group]
                problem = problems[(group, k)]
                name = group_name(group)
                tag = str(group).replace(" ", "-") + ("" if k == 1 else f"-k{k}")
                title = name if problem.name in name else f"{name} ({problem.name})"
                lines += [f"### {title}: {_runs(len(g['finals']))}", ""]
                if isinstance(group_of(group), RunSetGroup):
                    lines += [f"Physics: {physics_text(problem.config.to_dict())}.", ""]
                done = analyse_group(problem, name, tag, g["finals"], g["steps"], folder, settings=s, cache=shared,
                                     where=where, progress=None if progress is None else
                                     (lambda text, k=k: progress(f"K={k} {text}")))
                lines += done.lines
                record["groups"][name] = {**done.record, "findings": [f.to_dict() for f in done.findings]}
                findings[landscape][name] = done.findings
                costs += [(f"{landscape}, {name}: {c['analysis']}", c["evaluations"] * k, c["minutes"])
                          for c in done.record["costs"]]
            summary["landscapes"][landscape] = record
    finally:
        shared.close()
    if len(s.starts) > 1:
        lines += ["## Which conclusions hold on every landscape", "",
                  "Full space minus control-only space, median over paired starts [95 % bootstrap interval]; for "
                  "the bypass verdicts, frozen minus free barrier and the one-sided Wilcoxon p.", ""]
        summary["agreement"] = {}
        for group in sorted(groups, key=group_order):
            name = group_name(group)
            table, rows = agreement_table({ls: findings[ls][name] for ls in findings})
            if rows:
                lines += [f"### {name}", "", *table, ""]
                summary["agreement"][name] = rows
    lines += _reading(findings)
    lines += ["## Cost", "", "| analysis | simulations | minutes |", "|---|---|---|"]
    lines += [f"| {label} | {n} | {m:.1f} |" for label, n, m in costs]
    total = sum(n for _, n, _ in costs), sum(m for _, _, m in costs)
    lines += [f"| total | {total[0]} | {total[1]:.1f} |", ""]
    summary["costs"] = [{"analysis": label, "simulations": n, "minutes": m} for label, n, m in costs]
    folder.write_json("summary.json", summary)
    return folder.write_readme(lines)
