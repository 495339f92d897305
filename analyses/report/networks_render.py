"""Writing the network report: README.md, summary.json, and each study's traces, GraphML and figures.

The README gives each landscape's LON metrics side by side, the control-only spaces' differences
from the full space, the precision sensitivity and a CMLON figure per space; then the STNs, their
partition sensitivity and figure; what the intervals allow on the paper's claim (that the body's
dimensions merge funnels: fewer local funnels and a larger global funnel in the full space); and
what everything cost. It is all read off a :class:`NetworkReport` already computed
(:func:`analyses.report.networks.study_networks`): nothing is sampled or evaluated here.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Any

from analyses.lon.render import file_tag, write_lon_study
from analyses.output.report_folder import ReportFolder
from analyses.report.networks import LandscapeNetworks, NetworkReport, NetworkSettings, run_rows
from analyses.stats.multiplicity import HolmFamily
from analyses.stats.text import render
from analyses.stn.render import write_stn_files
from analyses.stn.study import StnStudy

SHOWN = ("optima", "funnels", "local_funnels", "global_funnel_proportion", "sink_strength", "neutral_share",
         "success", "sink_fitness", "best")
CLAIM = ("local_funnels", "global_funnel_proportion", "funnels")
MAXIMA = {"best": "best fitness"}
"""Metrics that are a maximum over runs, and the per-run test of the same quantity: a percentile bootstrap of a
maximum is no test of it (a resample cannot exceed the sample's own maximum), so the per-run test decides."""
RUN_COLUMNS = ["landscape", "space", "run", "best fitness", "optima reached", "kicks", "kicks climbing at least as fit",
               "kicks accepted", "evaluations"]
LARGE = 10
"""Loci above which the report says that STN locations shared between runs are uninformative."""


def _move(step: Any) -> str:
    d = step.describe()
    return f"{d['kind']}:{d.get('k', d.get('sigma', d.get('share')))}"


def _cell(m: dict[str, Any]) -> str:
    v = m["value"]
    text = f"{v:.3g}" if isinstance(v, float) else str(v)
    return text if m["low"] is None else f"{text} [{m['low']:.3g}, {m['high']:.3g}]"


def _per_run_lines(landscape: LandscapeNetworks, family: HolmFamily | None) -> list[str]:
    if not landscape.per_run:
        return []
    return ["**Run against run** (each run's value: its fittest optimum, the distinct optima it stood on, the share "
            "of its kicks that climbed to an optimum at least as fit; two-sided Mann-Whitney, A12 of the control-only "
            "space over the full one with its 95 % bootstrap interval, Holm over every per-run test of the report; "
            "beside a non-rejection, the smallest A12 those runs could have detected with power 0.8; every run's "
            "values in `per-run.csv`)", "",
            *[f"- {render(c, family)}" for c in landscape.per_run], ""]


def _mark(landscape: LandscapeNetworks, name: str, metric: str, interval: bool, family: HolmFamily | None) -> str:
    """``*shown*`` when the interval excludes 0, unless the metric is a maximum the per-run test does not back."""
    if metric not in MAXIMA:
        return " *shown*" if interval else ""
    test = next((c for c in landscape.per_run if c.names[0] == name and c.label.endswith(f": {MAXIMA[metric]}")), None)
    backed = test is not None and (family.is_rejected(test.label) if family is not None else test.rejected)
    if interval and backed:
        return " *shown*"
    return " (interval excludes 0; the per-run test does not reject: not shown)" if interval else ""


def run_table(landscape: LandscapeNetworks, precision: int) -> list[list[Any]]:
    """The per-run values behind every per-run test of one landscape, one row a run and space."""
    name = "single start" if landscape.starts == 1 else f"{landscape.starts} starts"
    return [[name, label, *(row[c] for c in RUN_COLUMNS[2:])]
            for label, r in zip(landscape.labels, landscape.study.spaces, strict=True)
            for row in run_rows(r.sample, precision)]


def _saturated(record: dict[str, Any]) -> bool:
    """Every space has as many funnels as runs: no two runs met, so the count cannot differ."""
    return all(r["metrics"]["funnels"]["value"] >= r["metrics"]["runs"]["value"] for r in record["spaces"].values())


def _lon_section(landscape: LandscapeNetworks, s: NetworkSettings,
                 family: HolmFamily | None = None) -> tuple[list[str], dict[str, Any]]:
    k, labels, results = landscape.starts, list(landscape.labels), landscape.study.spaces
    nodes = f"nodes at {s.precision} decimals" if s.identity == "rounded" else \
        (f"nodes by basin (optima at {s.precision} decimals joined when the segment between them dips at most "
         f"{s.basin.tolerance:g} of the lower one's fitness, each tested against its {s.basin.neighbours} nearest, "
         f"{s.basin.points} points a segment)")
    lines = [f"## {'Single start' if k == 1 else f'Smoothed over {k} starts'}: local optima networks", "",
             f"{s.lon.runs} runs a space, {s.lon.budget} evaluations each; {nodes}"
             + ("" if s.fitness_precision is None else f", fitness at {s.fitness_precision}")
             + f"; the value over all runs [95 % bootstrap interval over runs, {s.resamples} resamples].", "",
             "| metric | " + " | ".join(labels) + " |", "|---" * (len(labels) + 1) + "|"]
    for name in SHOWN:
        lines.append(f"| {name} | " + " | ".join(_cell(r.metrics[name]) for r in results) + " |")
    lines.append("| evaluations | " + " | ".join(str(r.evaluations) for r in results) + " |")
    lines += [""] + [f"![{label}]({file_tag(r.space, s.identity)}-cmlon.png)"
                     for label, r in zip(labels, results, strict=True)] + [""]
    differences = landscape.differences
    lines += ["**Control-only minus full** (95 % bootstrap interval over runs; *shown* when it excludes 0; for "
              + ", ".join(f"{m} (a maximum over runs)" for m in MAXIMA) + " only when the per-run test of "
              + ", ".join(MAXIMA.values()) + " rejects after Holm too)", "",
              "| metric | " + " | ".join(labels[1:]) + " |", "|---" * len(labels) + "|"]
    for metric in SHOWN:
        cells = []
        for name in labels[1:]:
            d = differences[name][metric]
            ci = "" if d["low"] is None else f" [{d['low']:.3g}, {d['high']:.3g}]"
            cells.append(f"{d['difference']:.3g}{ci}{_mark(landscape, name, metric, d['shown'], family)}")
        lines.append(f"| {metric} | " + " | ".join(cells) + " |")
    lines += ["", "**Precision sensitivity** (optima / funnels / local funnels / global funnel proportion)", "",
              "| decimals | " + " | ".join(labels) + " |", "|---" * (len(labels) + 1) + "|"]
    for i, p in enumerate(sorted({s.precision, *s.precisions})):
        cells = [f"{r.sensitivity[i]['optima']} / {r.sensitivity[i]['funnels']} / {r.sensitivity[i]['local_funnels']}"
                 f" / {r.sensitivity[i]['global_funnel_proportion']:.2f}" for r in results]
        lines.append(f"| {p} | " + " | ".join(cells) + " |")
    record = {"spaces": {label: r.to_dict() for label, r in zip(labels, results, strict=True)},
              "differences": differences}
    if landscape.per_run:
        record["per_run"] = [c.to_dict() for c in landscape.per_run]
    return [*lines, "", *_per_run_lines(landscape, family)], record


def _reading(records: dict[int, dict[str, Any]], stn: dict[str, Any] | None,
             family: HolmFamily | None = None, loci: int = 0) -> list[str]:
    """The claim read off the intervals: each metric of ``CLAIM`` against the sign the claim predicts.

    The claim predicts more funnels and local funnels and a smaller global funnel with the body
    frozen, so a control-only-minus-full difference shown with that sign is evidence for it, one
    shown with the other sign evidence against, and intervals that all include 0 no evidence.
    Funnels are read against runs: when a space has about as many funnels as runs, its runs never
    met, and its funnel count says more about the sample than about the landscape.
    """
    lines = ["## What it shows about the paper's claim", "",
             "The claim predicts, with the body frozen, more funnels and local funnels and a smaller global funnel "
             "proportion than with it free.", ""]
    rejected = set() if family is None else {label for label in family.labels if family.is_rejected(label)}
    for k, record in records.items():
        landscape = "Single start" if k == 1 else f"Smoothed over {k} starts"
        counts = [f"{space} {r['metrics']['funnels']['value']} funnels from {r['metrics']['runs']['value']} runs "
                  f"({r['metrics']['optima']['value']} optima, global funnel proportion "
                  f"{r['metrics']['global_funnel_proportion']['value']:.2f})" for space, r in record["spaces"].items()]
        lines.append(f"- {landscape}: " + "; ".join(counts) + ".")
        for space, diff in record["differences"].items():
            parts, verdicts = [], set()
            for m in CLAIM:
                d = diff[m]
                ci = "" if d["low"] is None else f" [{d['low']:.3g}, {d['high']:.3g}]"
                parts.append(f"{m} {d['difference']:+.3g}{ci}")
                if d["shown"]:
                    predicted = d["difference"] < 0 if m == "global_funnel_proportion" else d["difference"] > 0
                    verdicts.add("for" if predicted else "against")
            verdict = ("no evidence either way (every 95 % interval includes 0)" if not verdicts else
                       "mixed: some intervals for the claim, some against" if len(verdicts) == 2 else
                       f"evidence {verdicts.pop()} the claim")
            lines.append(f"  - {space} minus full: " + "; ".join(parts) + f": {verdict}.")
        if _saturated(record):
            lines.append("  - The funnel count is saturated: in every space each run ends in a funnel of its own "
                         "(funnels = runs), so it cannot differ between the spaces at this budget and identity, and "
                         "its interval [0, 0] is no measurement of the claim. The run-against-run tests compare what "
                         "can differ.")
        for c in record.get("per_run", []):
            shown = c["label"] in rejected
            lines.append(f"  - {c['label']}: medians {c['medians'][0]:.3g} against {c['medians'][1]:.3g}, "
                         f"A12 = {c['a12']['estimate']:.2f} "
                         f"[{c['a12']['low']:.2f}, {c['a12']['high']:.2f}], "
                         + ("rejected after Holm" if shown else "not rejected after Holm") + ".")
    if stn is not None:
        merged = stn["networks"].get("merged")
        if merged is not None:
            sets = [n for n in stn["networks"] if n != "merged"]
            reach = [n for n in sets if stn["networks"][n]["best_nodes"]]
            shared = "; ".join(f"{row['partition']}: {(row.get('merged') or {}).get('shared_nodes', 0)} of "
                               f"{(row.get('merged') or {}).get('nodes', 0)}" for row in stn["sensitivity"])
            lines.append(f"- STNs ({stn['partition']}): the run sets share {merged['shared_nodes']} of "
                         f"{merged['nodes']} locations (over the partitions: {shared}); the pooled best "
                         f"({merged['best']:.3g}) is reached by {', '.join(reach) if reach else 'no run set'}."
                         + (f" In {loci} dimensions that overlap is uninformative (the STN section says why)."
                            if loci > LARGE else ""))
    return [*lines, ""]



def uninformative(loci: int, precision_text: str = "") -> str:
    """Why, in many dimensions, runs sharing no STN location says nothing about the landscape."""
    return (f"In {loci} dimensions two runs share a location only where they agree on every one of {loci} loci at the "
            f"partition's resolution{precision_text}: runs from different random starts almost never do, on any "
            "landscape, so the shared locations (0 or not) are uninformative about funnels or bypasses here.")


def _stn_section(study: StnStudy, loci: int = 0) -> list[str]:
    stn = study.to_dict()
    nets = stn["networks"]
    names = ["nodes", "edges", "best_nodes", "end_nodes", "components", "best_strength", "mean_path_length",
             "mean_weighted_path_length", "paths", "shared_nodes", "shared_share", "best"]
    lines = [f"## Search trajectory networks of {stn['runs']} stored runs ({stn['partition']})", "",
             "| metric | " + " | ".join(nets) + " |", "|---" * (len(nets) + 1) + "|"]
    lines += [f"| {m} | " + " | ".join("n/a" if nets[n][m] is None else f"{nets[n][m]:.3g}" for n in nets) + " |"
              for m in names]
    lines += ["", "![STN](stn.png)", "", "**Partition sensitivity** (nodes / shared nodes of the merged STN)", "",
              "| partition | nodes | shared |", "|---|---|---|"]
    for row in stn["sensitivity"]:
        merged = row.get("merged") or next(v for key, v in row.items() if key != "partition")
        lines.append(f"| {row['partition']} | {merged['nodes']} | {merged['shared_nodes']} |")
    if loci > LARGE:
        lines += ["", uninformative(loci)]
    return [*lines, ""]


def _cost(records: dict[int, dict[str, Any]]) -> list[str]:
    lines = ["## Cost", "", "| landscape | space | evaluations | candidates | simulations | minutes |",
             "|---|---|---|---|---|---|"]
    for k, record in records.items():
        for space, r in record["spaces"].items():
            lines.append(f"| {k} start{'s' if k > 1 else ''} | {space} | {r['evaluations']} | {r['candidates']} | "
                         f"{r['candidates'] * k} | {r['minutes']:.1f} |")
            if r["basins"] is not None:
                b = r["basins"]
                lines.append(f"| {k} start{'s' if k > 1 else ''} | {space}: basins | {b['evaluations']} | "
                             f"{b['evaluations']} | {b['simulated'] * k} | {b['minutes']:.1f} |")
    spaces = [r for record in records.values() for r in record["spaces"].values()]
    extra = [(k, r["basins"]) for k, rec in records.items() for r in rec["spaces"].values() if r["basins"]]
    points = sum(b["evaluations"] for _, b in extra)
    simulations = sum(r["candidates"] * k for k, rec in records.items() for r in rec["spaces"].values()) + \
        sum(b["simulated"] * k for k, b in extra)
    minutes = sum(r["minutes"] for r in spaces) + sum(b["minutes"] for _, b in extra)
    return [*lines, f"| all | | {sum(r['evaluations'] for r in spaces) + points} | "
            f"{sum(r['candidates'] for r in spaces) + points} | {simulations} | {minutes:.1f} |", "",
            "Evaluations are the budget spent; candidates, all that were evaluated (a climb evaluates --batch at "
            "once and drops those after the first improvement); simulations, every start of every candidate, "
            "cached or not (for the basins, of the segment points the cache lacked); minutes, the sampling's wall "
            "time.", ""]


def write_network_report(report: NetworkReport, out: str | Path, *, command: str) -> Path:
    """Writes the report of ``report`` into ``out`` (see the module docstring); returns the README's path.

    ``command`` is the command line that made it, quoted at the README's top.
    """
    s = report.settings
    folder = ReportFolder(out)
    lines = ["# Local optima networks (body free against frozen) and search trajectory networks", "",
             "Generated by:", "", "```sh", command, "```", "",
             f"Problem: {report.problem}. LON sampling: iterated local search, climbs by {_move(s.lon.climb)} "
             f"ending after {s.lon.patience} failed tries, kicks by {_move(s.lon.kick)}, accepting equal or "
             f"better; seed {s.lon.seed}.", ""]
    if report.physics is not None:  # the physics its LONs were sampled under (the STN stores' own
        lines += [f"Physics: {report.physics}.", ""]  # are in their run records)
    if report.body is not None:
        body = next(label for label in next(iter(report.landscapes.values())).labels if "body of" in label)
        lines += [f"The {body.removeprefix('control (').removesuffix(')')}: {report.body}.", ""]
    summary: dict[str, Any] = {"problem": report.problem, "settings": {**asdict(s), "lon": {
        "runs": s.lon.runs, "budget": s.lon.budget, "climb": _move(s.lon.climb), "kick": _move(s.lon.kick),
        "patience": s.lon.patience, "seed": s.lon.seed}}, "landscapes": {}}
    records: dict[int, dict[str, Any]] = {}
    runs: list[list[Any]] = []
    for k, landscape in report.landscapes.items():
        write_lon_study(landscape.study, folder)
        more, records[k] = _lon_section(landscape, s, report.family)
        lines += more
        summary["landscapes"][str(k)] = records[k]
        runs += run_table(landscape, s.precision)
    folder.write_csv("per-run.csv", RUN_COLUMNS, runs)
    if report.body is not None:
        summary["body"] = report.body
    if report.stn is not None:
        write_stn_files(report.stn, folder)
        lines += _stn_section(report.stn, report.loci)
        summary["stn"] = report.stn.to_dict()
    lines += _reading(records, summary.get("stn"), report.family, report.loci)
    if report.family is not None:
        summary["holm"] = report.family.to_dict()
    lines += _cost(records)
    folder.write_json("summary.json", summary)
    return folder.write_readme(lines)
