"""One logged individual re-simulated under its run's stored problem, filmed if asked, and compared with its log.

The film's frames come from the very simulation whose fitness is compared (:func:`landscape.biped.render.film`),
so a film that says "identical" shows the logged gait.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from analyses.selection import in_run_set, open_lineage
from landscape.biped.animation import frame_milliseconds, write_animation
from landscape.biped.render import Camera, film
from landscape.evaluation import Evaluation
from landscape.registry import physics_of


@dataclass(frozen=True)
class FilmSettings:
    """A film of the replay: a frame every ``every`` physics steps (12: 20 a second at 1/240 s), of ``size`` pixels."""

    path: str
    every: int = 12
    size: tuple[int, int] = (Camera.width, Camera.height)


@dataclass(frozen=True)
class Replayed:
    """A logged individual and its replay: whether fitness, steps and halt came back, and the film made."""

    individual: int
    run: int
    logged_fitness: float
    replayed_fitness: float
    logged_steps: int
    replayed_steps: int
    logged_halt: str
    replayed_halt: str
    match: bool
    seconds: float
    animation: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready; the film's entry only when there is one."""
        out = asdict(self)
        if out["animation"] is None:
            del out["animation"]
        return out

    def text(self) -> str:
        """The verdict line, and the film's."""
        verdict = "identical" if self.match else "DIFFERENT"
        lines = [f"individual {self.individual} (run {self.run}): logged {self.logged_fitness!r}, replayed "
                 f"{self.replayed_fitness!r}: {verdict}"]
        a = self.animation
        if a is not None:
            lines.append(f"wrote {a['path']}: {a['frames']} frames of {a['width']}x{a['height']}, one every "
                         f"{a['every']} steps ({a['frame_ms']} ms each), {a['bytes'] / 1e6:.2f} MB, "
                         f"{a['seconds']:.1f} s")
        return "\n".join(lines)


def physics_of_individual(store: str, individual: int, run_set: int | None) -> dict[str, Any]:
    """The stored physics of the individual's run (``{}`` for a problem without physics)."""
    with open_lineage(store, run_set) as lin:
        ind = in_run_set(lin, lin.individual(individual), run_set)
        return physics_of(lin.problem(ind.run)) or {}


def replay_individual(store: str, individual: int, *, run_set: int | None = None, trajectory: bool = False,
                      film_settings: FilmSettings | None = None) -> tuple[Replayed, Evaluation]:
    """Re-simulates the individual under its run's stored problem (filmed with ``film_settings``) and compares.

    Returns the comparison and the replayed evaluation (its trajectory with ``trajectory``).
    """
    with open_lineage(store, run_set) as lin:
        ind = in_run_set(lin, lin.individual(individual), run_set)
        problem = lin.rebuild(ind.run)
    animation: dict[str, Any] | None = None
    t = time.perf_counter()
    if film_settings is None:
        e = problem.evaluate(ind.genome, trajectory=trajectory)
        seconds = time.perf_counter() - t
    else:
        width, height = film_settings.size
        shot = film(problem, ind.genome, every=film_settings.every, camera=Camera(width=width, height=height),
                    title=f"{problem.name}, run {ind.run}, individual {individual}", trajectory=trajectory)
        e = shot.evaluation
        seconds = time.perf_counter() - t
        size = write_animation(shot.frames, shot.frame_seconds, Path(film_settings.path))
        animation = {"path": str(film_settings.path), "frames": len(shot.frames), "every": film_settings.every,
                     "frame_ms": frame_milliseconds(shot.frame_seconds), "width": width, "height": height,
                     "bytes": size, "seconds": time.perf_counter() - t}
    match = e.fitness == ind.fitness and e.steps == ind.steps and e.halt == ind.halt
    return Replayed(individual, ind.run, ind.fitness, e.fitness, ind.steps, e.steps, ind.halt, e.halt, match, seconds,
                    animation), e
