"""PCA of genomes: the plane that shows most of how a set of genomes varies.

scikit-learn's PCA, fitted on any genomes (the best of each generation of some runs, populations,
walks) and then used to place any other genomes in the same plane, so the lineages of two run sets
can be drawn side by side in one frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from sklearn.decomposition import PCA

from landscape.errors import InputError


@dataclass(frozen=True)
class Projection:
    """A fitted PCA.

    Attributes:
        mean: The genomes' mean, subtracted before projecting.
        components: The principal axes, one per row, unit length, in order of variance.
        explained: The share of the genomes' variance along each axis.
        fitted_on: How many genomes it was fitted on.
    """

    mean: np.ndarray
    components: np.ndarray
    explained: np.ndarray
    fitted_on: int

    def project(self, genomes: np.ndarray) -> np.ndarray:
        """Coordinates of genomes along the axes, shape ``(len(genomes), n_axes)``.

        Raises:
            InputError: If the genomes' length is not the fitted one.
        """
        g = np.atleast_2d(np.asarray(genomes, dtype=float))
        if g.shape[1] != self.mean.size:
            raise InputError(f"genomes of {g.shape[1]} genes for a projection fitted on {self.mean.size}")
        return (g - self.mean) @ self.components.T


def fit_pca(genomes: np.ndarray, n_components: int = 2) -> Projection:
    """Fits ``n_components`` principal axes to the genomes.

    Raises:
        InputError: On fewer genomes than axes plus one, or genomes that do not vary.
    """
    g = np.atleast_2d(np.asarray(genomes, dtype=float))
    if len(g) < n_components + 1:
        raise InputError(f"a PCA of {n_components} axes needs at least {n_components + 1} genomes, not {len(g)}")
    if not np.ptp(g, axis=0).any():
        raise InputError("the genomes are all the same: there is no variance to project")
    pca = PCA(n_components=min(n_components, g.shape[1]), svd_solver="full").fit(g)
    return Projection(mean=pca.mean_, components=pca.components_, explained=pca.explained_variance_ratio_,
                      fitted_on=len(g))
