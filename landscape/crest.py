"""A crest curve of the bypass family, sampled in a basis of its span, and the fixed-order Gram-Schmidt it needs.

Apart from :mod:`landscape.bypass_family` because the geometry (a nearest point on a half
ellipse, an orthonormal basis with the same bits on every machine) is not the family's choices.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from landscape.fixed_order import libm_map


@dataclass(frozen=True)
class CrestPiece:
    """One piece of crest: ``theta`` in [lo, hi], sampled, in a basis of its span through A."""

    lo: float
    hi: float
    theta: np.ndarray
    basis: np.ndarray
    crest: np.ndarray
    crest_norms: np.ndarray
    axes: tuple[np.ndarray, np.ndarray]  # crest(theta) = (1 - cos theta) / 2 * axes[0] + sin theta * axes[1]
    refine: np.ndarray  # offsets in theta about the nearest coarse sample, where the crest is sampled finely

    @property
    def basis_t(self) -> np.ndarray:
        """The basis transposed and contiguous, for the projection of every evaluation."""
        return self._basis_t

    def __post_init__(self) -> None:
        object.__setattr__(self, "_basis_t", np.ascontiguousarray(self.basis.T))

    def nearest(self, y: np.ndarray) -> tuple[float, float]:
        """The angle nearest to coordinates ``y`` and the squared distance (to about 1e-4 of pi)."""
        k = int((self.crest_norms - 2.0 * (self.crest * y).sum(axis=1)).argmin())
        theta = np.clip(self.theta[k] + self.refine, self.lo, self.hi)
        fine = (np.outer((1 - libm_map(math.cos, theta)) / 2, self.axes[0])
                + np.outer(libm_map(math.sin, theta), self.axes[1]))
        d2 = ((fine - y) ** 2).sum(axis=1)
        j = int(np.argmin(d2))
        return float(theta[j]), float(d2[j])


def orthogonal(v: np.ndarray, span: list[np.ndarray]) -> np.ndarray:
    """``v`` less its projection on the span (Gram-Schmidt, fixed-order sums)."""
    out = v.copy()
    for q in gram_schmidt(span).T:
        out = out - float(np.sum(out * q)) * q
    return out


def gram_schmidt(vectors: list[np.ndarray]) -> np.ndarray:
    """An orthonormal basis (columns) of the vectors' span, in their order (twice, for accuracy); zero ones dropped."""
    basis: list[np.ndarray] = []
    for v in vectors:
        w = np.asarray(v, dtype=float).copy()
        for _ in range(2):
            for q in basis:
                w = w - float(np.sum(w * q)) * q
        norm = math.sqrt(float(np.sum(w * w)))
        if norm > 1e-12:
            basis.append(w / norm)
    return np.column_stack(basis)
