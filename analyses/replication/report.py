"""The replication report: README.md, figures, tables and summary.json from a :class:`Replication`.

The files are written into a temporary folder beside the target and moved in when all are whole,
so a report is never half written; the study file and its archives, in the same folder, are left
as they are.
"""

from __future__ import annotations

import os
import shutil
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import numpy as np

from analyses.output.report_folder import ReportFolder
from analyses.output.settings import physics_text
from analyses.replication.claims import H4_MARGIN
from analyses.replication.fig5_events import FIG5_FILE, fig5_lines, write_fig5_figure
from analyses.replication.figure_files import write_figures
from analyses.replication.gaits import gait_lines, write_gaits
from analyses.replication.reading import ClaimReading, Verdict
from analyses.replication.scale import scale_lines, scale_summary
from analyses.replication.secondary import secondary_lines
from analyses.replication.selected_null import null_headline, null_section
from analyses.replication.study_result import Replication
from analyses.stats import compare_pairs, render, render_family
from evolve.study_status import format_seconds
from landscape.biped.starts import start_poses
from landscape.evaluation import WALK_MIN_DISTANCE
from landscape.registry import rebuild

FIXED_OF = {"2": "1", "4": "3"}  # each variable set's fixed counterpart, whose body is the variable one's default


def _table(result: Replication) -> list[str]:
    lines = ["| set | what | runs | median final best (ul) | quartiles | best | real walkers (final best) | "
             "runs that bred one (any generation) | ERT to the first real walker (evaluations) | "
             "how the final bests stopped | alternating touchdowns (median) | "
             "CoM height / body height (final bests' bodies, median) | evaluation time |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in result.sets:
        ert = "-" if s.first_walker is None else (
            "none found" if not np.isfinite(s.first_walker.ert) else
            f"{s.first_walker.ert:,.0f} [{s.first_walker.low:,.0f}, {s.first_walker.high:,.0f}]")
        lines.append(f"| {s.label} | {s.what} | {s.runs} of {s.planned} | {s.median:.2f} | {s.q1:.2f}-{s.q3:.2f} | "
                     f"{s.best:.2f} | {s.walkers} | {s.runs_with_walkers} | {ert} | "
                     f"{', '.join(f'{halt} {n}' for halt, n in s.halts)} | {s.touchdowns:g} | {s.com_height:.3f} | "
                     f"{format_seconds(s.seconds)} |")
    return lines


def _walker(result: Replication) -> str:
    steps = result.study.physics.max_steps
    return (f"A *real walker* lasts all {steps} steps upright, touches down with alternate feet at least 4 times "
            f"(two strides) and goes at least {WALK_MIN_DISTANCE:g} ul north (a foot's length). A final best "
            f"stopped when it fell (`fallen`: the waist down to the knees), when both feet left the ground at "
            f"once (`feet_off_ground`), when it turned more than 90 degrees (`twisted`), or went all {steps} "
            "steps (`completed`, walker or not). The ERT is IOHanalyzer's fixed-target expected running time: "
            "the evaluations of all runs up to the end of the generation of their first real walker (or "
            "their whole budget) over the runs that bred one, with a 95 % bootstrap interval over runs (inf: "
            "a resample with none).")


def _claims(result: Replication) -> list[str]:
    c = result.claims
    final = {r.name: r.verdict is not Verdict.INTERIM for r in result.reading}
    lines = ["## The claims", ""]
    if c.families:
        lines += ["Holm's correction runs over each experiment's claims: "
                  + "; ".join(f"{f.family}, {f.size} test{'s' if f.size != 1 else ''} present" for f in c.families)
                  + ".", ""]
    for name, test, what in (("H1", c.h1, "set 2 (variable body) above set 1 (fixed), one-sided Mann-Whitney"),
                             ("H1, smoothed", c.h1_smoothed, "the same on the final bests scored again over "
                              f"{_starts(result.rescores.starts, result) if result.rescores else '-'}"),
                             ("H3", c.h3, "set 2 above set 1t (its bodies fixed, evolved again)"),
                             ("H4", c.h4, f"set 4 no better than set 3 by A12 {0.5 + H4_MARGIN:g} or more "
                                          "(non-superiority, the primary), and equivalence within 0.5 +- "
                                          f"{H4_MARGIN}")):
        if test is not None:
            verdict = final.get(name.replace(",", ""), True)
            lines.append(f"- **{name}** ({what}): {render(test, c.family_of(test.label), verdict=verdict)}")
    if c.h3_paired is not None:
        lines.append(f"- **H3, paired by body** (run i of set 1t holds the body of set 2's run i, so the runs pair; "
                     "one-sided Wilcoxon signed-rank, a check on the unpaired test, outside Holm's families): "
                     f"{render(c.h3_paired, verdict=final.get('H3', True))}")
    lines += [f"- not yet tested: {m}" for m in c.missing]
    if c.families:
        lines += ["", *(f"- Holm: {render_family(f, verdict=_family_final(result, f.family))}" for f in c.families)]
    return [*lines, ""]


def _n(n: tuple[int, int]) -> str:
    return f"n = {n[0]}/{n[1]}"


def _interim_line(r: ClaimReading) -> str:
    """A claim short of its planned counts: estimates and intervals, labelled interim, no verdict words."""
    head = (f"- **{r.name}** (interim look at {_n(r.n)} of the planned {_n(r.planned)[4:]}: no verdict before the "
            f"planned counts): {r.question} A12 = {r.a12:.2f}, 95 % interval [{r.low:.2f}, {r.high:.2f}]")
    if r.margin is not None:
        interval = "" if r.interval is None else (f"; the {1 - 2 * r.level:.0%} interval [{r.interval[0]:.2f}, "
                                                  f"{r.interval[1]:.2f}] (the margin: {0.5 - r.margin:.2f}-"
                                                  f"{0.5 + r.margin:.2f})")
        return (f"{head}{interval}. At the planned counts, equal sets would be shown not superior with power "
                f"{r.power_planned:.2f} (equivalent with power {r.tost_power_planned:.2f}), simulated.")
    later = ("none would be detected" if r.detectable_planned is None else
             f"an A12 of {r.detectable_planned:.2f} or more would be detected with power 0.8")
    return f"{head}. At the planned counts {later}."


def _claim_line(r: ClaimReading) -> str:
    if r.verdict is Verdict.INTERIM:
        return _interim_line(r)
    head = f"- **{r.name}**: {r.question} **{r.verdict.value.capitalize()}**"
    if r.verdict is Verdict.NOT_TESTED:
        return f"{head}."
    effect = f"A12 = {r.a12:.2f} [{r.low:.2f}, {r.high:.2f}], Holm p = {r.holm_p:.2g} at {_n(r.n)}"
    if r.margin is not None:  # H4: non-superiority its primary, the equivalence (TOST) beside it
        interval = ("no interval (the data have no spread)" if r.interval is None else
                    f"{1 - 2 * r.level:.0%} interval [{r.interval[0]:.2f}, {r.interval[1]:.2f}]")
        excluded = (f"a large effect is excluded either way: {interval}" if r.equivalent else
                    f"a large effect the other way is not excluded: {interval}")
        shown = ("set 4 is not better than set 3 by a large effect (A12 0.71 or more, the smallest effect of "
                 "interest: Vargha and Delaney's large, the effect H1 is judged by)" if r.verdict is Verdict.SHOWN
                 else "set 4 may be better than set 3 by a large effect")
        return (f"{head}: {shown}: non-superiority {effect}; {excluded}. Its power at {_n(r.planned)} for equal "
                f"sets, simulated: {r.power_planned:.2f} (the equivalence's: {r.tost_power_planned:.2f}).")
    if r.verdict is Verdict.SHOWN:
        return f"{head}: {effect}."
    now = ("no A12 could have been detected" if r.detectable is None else
           f"an A12 of {r.detectable:.2f} or more would have been detected with power 0.8")
    later = ("none would be" if r.detectable_planned is None else f"{r.detectable_planned:.2f} or more would be")
    short = (f" (so an effect the size of the one seen, {r.a12:.2f}, would be detected with power only "
             f"{r.power_planned:.2f} even then)" if r.power_planned is not None and r.power_planned < 0.8 else "")
    return f"{head}: {effect}; at this size {now}; at the planned {_n(r.planned)}, {later}{short}."


def _reading(result: Replication) -> list[str]:
    if not result.reading:
        return []
    families = result.claims.families
    level = "" if not families else (f" (Holm's correction over each experiment's claims, alpha "
                                     f"{families[0].alpha:g}; each detectable effect is the smallest detected "
                                     "with power 0.8 at Holm's strictest level, alpha / k, over k claims)")
    interim = _is_interim(result)
    looks = (" These are interim looks: a claim gets a verdict only when both its sets reach their planned "
             "counts; before, it shows its estimates and intervals, labelled interim. (Over this study's looks a "
             "verdict at every look would falsely reject H1 at alpha 0.05 in 0.16 of studies; at the planned "
             "counts alone, 0.05: docs/statistics.md.)" if interim else "")
    lines = ["## What this stage says", "", f"The paper's claims{level}; the tests in full are under "
             f"[The claims](#the-claims).{looks}", "", *(_claim_line(r) for r in result.reading)]
    if result.knockout_null is not None:  # the unmatched null's tests stay in their section, as description
        lines += null_headline(result.knockout_null, verdict=not _is_interim(result))
    return [*lines, ""]


def _family_final(result: Replication, family: str) -> bool:
    """Whether every claim of a Holm family is at its planned counts (so the family gives verdicts)."""
    return all(r.verdict is not Verdict.INTERIM for r in result.reading if r.family == family)


def _is_interim(result: Replication) -> bool:
    """Whether any set is short of its planned count (then no claim of it gets a verdict)."""
    return any(s.runs < result.runs.planned.get(s.label, 0) for s in result.sets)


def _starts(k: int, result: Replication) -> str:
    """The smoothed landscape's starts in words, as the biped makes them (standing still, then leans)."""
    leans = [p.lean for p in start_poses(replace(result.study.physics, starts=k))[1:]]
    return (f"{k} starts (standing still, and leaned {', '.join(f'{x:+g}' for x in leans)} rad)" if leans
            else "1 start (standing still)")


def _simulated(r: Any) -> str:
    """How many of a cost's evaluations were simulated this time: a remade report reads the rest from its cache."""
    if r.simulated is None or r.simulated >= r.evaluations:
        return ""
    return (f" ({r.simulated:,} simulated this time, the rest read from the cache: earlier remakes', or for the "
            "knockouts the parents and children the archives logged)")


def _rescores(result: Replication) -> list[str]:
    r = result.rescores
    if r is None:
        return []
    lines = ["## The winner's curse, and the bodies' share", "",
             f"Every final best scored again as the lower median of {_starts(r.starts, result)}, and each "
             "variable-body final controller on the default body (every body gene at the middle of its range: set "
             "1's body for set 2, set 3's for set 4), from the one standing start it was evolved on and over the "
             f"same {r.starts} starts: {r.evaluations} evaluations{_simulated(r)}, {r.simulations} simulations, "
             f"{format_seconds(r.seconds)}. "
             "The drop is each run's own (as evolved minus smoothed), and its median is given; the default "
             "body's one-start scores compare with the scores as evolved, which carry the winner's curse, its "
             "smoothed scores with the smoothed ones (the fair comparison, tested below).", "",
             "| set | median as evolved | median smoothed | median drop | median on the default body (one start) | "
             "median on the default body (smoothed) |", "|---|---|---|---|---|---|"]
    tests = []
    for s in result.sets:
        f, sm = r.of(s.label, "fitness"), r.of(s.label, "smoothed")
        pairs = [(x.smoothed, x.default_body, x.default_body_smoothed) for x in r.rows
                 if x.label == s.label and x.default_body is not None]
        cells = (f"{np.median([p[1] for p in pairs]):.2f} | {np.median([p[2] for p in pairs]):.2f}" if pairs
                 else "- | -")
        lines.append(f"| {s.label} | {np.median(f):.2f} | {np.median(sm):.2f} | {np.median(f - sm):.2f} | {cells} |")
        if len(pairs) >= 2:
            tests.append(compare_pairs([p[0] for p in pairs], [p[2] for p in pairs], alternative="two-sided",
                                       names=(f"set {s.label} smoothed", "its controllers on the default body, "
                                              "smoothed")))
    lines += ["", *(f"- {render(t, verdict=not _is_interim(result))}" for t in tests)]
    return [*lines, ""]


def _bodies(result: Replication) -> list[str]:
    lines = []
    for s in result.sets:
        runs = result.runs.of(s.label)
        if not runs[0].body_genes.size:
            continue
        layout = rebuild(runs[0].problem).layout
        best = np.abs(np.array([r.body_genes for r in runs])) / 2
        pop = np.abs(np.concatenate([r.population_body_genes for r in runs])) / 2
        cells = ", ".join(f"{layout.names[i]} {np.median(best[:, j]):.2f} (population {np.median(pop[:, j]):.2f})"
                          for j, i in enumerate(layout.morphology_loci))
        ratios = sorted((r.fitness, r.com_height_ratio) for r in runs)[-3:]
        fixed = next((x for x in result.sets if x.label == FIXED_OF.get(s.label)), None)
        own = f"; the fixed body of set {fixed.label}: {fixed.com_height:.3f}" if fixed is not None else ""
        lines.append(f"- set {s.label}: median distance from the default body, as a share of each locus's range "
                     f"(0.5 is a range's end; a uniformly random gene would give 0.25): {cells}; centre-of-mass "
                     f"height over body height of the {len(ratios)} fittest (from the third fittest to the "
                     f"fittest): {', '.join(f'{x:.3f}' for _, x in ratios)} (the paper: 0.52-0.57{own}).")
    if not lines:
        return []
    return ["## H2: do variable bodies stay near the default?", "",
            "Described here (tested under the paper's other claims): each set's final bests and, in brackets, "
            "every individual of its final populations pooled over runs; each population converges tightly, so "
            "the pooled boxes of `bodies.png` show mostly the spread between runs.", "", *lines, "",
            "![bodies](bodies.png)", ""]


def _knockouts(result: Replication) -> list[str]:
    k = result.knockouts
    if k is None:
        return []
    lines = ["## Knockouts over every run", "",
             "Every best-so-far improvement of every archived run knocked out against its parent (the paper's Fig. 5 "
             "over all of them); each that edits the body is matched with random edits of as many loci of each "
             "kind (body and control), each given a fresh uniform gene, on the same parent. An improvement's "
             "*Moebius part* of the body is f(parent with the body edits alone) - f(parent); the *paper's* measure "
             "is f(child) - f(child with its body edits undone); the *interaction* is the gain less both kinds' "
             "parts. A share is the sum of a measure over all improvements divided by their total gain (a set "
             "without body loci has none: -); the positive interaction share is the fraction of improvements "
             f"editing both kinds whose interaction is positive. {k.evaluations:,} genomes evaluated"
             f"{_simulated(k)}, {format_seconds(k.seconds)}.", "",
             "| set | improvements | editing the body | with body and control edits | total gain (ul) | "
             "morphology share (Moebius part) | morphology share (paper: child minus body undone) | "
             "positive interaction share |",
             "|---|---|---|---|---|---|---|---|"]

    def share(x: float | None) -> str:
        return "-" if x is None else f"{x:.3f}"

    for s in k.sets:
        m = s.summary
        body = sum(1 for e in s.events if e.knockout.morphology_edits)
        has_body = bool(s.null) or body > 0
        lines.append(f"| {s.label} | {m.events} | {body} | {m.events_with_both} | {m.total_gain:.2f} | "
                     f"{share(m.morphology_share if has_body else None)} | "
                     f"{share(m.paper_morphology_share if has_body else None)} | "
                     f"{share(m.positive_interaction_share)} |")
    lines += ["", "The random edits here were not selected: an event that edits only the body has a Moebius part "
              "equal to its gain, always positive, and a random one has not, so a real edit's excess over them "
              "mostly shows that selection happened. They are given as description, without verdicts; the test is "
              "against random children selected as the real ones were"
              + (" (below)." if result.knockout_null is not None else
                 " (`--null-draws`, not run for this report)."), ""]
    for s in k.sets:
        for test in (s.test, s.paper_test):
            if test is not None:
                lines.append(f"- {render(test, result.knockout_family, verdict=False)}".replace(
                    "interim, no verdict before the planned counts", "unselected null, no verdict"))
    if result.knockout_family is not None:
        lines += ["", f"Holm over {result.knockout_family.family}: "
                      f"{render_family(result.knockout_family, verdict=False)}"]
    lines += ["", *fig5_lines(k)]
    if result.fig5:
        lines += ["Their centre-of-mass paths: the parent (light grey), the child (dark grey, dashed) and the child "
                  "with its body edits undone (black, dotted), as the paper's Fig. 5 draws them; the endpoints' "
                  "distances north are the fitnesses in the legend.", "", f"![fig5]({FIG5_FILE})", ""]
    if result.knockout_null is not None:
        lines += null_section(result.knockout_null)
    return lines


def _protocol(ga: Any) -> str:
    new = ga.population - ga.elites
    text = f"population {ga.population}, generations 0-{ga.generations}"
    if ga.population + ga.generations * new == ga.evaluations:
        return (f"{text}: the first {ga.population}, then {new} new a generation (its {ga.elites} elites kept, not "
                f"evaluated again), {ga.population} + {ga.generations} x {new} = {ga.evaluations:,} evaluations a run")
    return f"{text}, {ga.evaluations:,} evaluations a run"


def _summary(result: Replication) -> dict[str, Any]:
    def clean(x: Any) -> Any:
        if isinstance(x, float) and not np.isfinite(x):
            return None
        if isinstance(x, dict):
            return {k: clean(v) for k, v in x.items()}
        if isinstance(x, list | tuple):
            return [clean(v) for v in x]
        if isinstance(x, np.generic):
            return clean(x.item())
        if isinstance(x, Path):
            return str(x)
        return x

    c = result.claims
    return clean({
        "study": result.study.name, "stage": result.runs.stage_text,
        "settings": {"planned": dict(result.runs.planned), "first_stage": result.study.first_stage,
                     "rescore_starts": None if result.rescores is None else result.rescores.starts,
                     "knockouts": result.knockouts is not None, "gaits": bool(result.gaits),
                     "h4_margin": H4_MARGIN, "alpha": c.families[0].alpha if c.families else None},
        "physics": result.study.physics.to_dict(), "protocol": result.study.ga.to_dict(),
        "ga": result.study.ga.to_dict(), "stores": [f"{r.path.parent.name}/{r.path.name}" for r in result.runs.runs],
        "archives": result.runs.archives.to_dict(), "archive_digest": result.runs.archives.digest,
        "sets": [asdict(s) for s in result.sets],
        "runs": [{"set": r.label, "seed": r.seed, "fitness": r.fitness, "walker": r.walker, "halt": r.halt,
                  "first_walker": r.first_walker, "seconds": r.seconds, "archive": r.path.name}
                 for r in result.runs.runs],
        "claims": {k: None if v is None else v.to_dict() for k, v in
                   (("h1", c.h1), ("h1_smoothed", c.h1_smoothed), ("h3", c.h3), ("h4", c.h4),
                    ("h3_paired", c.h3_paired))},
        "holm": [f.to_dict() for f in c.families], "missing": list(c.missing),
        "reading": [r.to_dict() for r in result.reading],
        "rescores": None if result.rescores is None else asdict(result.rescores),
        "knockouts": None if result.knockouts is None else [
            {"set": s.label, "summary": asdict(s.summary), "test": None if s.test is None else s.test.to_dict(),
             "paper_test": None if s.paper_test is None else s.paper_test.to_dict()} for s in result.knockouts.sets],
        "secondary": None if result.secondary is None else asdict(result.secondary),
        "scale": scale_summary(result.runs, result.study.physics, result.slips),
        "fig5": [{"set": label, "store": Path(p.event.store).name, "individual": p.event.individual,
                  "generation": p.event.generation,
                  "paths": [{"label": x.label, "fitness": x.fitness} for x in p.paths]} for label, p in result.fig5]
        or None,
        "knockout_holm": None if result.knockout_family is None else result.knockout_family.to_dict(),
        "knockout_null": None if result.knockout_null is None else {
            "settings": asdict(result.knockout_null.settings), "evaluations": result.knockout_null.evaluations,
            "sets": [{"set": s.label, "tests": [t.to_dict() for t in s.tests], "tries": s.null.tries,
                      "short": s.null.short} for s in result.knockout_null.sets],
            "contrast": None if result.knockout_null.contrast is None else result.knockout_null.contrast.to_dict(),
            "holm": None if result.knockout_null.family is None else result.knockout_null.family.to_dict()},
    })


def write_replication(result: Replication, out: str | Path, *, command: str = "") -> list[Path]:
    """Writes the report into ``out`` (files replaced only once all are written); returns them.

    It simulates nothing: the films of ``result.gaits`` were made by :func:`replicate`.
    """
    target = Path(out)
    tmp = target.parent / f".{target.name}.report-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    folder = ReportFolder(tmp)
    try:
        figures = write_figures(result, folder)
        films = write_gaits(result.gaits, folder.path)
        write_fig5_figure(result.fig5, folder.file(FIG5_FILE))
        study, runs = result.study, result.runs
        evaluations = sum(r.evaluations for r in runs.runs)
        seconds = sum(r.seconds for r in runs.runs)
        lines = [f"# The replication: {study.description or study.name}", "",
                 f"**Stage:** {runs.stage_text}. Made from the {len(runs.archives.archives)} archives in "
                 f"`{study.archive.name}/` (SHA-256 of the set: `{runs.archives.digest}`; each archive's is in "
                 "`summary.json`, and `landscape report-replication FILE --check` says whether the folder still "
                 "holds exactly these) by:", "",
                 "```sh", command or f"landscape report-replication {study.path.name}", "```", "",
                 f"**Physics:** {physics_text(study.physics.to_dict())}.", "",
                 f"**Protocol:** {_protocol(study.ga)}. **Budget so far:** {evaluations:,} evaluations over "
                 f"{len(runs.runs)} runs, {format_seconds(seconds)} of evaluation time.", "",
                 *_reading(result), "## Table 2 at this stage", "", *_table(result), "", _walker(result), "",
                 *_claims(result),
                 "![fitness](fitness.png)" if "fitness.png" in figures else "", "",
                 "![ecdf](ecdf.png)" if "ecdf.png" in figures else "", "",
                 "![means](means.png)" if "means.png" in figures else "", "",
                 *scale_lines(runs, study.physics, result.slips), *_rescores(result), *_bodies(result),
                 *([] if result.secondary is None else secondary_lines(result.secondary,
                                                                       verdict=not _is_interim(result))),
                 *_knockouts(result), *gait_lines(films)]
        folder.write_readme(lines)
        folder.write_json("summary.json", {**_summary(result), "gaits": [asdict(g) for g in films] or None})
        folder.write_csv("runs.csv", ["set", "seed", "fitness", "steps", "halt", "walker", "first_walker",
                                      "evaluations", "seconds", "archive"],
                         [(r.label, r.seed, r.fitness, r.steps, r.halt, r.walker, r.first_walker, r.evaluations,
                           r.seconds, r.path.name) for r in runs.runs])
        target.mkdir(parents=True, exist_ok=True)
        written = []
        for p in sorted(tmp.iterdir()):
            os.replace(p, target / p.name)
            written.append(target / p.name)
        return written
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
