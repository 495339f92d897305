"""The report of ``landscape test-bypass``: README, pairs.csv, replicates.csv, summary.json and figures.

It evaluates nothing: every number is in the :class:`~analyses.bypass.run_set_test.BypassTestResult`.
The verdict of a run set is worded from its tests alone: "some pairs hold a bypass" only when the
count of bypass verdicts beats the false-bypass rate; otherwise the share's upper bound, or that
there is none (no detection rate measured for its body and budget).
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Any

from analyses.budget.plan import render as render_plan
from analyses.bypass.figure import plot_detection, summary_line
from analyses.bypass.journal import FIGURES
from analyses.bypass.run_set_figure import plot_verdicts
from analyses.bypass.run_set_test import BypassTestPlan, BypassTestResult, RunSetPlan, RunSetVerdict
from analyses.output.progress import duration_text
from analyses.output.report_folder import ReportFolder
from analyses.output.tables import plural
from analyses.stats.text import render
from landscape.problem import Simulated

PAIR_COLUMNS = ["run_set", "kind", "store_a", "run_a", "a", "store_b", "run_b", "b", "f_a", "f_b", "aligned",
                "straight", "frozen", "free", "frozen_median", "free_median", "difference", "relative", "low", "high",
                "tolerance", "verdict", "evaluations"]
REPLICATE_COLUMNS = ["run_set", "a", "b", "replicate", "frozen", "free"]


def _f(x: float | None, digits: int = 3) -> str:
    return "n/a" if x is None else f"{x:.{digits}g}"


def _wilcoxon(v: RunSetVerdict) -> str:
    """The paired test's p, or why there is none (no pair's barriers differ, or too few pairs to test)."""
    if v.test.wilcoxon_p is not None:
        return f"{v.test.wilcoxon_p:.3g}"
    return "none: frozen and free equal in every pair" if v.test.comparison is not None else "n/a (under 2 pairs)"


def verdict_text(v: RunSetVerdict) -> str:
    """The run set's verdict in one sentence, from its tests alone."""
    b = v.bound
    head = f"{v.name}: bypass in {b.bypasses} of {plural(b.pairs, 'pair')}"
    if b.shown:
        return (f"{head}, more than a false-bypass rate of {b.false_rate:g} gives (one-sided binomial p = "
                f"{_f(b.p_some, 2)}): some pairs hold a bypass")
    detectable = ("no share is detectable at these pairs" if b.detectable is None else
                  f"a share of {b.detectable:.2f} or more would have shown with power 0.8")
    if b.share_upper is None:
        return (f"{head}; no bypass shown (p = {_f(b.p_some, 2)}); no detection rate was measured for "
                f"{plural(v.plan.body_loci, 'body locus', 'body loci')} at this budget, so the share holding one "
                "has no bound")
    return (f"{head}; no bypass shown (p = {_f(b.p_some, 2)}; {detectable}); at most {b.share_upper:.2f} of such pairs "
            f"hold a bypass like the validated family's (joint {b.confidence:.0%}, the detector finding "
            f"{b.rate[0] if b.rate else 0} of {b.rate[1] if b.rate else 0} of its bypasses)")


def plan_lines(plan: BypassTestPlan) -> list[str]:
    """What ``--dry-run`` prints: each run set's pairs, budget, rate and cost, then the advisor's lines."""
    lines = []
    for p in plan.run_sets:
        kinds = [c.kind for c in p.pairs]
        rate = "none measured" if p.rate is None else f"{p.rate[0]} of {p.rate[1]}"
        time = "untimed" if p.seconds is None else duration_text(len(p.pairs) * p.seconds)
        lines.append(f"{p.run_set.name} ({p.searched.name}): {plural(len(p.pairs), 'pair')} "
                     f"({kinds.count('improvement')} of {len(p.run_set.improvements)} improvements, "
                     f"{kinds.count('final bests')} of {len(p.run_set.finals)} pairs of final bests), {p.budget} "
                     f"evaluations a path x {plan.settings.replicates}, "
                     f"detection rate {rate}; {len(p.pairs) * sum(p.per_pair):,} evaluations, "
                     f"{p.simulations:,} simulations, about {time}")
    if plan.cut is not None:
        lines.append(f"--minutes {plan.settings.minutes:g}: at most {plural(plan.cut, 'pair')} a run set")
    return lines + render_plan(plan.advice)


