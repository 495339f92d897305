"""The gaits to watch: each set's fittest final best, filmed headless as a GIF for the report.

A table of fitness says how far a body went, not how: a real walker, a lunge and a crouched
shuffle can score alike. The report embeds one film a set, of its fittest final best, replayed
under its run's own physics by :func:`landscape.biped.render.animate`, so each film is that
evaluation to the bit (its last frame's distance is the logged fitness). A transplant run's
problem is its fixed body's subspace; it is filmed in the whole biped with the body filled in.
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
        file: The GIF's name in the report folder.
        fitness: Its fitness as logged, ul.
        filmed: The fitness the film's evaluation gave (equal to ``fitness``, or the film is wrong).
        steps: Physics steps of the evaluation.
        halt: Why it stopped.
        frames: Frames in the GIF.
        bytes: The GIF's size.
        seconds: Wall time of filming and writing it.
    """

    label: str
    seed: int
    file: str
    fitness: float
    filmed: float
    steps: int
    halt: str
    frames: int
    bytes: int
    seconds: float


def fittest(runs: Sequence[ArchivedRun]) -> dict[str, ArchivedRun]:
    """Each set's run with the fittest final best (the first such run on a tie), in the sets' order."""
    out: dict[str, ArchivedRun] = {}
    for r in runs:
        if r.label not in out or r.fitness > out[r.label].fitness:
            out[r.label] = r
    return out


@dataclass(frozen=True)
class FilmedGait:
    """A set's fittest final best as filmed, not yet written.

    Attributes:
        label: Its set.
        run: Its run.
        film: The frames and the evaluation they show (:class:`landscape.biped.render.Film`).
        seconds: Wall time of filming it.
    """

    label: str
    run: ArchivedRun
    film: Any = field(repr=False)
    seconds: float


def film_gaits(runs: Sequence[ArchivedRun], *, every: int = 12) -> tuple[FilmedGait, ...]:
    """Films each set's fittest final best (the frames are kept; nothing is written).

    Raises:
        InputError: If a run's problem is not one the biped's renderer can film.
    """
    from landscape.biped.render import film

    filmed = []
    for label, run in fittest(runs).items():
        problem, _ = biped_of(rebuild(run.problem))  # a transplant's subspace filmed whole, its body filled in
        if not hasattr(problem, "morphology"):
            raise InputError(f"set {label}'s problem {problem.name} has no body to film; drop --gaits")
        t = time.perf_counter()
        shot = film(problem, run.full_genome, every=every,  # type: ignore[arg-type]
                    title=f"set {label}, seed {run.seed}: the fittest final best")
        filmed.append(FilmedGait(label, run, shot, time.perf_counter() - t))
    return tuple(filmed)


def write_gaits(filmed: Sequence[FilmedGait], folder: Path) -> list[Gait]:
    """Writes each film as ``gait-set{label}.gif`` into ``folder``; their rows for the report."""
    from landscape.biped.animation import write_animation

    gaits = []
    for f in filmed:
        name = f"gait-set{f.label}.gif"
        t = time.perf_counter()
        size = write_animation(f.film.frames, f.film.frame_seconds, folder / name)
        e = f.film.evaluation
        gaits.append(Gait(f.label, f.run.seed, name, f.run.fitness, e.fitness, e.steps, e.halt, len(f.film.frames),
                          size, f.seconds + time.perf_counter() - t))
    return gaits


def gait_lines(gaits: Sequence[Gait]) -> list[str]:
    """The report's section of films, each with what it shows and its cost."""
    if not gaits:
        return []
    lines = ["## The gaits", "",
             "Each set's fittest final best, replayed under its run's physics and filmed headless (pybullet's "
             "software renderer, 320x240, a frame every 12 steps, real time); the walker goes to the right, its right "
             "leg green, and the top band gives the time and the distance walked so far.", "",
             "| set | seed | fitness (ul) | filmed (ul) | steps | halt | frames | size | cost |",
             "|---|---|---|---|---|---|---|---|---|"]
    for g in gaits:
        lines.append(f"| {g.label} | {g.seed} | {g.fitness:.2f} | {g.filmed:.2f} | {g.steps} | {g.halt} | {g.frames} | "
                     f"{g.bytes / 1e6:.2f} MB | {g.seconds:.0f} s |")
    lines.append("")
    lines += [f"![set {g.label}]({g.file})" for g in gaits]
    return [*lines, ""]
