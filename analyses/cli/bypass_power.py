"""``landscape bypass-power``: the bypass detectors' power curves on the bypass family, from one command."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from analyses.cli.args import check_output, int_list, non_negative, progress
from analyses.cli.bounds import MAX_SEED, count
from landscape.errors import InputError

_budgets = int_list("evaluations a detection", 1, "2000,5000,10000,20000")

MAX_SEEDS = 1000
"""The most seeds of a power curve: at 1000 a rate's 95 % interval is within 3 points; more costs hours for nothing."""

MAX_EVALUATIONS = 1_000_000_000
"""The most evaluations one ``bypass-power`` may ask for in all (seeds x kinds x detectors x budgets)."""


def check_scale(args: argparse.Namespace) -> int:
    """The evaluations the flags ask for, refused above :data:`MAX_EVALUATIONS` before any trial.

    Raises:
        InputError: Stating the evaluations and the bound.
    """
    if args.first_seed + args.seeds - 1 > MAX_SEED:
        raise InputError(f"--first-seed {args.first_seed} with --seeds {args.seeds} runs past the largest seed, "
                         "2**63 - 1; pass a smaller --first-seed")
    total = len(args.detector) * len(args.kinds) * args.seeds * sum(args.budgets)
    if total > MAX_EVALUATIONS:
        raise InputError(f"--seeds {args.seeds} x {len(args.kinds)} kinds x {len(args.detector)} detectors at "
                         f"--budgets {','.join(map(str, args.budgets))} is up to {total:,} evaluations, above the "
                         f"{MAX_EVALUATIONS:,} allowed; pass fewer --seeds or smaller --budgets")
    return total


def _family(value: str) -> dict[str, Any]:
    """``KEY=VALUE,...``: the family's sizes and shape (JSON values)."""
    out: dict[str, Any] = {}
    for item in filter(None, value.split(",")):
        key, sep, text = item.partition("=")
        if not sep or not key:
            raise argparse.ArgumentTypeError(f"{item!r} in {value!r}: expected KEY=VALUE, e.g. "
                                             "n_control=60,n_morphology=3")
        try:
            out[key] = json.loads(text)
        except json.JSONDecodeError:
            out[key] = text
    return out


def _names(what: str, known: tuple[str, ...]) -> Any:
    def parse(value: str) -> tuple[str, ...]:
        names = tuple(dict.fromkeys(v.strip() for v in value.split(",") if v.strip()))
        bad = [n for n in names if n not in known]
        if not names or bad:
            raise argparse.ArgumentTypeError(f"{value!r}: expected {what} among {', '.join(known)}, comma-separated")
        return names

    return parse


def _rate(rate: float | None, interval: tuple[float, float] | None) -> str:
    if rate is None or interval is None:
        return "not tried".ljust(18)
    return f"{rate:5.2f} [{interval[0]:.2f}, {interval[1]:.2f}]"