def summary_lines(result: BypassTestResult) -> list[str]:
    """What the command prints once it is done: one verdict a run set, the comparison, the cost."""
    lines = [verdict_text(v) + "." for v in result.verdicts]
    for v in result.verdicts:
        ci = "" if v.interval is None else f" [{v.interval[0]:.2f}, {v.interval[1]:.2f}]"
        lines.append(f"{v.name}: frozen minus free barrier over the lower end, median {v.median_relative:.3g}{ci}; "
                     f"one-sided Wilcoxon p = {_wilcoxon(v)}")
    c = result.comparison
    if c is not None:
        lines.append(f"{c.first} against {c.second}: more bypass verdicts, one-sided Fisher p = {c.fisher_p:.3g}"
                     + ("" if c.relative is None else f"; {render(c.relative)}"))
    lines.append(f"{result.evaluations:,} evaluations, {result.minutes:.1f} min")
    return lines


def _pair_rows(v: RunSetVerdict) -> tuple[list[list[Any]], list[list[Any]]]:
    rows, reps = [], []
    for r in v.pairs:
        c, d = r.choice, r.detection
        dec = d.decision
        low, high = dec.interval if dec is not None and dec.interval is not None else (None, None)
        rows.append([v.name, c.kind, c.store_a, c.a.run, c.a.id, c.store_b, c.b.run, c.b.id, d.fitness_a, d.fitness_b,
                     r.aligned, d.straight.below_lower, dec.frozen if dec else None, dec.free if dec else None,
                     d.frozen_median, d.free_median, d.difference, dec.relative if dec else None, low, high,
                     d.tolerance, str(d.verdict), d.evaluations])
        reps += [[v.name, c.a.id, c.b.id, i, f, g] for i, (f, g) in enumerate(zip(d.frozen, d.free, strict=True))]
    return rows, reps


def _table(result: BypassTestResult) -> list[str]:
    lines = ["| run set | body loci | budget a path | pairs | bypass verdicts | verdict rate at most | detection rate "
             "(its lower bound) | share holding a bypass at most (joint) | some hold one: p | detectable share | "
             "median relative difference [interval] | Wilcoxon p |", "|---" * 12 + "|"]
    for v in result.verdicts:
        b, p = v.bound, v.plan
        rate = "not measured" if b.rate is None else f"{b.rate[0]}/{b.rate[1]} ({b.detection_lower:.3f})"
        ci = "" if v.interval is None else f" [{v.interval[0]:.3g}, {v.interval[1]:.3g}]"
        lines.append(f"| {v.name} | {p.body_loci} | {p.budget} | {b.pairs} | {b.bypasses} | {b.verdict_upper:.3f} | "
                     f"{rate} | {'no bound' if b.share_upper is None else f'{b.share_upper:.3f}'} | "
                     f"{_f(b.p_some, 3)} | {_f(b.detectable, 3)} | {v.median_relative:.3g}{ci} | "
                     f"{_wilcoxon(v)} |")
    return [*lines, ""]


def _smoothing(starts: int, measure: int | None, names: list[str], named: bool) -> str:
    landscape = "the stores' own (single start)" if starts == 1 else f"smoothed over {starts} starts"
    measured = "" if measure is None else f", paths profiled smoothed over {measure} starts"
    return landscape + measured + (f" ({', '.join(names)})" if named else "")


def _settings_line(result: BypassTestResult) -> str:
    s = result.settings
    smoothings = sorted({(v.plan.starts, v.plan.measure_starts) for v in result.verdicts}, key=str)
    landscape = "; ".join(_smoothing(k, m, [v.name for v in result.verdicts
                                             if (v.plan.starts, v.plan.measure_starts) == (k, m)], len(smoothings) > 1)
                          for k, m in smoothings) or "the stores' own (single start)"
    budget = "the power curve's validated budget for each body" if s.budget is None else f"{s.budget} evaluations"
    low = "minimum" if s.quantile == 0 else f"{s.quantile:g} quantile"
    return (f"Settings: up to {plural(s.improvements, 'body-editing improvement')} and "
            f"{plural(s.finals, 'pair')} of final bests a run set; "
            f"{plural(s.replicates, 'path search', 'path searches')} a space of {budget} a path "
            f"({s.search} search, barrier at the profile's {low}); paths searched on {landscape}; "
            f"joint confidence {s.confidence:g}, tests at {s.alpha:g}, false-bypass rate {s.false_rate:g}; "
            f"seed {s.seed}.")


