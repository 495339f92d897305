"""Information content of a fitness sequence (Vassilev, Fogarty & Miller 2000; Munoz et al. 2015).

The definitions are those of flacco's ``ic`` feature set (Kerschke & Trautmann), which pflacco
follows, so that numbers computed here on a sample in some order equal theirs on the same order:

- The sequence ``f_1 .. f_n`` of genomes ``x_1 .. x_n`` gives the slopes
  ``(f_{i+1} - f_i) / |x_{i+1} - x_i|`` and, for a sensitivity ``eps``, the symbols
  ``psi_i(eps) = 0`` if ``|slope_i| < eps``, else the slope's sign (-1 or +1).
- **Information content** ``H(eps) = -sum_{p != q} P[pq] log_6 P[pq]``, over the six ordered
  pairs of different symbols, ``P[pq]`` being the share of consecutive symbol pairs that are
  ``pq``: how much the sequence changes direction. **h_max** is its largest value over ``eps``.
- **Partial information content** ``M(eps)``: the zeros of ``psi`` dropped, the number of changes
  of sign in what is left, over ``n - 2`` (the number of symbols less one): how many slopes
  change direction. **m0** is ``M(0)``.
- **eps_s** (settling sensitivity): log10 of the smallest ``eps`` with ``H(eps) < 0.05``, where
  the sequence looks flat. **eps_ratio** (half partial information sensitivity): log10 of the
  largest ``eps`` with ``M(eps) > 0.5 * m0``. **eps_max**: the median of the ``eps`` at which
  ``H`` reaches ``h_max`` (pflacco's definition, not logged; flacco's R code reports log10 of the
  largest ``eps`` of its grid instead, a slip this module does not copy).
- The sensitivities are flacco's grid: 0 and 1000 values from ``1e-5`` to ``1e15``, evenly spaced
  in log10.

A sample that is not a walk is put in order by flacco's nearest-neighbour tour
(:func:`nearest_neighbour_order`): from a start, each next genome is the nearest not yet visited
among the current one's ``hood`` nearest neighbours, or, if all of those were visited, the
nearest unvisited genome of all.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from sklearn.neighbors import NearestNeighbors

from landscape.errors import InputError

EPSILONS: np.ndarray = np.concatenate([[0.0], 10.0 ** np.linspace(-5, 15, 1000)])
"""flacco's default sensitivities."""

_PAIRS = ((-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0))


