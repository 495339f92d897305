"""The gaits to watch: each set's fittest final best, its fittest real walker and its median run, filmed as GIFs.

A table of fitness says how far a body went, not how: a real walker, a lunge and a crouched
shuffle can score alike, and the fittest final best of a set need not walk (set 1's falls at
7.8 s while another of its runs walks). So the report films up to three final bests a set
(:func:`film_choices`): the fittest, the fittest that is a real walker (when that is another
run), and the median run (the lower median of its final bests: what a typical run found), each
replayed under its run's own physics by :func:`landscape.biped.render.film`, so each film is that
evaluation to the bit (its last frame's distance is the logged fitness). A transplant run's
problem is its fixed body's subspace; it is filmed in the whole biped with the body filled in.
Each film costs one evaluation with rendering, about 10-70 s of one core.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from analyses.replication.collect import ArchivedRun, biped_of
from landscape.errors import InputError
from landscape.registry import rebuild


@dataclass(frozen=True)
class Gait:
    """One filmed final best.

    Attributes:
        label: Its set.
        seed: Its run's seed.
        role: Why it was filmed: one of :data:`ROLES`.
        file: The GIF's name in the report folder.
        fitness: Its fitness as logged, ul.
        filmed: The fitness the film's evaluation gave (equal to ``fitness``, or the film is wrong).
        steps: Physics steps of the evaluation.
        halt: Why it stopped.
        walker: Whether it is a real walker.
        frames: Frames in the GIF.
        bytes: The GIF's size.
        seconds: Wall time of filming and writing it.
    """

    label: str
    seed: int
    role: str
    file: str
    fitness: float
    filmed: float
    steps: int
    halt: str
    walker: bool
    frames: int
    bytes: int
    seconds: float


ROLES = {"fittest": "", "walker": "-walker", "median": "-median"}
"""Why a final best is filmed, and its film's suffix: the set's fittest, its fittest real walker, its median run."""


def fittest(runs: Sequence[ArchivedRun]) -> dict[str, ArchivedRun]:
    """Each set's run with the fittest final best (the first such run on a tie), in the sets' order."""
    out: dict[str, ArchivedRun] = {}
    for r in runs:
        if r.label not in out or r.fitness > out[r.label].fitness:
            out[r.label] = r
    return out


def film_choices(runs: Sequence[ArchivedRun]) -> tuple[tuple[str, str, ArchivedRun], ...]:
    """``(set, role, run)`` of each film, in the sets' order: the fittest, the fittest real walker, the median run.

    A role whose run is one already chosen is left out (a fittest final best that walks is filmed
    once); so is the walker's when no final best of the set walks. The median run is the lower
    median of the set's final bests by fitness (the first in the study's order on a tie).
    """
    out = []
    for label, best in fittest(runs).items():
        mine = [r for r in runs if r.label == label]
        walkers = fittest([r for r in mine if r.walker])
        ranked = sorted(mine, key=lambda r: r.fitness)  # stable: ties keep the study's order
        chosen = [("fittest", best), *(("walker", w) for w in walkers.values()),
                  ("median", ranked[(len(ranked) - 1) // 2])]
        seen: list[ArchivedRun] = []
        for role, run in chosen:
            if not any(run is x for x in seen):
                out.append((label, role, run))
                seen.append(run)
    return tuple(out)


@dataclass(frozen=True)
class FilmedGait:
    """A set's fittest final best as filmed, not yet written.

    Attributes:
        label: Its set.
        role: Why it was filmed (:data:`ROLES`).
        run: Its run.
        film: The frames and the evaluation they show (:class:`landscape.biped.render.Film`).
        seconds: Wall time of filming it.
    """

    label: str
    role: str
    run: ArchivedRun
    film: Any = field(repr=False)
    seconds: float


def film_gaits(runs: Sequence[ArchivedRun], *, every: int = 12) -> tuple[FilmedGait, ...]:
    """Films the final bests of :func:`film_choices` (the frames are kept; nothing is written).

    Raises:
        InputError: If a run's problem is not one the biped's renderer can film.
    """
    from landscape.biped.render import film

    filmed = []
    what = {"fittest": "the fittest final best", "walker": "the fittest real walker", "median": "the median run"}
    for label, role, run in film_choices(runs):
        problem, _ = biped_of(rebuild(run.problem))  # a transplant's subspace filmed whole, its body filled in
        if not hasattr(problem, "morphology"):
            raise InputError(f"set {label}'s problem {problem.name} has no body to film; drop --gaits")
        t = time.perf_counter()
        shot = film(problem, run.full_genome, every=every,  # type: ignore[arg-type]
                    title=f"set {label}, seed {run.seed}: {what[role]}")
        filmed.append(FilmedGait(label, role, run, shot, time.perf_counter() - t))
    return tuple(filmed)


def write_gaits(filmed: Sequence[FilmedGait], folder: Path) -> list[Gait]:
    """Writes each film as ``gait-set{label}{suffix}.gif`` (:data:`ROLES`) into ``folder``; their report rows."""
    from landscape.biped.animation import write_animation

    gaits = []
    for f in filmed:
        name = f"gait-set{f.label}{ROLES[f.role]}.gif"
        t = time.perf_counter()
        size = write_animation(f.film.frames, f.film.frame_seconds, folder / name)
        e = f.film.evaluation
        gaits.append(Gait(f.label, f.run.seed, f.role, name, f.run.fitness, e.fitness, e.steps, e.halt, f.run.walker,
                          len(f.film.frames), size, f.seconds + time.perf_counter() - t))
    return gaits


def gait_lines(gaits: Sequence[Gait]) -> list[str]:
    """The report's section of films, each with what it shows and its cost."""
    if not gaits:
        return []
    roles = {"fittest": "fittest final best", "walker": "fittest real walker", "median": "median run"}
    lines = ["## The gaits", "",
             "Each set's fittest final best, beside its fittest real walker (when that is another run; none when no "
             "final best of the set walks) and its median run (the lower median of its final bests), each replayed "
             "under its run's physics and filmed headless (pybullet's software renderer, 320x240, a frame every 12 "
             "steps, real time); the walker goes to the right, its right leg green, and the top band gives the time "
             "and the distance walked so far.", "",
             "| set | film | seed | fitness (ul) | filmed (ul) | steps | halt | frames | size | cost |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for g in gaits:
        lines.append(f"| {g.label} | {roles[g.role]} | {g.seed} | {g.fitness:.2f} | {g.filmed:.2f} | {g.steps} | "
                     f"{g.halt} | {g.frames} | {g.bytes / 1e6:.2f} MB | {g.seconds:.0f} s |")
    lines.append("")
    for label in dict.fromkeys(g.label for g in gaits):  # one line a set: its films side by side
        mine = [g for g in gaits if g.label == label]
        walks = ("" if any(g.role == "walker" for g in mine) else
                 " (its fittest final best is a real walker)" if any(g.walker for g in mine) else
                 " (no final best of this set is a real walker)")
        lines.append(f"Set {label}{walks}: " + " ".join(f"![set {label}, {roles[g.role]}]({g.file})" for g in mine))
        lines.append("")
    return lines
