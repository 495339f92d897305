"""Earlier power curves in one table: their ``power.json`` pooled by family, a row a case, kind, detector and budget.

``landscape bypass-power --collect`` runs no trial; it reads what earlier runs wrote (a long curve
may be run in pieces), pools them (:func:`pool_curves`), gives each case the rate that matters
(:func:`case_rows`), and draws each case at its largest budget and the curves of several budgets.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from analyses.bypass.power import PowerPoint, Trial, rate_interval, summarise
from landscape.errors import InputError
from landscape.synthetic import KINDS, BypassVerdict


def family_label(family: dict[str, Any]) -> str:
    """The family's arguments as a command line gives them (``defaults`` for none)."""
    return ",".join(f"{k}={v}" for k, v in family.items()) or "defaults"


def case_rows(curves: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per family, kind, detector and budget of some power curves (``power.json`` contents): the rate that matters.

    On the bypass kind it is the detection rate (right verdicts); on a twin the false-bypass rate.
    Each row has its 95 % Clopper-Pearson interval, the seeds, and the evaluations a detection
    (mean and most).

    Raises:
        InputError: For a curve without trials.
    """
    rows = []
    for curve in curves:
        trials = curve.get("trials")
        if not trials:
            raise InputError("a power curve without trials: give the power.json that bypass-power --out wrote")
        case = family_label(curve["family"])
        for key in sorted({(t["kind"], t["detector"], t["budget"]) for t in trials}, key=lambda k: (KINDS.index(k[0]),
                                                                                                     k[1], k[2])):
            mine = [t for t in trials if (t["kind"], t["detector"], t["budget"]) == key]
            hits = sum(t["right"] if key[0] == "ridge" else t["verdict"] == BypassVerdict.BYPASS for t in mine)
            rate, ci = rate_interval(hits, len(mine))
            assert rate is not None and ci is not None
            rows.append({"case": case, "kind": key[0], "detector": key[1], "budget": key[2], "n": len(mine),
                         "rate": rate, "low": ci[0], "high": ci[1],
                         "mean_evaluations": float(np.mean([t["evaluations"] for t in mine])),
                         "max_evaluations": int(max(t["evaluations"] for t in mine))})
    return rows


def pool_curves(curves: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Power curves (``power.json`` contents) of one family pooled: one curve a family, its trials together.

    A long curve may be run in pieces (detectors, budgets or seeds in separate commands); pooled,
    each detector, budget, kind and seed counts once (the first curve's trial where two hold it:
    the same seed and settings give the same bits). Curves keep their first appearance's order.

    Raises:
        InputError: For a curve without trials.
    """
    pooled: dict[str, dict[str, Any]] = {}
    for curve in curves:
        trials = curve.get("trials")
        if not trials:
            raise InputError("a power curve without trials: give the power.json that bypass-power --out wrote")
        case = family_label(curve["family"])
        into = pooled.setdefault(case, {"family": curve["family"], "trials": [], "seen": set()})
        for t in trials:
            key = (t["detector"], t["budget"], t["kind"], t["seed"])
            if key not in into["seen"]:
                into["seen"].add(key)
                into["trials"].append(t)
    return [{"family": c["family"], "trials": c["trials"]} for c in pooled.values()]


def curve_points(curve: dict[str, Any]) -> list[PowerPoint]:
    """The power points of a curve read back from JSON (``power.json`` or :func:`pool_curves`)."""
    return summarise([Trial(**t) for t in curve["trials"]])


def largest_budgets(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Each case, kind and detector's rows at its largest budget: one bar each in the figure (the table has all)."""
    top: dict[tuple[str, str, str], int] = {}
    for r in rows:
        key = (r["case"], r["kind"], r["detector"])
        top[key] = max(top.get(key, 0), r["budget"])
    return [r for r in rows if r["budget"] == top[r["case"], r["kind"], r["detector"]]]


@dataclass(frozen=True)
class Cases:
    """Earlier power curves, pooled, and their rows.

    Attributes:
        folders: The folders read (each holds the ``power.json`` that ``bypass-power --out`` wrote).
        curves: The curves pooled by family (:func:`pool_curves`).
        rows: A row a case, kind, detector and budget (:func:`case_rows`).
    """

    folders: tuple[str, ...]
    curves: tuple[dict[str, Any], ...]
    rows: tuple[dict[str, Any], ...]


def read_cases(folders: Sequence[str | Path]) -> Cases:
    """The power curves of these folders, pooled, and their rows.

    Raises:
        InputError: A folder without ``power.json``, one that is not JSON, or a curve without trials.
    """
    curves = []
    for folder in folders:
        path = Path(folder) / "power.json"
        if not path.is_file():
            raise InputError(f"--collect {folder}: no power.json there; give folders that bypass-power --out wrote")
        try:
            curves.append(json.loads(path.read_text()))
        except json.JSONDecodeError:
            raise InputError(f"--collect {folder}: its power.json is not JSON") from None
    pooled = pool_curves(curves)
    return Cases(tuple(str(f) for f in folders), tuple(pooled), tuple(case_rows(pooled)))


def write_cases(cases: Cases, folder: str | Path) -> None:
    """``cases.csv``, ``cases.json``, ``cases.png`` (each case at its largest budget), ``curves.png`` (if any).

    ``curves.png`` holds the power curve of each case measured at several budgets, a panel each.
    """
    import matplotlib.pyplot as plt

    from analyses.bypass.figure import plot_cases, plot_power
    from analyses.output.figures import save_figure
    from analyses.output.report_folder import ReportFolder

    out, rows = ReportFolder(folder), list(cases.rows)
    cols = ["case", "kind", "detector", "budget", "n", "rate", "low", "high", "mean_evaluations", "max_evaluations"]
    out.write_csv("cases.csv", cols, [[r[c] for c in cols] for r in rows])
    out.write_json("cases.json", {"rows": rows, "from": list(cases.folders)})
    drawn = largest_budgets(rows)
    n_left = len({r["case"] for r in drawn if r["kind"] == "ridge"})
    n_right = len({(r["case"], r["kind"]) for r in drawn if r["kind"] != "ridge"})
    longest = max((len(f"{r['case']}: {r['kind']}") for r in drawn), default=0)  # the tick labels take this much
    width = 13 + 0.12 * max(0, longest - 35)
    fig, (left, right) = plt.subplots(1, 2, figsize=(width, 1.2 + 0.55 * max(n_left, n_right, 2)), layout="constrained")
    plot_cases(drawn, left, right)
    budgets = sorted({r["budget"] for r in drawn})
    fig.suptitle("bypass detectors on the widened family, each case at its largest budget ("
                 + ", ".join(f"{b:,}" for b in budgets) + " evaluations a detection): detection (target 90 %) "
                 "and false bypass (limit 5 %)", fontsize=10)
    save_figure(fig, out.file("cases.png"))
    curved = [c for c in cases.curves if len({t["budget"] for t in c["trials"]}) > 1]
    if curved:  # the cases measured at several budgets: their power curves, one panel each
        cols = min(4, len(curved))  # a grid: a suite's 12 curves in one row were 10,920 pixels wide
        rows = -(-len(curved) // cols)
        fig, axes = plt.subplots(rows, cols, figsize=(6 * cols, 5.2 * rows), layout="constrained", squeeze=False)
        for ax, curve in zip(axes.flat, curved, strict=False):
            plot_power(curve_points(curve), ax)
            ax.set_title(f"{family_label(curve['family'])}: {ax.get_title()}", fontsize=9)
        for ax in list(axes.flat)[len(curved):]:
            ax.set_visible(False)
        save_figure(fig, out.file("curves.png"))


def cases_table(cases: Cases) -> str:
    """A row a case, kind, detector and budget: right (or false) over tried, the rate and its interval."""
    lines = [f"{'case':40s}  kind     detector  budget   rate [95 % CI]      mean (max) evals"]
    for r in cases.rows:
        what = "right" if r["kind"] == "ridge" else "false"
        lines.append(f"{r['case'][:40]:40s}  {r['kind']:7s}  {r['detector']:8s} {r['budget']:7d}  {what} "
                     f"{round(r['rate'] * r['n']):2d}/{r['n']:<2d} {r['rate']:.2f} [{r['low']:.2f}, {r['high']:.2f}]  "
                     f"{r['mean_evaluations']:8.0f} ({r['max_evaluations']})")
    return "\n".join(lines)