def run(args: argparse.Namespace) -> int:
    """Runs every detector at every budget on every member of every seed; prints and writes the curve."""
    import matplotlib.pyplot as plt

    from analyses.bypass.figure import plot_power
    from analyses.bypass.power import DETECTORS, family_problem, path_budget, power_curve
    from analyses.output.figures import save_figure
    from analyses.output.report_folder import ReportFolder

    if args.out is not None:
        check_output(args.out, directory=True)
    if args.collect:
        return _collect(args)
    check_scale(args)
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    first = family_problem(args.family, args.kinds[0], seeds[0])  # a bad family is refused before any trial
    for k in (args.starts, args.measure_starts):
        if k is not None:
            first.with_starts(k)
    for d in args.detector:
        for b in args.budgets:
            path_budget(b, DETECTORS[d])
    total = len(args.detector) * len(args.budgets) * len(seeds) * len(args.kinds)
    started = time.perf_counter()
    with progress(total, "bypass-power", "detection") as bar:
        curve = power_curve(args.family, seeds=seeds, budgets=args.budgets, detectors=args.detector,
                            kinds=args.kinds, progress=lambda _: bar.update(1), starts=args.starts,
                            measure_starts=args.measure_starts)
    minutes = (time.perf_counter() - started) / 60
    data = curve.to_dict() | {"minutes": minutes, "evaluations": sum(t.evaluations for t in curve.trials),
                              "seeds": seeds, "budgets": list(args.budgets), "kinds": list(args.kinds)}
    if args.out is not None:
        folder = ReportFolder(args.out)
        folder.write_json("power.json", data)
        cols = ["detector", "budget", "seeds", "detection", "detection_low", "detection_high", "false_bypass",
                "false_low", "false_high", *[f"right_{k}" for k in args.kinds], "mean_evaluations",
                "max_evaluations"]
        folder.write_csv("power.csv", cols, [[p.detector, p.budget, p.seeds, p.detection,
                                               *(p.detection_interval or (None, None)), p.false_bypass,
                                               *(p.false_interval or (None, None)),
                                               *[p.right.get(k) for k in args.kinds], p.mean_evaluations,
                                               p.max_evaluations] for p in curve.points])
        folder.write_csv("trials.csv", ["detector", "budget", "kind", "seed", "verdict", "right", "evaluations",
                                        "relative", "low", "high"],
                         [[t.detector, t.budget, t.kind, t.seed, t.verdict, t.right, t.evaluations, t.relative,
                           t.low, t.high] for t in curve.trials])
        fig, ax = plt.subplots(figsize=(7, 4.5))
        plot_power(curve.points, ax)
        fig.tight_layout()
        save_figure(fig, folder.file("power.png"))
    if args.json:
        print(json.dumps({k: v for k, v in data.items() if k != "trials"}, indent=2, allow_nan=False))
        return 0
    print(f"bypass family {args.family or '(defaults)'}: {len(seeds)} seeds x {', '.join(args.kinds)}; "
          f"{data['evaluations']:,} evaluations, {minutes:.1f} min")
    print("detector  budget  detection [95 % CI]    false bypass [95 % CI]  mean evals  max evals")
    for p in curve.points:
        print(f"{p.detector:8s} {p.budget:7d}  {_rate(p.detection, p.detection_interval)}      "
              f"{_rate(p.false_bypass, p.false_interval)}   {p.mean_evaluations:9.0f}  {p.max_evaluations:9d}")
    for d in args.detector:
        v = curve.validated_budget(d)
        print(f"{d}: " + (f"validated from {v:,} evaluations a detection" if v is not None else
                          "reaches the targets at no budget tried"))
    return 0


def _collect(args: argparse.Namespace) -> int:
    """The cases of earlier runs (their power.json) in one table and one figure, no trial run."""
    import matplotlib.pyplot as plt

    from analyses.bypass.figure import plot_cases, plot_power
    from analyses.bypass.power import case_rows, curve_points, family_label, pool_curves
    from analyses.output.figures import save_figure
    from analyses.output.report_folder import ReportFolder

    curves = []
    for folder in args.collect:
        path = Path(folder) / "power.json"
        if not path.is_file():
            raise InputError(f"--collect {folder}: no power.json there; give folders that bypass-power --out wrote")
        try:
            curves.append(json.loads(path.read_text()))
        except json.JSONDecodeError:
            raise InputError(f"--collect {folder}: its power.json is not JSON") from None
    curves = pool_curves(curves)
    rows = case_rows(curves)
    if args.out is not None:
        out = ReportFolder(args.out)
        cols = ["case", "kind", "detector", "budget", "n", "rate", "low", "high", "mean_evaluations",
                "max_evaluations"]
        out.write_csv("cases.csv", cols, [[r[c] for c in cols] for r in rows])
        out.write_json("cases.json", {"rows": rows, "from": [str(f) for f in args.collect]})
        drawn = largest_budgets(rows)
        n_left = len({r["case"] for r in drawn if r["kind"] == "ridge"})
        n_right = len({(r["case"], r["kind"]) for r in drawn if r["kind"] != "ridge"})
        fig, (left, right) = plt.subplots(1, 2, figsize=(13, 1.2 + 0.55 * max(n_left, n_right, 2)),
                                          layout="constrained")
        plot_cases(drawn, left, right)
        budgets = sorted({r["budget"] for r in drawn})
        fig.suptitle("bypass detectors on the widened family, each case at its largest budget ("
                     + ", ".join(f"{b:,}" for b in budgets) + " evaluations a detection): detection (target 90 %) "
                     "and false bypass (limit 5 %)", fontsize=10)
        save_figure(fig, out.file("cases.png"))
        curved = [c for c in curves if len({t["budget"] for t in c["trials"]}) > 1]
        if curved:  # the cases measured at several budgets: their power curves, one panel each
            fig, axes = plt.subplots(1, len(curved), figsize=(7 * len(curved), 4.8), layout="constrained",
                                     squeeze=False)
            for ax, curve in zip(axes[0], curved, strict=True):
                plot_power(curve_points(curve), ax)
                ax.set_title(f"{family_label(curve['family'])}: {ax.get_title()}", fontsize=10)
            save_figure(fig, out.file("curves.png"))
    if args.json:
        print(json.dumps(rows, indent=2, allow_nan=False))
        return 0
    print("case                                      kind     detector  budget   rate [95 % CI]      mean (max) evals")
    for r in rows:
        what = "right" if r["kind"] == "ridge" else "false"
        print(f"{r['case'][:40]:40s}  {r['kind']:7s}  {r['detector']:8s} {r['budget']:7d}  {what} "
              f"{round(r['rate'] * r['n']):2d}/{r['n']:<2d} {r['rate']:.2f} [{r['low']:.2f}, {r['high']:.2f}]  "
              f"{r['mean_evaluations']:8.0f} ({r['max_evaluations']})")
    return 0


