"""``landscape bypass-power --suite NAME``: every case of a suite, a power curve a folder, resumable, then collected."""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from analyses.bypass.power_study import PowerResult, PowerSettings
from analyses.bypass.power_suite import PowerSuite, SuiteCase, SuiteSettings, settings_differ
from analyses.cli.args import print_json, progress
from analyses.cli.settings import print_plan, settings_of
from analyses.output.staging import staged_folder
from landscape.errors import InputError

_SET_BY_SUITE = (("--family", "family"), ("--kinds", "kinds"), ("--starts", "starts"),
                 ("--measure-starts", "measure_starts"))
"""Flags a suite sets case by case, refused rather than ignored beside ``--suite``."""


def held_curves(suite: PowerSuite, out: Path) -> dict[str, dict[str, Any]]:
    """The cases already written under ``out`` (their ``power.json``), each checked against its settings.

    Raises:
        InputError: A case's folder that holds no curve, a curve that is not JSON, or one made
            with other settings (it is never replaced: the suite would mix two settings).
    """
    held = {}
    for case, study in suite.studies:
        folder = out / case.name
        if not folder.exists():
            continue
        path = folder / "power.json"
        if not path.is_file():
            raise InputError(f"{folder} exists and holds no power.json: it is no case of this suite; "
                             "pass another --out, or move that folder away")
        try:
            curve = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError):
            raise InputError(f"{path} is not JSON; pass another --out, or move that folder away") from None
        differ = settings_differ(curve, study.settings)
        if differ is not None:
            raise InputError(f"{folder} holds case {case.name} under other settings ({differ}); pass the flags "
                             "it was run with, or another --out")
        held[case.name] = curve
    return held


def check_collected(out: Path, folders: list[str]) -> None:
    """Refuses an ``out/collected`` that this suite did not write (its ``cases.json`` from other folders).

    A collection this suite wrote is derived from its cases and is written again whole; any other
    is someone's data and is never replaced.

    Raises:
        InputError: Naming the folder and what to do.
    """
    collected = out / "collected"
    if not collected.exists():
        return
    try:
        made = json.loads((collected / "cases.json").read_text()).get("from")
    except (OSError, json.JSONDecodeError, UnicodeDecodeError, AttributeError):
        made = None
    if made != folders:
        raise InputError(f"{collected} exists and is not this suite's collection (its cases.json is from other "
                         "folders); pass another --out, or move that folder away")


def run_suite(args: argparse.Namespace, *, most: int, check_scale: Callable[[PowerSettings], int]) -> int:
    """Settings, the cases held, the plan of the rest, each case run and written, the collection, the table.

    ``most`` is the most evaluations a suite may ask for in all, and ``check_scale`` what one curve
    is checked by (``bypass-power``'s own: each case is one of its curves).
    """
    from analyses.bypass.power_cases import cases_table, curve_points, write_cases
    from analyses.bypass.power_study import write_power, write_power_figure

    given = [flag for flag, name in _SET_BY_SUITE if getattr(args, name, None) is not None]
    if given:
        raise InputError(f"--suite sets each case's {', '.join(given)}: drop {'it' if len(given) == 1 else 'them'}, "
                         "or run one curve without --suite")
    if args.out is None:
        raise InputError("--suite writes a folder a case (so that a killed suite resumes): pass --out DIR")
    suite = PowerSuite(settings_of(SuiteSettings, args))
    for _, study in suite.studies:
        check_scale(study.settings)  # a seed past the largest, as for one curve
    nominal = sum(study.settings.nominal for _, study in suite.studies)
    if nominal > most:
        raise InputError(f"--suite {suite.settings.suite} at these --seeds and --budgets is up to {nominal:,} "
                         f"evaluations, above the {most:,} allowed; pass fewer --seeds or smaller --budgets")
    out = Path(args.out)
    held = held_curves(suite, out)
    cases = suite.settings.cases
    folders = [str(out / c.name) for c in cases]
    check_collected(out, folders)
    names = ", ".join(c.name for c in cases)
    print(f"landscape bypass-power: suite {suite.settings.suite}: {len(cases)} cases ({names}); {len(held)} held in "
          f"{out} (read, not run)", file=sys.stderr)
    print_plan(suite.plan(skip=tuple(held)))
    if args.dry_run:
        return 0

    def write(case: SuiteCase, result: PowerResult) -> None:
        with staged_folder(out / case.name) as folder:
            write_power(result, folder)

    todo = sum(study.settings.detections for case, study in suite.studies if case.name not in held)
    with progress(todo, "bypass-power suite", "detection") as bar:
        result = suite.run(held=lambda case: held.get(case.name), done=write, progress=lambda _: bar.update(1))
    for name, curve in held.items():  # derived, like the collection: drawn by today's code from the case's numbers
        write_power_figure(curve_points(curve), out / name / "power.png")
    collected = result.cases(tuple(folders))
    with staged_folder(out / ".collected-new") as folder:  # then in place of the old, whole: no stale figure kept
        write_cases(collected, folder)
    if (out / "collected").exists():
        shutil.rmtree(out / "collected")  # this suite's own (checked above), derived from the cases kept beside it
    os.replace(out / ".collected-new", out / "collected")
    if args.json:
        print_json(list(collected.rows))
        return 0
    print(cases_table(collected))
    print(f"suite written to {out} ({len(result.searched)} cases run, {result.minutes:.1f} min; collected in "
          f"{out / 'collected'})")
    return 0
