"""How the follow search (:mod:`analyses.bypass.follow`) follows a ridge: its settings, with their reasons."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from landscape.errors import InputError


@dataclass(frozen=True)
class FollowSettings:
    """How the ridge is followed.

    Attributes:
        axis: Bodies at the dip that move one locus over its range, per locus.
        seed_share: The share of the budget the dip's seed may take (axis, Sobol and CMA-ES) on a chaotic
            fitness (the means rule).
        smooth_seed_share: The same on a smooth one, where a ridge the dip shows needs fewer bodies to
            find and its march more steps (a ridge of width 0.05 took 60-112).
        sobol_max: Sobol points at most (a power of 2).
        local_budget: Evaluations of each march step's CMA-ES over the body, per body locus.
        local_step: Its first step over all body loci, gene units.
        probe: The forward difference's step on a control locus, gene units.
        line: The line search's first step along the controller's gradient, gene units (doubled
            up to five times while it gains).
        corrections: Controller corrections at most at the dip.
        correction_share: The share of what is left at the start of each half of the march that
            its controller corrections may take (each costs a gradient, one evaluation a control
            locus, so that a narrow straight ridge, whose steps fail for the body's sake, keeps its
            budget for the body).
        futile: Corrections in a row that leave their step below the floor, after which this half
            of the march corrects no more (on a narrow straight ridge the steps fail for the body's
            sake, and each correction costs a gradient that the march needs for its steps).
        means: On a chaotic fitness (a jitter whose 2.5 standard deviations exceed half the tolerance),
            judge each march step by the mean of its segment's points, not by their lowest (issue 29:
            on the twin as chaotic as today's biped, one point cannot tell the ridge from the gulf).
        recheck: Under the means rule, the dip's best bodies whose neighbourhoods are measured.
        copies: Bodies 1e-4 from each of them that are evaluated (:func:`analyses.bypass.march.steady`).
        along: With ``along_loci`` body loci or more, the bodies a march step tries on the line from the
            end's body to the dip's, instead of CMA-ES over every body locus (under the means rule; on a
            smooth fitness too with ``along_smooth``; :mod:`analyses.bypass.body_line`; 0: CMA-ES at every
            size).
        along_step: Their spacing, as a share of that line.
        along_loci: The body size from which the line replaces CMA-ES: on the chaotic twin CMA-ES
            held the tube in 3 loci (20 of 20, the line 15) and lost it in 8 (1 of 20, the line 17);
            sizes between were not measured, and take the line.
        along_smooth: The line on a smooth fitness too, one evaluation a body (no copies): in 8 body
            loci a step's CMA-ES costs 80 evaluations, and the march ran out of budget before the ends
            (the detour along one locus: 9 of 20 at 20,000 a detection; on the line 20 of 20 from 5,000).
        sites: Shares of the path's length where the body's box is sampled again, in this order, when
            nothing at the dip lifts it by the graze: a crest that bends away from the straight line
            in the middle must come back to it near A and B, so where the dip shows only the
            background it may show nearer the ends (issue 29, the bend of 3 widths). On a smooth
            fitness only: under the means rule they were never measured.
        site_share: Each site's seed, as a share of the dip's (tried while twice that is left).
        graze: The share of the tolerance a body must lift the dip by for the controller to be
            corrected there (the tail of a ridge the controller misses by a few widths); after the
            corrections it must lift it by the whole tolerance to be followed.
        step: First march step, as a share of the path's length.
        step_max: Largest march step.
        step_min: Smallest; a segment still dipping there is kept.
        density: Points checked on each new segment.
    """

    axis: int = 16
    seed_share: float = 1 / 3
    smooth_seed_share: float = 0.15
    sobol_max: int = 1024
    local_budget: int = 10
    local_step: float = 0.17
    probe: float = 0.01
    line: float = 0.02
    corrections: int = 6
    correction_share: float = 0.8
    futile: int = 2
    means: bool = True
    recheck: int = 8
    copies: int = 4
    along: int = 8
    along_step: float = 0.05
    along_loci: int = 4
    along_smooth: bool = True
    sites: tuple[float, ...] = (0.25, 0.75)
    site_share: float = 0.5
    graze: float = 0.1
    step: float = 0.05
    step_max: float = 0.1
    step_min: float = 1 / 256
    density: int = 3

    def __post_init__(self) -> None:
        if self.futile < 1:
            raise InputError(f"futile {self.futile}: expected at least 1 correction before the march stops correcting")
        if self.sobol_max < 2 or self.sobol_max & (self.sobol_max - 1) or not (
                0 < self.seed_share < 1 and 0 < self.smooth_seed_share < 1):
            raise InputError(f"sobol_max {self.sobol_max}, seed_share {self.seed_share}, smooth_seed_share "
                             f"{self.smooth_seed_share}: expected a power of 2 and shares strictly between 0 and 1")
        if not 0 < self.step_min <= self.step <= self.step_max <= 1 or min(self.local_budget, self.density) < 1:
            raise InputError("0 < step_min <= step <= step_max <= 1, and local_budget and density at least 1")
        if min(self.probe, self.line, self.local_step) <= 0 or self.corrections < 0 or self.axis < 0:
            raise InputError("probe, line and local_step must be positive; axis and corrections 0 or more")
        if not all(0 < t < 1 for t in self.sites) or not 0 < self.site_share <= 1:
            raise InputError(f"sites {self.sites}, site_share {self.site_share}: expected shares strictly between 0 "
                             "and 1 of the path's length, and a share in (0, 1] of the dip's seed")
        if self.along < 0 or not 0 < self.along_step <= 1 or self.along_loci < 1:
            raise InputError(f"along {self.along}, along_step {self.along_step}, along_loci {self.along_loci}: "
                             "expected 0 or more bodies a step, spaced by a share in (0, 1], from 1 body locus or more")

    def keyed(self, body_loci: int) -> dict[str, Any]:
        """The fields a journal keys a search of ``body_loci`` body loci by: those that can act on it.

        ``along_smooth`` acts only where the line is searched (``along`` bodies and ``along_loci`` body
        loci or more); elsewhere it is left out, so that a line journaled before the field (the biped
        test's run set 2, 3 body loci) still serves a search that it cannot change.
        """
        fields = asdict(self)
        if self.along == 0 or body_loci < self.along_loci:
            del fields["along_smooth"]
        return fields


def chaotic(noise: float, tolerance: float, settings: FollowSettings | None = None) -> bool:
    """Whether the means rule holds: a jitter whose 2.5 standard deviations exceed half the tolerance."""
    s = settings or FollowSettings()
    return s.means and 2.5 * noise > tolerance / 2
