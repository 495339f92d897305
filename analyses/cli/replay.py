"""``landscape replay``: re-simulate a logged individual under its run's stored problem and compare.

One individual: :mod:`analyses.replay.individual` (with ``--animation``, filmed by the very
simulation whose fitness is compared); ``--all``: :func:`evolve.replay.replay_stores`.
"""

from __future__ import annotations

import argparse
import json
import os
import re
from pathlib import Path
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    check_stores,
    print_json,
    run_set,
    where_of,
    write_trajectory,
)
from analyses.cli.bounds import MAX_STEPS, check_memory, count, size_text
from analyses.cli.settings import default
from analyses.replay.individual import FilmSettings, physics_of_individual, replay_individual
from analyses.replay.stores import replay_check_dict, replay_check_text
from evolve.replay import replay_stores
from landscape.biped.animation import FORMATS, check_animation_path
from landscape.errors import InputError


def frame_size(value: str) -> tuple[int, int]:
    """``WIDTHxHEIGHT`` in pixels, e.g. ``320x240``."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", value)
    if m is None or not all(32 <= int(v) <= 4096 for v in m.groups()):
        raise argparse.ArgumentTypeError(f"{value!r} is not WIDTHxHEIGHT in pixels of 32-4096 (e.g. 320x240)")
    return int(m[1]), int(m[2])


MAX_FILM_BYTES = 500_000_000
"""The most a film's frames may hold before they are encoded (RGB, 3 bytes a pixel): 1,300 frames of 320x400."""

MAX_FRAME_MS = 655_350
"""The longest a GIF frame may last (its delay is 16 bits of hundredths of a second)."""


def check_outputs(args: argparse.Namespace) -> None:
    """The files replay writes are two different files, and neither is the store it reads.

    Raises:
        InputError: Naming the flags that give the same file.
    """
    named = [(flag, Path(v)) for flag, v in (("--animation", args.animation), ("--trajectory", args.trajectory))
             if v is not None]
    for i, (flag, path) in enumerate(named):
        for other, earlier in named[:i]:
            if path.resolve() == earlier.resolve() or (path.exists() and earlier.exists()
                                                       and os.path.samefile(path, earlier)):
                raise InputError(f"{other} and {flag} name the same file {path}; give each its own file")
        if path.exists() and os.path.exists(args.db) and os.path.samefile(path, args.db):
            raise InputError(f"{flag} {path} is the store being replayed; give another file")


def check_film(film: FilmSettings, physics: dict[str, Any]) -> None:
    """Refuses, before any simulation, a film whose frames would not fit the bounds (stated) or a GIF's delays.

    Raises:
        InputError: Stating the frames, their bytes and the bound.
    """
    (width, height), every = film.size, film.every
    step = float(physics.get("time_step", 1 / 240))
    ms = every * step * 1000
    if ms > MAX_FRAME_MS:
        most = int(MAX_FRAME_MS / 1000 / step)
        raise InputError(f"--every {every} makes each frame last {ms / 1000:,.0f} s of simulated time, above the "
                         f"{MAX_FRAME_MS / 1000:g} s a GIF frame can; pass at most --every {most:,}")
    steps = int(physics.get("max_steps", 2000))
    frames = steps // every + 2
    needed = frames * width * height * 3
    if needed > MAX_FILM_BYTES:
        most = max(1, MAX_FILM_BYTES // (width * height * 3) - 2)
        raise InputError(f"--every {every} --size {width}x{height} films up to {frames:,} frames of {steps:,} steps, "
                         f"about {size_text(needed)} of frames, above the {size_text(MAX_FILM_BYTES)} allowed; "
                         f"pass a larger --every (at least {-(-steps // most):,}) or a smaller --size")
    check_memory(f"--every {every} --size {width}x{height}", needed * 2, "pass a larger --every or a smaller --size")


def film_settings(args: argparse.Namespace) -> FilmSettings | None:
    """The film the flags ask for (``None``: none)."""
    if args.animation is None:
        return None
    size = args.size if args.size is not None else default(FilmSettings, "size")
    every = args.every if args.every is not None else default(FilmSettings, "every")
    return FilmSettings(path=args.animation, every=every, size=size)


def run(args: argparse.Namespace) -> int:
    """Re-simulates one logged individual (or all); exit 0 if each gives its logged evaluation, 1 if not."""
    if args.all:
        return run_all(args)
    if args.individual is None:
        raise InputError("name the individual to replay with --individual ID, or pass --all to replay every one")
    if len(args.db) > 1:
        raise InputError("--individual replays one individual of one store; pass one store, or --all for every one")
    args.db = args.db[0]
    if args.animation is None and (args.every is not None or args.size is not None):
        raise InputError("--every and --size set the frames of an animation; pass --animation OUT.gif too")
    if args.animation is not None:
        check_animation_path(args.animation)  # before any simulation
    check_outputs(args)
    check_stores([args.db], run_set=args.run_set)
    film = film_settings(args)
    if film is not None:
        check_film(film, physics_of_individual(args.db, args.individual, args.run_set))
    result, e = replay_individual(args.db, args.individual, run_set=args.run_set,
                                  trajectory=args.trajectory is not None, film_settings=film)
    if args.trajectory is not None:
        write_trajectory(Path(args.trajectory), e.trajectory)
    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
    else:
        print(result.text())
    return 0 if result.match else 1


def run_all(args: argparse.Namespace) -> int:
    """Re-simulates every logged individual of the stores; exit 0 if all come back to the bit."""
    for flag, value in (("--individual", args.individual), ("--animation", args.animation),
                        ("--trajectory", args.trajectory), ("--every", args.every), ("--size", args.size)):
        if value is not None:
            raise InputError(f"--all replays every individual and films or writes none; drop {flag}")
    check_stores(args.db, run_set=args.run_set)
    result = replay_stores(args.db, where=where_of(args), run_set=args.run_set)
    if args.json:
        print_json(replay_check_dict(result))
    else:
        print(replay_check_text(result))
    return 0 if not result.mismatches else 1


def add_command(sub: Any) -> None:
    """Registers ``landscape replay``."""
    p = sub.add_parser("replay",
                       description="Re-simulate one individual with its run's stored physics and compare; "
                                   "--animation films that very simulation.")
    p.add_argument("db", metavar="DB", nargs="+", help="the lineage store (with --all, any number of stores)")
    p.add_argument("--individual", type=int, metavar="ID", help="individual id")
    p.add_argument("--all", action="store_true",
                   help="replay every logged individual of every run of the stores and count those that come back "
                        "to the bit (exit 1 if any does not)")
    p.add_argument("--run-set", type=run_set, help="refuse the individual unless it is of this run set (a store of "
                   "several, as the main job's compare.db)")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the centre of mass path (ul) as CSV")
    formats = ", ".join(FORMATS)
    p.add_argument("--animation", metavar="OUT.gif",
                   help=f"film the replay headless and write it ({formats}): a camera that follows the waist, "
                        "the time and the distance so far on each frame")
    p.add_argument("--every", type=count("steps between frames", MAX_STEPS), metavar="STEPS",
                   help=f"physics steps between frames of the animation (default {default(FilmSettings, 'every')}: "
                        "20 frames a second, real time at the 1/240 s step)")
    p.add_argument("--size", type=frame_size, metavar="WxH",
                   help="frame size of the animation in pixels (default {}x{})".format(*default(FilmSettings, "size")))
    p.add_argument("--json", action="store_true", help="print JSON")
    add_executor_arguments(p)
    p.set_defaults(func=run)