def largest_budgets(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Each case, kind and detector's rows at its largest budget: one bar each in the figure (the table has all)."""
    top: dict[tuple[str, str, str], int] = {}
    for r in rows:
        key = (r["case"], r["kind"], r["detector"])
        top[key] = max(top.get(key, 0), r["budget"])
    return [r for r in rows if r["budget"] == top[r["case"], r["kind"], r["detector"]]]


def add_command(sub: Any) -> None:
    """Registers ``landscape bypass-power``."""
    from analyses.bypass.power import DEFAULT_KINDS, DETECTORS
    from landscape.synthetic import KINDS

    p = sub.add_parser("bypass-power", help="the bypass detectors' power curves on synthetic bypass landscapes",
                       description="For each seed of the bypass family (60+ loci, peaks apart on every control "
                                   "locus), its three landscapes (a ridge through the body, a ridge through the "
                                   "controller, none) are put to each detector at each budget: the detection rate "
                                   "(right verdicts on the bypass) and the false-bypass rate (bypass on the other "
                                   "two), with Clopper-Pearson intervals, against the evaluations a detection took.")
    p.add_argument("--family", type=_family, default={}, metavar="KEY=VALUE,...",
                   help="sizes and shape of the family (default n_control=60,n_morphology=3 and the shape's defaults)")
    p.add_argument("--seeds", type=count("seeds", MAX_SEEDS), default=20,
                   help=f"seeds of the family (default 20, at most {MAX_SEEDS:,})")
    p.add_argument("--first-seed", type=non_negative, default=0, help="the first seed (default 0)")
    p.add_argument("--budgets", type=_budgets, default=(2000, 5000, 10000, 20000), metavar="EVALS,...",
                   help="evaluations a detection, both spaces and every replicate (default 2000,5000,10000,20000)")
    p.add_argument("--detector", type=_names("detectors", tuple(DETECTORS)), default=("old", "new"),
                   metavar="NAME,...", help="old (issue 13's random steps, median rule), new (the body's curve, best "
                   "replicate), follow (issue 29's: the controller corrected, the guard, a noise margin); default "
                   "old,new")
    p.add_argument("--kinds", type=_names("kinds", KINDS), default=DEFAULT_KINDS, metavar="KIND,...",
                   help="landscapes of each seed: ridge, control, none, split (default ridge,control,none)")
    p.add_argument("--starts", type=count("starts", 1000), metavar="K", help="search on the family smoothed "
                   "over K starts (its white noise the lower median of K deviates)")
    p.add_argument("--measure-starts", type=count("starts", 1000), metavar="K", help="profile the paths found on "
                   "the family smoothed over K starts (the chaotic twin's smoothed landscape)")
    p.add_argument("--out", metavar="DIR", help="write power.json, power.csv, trials.csv and power.png into DIR")
    p.add_argument("--collect", nargs="+", metavar="DIR", help="run nothing: put the power.json of earlier runs "
                   "(pooled by family: a curve may be run in pieces) into one table, and with --out into cases.csv, "
                   "cases.png (each case at its largest budget) and curves.png (the cases of several budgets)")
    p.add_argument("--json", action="store_true", help="print JSON (without the trials)")
    p.set_defaults(func=run)

