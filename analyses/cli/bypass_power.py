"""``landscape bypass-power``: the bypass detectors' power curves on the bypass family, from one command."""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.bypass.power_study import PowerSettings
from analyses.cli.args import check_output, int_list, non_negative, print_json, progress
from analyses.cli.bounds import MAX_SEED, MAX_STARTS, count
from analyses.cli.settings import add_dry_run, add_setting, default, print_plan, settings_of
from analyses.output.staging import staged_folder
from landscape.errors import InputError

S = PowerSettings
_budgets = int_list("evaluations a detection", 1, "2000,5000,10000,20000")

MAX_SEEDS = 1000
"""The most seeds of a power curve: at 1000 a rate's 95 % interval is within 3 points; more costs hours for nothing."""

MAX_EVALUATIONS = 1_000_000_000
"""The most evaluations one ``bypass-power`` may ask for in all (seeds x kinds x detectors x budgets)."""


def check_scale(settings: PowerSettings) -> int:
    """The evaluations the flags ask for, refused above :data:`MAX_EVALUATIONS` before any trial.

    Raises:
        InputError: Stating the evaluations and the bound.
    """
    s = settings
    if s.first_seed + s.seeds - 1 > MAX_SEED:
        raise InputError(f"--first-seed {s.first_seed} with --seeds {s.seeds} runs past the largest seed, "
                         "2**63 - 1; pass a smaller --first-seed")
    if s.nominal > MAX_EVALUATIONS:
        raise InputError(f"--seeds {s.seeds} x {len(s.kinds)} kinds x {len(s.detectors)} detectors at "
                         f"--budgets {','.join(map(str, s.budgets))} is up to {s.nominal:,} evaluations, above the "
                         f"{MAX_EVALUATIONS:,} allowed; pass fewer --seeds or smaller --budgets")
    return s.nominal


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


def _listed(values: tuple[Any, ...]) -> str:
    return ",".join(map(str, values))


def _names(what: str, known: tuple[str, ...]) -> Any:
    def parse(value: str) -> tuple[str, ...]:
        names = tuple(dict.fromkeys(v.strip() for v in value.split(",") if v.strip()))
        bad = [n for n in names if n not in known]
        if not names or bad:
            raise argparse.ArgumentTypeError(f"{value!r}: expected {what} among {', '.join(known)}, comma-separated")
        return names

    return parse


def run(args: argparse.Namespace) -> int:
    """Settings, the study's plan, every detector at each budget on each member of each seed, the files, the table."""
    from analyses.bypass.power_study import PowerStudy, power_table, write_power

    if args.out is not None:
        check_output(args.out, directory=True)
    if args.collect:
        given = [flag for flag, name in _STUDY_FLAGS if getattr(args, name, None) not in (None, False)]
        if given:
            raise InputError(f"--collect runs nothing, so {', '.join(given)} would set nothing: drop "
                             f"{'it' if len(given) == 1 else 'them'}, or run the curve without --collect")
        return _collect(args)
    if args.suite is not None:
        from analyses.cli.bypass_suite import run_suite

        return run_suite(args, most=MAX_EVALUATIONS, check_scale=check_scale)
    settings = settings_of(PowerSettings, args)
    check_scale(settings)
    study = PowerStudy(settings)
    print_plan(study.plan())
    if args.dry_run:
        return 0
    with progress(settings.detections, "bypass-power", "detection") as bar:
        result = study.run(progress=lambda _: bar.update(1))
    if args.out is not None:
        with staged_folder(args.out) as out:
            write_power(result, out)
    if args.json:
        print_json({k: v for k, v in result.to_dict().items() if k != "trials"})
        return 0
    print(power_table(result))
    return 0


_STUDY_FLAGS = (("--family", "family"), ("--seeds", "seeds"), ("--first-seed", "first_seed"), ("--budgets", "budgets"),
                ("--detector", "detectors"), ("--kinds", "kinds"), ("--starts", "starts"),
                ("--measure-starts", "measure_starts"), ("--suite", "suite"), ("--dry-run", "dry_run"))
