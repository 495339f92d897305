"""The landscape report's renderer: a :class:`LandscapeStudy` as README, CSV tables, figures and summary.json.

It evaluates nothing: everything it shows is in the study's results
(:func:`analyses.report.landscape_study.study_landscape`), so the same results give the same
files, and a report can be drawn again without simulating. The README says what the statistics
allow on the paper's claim, and "no evidence" when that is what they show; every analysis
states its cost in evaluations and minutes.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from analyses.bypass.figure import plot_detection
from analyses.bypass.share import share_bound
from analyses.bypass.validated import detection_rate
from analyses.output.report_folder import ReportFolder
from analyses.output.settings import physics_text
from analyses.output.tables import plural
from analyses.projection.figure import CLIP_PERCENTILE, plot_chains, plot_plane
from analyses.report.conclusions import Conclusion, Finding, agreement_table
from analyses.report.landscape_group import BYPASS_LABEL, BypassStudy, GroupStudy, PlaneStudy, WalkSet
from analyses.report.landscape_study import LandscapeSettings, LandscapeStudy, Lineages, Smoothing
from analyses.stats.multiplicity import HolmFamily
from analyses.stats.text import render

RANDOM_MEASURES = ("r1", "correlation_length", "h_max", "neutral_share")
RIDGE_MEASURES = ("steps", "acceptance", "max_distance", "plane_spread", "best_fitness")
FIGURES = 3  # bypass profile figures drawn per group and landscape
BYPASS_COLUMNS = ["A", "B", "pair", "f(A)", "f(B)", "straight", "frozen", "free", "frozen median", "free median",
                  "spread", "verdict"]
REPLICATE_COLUMNS = ["A", "B", "replicate", "frozen", "free"]
CHAOS = ("A barrier is how far a path's re-measured profile dips below its lower end, so it is the profile's lowest "
         "point. On a chaotic fitness (the biped's single start: a 1e-4 step of one gene moves an evolved genome by "
         "several ul) the profile jags, and the lowest of more points of a jagged profile lies deeper: a larger budget "
         "finds paths of more pivots, profiled at more points, so the barriers need not fall with budget, and can "
         "rise (docs/test-bypass.md). The smoothed landscape (`--starts`) and `landscape test-bypass "
         "--measure-starts K` measure above the chaos.")


def fmt(x: Any) -> str:
    """A table cell: 3 significant digits, ``n/a`` for nothing."""
    return "n/a" if x is None else f"{x:.3g}" if isinstance(x, float) else str(x)


def _runs(n: int) -> str:
    return plural(n, "run")


def _pairs(n: int) -> str:
    return plural(n, "pair")


def _improvements(n: int) -> str:
    what = "best-so-far improvement{} that edit{} the body (one pair an event)"
    return ("no pair tested for a bypass" if n == 0 else "bypass verdicts on the largest " + what.format("", "s")
            if n == 1 else f"bypass verdicts on up to the {n} largest " + what.format("s", ""))


def _spread_table(title: str, by: dict[str, dict[str, Any]], names: tuple[str, ...]) -> list[str]:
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


def _walks(ws: WalkSet, g: GroupStudy, s: LandscapeSettings, folder: ReportFolder) -> list[str]:
    folder.write_csv(f"{g.tag}-{ws.kind}-walks.csv", list(ws.walks[0].to_dict()),
                     [list(w.to_dict().values()) for w in ws.walks])
    names = RANDOM_MEASURES if ws.kind == "random" else RIDGE_MEASURES
    return _spread_table(f"{ws.label} ({ws.move}, {s.length} steps)", ws.spreads, names)


def _plane(p: PlaneStudy, g: GroupStudy, folder: ReportFolder) -> list[str]:
    plot_plane(p.sample, folder.file(f"{g.tag}-plane.png"),
               points={f"A (id {p.a.id})": p.a.genome, f"B (id {p.b.id})": p.b.genome},
               v_label=f"along {p.axis} (gene units)",
               fitness_label=("fitness (ul)" if p.starts == 1 else f"fitness over {p.starts} starts (ul, lower median)")
               if p.simulated else "fitness",
               title=f"{g.name}: the two fittest final bests (as evolved, from one start) and a body axis"
               + ("" if p.starts == 1 else f",\nscored over {p.starts} starts"))
    return [f"Fitness on the plane through final bests {p.a.id} and {p.b.id} (the two fittest as evolved) and the "
            f"{p.axis} axis, {p.sample.evaluations} grid points evaluated. Grid points "
            "outside the genome box are not genomes and are not evaluated: hatched grey, the view cut to the "
            f"box; colours clipped at percentiles {100 - CLIP_PERCENTILE:g} and {CLIP_PERCENTILE:g} of the "
            "plane's fitness (arrows on the colour bar when values lie beyond).", "",
            f"![Fig. 6 plane]({g.tag}-plane.png)", ""]


def _plane_record(p: PlaneStudy) -> dict[str, Any]:
    sample = p.sample
    return {"a": p.a.id, "b": p.b.id, "axis": p.axis, "evaluations": sample.evaluations,
            "fitness_max": float(np.nanmax(sample.fitness)) if sample.evaluations else None}


def _bypass(b: BypassStudy, g: GroupStudy, s: LandscapeSettings, folder: ReportFolder,
            family: HolmFamily | None) -> list[str]:
    rows = [[pa.id, pb.id, kind, d.fitness_a, d.fitness_b, d.straight.below_lower, *_used(d), d.frozen_median,
             d.free_median, d.spread, d.verdict] for (pa, pb, kind), d in zip(b.pairs, b.detections, strict=True)]
    for r, d in list(zip(rows, b.detections, strict=True))[:FIGURES]:
        plot_detection(d, folder.file(f"{g.tag}-pair-{r[0]}-{r[1]}.png"), unit="ul" if g.simulated else None)
    folder.write_csv(f"{g.tag}-bypass.csv", BYPASS_COLUMNS, rows)
    folder.write_csv(f"{g.tag}-bypass-replicates.csv", REPLICATE_COLUMNS,
                     [[pa.id, pb.id, i, f, h] for (pa, pb, _), d in zip(b.pairs, b.detections, strict=True)
                      for i, (f, h) in enumerate(zip(d.frozen, d.free, strict=True))])
    rule = b.detections[0].decision.rule if b.detections and b.detections[0].decision is not None else "median"
    used = (f"the best of {plural(s.replicates, 're-measured search', 're-measured searches')}, as the verdict and "
            "the test use them" if rule == "best" else
            f"the median over {plural(s.replicates, 'search', 'searches')}, as the verdict uses them")
    lines = ["**Bypass verdicts** on pairs taken within runs, one per event: the parent and child of each best-so-far "
             "improvement that edits the body, largest gains first (barriers: how far the path dips below the lower "
             f"endpoint{', ul' if g.simulated else ''}; frozen and free: {used}; the medians over the searches beside "
             f"them; every search's barriers in `{g.tag}-bypass-replicates.csv`)", "",
             "| " + " | ".join(BYPASS_COLUMNS) + " |",
             "|---" * len(BYPASS_COLUMNS) + "|"]
    lines += ["| " + " | ".join(fmt(x) for x in r) + " |" for r in rows]
    lines.append("")
    test = b.test
    said = ("evidence that freeing the body lowers the barriers (one-sided Wilcoxon p < 0.05 before Holm)"
            if b.finding.verdict is Conclusion.FREE_LOWER else "no evidence that freeing the body lowers the "
            "barriers at the 5 % level, before Holm")
    share = _share(test.bypasses, test.pairs, _rate(g, s), _body(g.body_loci))
    lines.append(f"- {BYPASS_LABEL}: bypass in {test.bypasses} of {test.pairs}: {share}; "
                 f"frozen minus free barrier, median {test.median_difference:.3g}; "
                 + ("the frozen and the free barrier equal in every pair" if test.wilcoxon_p is None else
                    f"one-sided Wilcoxon p = {fmt(test.wilcoxon_p)}: {said}") + ".")
    if b.finding.test is not None:
        lines.append(f"- {render(b.finding.test, family)}")
    if g.simulated:
        lines.append(f"- {CHAOS}")
    lines.append("")
    return lines + [f"![pair {r[0]}-{r[1]}]({g.tag}-pair-{r[0]}-{r[1]}.png)" for r in rows[:FIGURES]] + [""]


def _used(d: Any) -> tuple[float, float]:
    """The frozen and free barriers the verdict compared (the best replicates, or the medians)."""
    v = d.decision
    return (v.frozen, v.free) if v is not None else (d.frozen_median, d.free_median)


def _share(bypasses: int, pairs: int, rate: tuple[int, int] | None, body: str) -> str:
    """What a count of bypass verdicts allows: the share of bypass verdicts, and of real bypasses, at most.

    Both bounds at a joint 95 %: each one-sided Clopper-Pearson bound at its square root
    (:func:`analyses.bypass.share.share_bound`), not a ratio of two 95 % bounds.
    """
    bound = share_bound(bypasses, pairs, rate=rate)
    verdicts, events = bound.verdict_upper, bound.share_upper
    text = (f"at most {verdicts:.2f} of such pairs would get a bypass verdict (one-sided Clopper-Pearson at "
            f"{bound.each:.4f})")
    if rate is None:
        return text + (f"; the power curve measured no detection rate at this budget for {body}, so no bound on real "
                       "bypasses")
    right, tried = rate
    blind = (" (an underpowered budget for this body: the count says little)" if right < 0.9 * tried else
             " (too few pairs for a tight bound)" if events is not None and events >= 0.5 else "")
    return (text + f", and at most {events:.2f} hold a bypass like the validated family's (both bounds together at "
            f"{bound.confidence:.0%}), the detector finding {right} of {tried} of the family's bypasses for {body} at "
            f"this budget (docs/bypass.md){blind}")


def _rate(g: GroupStudy, s: LandscapeSettings) -> tuple[int, int] | None:
    return detection_rate(g.body_loci, s.budget, s.replicates, landscape="chaotic" if g.simulated else "smooth")


def _body(n: int) -> str:
    return plural(n, "body locus", "body loci")


def _walk_tests(g: GroupStudy, family: HolmFamily | None) -> list[str]:
    tested = [f for f in g.findings if f.kind == "walk" and f.test is not None]
    if not tested:
        return []
    return ["**Full against control-only, start by start** (each walk and its twin from the same start with the "
            "body frozen: two-sided Wilcoxon signed-rank test of full minus control, r_rb with its 95 % bootstrap "
            f"interval, Holm over {_tests(family)}; beside a non-rejection, the smallest r_rb those starts could have "
            "detected with power 0.8)", "", *[f"- {render(f.test, family)}" for f in tested], ""]


def _tests(family: HolmFamily | None) -> str:
    return "no family" if family is None else f"{family.family}: {plural(family.size, 'test')}"


def _group(g: GroupStudy, s: LandscapeSettings, folder: ReportFolder,
           families: dict[str, HolmFamily]) -> tuple[list[str], dict[str, Any]]:
    """The README's lines for one group on one landscape, and its numbers for summary.json."""
    lines = [f"### {g.title}: {_runs(g.runs)}", ""]
    if g.physics is not None:
        lines += [f"Physics: {physics_text(g.physics)}.", ""]
    record: dict[str, Any] = {}
    for ws in g.walks:
        lines += _walks(ws, g, s, folder)
        record[ws.kind] = ws.spreads
    lines += _walk_tests(g, families.get("walk"))
    if g.plane is not None:
        lines += _plane(g.plane, g, folder)
        record["plane"] = _plane_record(g.plane)
    if g.bypass is not None:
        lines += _bypass(g.bypass, g, s, folder, families.get("bypass"))
        record["bypass"] = {BYPASS_LABEL: g.bypass.test.to_dict()}
    lines += ["**Cost**", "", "| analysis | evaluations | minutes |", "|---|---|---|"]
    lines += [f"| {c.analysis} | {c.evaluations} | {c.minutes:.1f} |" for c in g.costs] + [""]
    record["costs"] = [asdict(c) for c in g.costs]
    record["findings"] = [f.to_dict() for f in g.findings]
    return lines, record


