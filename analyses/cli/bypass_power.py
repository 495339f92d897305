"""``landscape bypass-power``: the bypass detectors' power curves on the bypass family, from one command."""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

from analyses.cli.args import check_output, int_list, non_negative, positive, progress

_budgets = int_list("evaluations a detection", 1, "2000,5000,10000,20000")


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
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    family_problem(args.family, args.kinds[0], seeds[0])  # a bad family is refused before any trial
    for d in args.detector:
        for b in args.budgets:
            path_budget(b, DETECTORS[d])
    total = len(args.detector) * len(args.budgets) * len(seeds) * len(args.kinds)
    started = time.perf_counter()
    with progress(total, "bypass-power", "detection") as bar:
        curve = power_curve(args.family, seeds=seeds, budgets=args.budgets, detectors=args.detector,
                            kinds=args.kinds, progress=lambda _: bar.update(1))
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


def add_command(sub: Any) -> None:
    """Registers ``landscape bypass-power``."""
    from analyses.bypass.power import DETECTORS
    from landscape.synthetic import KINDS

    p = sub.add_parser("bypass-power", help="the bypass detectors' power curves on synthetic bypass landscapes",
                       description="For each seed of the bypass family (60+ loci, peaks apart on every control "
                                   "locus), its three landscapes (a ridge through the body, a ridge through the "
                                   "controller, none) are put to each detector at each budget: the detection rate "
                                   "(right verdicts on the bypass) and the false-bypass rate (bypass on the other "
                                   "two), with Clopper-Pearson intervals, against the evaluations a detection took.")
    p.add_argument("--family", type=_family, default={}, metavar="KEY=VALUE,...",
                   help="sizes and shape of the family (default n_control=60,n_morphology=3 and the shape's defaults)")
    p.add_argument("--seeds", type=positive, default=20, help="seeds of the family (default 20)")
    p.add_argument("--first-seed", type=non_negative, default=0, help="the first seed (default 0)")
    p.add_argument("--budgets", type=_budgets, default=(2000, 5000, 10000, 20000), metavar="EVALS,...",
                   help="evaluations a detection, both spaces and every replicate (default 2000,5000,10000,20000)")
    p.add_argument("--detector", type=_names("detectors", tuple(DETECTORS)), default=tuple(DETECTORS),
                   metavar="NAME,...", help="old (issue 13's random steps, median rule), new (the body's curve, best "
                   "replicate), or both (default)")
    p.add_argument("--kinds", type=_names("kinds", KINDS), default=KINDS, metavar="KIND,...",
                   help="landscapes of each seed (default ridge,control,none)")
    p.add_argument("--out", metavar="DIR", help="write power.json, power.csv, trials.csv and power.png into DIR")
    p.add_argument("--json", action="store_true", help="print JSON (without the trials)")
    p.set_defaults(func=run)