"""The flags of a run of the curve, which ``--collect`` (it runs nothing) refuses rather than ignores."""


def _collect(args: argparse.Namespace) -> int:
    """The cases of earlier runs (their power.json) in one table and one figure, no trial run."""
    from analyses.bypass.power_cases import cases_table, read_cases, write_cases

    cases = read_cases(args.collect)
    if args.dry_run:
        return 0
    if args.out is not None:
        with staged_folder(args.out) as out:
            write_cases(cases, out)
    if args.json:
        print_json(list(cases.rows))
        return 0
    print(cases_table(cases))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape bypass-power``."""
    from analyses.bypass.power import DETECTORS
    from landscape.synthetic import KINDS

    p = sub.add_parser("bypass-power",
                       description="For each seed of the bypass family (60+ loci, peaks apart on every control "
                                   "locus), its three landscapes (a ridge through the body, a ridge through the "
                                   "controller, none) are put to each detector at each budget: the detection rate "
                                   "(right verdicts on the bypass) and the false-bypass rate (bypass on the other "
                                   "two), with Clopper-Pearson intervals, against the evaluations a detection took.")
    add_setting(p, "--family", S, type=_family, metavar="KEY=VALUE,...", help="sizes and shape of the family "
                "(default n_control=60,n_morphology=3 and the shape's defaults)")
    add_setting(p, "--seeds", S, type=count("seeds", MAX_SEEDS),
                help=f"seeds of the family (default {{default}}, at most {MAX_SEEDS:,})")
    add_setting(p, "--first-seed", S, type=non_negative, help="the first seed (default {default})")
    add_setting(p, "--budgets", S, type=_budgets, metavar="EVALS,...", help="evaluations a detection, both spaces "
                f"and every replicate (default {_listed(default(S, 'budgets'))})")
    add_setting(p, "--detector", S, name="detectors", type=_names("detectors", tuple(DETECTORS)), metavar="NAME,...",
                help="old (issue 13's random steps, median rule), new (the body's curve, best replicate), follow "
                f"(issue 29's: the controller corrected, the guard, a noise margin); default "
                f"{_listed(default(S, 'detectors'))}")
    add_setting(p, "--kinds", S, type=_names("kinds", KINDS), metavar="KIND,...",
                help=f"landscapes of each seed: {', '.join(KINDS)} (default {_listed(default(S, 'kinds'))})")
    add_setting(p, "--starts", S, type=count("starts", MAX_STARTS), metavar="K", help="search on the family "
                "smoothed over K starts (its white noise the lower median of K deviates)")
    add_setting(p, "--measure-starts", S, type=count("starts", MAX_STARTS), metavar="K", help="profile the paths "
                "found on the family smoothed over K starts (the chaotic twin's smoothed landscape)")
    p.add_argument("--out", metavar="DIR", help="write power.json, power.csv, trials.csv and power.png into DIR")
    p.add_argument("--collect", nargs="+", metavar="DIR", help="run nothing: put the power.json of earlier runs "
                   "(pooled by family: a curve may be run in pieces) into one table, and with --out into cases.csv, "
                   "cases.png (each case at its largest budget) and curves.png (the cases of several budgets)")
    p.add_argument("--suite", metavar="NAME", help="run every case of a suite (widened: issue 29's bends, narrow "
                   "ridge, 8 body loci and chaotic twins, each with its twins), a folder a case under --out and "
                   "their collection in --out/collected; a case already written there is read, not run, so a "
                   "killed suite resumes. --seeds, --first-seed, --budgets and --detector apply to every case "
                   "(defaults 20 seeds, 5000,10000,20000, follow); the suite sets each case's family, kinds and "
                   "starts")
    p.add_argument("--json", action="store_true", help="print JSON (without the trials)")
    add_dry_run(p)
    p.set_defaults(func=run)

