"""``landscape bench --part chaos``: how far fitness moves under steps of 1e-4, engine beside engine.

The biped's gaits are chaotic: a step of 1e-4 a locus can move an evolved best's fitness by whole
ul. The fidelity bench asks how close a setting comes to its reference; this asks how rough each
engine's landscape is where evolution ends. Every run's final best of the stores is evaluated
under its own stored physics, then after ``neighbours`` Gaussian steps of ``sigma`` on every locus
(:class:`~analyses.walks.steps.GaussianStep`) and ``neighbours`` one-gene steps (one locus, drawn
at random, moved by +-``sigma``); rows are grouped by engine, so stores evolved under each engine
give the two side by side. The draws come from one seed, so the bench repeats to the bit.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from analyses.bench.slip import biped_final_bests
from analyses.walks.steps import GaussianStep
from landscape.genome import GENE_HIGH, GENE_LOW


@dataclass(frozen=True)
class Roughness:
    """One engine's final bests and how far their fitness moved, ul.

    Attributes:
        engine: The engine.
        bests: Final bests measured.
        neighbours: Steps of each kind around each.
        gaussian_median, gaussian_max: Median and largest |fitness change| under the Gaussian steps.
        one_gene_median, one_gene_max: The same under the one-gene steps.
        moved_share: Share of all steps that changed fitness at all.
    """

    engine: str
    bests: int
    neighbours: int
    gaussian_median: float
    gaussian_max: float
    one_gene_median: float
    one_gene_max: float
    moved_share: float

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)


def one_gene_step(rng: np.random.Generator, genome: np.ndarray, sigma: float) -> np.ndarray:
    """``genome`` with one locus, drawn at random, moved by +-``sigma`` (clipped to the gene range)."""
    out = np.array(genome, dtype=float)
    i = int(rng.integers(out.size))
    out[i] = min(GENE_HIGH, max(GENE_LOW, out[i] + (sigma if rng.random() < 0.5 else -sigma)))
    return out


def bench_chaos(stores: Sequence[str], *, neighbours: int = 8, sigma: float = 1e-4, seed: int = 0,
                progress: Callable[[int], None] | None = None) -> tuple[Roughness, ...]:
    """Every run's final best of the stores and its ``2 * neighbours`` steps, grouped by engine."""
    rng = np.random.default_rng(seed)
    gaussian = GaussianStep(sigma)
    changes: dict[str, tuple[list[float], list[float], list[int]]] = {}
    for _, _, best, problem, _ in biped_final_bests(stores, "chaos"):
        genome = np.asarray(best.genome, dtype=float)
        base = problem.evaluate(genome).fitness
        engine = problem.config.engine if hasattr(problem, "config") else problem.problem.config.engine
        g, o, n = changes.setdefault(engine, ([], [], [0]))
        for _ in range(neighbours):
            g.append(abs(problem.evaluate(gaussian(rng, genome)).fitness - base))
            o.append(abs(problem.evaluate(one_gene_step(rng, genome, sigma)).fitness - base))
        n[0] += 1
        if progress is not None:
            progress(1)
    out = []
    for engine, (g, o, n) in sorted(changes.items()):
        both = np.array(g + o)
        out.append(Roughness(engine=engine, bests=n[0], neighbours=neighbours,
                             gaussian_median=float(np.median(g)), gaussian_max=float(np.max(g)),
                             one_gene_median=float(np.median(o)), one_gene_max=float(np.max(o)),
                             moved_share=float(np.mean(both > 0))))
    return tuple(out)


def format_chaos(rows: Sequence[Roughness], sigma: float) -> str:
    """One row per engine."""
    head = ["engine", "final bests", "steps of each kind", f"Gaussian {sigma:g} median", "max",
            f"one gene +-{sigma:g} median", "max", "share moved"]
    lines = [f"|fitness change| (ul) of final bests under steps of {sigma:g}:", "",
             "| " + " | ".join(head) + " |", "| " + " | ".join(["---"] * len(head)) + " |"]
    lines += [f"| {r.engine} | {r.bests} | {r.neighbours} | {r.gaussian_median:.3f} | {r.gaussian_max:.3f} | "
              f"{r.one_gene_median:.3f} | {r.one_gene_max:.3f} | {r.moved_share:.2f} |" for r in rows]
    return "\n".join(lines)
