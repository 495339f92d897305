"""The network report: local optima networks, body free against frozen, and search trajectory networks.

For a problem with a body (the biped of run set 2, say), on each landscape asked for (the single
start, and the biped smoothed over K starts): LONs sampled on one budget in the full space and
in the control-only space with the body frozen at the range midpoints and, if given, at an
evolved genome's body; their metrics with bootstrap intervals over runs; the difference of each
control-only space from the full space with its interval; the metrics' sensitivity to the node
precision; a CMLON figure per space. Then the STNs of the given stores (one per run set and
merged), their sensitivity to the partition, and a figure. The README says what the intervals
allow on the paper's claim (that the body's dimensions merge funnels: fewer local funnels and a
larger global funnel in the full space), and what everything cost.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from analyses.lon.basin import BasinSettings
from analyses.lon.bootstrap import bootstrap_difference
from analyses.lon.sample import LonSettings
from analyses.lon.study import lon_study
from analyses.output.report_folder import ReportFolder
from analyses.output.settings import physics_text
from analyses.stn.study import Partition, stn_study
from analyses.walks.smoothing import smoothed
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem, Simulated
from landscape.subspace import freeze_morphology

SHOWN = ("optima", "funnels", "local_funnels", "global_funnel_proportion", "sink_strength", "neutral_share",
         "success", "sink_fitness", "best")
CLAIM = ("local_funnels", "global_funnel_proportion", "funnels")


@dataclass(frozen=True)
class NetworkSettings:
    """The budgets and choices of a network report.

    Attributes:
        lon: The LON sampling of every space (runs, budget per run, moves, seed).
        precision: Decimals of node identity of the study (the basins start from it).
        identity: ``rounded`` (genes rounded at the precision) or ``basin`` (those joined by
            barrier-free segments, :mod:`analyses.lon.basin`).
        basin: The basin identity's tolerance, neighbours and points.
        precisions: The precision sensitivity.
        fitness_precision: Decimals fitness is rounded to (None: exact).
        resamples: Bootstrap resamples of the runs.
        starts: The landscapes (1: single start; K > 1: the biped over K starts).
        stn_precision: Decimals of the STN's hypercube.
        stn_precisions: Its sensitivity, hypercubes.
        stn_grids: Its sensitivity, PCA grids.
    """

    lon: LonSettings = field(default_factory=LonSettings)
    precision: int = 2
    identity: str = "rounded"
    basin: BasinSettings = field(default_factory=BasinSettings)
    precisions: tuple[int, ...] = (0, 1, 2, 3, 4)
    fitness_precision: int | None = None
    resamples: int = 200
    starts: tuple[int, ...] = (1,)
    stn_precision: int = 1
    stn_precisions: tuple[int, ...] = (0, 1, 2)
    stn_grids: tuple[int, ...] = (10, 20)


def spaces_of(problem: Problem, body: tuple[str, np.ndarray] | None) -> dict[str, Any]:
    """Full; control with the body at the midpoints; and, given ``(label, genome)``, at that genome's body.

    Raises:
        InputError: If the problem has no morphological locus.
    """
    if problem.layout.morphology_loci.size == 0:
        raise InputError(f"{problem.name} has no morphological locus: nothing to free or freeze")
    out = {"full": problem, "control (midpoints)": freeze_morphology(problem)}
    if body is not None:
        out[f"control (body of {body[0]})"] = freeze_morphology(problem, body[1])
    return out


def _move(step: Any) -> str:
    d = step.describe()
    return f"{d['kind']}:{d.get('k', d.get('sigma', d.get('share')))}"


def _cell(m: dict[str, Any]) -> str:
    v = m["value"]
    text = f"{v:.3g}" if isinstance(v, float) else str(v)
    return text if m["low"] is None else f"{text} [{m['low']:.3g}, {m['high']:.3g}]"


def _tag(space: str, k: int) -> str:
    base = space.replace(" (", "-").replace(")", "").replace(" ", "-")
    return base if k == 1 else f"{base}-k{k}"


def _lon_section(problem: Problem, body: tuple[str, np.ndarray] | None, k: int, s: NetworkSettings,
                 folder: ReportFolder, cache: EvaluationCache, where: Where | None,
                 progress: Callable[[int], None] | None) -> tuple[list[str], dict[str, Any]]:
    base = problem if k == 1 else smoothed(problem, k)
    spaces = spaces_of(base, body)
    named = {_tag(name, k): space for name, space in spaces.items()}
    results = lon_study(named, s.lon, folder, precision=s.precision, precisions=s.precisions,
                        fitness_precision=s.fitness_precision, resamples=s.resamples, identities=(s.identity,),
                        basin=s.basin, where=where, cache=cache, progress=progress)
    labels = list(spaces)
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
    lines += [""] + [f"![{label}]({r.space}-cmlon.png)" for label, r in zip(labels, results, strict=True)] + [""]
    samples = {label: r.sample for label, r in zip(labels, results, strict=True)}
    naming = {label: r.namings[s.identity] for label, r in zip(labels, results, strict=True)}
    differences = {}
    lines += ["**Control-only minus full** (95 % bootstrap interval; *shown* when it excludes 0)", "",
              "| metric | " + " | ".join(labels[1:]) + " |", "|---" * len(labels) + "|"]
    for name in labels[1:]:
        differences[name] = bootstrap_difference(samples[name], samples["full"], naming[name],
                                                 identity_b=naming["full"], fitness_precision=s.fitness_precision,
                                                 resamples=s.resamples, seed=s.lon.seed)
    for metric in SHOWN:
        cells = []
        for name in labels[1:]:
            d = differences[name][metric]
            ci = "" if d["low"] is None else f" [{d['low']:.3g}, {d['high']:.3g}]"
            cells.append(f"{d['difference']:.3g}{ci}{' *shown*' if d['shown'] else ''}")
        lines.append(f"| {metric} | " + " | ".join(cells) + " |")
    lines += ["", "**Precision sensitivity** (optima / funnels / local funnels / global funnel proportion)", "",
              "| decimals | " + " | ".join(labels) + " |", "|---" * (len(labels) + 1) + "|"]
    for i, p in enumerate(sorted({s.precision, *s.precisions})):
        cells = [f"{r.sensitivity[i]['optima']} / {r.sensitivity[i]['funnels']} / {r.sensitivity[i]['local_funnels']}"
                 f" / {r.sensitivity[i]['global_funnel_proportion']:.2f}" for r in results]
        lines.append(f"| {p} | " + " | ".join(cells) + " |")
    record = {"spaces": {label: r.to_dict() for label, r in zip(labels, results, strict=True)},
              "differences": differences}
    return [*lines, ""], record


def _reading(records: dict[int, dict[str, Any]], stn: dict[str, Any] | None) -> list[str]:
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
    if stn is not None:
        merged = stn["networks"].get("merged")
        if merged is not None:
            sets = [n for n in stn["networks"] if n != "merged"]
            reach = [n for n in sets if stn["networks"][n]["best_nodes"]]
            shared = "; ".join(f"{row['partition']}: {(row.get('merged') or {}).get('shared_nodes', 0)} of "
                               f"{(row.get('merged') or {}).get('nodes', 0)}" for row in stn["sensitivity"])
            lines.append(f"- STNs ({stn['partition']}): the run sets share {merged['shared_nodes']} of "
                         f"{merged['nodes']} locations (over the partitions: {shared}); the pooled best "
                         f"({merged['best']:.3g}) is reached by {', '.join(reach) if reach else 'no run set'}.")
    return [*lines, ""]


def write_network_report(problem: Problem, out: str | Path, *, settings: NetworkSettings, command: str,
                         body: tuple[str, np.ndarray] | None = None, stores: Sequence[str] = (),
                         where: Where | None = None, cache: str | Path = MEMORY,
                         progress: Callable[[int], None] | None = None) -> Path:
    """Samples and writes every network of the module docstring, and the README.

    Raises:
        InputError: If the problem has no body, or a landscape K > 1 is asked of a problem other
            than the biped.
    """
    s = settings
    spaces_of(problem, body)  # refuse a problem without a body before any work
    for k in s.starts:
        if k > 1:
            smoothed(problem, k)
    folder = ReportFolder(out)
    lines = ["# Local optima networks (body free against frozen) and search trajectory networks", "",
             "Generated by:", "", "```sh", command, "```", "",
             f"Problem: {problem.name}. LON sampling: iterated local search, climbs by {_move(s.lon.climb)} "
             f"ending after {s.lon.patience} failed tries, kicks by {_move(s.lon.kick)}, accepting equal or "
             f"better; seed {s.lon.seed}.", ""]
    if isinstance(problem, Simulated):  # the physics its LONs were sampled under (the STN stores' own
        lines += [f"Physics: {physics_text(problem.physics())}.", ""]  # are in their run records)
    summary: dict[str, Any] = {"problem": problem.name, "settings": {**asdict(s), "lon": {
        "runs": s.lon.runs, "budget": s.lon.budget, "climb": _move(s.lon.climb), "kick": _move(s.lon.kick),
        "patience": s.lon.patience, "seed": s.lon.seed}}, "landscapes": {}}
    records: dict[int, dict[str, Any]] = {}
    shared = EvaluationCache(cache)
    try:
        for k in s.starts:
            more, records[k] = _lon_section(problem, body, k, s, folder, shared, where, progress)
            lines += more
            summary["landscapes"][str(k)] = records[k]
    finally:
        shared.close()
    if stores:
        stn = stn_study(stores, folder, Partition("hypercube", s.stn_precision),
                        [Partition("hypercube", p) for p in s.stn_precisions] +
                        [Partition("pca", c) for c in s.stn_grids])
        nets = stn["networks"]
        names = ["nodes", "edges", "best_nodes", "end_nodes", "components", "best_strength", "mean_path_length",
                 "mean_weighted_path_length", "paths", "shared_nodes", "shared_share", "best"]
        lines += [f"## Search trajectory networks of {stn['runs']} stored runs ({stn['partition']})", "",
                  "| metric | " + " | ".join(nets) + " |", "|---" * (len(nets) + 1) + "|"]
        lines += [f"| {m} | " + " | ".join("n/a" if nets[n][m] is None else f"{nets[n][m]:.3g}" for n in nets) + " |"
                  for m in names]
        lines += ["", "![STN](stn.png)", "", "**Partition sensitivity** (nodes / shared nodes of the merged STN)", "",
                  "| partition | nodes | shared |", "|---|---|---|"]
        for row in stn["sensitivity"]:
            merged = row.get("merged") or next(v for key, v in row.items() if key != "partition")
            lines.append(f"| {row['partition']} | {merged['nodes']} | {merged['shared_nodes']} |")
        lines.append("")
        summary["stn"] = stn
    lines += _reading(records, summary.get("stn"))
    lines += ["## Cost", "", "| landscape | space | evaluations | candidates | simulations | minutes |",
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
    lines += [f"| all | | {sum(r['evaluations'] for r in spaces) + points} | "
              f"{sum(r['candidates'] for r in spaces) + points} | {simulations} | {minutes:.1f} |", "",
              "Evaluations are the budget spent; candidates, all that were evaluated (a climb evaluates --batch at "
              "once and drops those after the first improvement); simulations, every start of every candidate, "
              "cached or not (for the basins, of the segment points the cache lacked); minutes, the sampling's wall "
              "time.", ""]
    folder.write_json("summary.json", summary)
    return folder.write_readme(lines)