@dataclass(frozen=True)
class InformationContent:
    """flacco's ``ic`` features of one ordered sequence, with the curves they come from.

    Attributes:
        h_max: Largest information content.
        eps_s: Settling sensitivity, log10: ``-inf`` if the sequence is flat already at
            sensitivity 0 (a monotone walk, as flacco reports it), ``None`` if ``H`` never falls
            below 0.05.
        eps_max: Median sensitivity at which ``H`` is largest (not logged, as in pflacco).
        eps_ratio: Half partial information sensitivity, log10: ``-inf`` if only sensitivity 0
            has ``M`` above half of ``m0`` (flacco's value), ``None`` if none has.
        m0: Partial information content at sensitivity 0.
        epsilons: The sensitivities.
        h: ``H`` at each.
        m: ``M`` at each.
    """

    h_max: float
    eps_s: float | None
    eps_max: float
    eps_ratio: float | None
    m0: float
    epsilons: tuple[float, ...]
    h: tuple[float, ...]
    m: tuple[float, ...]

    def features(self) -> dict[str, float | None]:
        """The five features, under flacco's names with pflacco's ``ic.`` prefix."""
        return {"ic.h_max": self.h_max, "ic.eps_s": self.eps_s, "ic.eps_max": self.eps_max,
                "ic.eps_ratio": self.eps_ratio, "ic.m0": self.m0}

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the features and the curves (``-inf`` written as the string ``"-inf"``)."""
        out = asdict(self)
        for key in ("eps_s", "eps_ratio"):
            if out[key] == float("-inf"):
                out[key] = "-inf"
        return out


def _log10(x: float) -> float:
    return float("-inf") if x == 0 else float(np.log10(x))


def symbols(fitness: np.ndarray, distances: np.ndarray, epsilons: np.ndarray) -> np.ndarray:
    """``psi`` for each sensitivity: shape ``(len(fitness) - 1, len(epsilons))``, values -1, 0, 1."""
    slope = np.diff(np.asarray(fitness, dtype=float)) / np.asarray(distances, dtype=float)
    sign = np.sign(slope)[:, None].astype(np.int8)
    return np.where(np.abs(slope)[:, None] < np.asarray(epsilons)[None, :], np.int8(0), sign)


def information_content(fitness: np.ndarray, distances: np.ndarray, *, epsilons: np.ndarray = EPSILONS,
                        settling: float = 0.05, info: float = 0.5) -> InformationContent:
    """The information content of a sequence as flacco defines it, given the distances between its genomes.

    Args:
        fitness: ``f_1 .. f_n``, in order.
        distances: ``|x_{i+1} - x_i|``, the ``n - 1`` step lengths.
        epsilons: Sensitivities; must include 0 (for ``m0``).
        settling: The ``H`` below which a sequence counts as flat (flacco's 0.05).
        info: The share of ``m0`` of the half partial information sensitivity (flacco's 0.5).

    Raises:
        InputError: On fewer than 3 values, distances of the wrong number or not positive (a
            genome repeated in a row), or sensitivities without 0.
    """
    f = np.asarray(fitness, dtype=float)
    d = np.asarray(distances, dtype=float)
    eps = np.unique(np.asarray(epsilons, dtype=float))
    if len(f) < 3:
        raise InputError(f"information content needs at least 3 fitness values, not {len(f)}")
    if d.shape != (len(f) - 1,):
        raise InputError(f"{len(f)} fitness values need {len(f) - 1} distances, not {d.size}")
    if not np.all(d > 0):
        raise InputError("a distance of 0 between consecutive genomes (a genome repeated in a row); drop repeats")
    if not np.isfinite(f).all():
        raise InputError("information content of a sequence with NaN or infinite fitness")
    if 0.0 not in eps:
        raise InputError("the sensitivities must include 0")
    psi = symbols(f, d, eps)
    a, b = psi[:-1], psi[1:]
    h = np.zeros(len(eps))
    for p, q in _PAIRS:
        prob = ((a == p) & (b == q)).mean(axis=0)
        h -= np.where(prob > 0, prob * np.log(np.where(prob > 0, prob, 1.0)) / math.log(6), 0.0)
    m = np.empty(len(eps))
    for k in range(len(eps)):
        kept = psi[:, k][psi[:, k] != 0]
        m[k] = np.count_nonzero(kept[1:] != kept[:-1]) / (len(psi) - 1)
    m0 = float(m[eps == 0.0][0])
    h_max = float(h.max())
    flat = eps[h < settling]
    sensitive = eps[m > info * m0]
    return InformationContent(
        h_max=h_max,
        eps_s=_log10(flat.min()) if flat.size else None,
        eps_max=float(np.median(eps[h == h_max])),
        eps_ratio=_log10(sensitive.max()) if sensitive.size else None,
        m0=m0,
        epsilons=tuple(map(float, eps)),
        h=tuple(map(float, h)),
        m=tuple(map(float, m)),
    )


def nearest_neighbour_order(genomes: np.ndarray, *, start: int = 0, hood: int = 20) -> tuple[np.ndarray, np.ndarray]:
    """The nearest-neighbour tour of flacco through a sample: the visiting order and the step lengths.

    Raises:
        InputError: On a start outside the sample, a neighbourhood below 1, or repeated genomes.
    """
    x = np.atleast_2d(np.asarray(genomes, dtype=float))
    n = len(x)
    if not 0 <= start < n:
        raise InputError(f"a tour starting at genome {start} of a sample of {n}")
    if hood < 1:
        raise InputError(f"a nearest-neighbour tour with a neighbourhood of {hood}: expected 1 or more")
    if len(np.unique(x, axis=0)) < n:
        raise InputError("the sample repeats a genome; aggregate repeats first (sample_information does)")
    k = min(hood, n)
    dist, idx = NearestNeighbors(n_neighbors=k).fit(x).kneighbors(x)
    visited = np.zeros(n, dtype=bool)
    order, steps = [start], []
    visited[start] = True
    for _ in range(n - 1):
        here = order[-1]
        nxt = next(((int(j), float(dj)) for j, dj in zip(idx[here], dist[here], strict=True) if not visited[j]), None)
        if nxt is None:
            left = np.flatnonzero(~visited)
            dj = np.linalg.norm(x[left] - x[here], axis=1)
            nxt = (int(left[np.argmin(dj)]), float(dj.min()))
        order.append(nxt[0])
        steps.append(nxt[1])
        visited[nxt[0]] = True
    return np.array(order), np.array(steps)


def sample_information(genomes: np.ndarray, fitness: np.ndarray, *, start: int = 0, hood: int = 20,
                       epsilons: np.ndarray = EPSILONS) -> InformationContent:
    """Information content of any sample, ordered by the nearest-neighbour tour from ``start``.

    Repeated genomes are first merged into one, with the mean of their fitness (as pflacco does;
    flacco's R code drops exact repeats first, which is the same for a deterministic fitness).
    ``start`` indexes the merged sample.
    """
    x = np.atleast_2d(np.asarray(genomes, dtype=float))
    f = np.asarray(fitness, dtype=float)
    if len(x) != len(f):
        raise InputError(f"{len(x)} genomes and {len(f)} fitness values")
    unique, first, inverse = np.unique(x, axis=0, return_index=True, return_inverse=True)
    if len(unique) < len(x):
        inverse = inverse.ravel()
        keep = np.argsort(first)  # in order of first appearance
        x = unique[keep]
        f = np.array([f[inverse == u].mean() for u in keep])
    order, steps = nearest_neighbour_order(x, start=start, hood=hood)
    return information_content(f[order], steps, epsilons=epsilons)