def _method() -> list[str]:
    return ["## How each number is computed", "",
            "- **Pairs**: the parent and child of each best-so-far improvement that edits the body (taken run by run "
            "in turns, each run's largest gain first), and the final bests of two different runs (runs paired in "
            "order, each final best in one pair), interleaved. Pairs of one run share its history; pairs of final "
            "bests share no genome.",
            "- **Barriers**: each pair's frozen and free barriers are the verdict's (the best of its replicates, each "
            "re-measured; the median rule's medians with `--search random`); `replicates.csv` has every replicate.",
            "- **Share holding a bypass**: at most (the verdict rate's one-sided Clopper-Pearson upper bound) over "
            "(the detection rate's one-sided lower bound), each bound at the square root of the joint confidence: the "
            "two counts are independent, so both hold together at the joint confidence (docs/test-bypass.md).",
            "- **Some hold one**: a one-sided binomial test of the bypass verdicts against the false-bypass rate; the "
            "detectable share is the smallest share it finds with power 0.8 at the detection rate's lower bound.",
            "- **Paired effect**: frozen minus free barrier over the lower endpoint's fitness, median over pairs with "
            "its percentile bootstrap interval; the one-sided Wilcoxon signed-rank test of the barriers with r_rb.",
            "- **Run set against run set**: Fisher's exact test of the bypass verdicts and a Mann-Whitney test of the "
            "relative differences, one-sided (the first run set larger). When the two bodies differ in size the "
            "detector's power differs too, and the raw verdict counts do not compare like with like.", ""]


def _plan_record(p: RunSetPlan) -> dict[str, Any]:
    return {"problem": p.searched.name, "measured_on": None if p.measured is None else p.measured.name,
            "body_loci": p.body_loci, "budget": p.budget, "rate": None if p.rate is None else list(p.rate),
            "pairs": len(p.pairs), "improvements_available": len(p.run_set.improvements),
            "final_pairs_available": len(p.run_set.finals), "runs": len(p.run_set.runs),
            "evaluations_planned": len(p.pairs) * sum(p.per_pair), "simulations_planned": p.simulations}


def write_bypass_test(result: BypassTestResult, out: str | Path, *, command: str) -> Path:
    """Writes the report folder; returns its README's path."""
    folder = ReportFolder(out)
    lines = ["# One bypass verdict a run set", "", "Generated by:", "", "```sh", command, "```", "",
             _settings_line(result), "", "## Verdicts", "", *_table(result)]
    lines += [f"- {verdict_text(v)}." for v in result.verdicts] + [""]
    for v in result.verdicts:
        if v.test.comparison is not None:
            lines.append(f"- {v.name}: {render(v.test.comparison)}")
    c = result.comparison
    if c is not None:
        lines += ["", f"## {c.first[0].upper()}{c.first[1:]} against {c.second}", "",
                  f"- More bypass verdicts in {c.first} than in {c.second}: one-sided Fisher exact p = {c.fisher_p:.3g}"
                  + ("" if c.same_rate else " (their detection rates differ: the counts are not like for like)") + "."]
        if c.relative is not None:
            lines.append(f"- {render(c.relative)}")
    lines += ["", "![verdicts](verdicts.png)", ""]
    plot_verdicts(result.verdicts, folder.file("verdicts.png"),
                  title=f"{', '.join(v.name for v in result.verdicts)}: bypass verdicts")
    rows, reps = [], []
    for v in result.verdicts:
        more, more_reps = _pair_rows(v)
        rows += more
        reps += more_reps
        unit = "ul" if isinstance(v.plan.searched, Simulated) else None
        for r in v.pairs[:FIGURES]:
            name = f"{v.plan.run_set.key}-pair-{r.choice.a.id}-{r.choice.b.id}.png"
            plot_detection(r.detection, folder.file(name), unit=unit,
                           title=f"{v.name}, {r.choice.label()}: {summary_line(r.detection)}")
            lines.append(f"![{v.name} {r.choice.label()}]({name})")
    folder.write_csv("pairs.csv", PAIR_COLUMNS, rows)
    folder.write_csv("replicates.csv", REPLICATE_COLUMNS, reps)
    lines += ["", "Every pair: `pairs.csv` (one row each, the verdict's barriers and the medians beside them); every "
              "replicate's barriers: `replicates.csv`.", "", *_method(), "## Cost", "",
              "| run set | pairs | evaluations | minutes |", "|---|---|---|---|"]
    lines += [f"| {v.name} | {len(v.pairs)} | {v.evaluations} | {v.minutes:.1f} |" for v in result.verdicts]
    lines += [f"| all | {sum(len(v.pairs) for v in result.verdicts)} | {result.evaluations} | {result.minutes:.1f} |",
              ""]
    summary = {"stores": list(result.stores), "settings": asdict(result.settings),
               "run_sets": {v.name: {**_plan_record(v.plan), "test": v.test.to_dict(), "bound": v.bound.to_dict(),
                                     "median_relative": v.median_relative,
                                     "interval": None if v.interval is None else list(v.interval),
                                     "evaluations": v.evaluations, "minutes": v.minutes, "verdict": verdict_text(v)}
                            for v in result.verdicts},
               "comparison": None if c is None else {
                   "first": c.first, "second": c.second, "fisher_p": c.fisher_p, "same_rate": c.same_rate,
                   "relative": None if c.relative is None else c.relative.to_dict()},
               "evaluations": result.evaluations, "minutes": result.minutes}
    folder.write_json("summary.json", summary)
    return folder.write_readme(lines)
