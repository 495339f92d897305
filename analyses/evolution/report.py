"""An evolution report from lineage stores: Fig. 2, each run's final best and gait, and timings.

``landscape report-evolution DB [DB ...] --out DIR`` writes into ``DIR``:

* ``fitness.png``: best and mean fitness per generation, one line per run (the paper's Fig. 2);
* ``README.md``: the GA and physics settings stored with the runs; per run set, each run's final
  best with its halt and gait, whether it is a real walker, the median fitness it keeps from
  imperceptibly leaned starts (:mod:`analyses.evolution.robustness`), how many of the run's evaluations
  were real walkers, the median, the fall-only baseline, a one-sided Mann-Whitney test against
  the first run set, and the measured evaluation rates with the wall time they imply for one run
  of the paper's full protocol;
* ``summary.json``: the same numbers.

The time model is fitted over the runs: evaluation seconds = a * evaluations + b * steps (world
building, and stepping), by non-negative least squares; from two runs (or one) it is an exact solve
of two unknowns, not a fit, and the report says so. One full-protocol run (300 + 299 * 150 =
45,150 evaluations) is then priced at the mean evaluation length seen, at the length seen in the
last tenth of the generations, and at the 2000-step ceiling. A run whose genomes are evaluated from
several starts (``SimConfig.starts``) simulates each genome that many times; the model counts its
simulations, with the scoring start's steps standing in for every start's (they are not stored), and
the price is given per start count.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import nnls

from analyses.evolution.compare import RunBest, RunSetComparison, compare_runs
from analyses.evolution.figure import evolution_curves, plot_evolution
from analyses.evolution.robustness import LEANS, StartRobustness, start_robustness
from analyses.output.report_folder import ReportFolder
from analyses.output.settings import ga_text, physics_json, physics_text
from analyses.output.tables import incomplete_text, runs_text
from analyses.selection import open_lineage
from evolve.config import GAConfig
from evolve.lineage import Lineage
from landscape.biped.config import SimConfig
from landscape.errors import InputError
from landscape.evaluation import WALK_MIN_DISTANCE

FULL_PROTOCOL_EVALUATIONS = GAConfig().evaluations  # 300 + 299 * 150 = 45,150


@dataclass(frozen=True)
class RunCost:
    """What one run cost: evaluations, steps and evaluation seconds.

    ``starts`` is how many simulations each evaluation took (``SimConfig.starts``); ``steps`` counts
    the scoring start's steps only.
    """

    store: str
    run: int
    run_set: int | str
    evaluations: int
    steps: int
    late_mean_steps: float
    seconds: float
    starts: int


@dataclass(frozen=True)
class TimeEstimate:
    """The fitted time model and the wall time of one full-protocol run it implies.

    Times are evaluation wall times of the runs' executors: one core for runs evolved serially.

    Attributes:
        seconds_per_evaluation: ``a``, the fixed cost of a simulation (world building), s; an
            evaluation from ``starts`` starts is that many simulations.
        seconds_per_step: ``b``, s.
        mean_steps: Mean steps per evaluation over all runs.
        late_mean_steps: Mean steps per evaluation over the last tenth of the generations.
        full_run_minutes: Minutes for 45,150 evaluations at ``mean_steps``, ``late_mean_steps``
            and 2000 steps.
    """

    seconds_per_evaluation: float
    seconds_per_step: float
    mean_steps: float
    late_mean_steps: float
    full_run_minutes: dict[str, float]


def run_costs(lineage: Lineage) -> list[RunCost]:
    """Simulated evaluations, their steps, and the seconds of each run of a store.

    A clone that took an evaluation the run already had (``GAConfig.reuse_clones``) cost no
    simulation, so it is not counted: the time model prices what was simulated.
    """
    runs = lineage.runs()
    out = []
    for row in runs.itertuples():
        if row.generations_completed < 0:
            continue
        late_from = row.generations_completed - max(1, (row.generations_completed + 1) // 10) + 1
        if lineage.is_archive:  # its counts, not its few individuals
            g = lineage.generation_stats(int(row.run))
            tail = g[g["generation"] >= late_from]
            evaluations, steps = int(g["simulated"].sum()), int(g["simulated_steps"].sum())
            late = tail["simulated_steps"].sum() / tail["simulated"].sum()
        else:
            mine = lineage.simulated(int(row.run))
            evaluations, steps = len(mine), int(mine["steps"].sum())
            late = mine.loc[mine["generation"] >= late_from, "steps"].mean()
        physics = lineage.physics(int(row.run))
        starts = SimConfig.from_dict(physics).starts if physics is not None else 1
        out.append(RunCost(store=str(lineage.path), run=row.run, run_set=lineage.group(int(row.run)),
                           evaluations=evaluations, steps=steps, late_mean_steps=float(late),
                           seconds=float(row.seconds), starts=starts))
    return out


def estimate_time(costs: Sequence[RunCost]) -> TimeEstimate:
    """Fits seconds = a * simulations + b * steps over runs and prices one full-protocol run of one start."""
    a_matrix = np.array([[c.evaluations * c.starts, c.steps * c.starts] for c in costs], dtype=float)
    seconds = np.array([c.seconds for c in costs])
    (a, b), _ = nnls(a_matrix, seconds)
    evals = sum(c.evaluations for c in costs)
    mean_steps = sum(c.steps for c in costs) / evals
    late = float(np.mean([c.late_mean_steps for c in costs]))
    minutes = {label: FULL_PROTOCOL_EVALUATIONS * (a + b * m) / 60
               for label, m in (("mean", mean_steps), ("late", late), ("ceiling", 2000.0))}
    return TimeEstimate(float(a), float(b), float(mean_steps), late, minutes)


def _run_table(sets: list[RunSetComparison], robust: dict[tuple[str, int], StartRobustness]) -> list[str]:
    lines = ["| run set | store | run | generations | best id | fitness (ul) | steps | halt | alternating "
             "touchdowns | steps upright | real walker | leaned starts: median (kept), walkers | "
             "real-walker evaluations (fittest, ul) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in sets:
        for b in c.runs:
            walks = str(b.walker_evaluations) + ("" if b.best_walker is None else f" ({b.best_walker:.2f})")
            r = robust.get((b.store, b.run))
            leaned = "n/a" if r is None else (
                f"{r.median:.2f}{'' if np.isnan(r.kept) else f' ({r.kept:.2f})'}, {r.leaned_walkers}/{len(r.leans)}")
            lines.append(f"| {b.run_set} | `{Path(b.store).name}` | {b.run} | {b.generations_completed} | "
                         f"{b.individual} | {b.fitness:.2f} | {b.steps} | {b.halt} | {b.alternating_touchdowns} | "
                         f"{b.steps_upright} | {'yes' if b.walker else 'no'} | {leaned} | {walks} |")
    return lines


def write_report(paths: Sequence[str | Path], out: str | Path, *, title: str = "Evolution report",
                 command: str | None = None, run_set: int | None = None) -> dict[str, Any]:
    """Writes the report for the stores (their runs of ``run_set``, if given) into ``out``; returns its summary."""
    lineages = [open_lineage(p, run_set) for p in paths]
    try:
        sets = compare_runs(lineages)
        curves = evolution_curves(lineages)
        costs = [c for lin in lineages for c in run_costs(lin)]
        gas = {json.dumps(lin.ga(int(r)), sort_keys=True) for lin in lineages for r in lin.runs()["run"]}
        physics = {physics_json(lin.physics(int(r))) for lin in lineages for r in lin.runs()["run"]} - {None}
        others = sorted({str(lin.problem(int(r))["name"]) for lin in lineages for r in lin.runs()["run"]
                         if lin.physics(int(r)) is None})
        by_path = {str(lin.path): lin for lin in lineages}
        incomplete = [incomplete_text(lin.path, *x) for lin in lineages for x in lin.incomplete()]
        robust = {(b.store, b.run): start_robustness(by_path[b.store], b.individual) for c in sets for b in c.runs
                  if by_path[b.store].physics(b.run) is not None}  # only a body can lean
    finally:
        for lin in lineages:
            lin.close()
    if not sets:
        raise InputError("the stores hold no evaluated generation; evolve first")
    folder = ReportFolder(out)
    plot_evolution(curves, folder.file("fitness.png"),
                   baselines={c.run_set: c.fall_baseline for c in sets if c.fall_baseline is not None})
    estimate = estimate_time(costs)
    summary = {"stores": [str(p) for p in paths], "ga": [json.loads(g) for g in sorted(gas)],
               "physics": [json.loads(c) for c in sorted(physics)],
               "run_sets": [c.to_dict() for c in sets], "costs": [asdict(c) for c in costs],
               "leaned_starts": [r.to_dict() for r in robust.values()],
               "time_estimate": asdict(estimate)}
    folder.write_json("summary.json", summary)
    lines = [f"# {title}", ""]
    if incomplete:
        lines += [f"**Incomplete:** {text}." for text in incomplete] + [""]
    if command:
        lines += ["Generated by:", "", "```sh", command, "```", ""]
    lines += [f"GA: {', '.join(ga_text(json.loads(g)) for g in sorted(gas))}.", ""]
    lines += [f"Physics: {physics_text(json.loads(c))}." for c in sorted(physics)] + [""]
    if others:
        lines += [f"Problems without physics (synthetic landscapes): {', '.join(others)}.", ""]
    lines += ["![best and mean fitness per generation](fitness.png)", "", "## Final best of each run", ""]
    lines += _run_table(sets, robust)
    lines += ["", "A real walker lasts every step of its evaluation, keeps its waist upright throughout, "
              "makes at least 4 alternating touchdowns, and ends at least "
              f"{WALK_MIN_DISTANCE:g} ul north of its start. Real-walker evaluations counts every "
              "individual of the run, at any generation, that is one. Leaned starts: the final best "
              f"evaluated again from {len(LEANS)} starts leaned {', '.join(f'{x:g}' for x in LEANS)} rad, "
              "one start each; the median of their distances, the share of the logged fitness it keeps, "
              "and how many were real walkers (`landscape robustness`).", "", "## Per run set", ""]
    lines += ["| run set | runs | median final best (ul) | best (ul) | final bests that are real walkers | "
              "median share kept from leaned starts | real-walker evaluations | fall-only baseline (ul) | "
              "one-sided Mann-Whitney p vs first set |",
              "|---|---|---|---|---|---|---|---|---|"]
    for c in sets:
        p = "" if c.mann_whitney_p is None else f"{c.mann_whitney_p:.3g}"
        kept = [robust[(b.store, b.run)].kept for b in c.runs if (b.store, b.run) in robust]
        kept_text = "n/a" if not kept else "" if all(np.isnan(kept)) else f"{np.nanmedian(kept):.2f}"
        base = "n/a" if c.fall_baseline is None else f"{c.fall_baseline:.2f}"
        lines.append(f"| {c.run_set} | {len(c.runs)} | {c.median_best:.2f} | {c.best:.2f} | {c.walkers} | "
                     f"{kept_text} | {sum(b.walker_evaluations for b in c.runs)} | {base} | {p} |")
    lines += ["", "Best distance: " + _best_distance_text([b for c in sets for b in c.runs]), ""]
    total_evals = sum(c.evaluations for c in costs)
    total_s = sum(c.seconds for c in costs)
    m = estimate.full_run_minutes
    lines += ["## Time", "",
              f"{total_evals:,} evaluations took {total_s / 60:.1f} min of evaluation wall time "
              f"({total_evals / total_s:.1f} evaluations/s per run's executor, one core for a serial run; "
              f"{estimate.mean_steps:.0f} steps each on "
              f"average; {estimate.late_mean_steps:.0f} in the last tenth of the generations).",
              f"{_model_text(len(costs))}: {estimate.seconds_per_evaluation * 1e3:.2f} ms per simulation "
              f"(one start of one evaluation) plus {estimate.seconds_per_step * 1e6:.1f} us per step.",
              f"One run of the paper's full protocol ({FULL_PROTOCOL_EVALUATIONS:,} evaluations) on the same "
              "executor (one core, if these runs were serial): "
              f"{m['mean']:.0f} min at the mean length, {m['late']:.0f} min at the late length, "
              f"{m['ceiling']:.0f} min if every evaluation lasts 2000 steps."]
    for k in sorted({c.starts for c in costs} - {1}):
        n = sum(c.starts == k for c in costs)
        lines.append(f"With {k} starts per evaluation (as {n} of these {runs_text(len(costs))}), {k} times as long.")
    lines += [""]
    folder.write_readme(lines)
    return summary


def _best_distance_text(runs: list[RunBest]) -> str:
    """The best distance of any final best, of a final best that walks, and of any walker at all."""
    finals = [b.fitness for b in runs if b.walker]
    anywhere = [b.best_walker for b in runs if b.best_walker is not None]
    text = f"{max(b.fitness for b in runs):.2f} ul by any final best; "
    text += f"{max(finals):.2f} ul by a final best that is a real walker; " if finals else (
        "no final best is a real walker; ")
    text += (f"{max(anywhere):.2f} ul by the fittest real walker evaluated in any generation "
             f"({sum(b.walker_evaluations for b in runs)} real-walker evaluations)." if anywhere else
             "no real walker was evaluated in any generation.")
    return text


def _model_text(runs: int) -> str:
    """How the two costs were found: solved exactly from two runs or fewer, fitted over more."""
    if runs <= 2:
        return (f"Solved exactly from {runs} run{'s' if runs > 1 else ''} (two unknowns, so no residual: "
                "a solve, not a fit)")
    return f"Fitted over {runs} runs by non-negative least squares"
