"""The paper's biped as a :class:`~landscape.problem.Problem`: the four agents of Table 2.

:func:`make_problem` gives them. A biped can be scored over several starts
(:meth:`BipedProblem.with_starts`) and states its physics (:meth:`BipedProblem.physics`): the
capabilities analyses ask of a problem instead of its factory's name.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from landscape.biped.body import JOINT_RANGES
from landscape.biped.config import SimConfig
from landscape.biped.controller import WEIGHT_NAMES, Controller
from landscape.biped.morphology import (
    BLOCK_LENGTH_RANGE,
    BLOCK_POSITION_RANGE,
    BLOCK_WIDTH_RANGE,
    RADIUS_RANGE,
    Morphology,
)
from landscape.biped.simulate import Simulator, StartPose
from landscape.biped.starts import evaluate_from_starts
from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout, Locus
from landscape.problem import SUMMARY_COLUMNS
from landscape.registry import register_problem


@dataclass(frozen=True)
class RunSet:
    """One row of the paper's Table 2.

    Attributes:
        number: 1 to 4.
        morphology: ``"fixed"`` (body parameters at their range midpoints) or ``"variable"``.
        blocks: Whether the body carries the five mass blocks.
        runs: Independent runs the paper made.
    """

    number: int
    morphology: Literal["fixed", "variable"]
    blocks: bool
    runs: int


RUN_SETS: dict[int, RunSet] = {
    1: RunSet(1, "fixed", False, 30),
    2: RunSet(2, "variable", False, 30),
    3: RunSet(3, "fixed", True, 20),
    4: RunSet(4, "variable", True, 20),
}

RADIUS_LOCI: tuple[Locus, ...] = tuple(
    Locus(name, "morphology", *RADIUS_RANGE) for name in ("lower_leg_radius", "upper_leg_radius", "waist_radius")
)
"""Run set 2's body genes, in the paper's order."""

BLOCK_LOCI: tuple[Locus, ...] = (
    *(Locus(f"{s}_block_width", "morphology", *BLOCK_WIDTH_RANGE) for s in ("lower", "upper", "waist")),
    *(Locus(f"{s}_block_length", "morphology", *BLOCK_LENGTH_RANGE) for s in ("lower", "upper", "waist")),
    *(Locus(f"{s}_block_position", "morphology", *BLOCK_POSITION_RANGE) for s in ("lower", "upper")),
)
"""Run set 4's body genes, in the paper's order: widths, lengths, placements."""


def biped_layout(run_set: RunSet, config: SimConfig) -> GenomeLayout:
    """The genome layout of a run set's agent under ``config`` (whose weight scale sets ranges)."""
    w = config.weight_scale
    control = [Locus(name, "control", -w, w) for name in WEIGHT_NAMES]
    if run_set.morphology == "fixed":
        return GenomeLayout(tuple(control))
    return GenomeLayout.interleaved(control, BLOCK_LOCI if run_set.blocks else RADIUS_LOCI)


class BipedProblem:
    """The paper's biped, one agent of Table 2, as a :class:`Problem`.

    Args:
        run_set: Which agent.
        config: Physics and evaluation settings.
    """

    fitness_unit = "ul"
    """Fitness is distance in the paper's units (``ul``, body lengths; :mod:`landscape.biped.units`)."""
    summary_columns = SUMMARY_COLUMNS
    """Its evaluations fill steps, halt and gait."""

    def __init__(self, run_set: RunSet, config: SimConfig | None = None) -> None:
        self.run_set = run_set
        self.config = config if config is not None else SimConfig()
        self.name = f"biped-set{run_set.number}"
        self.layout = biped_layout(run_set, self.config)
        self.simulator = Simulator(self.config)

    def __repr__(self) -> str:
        return f"BipedProblem(run_set={self.run_set.number}, genome_length={len(self.layout)})"

    def morphology(self, genome: object) -> Morphology:
        """The body a genome encodes (the midpoint body for fixed-morphology run sets)."""
        _, values = self.layout.decode(self.layout.validate(genome))
        return Morphology.from_parameters(values, blocks=self.run_set.blocks)

    def controller(self, genome: object) -> Controller:
        """The network a genome encodes."""
        weights, _ = self.layout.decode(self.layout.validate(genome))
        return Controller(weights, JOINT_RANGES)

    def evaluate(
        self, genome: object, *, trajectory: bool = False, start: StartPose | None = None
    ) -> Evaluation:
        """Simulates one genome, from each of ``config.starts`` starts (:mod:`landscape.biped.starts`).

        Args:
            genome: ``len(self.layout)`` genes in [-1, 1].
            trajectory: Also return the centre of mass path (of the start that scores).
            start: One start other than standing still (for constructed cases and baselines); it
                replaces the config's starts.

        Raises:
            ValueError: On a genome of the wrong length, with NaN, or outside [-1, 1].
        """
        g = self.layout.validate(genome)
        weights, values = self.layout.decode(g)
        body = Morphology.from_parameters(values, blocks=self.run_set.blocks)
        policy = Controller(weights, JOINT_RANGES)
        if start is not None:
            return self.simulator.run(body, policy, trajectory=trajectory, start=start)
        return evaluate_from_starts(
            self.config, lambda pose: self.simulator.run(body, policy, trajectory=trajectory, start=pose)
        )

    def describe(self) -> dict[str, Any]:
        """The recipe (:func:`landscape.rebuild`): the run set and the full physics, JSON-ready, for stores."""
        return {"factory": "biped", "args": {"run_set": self.run_set.number, "config": self.config.to_dict()},
                "name": self.name, "genome_length": len(self.layout)}

    def with_starts(self, starts: int) -> BipedProblem:
        """The same agent and physics, each genome scored over ``starts`` starts (the smoothed landscape).

        Built as a store would rebuild it, so it evaluates every genome to the same bits.

        Raises:
            ValueError: On starts the physics refuses (fewer than 1, or leans past 0.1 rad).
        """
        return _biped(self.run_set.number, {**self.config.to_dict(), "starts": starts})

    def physics(self) -> dict[str, Any]:
        """The physics settings (``SimConfig.to_dict``), as stores keep them."""
        return self.config.to_dict()


def make_problem(run_set: int, config: SimConfig | None = None) -> BipedProblem:
    """The agent of one of the paper's four run sets (Table 2).

    Args:
        run_set: 1, 2, 3 or 4.
        config: Physics and evaluation settings; the defaults if ``None``.

    Raises:
        ValueError: On a run set other than 1 to 4.
    """
    if isinstance(run_set, bool) or not isinstance(run_set, (int, np.integer)) or int(run_set) not in RUN_SETS:
        raise ValueError(f"unknown run set {run_set!r}; expected one of 1, 2, 3, 4 (Table 2)")
    return BipedProblem(RUN_SETS[int(run_set)], config)


def _run_set(args: dict[str, Any]) -> int:
    return int(args["run_set"])


def _physics(args: dict[str, Any]) -> dict[str, Any]:
    return dict(args.get("config") or {})


@register_problem("biped", run_set=_run_set, physics=_physics, unit=lambda _: "ul", columns=lambda _: SUMMARY_COLUMNS)
def _biped(run_set: int, config: dict[str, Any] | None = None) -> BipedProblem:
    return make_problem(run_set, None if config is None else SimConfig.from_dict(config))