def _smoothing(sm: Smoothing, s: LandscapeSettings) -> list[str]:
    study = sm.study
    lines = ["## Choosing K: how the spread under tiny steps shrinks with the starts", "",
             f"Each of the {sm.genomes} final bests and {s.smoothing_neighbours} Gaussian steps of "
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
    return [*lines, "", f"Of the K measured, {said}; the smoothed landscapes below use K = {used}. "
            f"Cost: {sm.simulations} simulations, {sm.minutes:.1f} min.", ""]


def _lineages(ln: Lineages, folder: ReportFolder) -> tuple[list[str], dict[str, Any] | None]:
    if ln.projection is None:
        return [f"No PCA of the lineages: {ln.refusal}.", ""], None
    listed = ", ".join(map(str, ln.generations))
    title = f"best of each generation, {_runs(len(ln.chains))}\nPCA of the populations of generations {listed}"
    plot_chains(ln.projection, ln.chains, folder.file("pca.png"), clouds=ln.clouds, title=title)
    explained = ln.projection.explained.tolist()
    lines = ["## The lineages in a PCA plane", "",
             f"PCA fitted on the whole populations of generations {listed} of every run ({ln.projection.fitted_on} "
             f"genomes; PC1 and PC2 explain {explained[0]:.0%} and {explained[1]:.0%} of the variance); each run's "
             "best of every generation drawn over them (circle first, star last), coloured by fitness. No "
             "evaluation.", "", "![PCA of the lineages](pca.png)", ""]
    return lines, {"generations": list(ln.generations), "genomes": ln.projection.fitted_on, "explained": explained}


def _reading(findings: dict[str, dict[str, tuple[Finding, ...]]], families: dict[str, HolmFamily],
             bypass_counts: dict[str, tuple[Any, ...]] | None = None) -> list[str]:
    """What the findings show, one line per landscape and group: only what the tests allow after Holm."""
    lines = ["## What it shows about the paper's claim", "",
             "The paired tests form two families, each under Holm's correction at the 5 % level: "
             + "; ".join(_tests(f) for f in families.values()) + " (the walks are secondary measures, kept apart so "
             "that they do not take the bypass test's power). A difference is named only when its test is rejected "
             "in its family.", ""]

    bypass_counts = bypass_counts or {}

    def rejected(f: Finding) -> bool:
        family = families.get(f.kind)
        return f.test is not None and family is not None and family.is_rejected(f.test.label)

    for landscape, by_group in findings.items():
        for group, fs in by_group.items():
            if not fs:
                continue
            bypass = [f for f in fs if f.kind == "bypass"]
            head = f"- {landscape}, {group}: "
            if bypass:
                b, family = bypass[0], families.get("bypass")
                holm_p = ("" if b.test is None or family is None else
                          f", Holm p = {fmt(family.adjusted_p(b.test.label))}")
                head += ("freeing the body lowered the barriers between the genomes (one-sided Wilcoxon p = "
                         f"{fmt(b.p)}{holm_p}, {_pairs(b.n)}): evidence for an extradimensional bypass. "
                         if rejected(b) else
                         f"no evidence that freeing the body lowers the barriers ({_pairs(b.n)}, "
                         + ("the frozen and the free barrier equal in every pair: nothing for the rank test to rank"
                            if b.test is not None and b.test.nonzero == 0 else
                            f"one-sided Wilcoxon p = {fmt(b.p)}{holm_p}{_detectable(b, family)}") + "). ")
            walks, family = [f for f in fs if f.kind == "walk" and f.test is not None], families.get("walk")
            shown = [f for f in walks if rejected(f)]
            if shown:
                head += "Walks: " + "; ".join(
                    f"{f.claim}, {'full' if f.test.median_difference > 0 else 'control'} higher (r_rb = "
                    f"{f.test.r_rb.estimate:.2f}, Holm p = {fmt(family.adjusted_p(f.test.label))})"
                    for f in shown if f.test is not None and family is not None) + "."
            elif walks:
                smallest = [f.test.detectable_at(family.alpha / family.size) for f in walks
                            if f.test is not None and family is not None]
                known = [abs(d) for d in smallest if d is not None]
                head += ("Walks: no difference between the spaces survives Holm "
                         + (f"(the smallest |r_rb| these starts could have detected: {min(known):.2f})." if known else
                            "(these few starts could detect no effect at the family's level)."))
            else:
                head += "Walks: too few paired starts to test."
            lines.append(head)
        pooled = bypass_counts.get(landscape)
        if pooled is not None and len(pooled[2]) > 1 and len(set(pooled[4])) == 1:  # one body, one detection rate
            lines.append(f"- {landscape}, {', '.join(pooled[2])} together: bypass in {pooled[0]} of {pooled[1]} pairs: "
                         + _share(pooled[0], pooled[1], pooled[3][0], _body(pooled[4][0])) + ".")
    return [*lines, ""]


def _detectable(f: Finding, family: HolmFamily | None) -> str:
    if f.test is None:
        return ""
    d = f.test.detectable_at(family.alpha / family.size) if family is not None else f.test.detectable
    return "; no effect detectable at these pairs" if d is None else f"; smallest detectable r_rb {d:.2f}"


def write_landscape_report(result: LandscapeStudy, out: str | Path, *, command: str) -> Path:
    """Writes the report folder of a landscape study; returns its README.

    Args:
        result: What :func:`analyses.report.landscape_study.study_landscape` returned.
        out: The report's folder.
        command: The command line, for the README.

    Raises:
        InputError: If the folder cannot be written.
    """
    s = result.settings
    folder = ReportFolder(out)
    landscapes = ", ".join(ls.name for ls in result.landscapes)
    lines = ["# The landscape around the evolved genomes: walks, a Fig. 6 plane, bypass verdicts", "",
             "Generated by:", "", "```sh", command, "```", "",
             f"Settings: {s.walks} random start{'s' if s.walks != 1 else ''} a group; walks of {s.length} steps; "
             f"ridge walks by Gaussian steps "
             f"of {s.ridge_sigma:g} keeping 90 % of the start's fitness; a {s.grid}-point plane; "
             f"{plural(s.replicates, 'path search', 'path searches')} of {s.budget} evaluations per space and pair; "
             f"{_improvements(s.improvements)}; seed {s.seed}. "
             "Both spaces: full, and the body frozen at each start's body. "
             f"Landscapes: {landscapes}.", ""]
    summary: dict[str, Any] = {"stores": list(result.stores), "settings": asdict(s), "landscapes": {}}
    if result.smoothing is not None:
        lines += _smoothing(result.smoothing, s)
        summary["smoothing"] = result.smoothing.study.to_dict()
    more, pca = _lineages(result.lineages, folder)
    lines += more
    if pca is not None:
        summary["pca"] = pca
    findings: dict[str, dict[str, tuple[Finding, ...]]] = {}
    for ls in result.landscapes:
        lines += [f"## {ls.name[0].upper()}{ls.name[1:]}", ""]
        record: dict[str, Any] = {"groups": {}}
        findings[ls.name] = {}
        for g in ls.groups:
            more, record["groups"][g.name] = _group(g, s, folder, result.families)
            lines += more
            findings[ls.name][g.name] = g.findings
        summary["landscapes"][ls.name] = record
    if len(result.landscapes) > 1:
        lines += ["## Which conclusions hold on every landscape", "",
                  "Full space minus control-only space, median over paired starts [95 % bootstrap interval]; for "
                  "the bypass verdicts, frozen minus free barrier and the one-sided Wilcoxon p.", ""]
        summary["agreement"] = {}
        for g in result.landscapes[0].groups:
            table, rows = agreement_table({ls: findings[ls][g.name] for ls in findings})
            if rows:
                lines += [f"### {g.name}", "", *table, ""]
                summary["agreement"][g.name] = rows
    counts = {}
    for ls in result.landscapes:
        tested = [g for g in ls.groups if g.bypass is not None and g.bypass.test.pairs]
        counts[ls.name] = (sum(g.bypass.test.bypasses for g in tested if g.bypass),
                           sum(g.bypass.test.pairs for g in tested if g.bypass), [g.name for g in tested],
                           [_rate(g, s) for g in tested], [g.body_loci for g in tested])
    lines += _reading(findings, result.families, counts)
    if result.families:
        summary["holm"] = {kind: f.to_dict() for kind, f in result.families.items()}
    costs = result.costs()
    lines += ["## Cost", "", "| analysis | simulations | minutes |", "|---|---|---|"]
    lines += [f"| {c.analysis} | {c.evaluations} | {c.minutes:.1f} |" for c in costs]
    lines += [f"| total | {sum(c.evaluations for c in costs)} | {sum(c.minutes for c in costs):.1f} |", ""]
    summary["costs"] = [{"analysis": c.analysis, "simulations": c.evaluations, "minutes": c.minutes} for c in costs]
    folder.write_json("summary.json", summary)
    return folder.write_readme(lines)
