"""The march's body in 4 body loci or more: searched along one line, by neighbourhood means when chaotic (issue 29).

On the twin as chaotic as today's biped, a march step's CMA-ES over 8 body loci (80 evaluations)
picks its luckiest draw, and the jitter, a fifth of the ridge's height, drives the 7 loci the ridge
does not use off a tube one tenth of a gene unit wide within two or three steps (docs/bypass.md:
1 of 20 found). The paper's mechanism gives the search a direction instead: the body departs from
the end's body and comes back to it, so from the dip to an end a ridge's body travels along the
line from the body found at the dip to the end's body (exactly so for a straight tube, whatever its
direction in the body's loci). On that line the step's body is one number, its share ``s`` of the
way from the end's body (0) to the dip's (1): a few shares about the prediction's projection are
tried, each by the mean of its value and of bodies 1e-4 from it (each copy draws the chaos
afresh), and the best mean is kept. A body found off the line by the dip's seed is still reached
(``s = 1``); what the line cannot hold is a ridge whose body curves between the dip and the end.
On a smooth fitness the same line is searched with no copies, one evaluation a share: there
CMA-ES holds the tube but its 80 evaluations a step in 8 loci run the march out of budget.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from landscape.genome import GENE_HIGH, GENE_LOW


def along_line(f: Callable[[np.ndarray], np.ndarray], guess: np.ndarray, dip: np.ndarray, end: np.ndarray, *,
               points: int, step: float, copies: int, rng: np.random.Generator) -> tuple[float, np.ndarray, int]:
    """The body of best neighbourhood mean (with no copies, best value) among ``points`` on the end-dip line.

    Args:
        f: Values of a batch of bodies (rows), evaluated in order.
        guess: The predicted body (projected onto the line).
        dip: The body found at the dip (share 1).
        end: The end's body (share 0).
        points: Shares tried, ``step`` apart, centred on the projection (clipped to [0, 1]).
        step: Their spacing, as a share of the line.
        copies: Bodies 1e-4 from each tried one that are evaluated with it.
        rng: The copies' draws.

    Returns:
        The chosen body's own value (one draw, as CMA-ES's best is), the body, and the evaluations.
    """
    u = dip - end
    uu = float(np.sum(u * u))
    s0 = float(np.sum((guess - end) * u)) / uu if uu > 0 else 0.0
    shares = np.clip(s0 + step * (np.arange(points) - (points - 1) / 2), 0.0, 1.0)
    bodies = np.clip(end + shares[:, None] * u, GENE_LOW, GENE_HIGH)
    batch = []
    for body in bodies:
        batch.append(body)
        batch += [np.clip(body + rng.normal(0.0, 1e-4, body.size), GENE_LOW, GENE_HIGH) for _ in range(copies)]
    values = np.asarray(f(np.array(batch)), dtype=float).reshape(points, copies + 1)
    means = [float(np.mean(row)) for row in values]
    k = int(np.argmax(means))
    return float(values[k, 0]), bodies[k].copy(), len(batch)
