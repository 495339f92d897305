"""The genome layout: what each locus of a genome means.

Every gene is a float in [-1, 1] (the paper's genomes), mapped linearly onto its locus's range.
A layout lists the loci in genome order. The paper spreads the morphological loci "evenly across
the length of the genome in order to maximize recombination of these values during crossover";
:meth:`GenomeLayout.interleaved` does that: with ``n`` loci in all and ``m`` of them
morphological, morphological locus ``k`` (0-based) sits at index ``floor((2k + 1) n / (2m))``,
the centre of the ``k``-th of ``m`` equal stretches of the genome. For the paper's agents:

* run set 2 (63 loci, 3 radii): indices 10, 31, 52;
* run set 4 (68 loci, 8 block parameters): indices 4, 12, 21, 29, 38, 46, 55, 63.

The control loci fill the other indices in order.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np

LocusKind = Literal["control", "morphology"]

GENE_LOW: float = -1.0
GENE_HIGH: float = 1.0


@dataclass(frozen=True)
class Locus:
    """One position of the genome.

    Attributes:
        name: A unique, readable name (``"h1->out3"``, ``"lower_leg_radius"``).
        kind: ``"control"`` for a synapse weight, ``"morphology"`` for a body parameter.
        low: The parameter value that gene -1 maps to.
        high: The parameter value that gene +1 maps to.
    """

    name: str
    kind: LocusKind
    low: float
    high: float

    def decode(self, gene: float) -> float:
        """Maps a gene in [-1, 1] linearly onto ``[low, high]``."""
        return self.low + (gene - GENE_LOW) * (self.high - self.low) / (GENE_HIGH - GENE_LOW)

    def encode(self, value: float) -> float:
        """Maps a parameter value in ``[low, high]`` back onto its gene in [-1, 1]."""
        return GENE_LOW + (value - self.low) * (GENE_HIGH - GENE_LOW) / (self.high - self.low)


@dataclass(frozen=True)
class GenomeLayout:
    """The ordered loci of a genome.

    Attributes:
        loci: The loci in genome order.
    """

    loci: tuple[Locus, ...]

    def __post_init__(self) -> None:
        names = [locus.name for locus in self.loci]
        if len(set(names)) != len(names):
            raise ValueError("GenomeLayout: locus names must be unique")
        for locus in self.loci:
            if locus.kind not in ("control", "morphology"):
                raise ValueError(
                    f"GenomeLayout: locus {locus.name!r} has kind {locus.kind!r}; "
                    "expected 'control' or 'morphology'"
                )
            if not (math.isfinite(locus.low) and math.isfinite(locus.high)) or locus.low >= locus.high:
                raise ValueError(
                    f"GenomeLayout: locus {locus.name!r} has range [{locus.low}, {locus.high}]; "
                    "expected finite bounds with low < high"
                )

    @classmethod
    def interleaved(cls, control: Sequence[Locus], morphology: Sequence[Locus]) -> GenomeLayout:
        """Builds a layout with the morphological loci spread evenly over the genome.

        Args:
            control: The control loci, in the order they keep.
            morphology: The morphological loci, in the order they keep.

        Returns:
            The layout; see the module docstring for where the morphological loci go.
        """
        n, m = len(control) + len(morphology), len(morphology)
        slots = {(2 * k + 1) * n // (2 * m): locus for k, locus in enumerate(morphology)}
        rest = iter(control)
        return cls(tuple(slots[i] if i in slots else next(rest) for i in range(n)))

    def __len__(self) -> int:
        return len(self.loci)

    @cached_property
    def names(self) -> tuple[str, ...]:
        """The locus names in genome order."""
        return tuple(locus.name for locus in self.loci)

    @cached_property
    def control_loci(self) -> np.ndarray:
        """Indices of the control loci, ascending."""
        return self._indices("control")

    @cached_property
    def morphology_loci(self) -> np.ndarray:
        """Indices of the morphological loci, ascending."""
        return self._indices("morphology")

    @cached_property
    def kinds(self) -> tuple[LocusKind, ...]:
        """The kind of every locus, in genome order."""
        return tuple(locus.kind for locus in self.loci)

    def _indices(self, kind: LocusKind) -> np.ndarray:
        idx = np.array([i for i, locus in enumerate(self.loci) if locus.kind == kind], dtype=np.intp)
        idx.setflags(write=False)
        return idx

    def validate(self, genome: object) -> np.ndarray:
        """Checks a genome against this layout.

        Args:
            genome: Anything that numpy can turn into a 1-d float array.

        Returns:
            A read-only float64 copy of the genome.

        Raises:
            ValueError: If the genome is not 1-d, has the wrong length, holds NaN or infinity, or
                has a gene outside [-1, 1]. The message says what was expected.
        """
        try:
            g = np.array(genome, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"genome is not a sequence of numbers ({exc})") from None
        if g.ndim != 1:
            raise ValueError(f"genome must be a flat sequence of {len(self)} numbers; got shape {g.shape}")
        if g.size != len(self):
            raise ValueError(f"genome has {g.size} genes; this layout expects {len(self)}")
        bad = np.flatnonzero(~np.isfinite(g))
        if bad.size:
            raise ValueError(
                f"genome has a non-finite gene at locus {int(bad[0])} ({self.loci[bad[0]].name}); "
                "every gene must be a finite number in [-1, 1]"
            )
        out = np.flatnonzero((g < GENE_LOW) | (g > GENE_HIGH))
        if out.size:
            i = int(out[0])
            raise ValueError(
                f"gene {i} ({self.loci[i].name}) is {float(g[i])!r}; every gene must lie in [-1, 1]"
            )
        g.setflags(write=False)
        return g

    def decode(self, genome: np.ndarray) -> tuple[np.ndarray, dict[str, float]]:
        """Maps a validated genome onto its parameter values.

        Args:
            genome: A genome that :meth:`validate` accepted.

        Returns:
            The control values in locus order, and a mapping from morphological locus name to
            its value.
        """
        control = [self.loci[i].decode(float(genome[i])) for i in self.control_loci]
        morphology = {self.loci[i].name: self.loci[i].decode(float(genome[i])) for i in self.morphology_loci}
        return np.array(control, dtype=np.float64), morphology

    def random(self, rng: np.random.Generator) -> np.ndarray:
        """Draws a genome uniformly from [-1, 1]^n."""
        return rng.uniform(GENE_LOW, GENE_HIGH, size=len(self))

    def midpoint(self) -> np.ndarray:
        """The all-zero genome: every parameter at the midpoint of its range."""
        return np.zeros(len(self))

    def embed(self, genome: np.ndarray, layout: GenomeLayout) -> np.ndarray:
        """A genome of ``layout``, whose loci are some of this layout's, placed by locus name.

        Every locus ``layout`` lacks is at its midpoint (gene 0): that is where the fixed-body
        run sets hold the body, so a run set 1 genome embedded in run set 2's layout is the
        same biped, to the bit. It lets run sets of both kinds share one PCA frame.

        Raises:
            ValueError: If ``layout`` has a locus this layout lacks, or the genome is not of it.
        """
        names = [locus.name for locus in self.loci]
        missing = [locus.name for locus in layout.loci if locus.name not in names]
        if missing:
            raise ValueError(f"locus {missing[0]!r} is not in this layout: only a layout of some of its loci embeds")
        out = self.midpoint()
        out[[names.index(locus.name) for locus in layout.loci]] = layout.validate(genome)
        return out
