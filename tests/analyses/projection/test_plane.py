"""Planes through genomes, and PCA: against the bypass problem's analytic landscape and known data."""

import numpy as np
import pytest

from analyses.projection.pca import fit_pca
from analyses.projection.plane import axis, grid_for, plane_along, plane_through, sample_plane
from evolve import Evaluator
from landscape import bypass_problem
from landscape.errors import InputError
from landscape.synthetic import Bypass


@pytest.mark.parametrize("n_control", [2, 60])
def test_the_fig6_plane_of_the_bypass_problem_is_its_analytic_landscape(n_control):
    p = bypass_problem(n_control=n_control, n_morphology=3)
    ci, mi = p.config.parameters["control_locus"], p.config.parameters["morphology_locus"]
    a, b = np.zeros(len(p.layout)), np.zeros(len(p.layout))
    a[ci], b[ci] = -0.5, 0.5
    plane = plane_along(a, b, axis(len(p.layout), mi))
    xs, ys = grid_for(plane, 41)
    with Evaluator(p) as ev:
        sample = sample_plane(ev, plane, xs, ys)
    gx, gy = np.meshgrid(xs, ys)
    expected = Bypass().value(-0.5 + gx, gy)  # on this plane c = -0.5 + x, m = y, every other gene 0
    inside = np.abs(gy) <= 1.0
    assert np.allclose(sample.fitness[inside], expected[inside], atol=1e-12)
    assert np.isnan(sample.fitness[~inside]).all() and sample.evaluations == int(inside.sum())
    # the measured Fig. 6: across the gulf at m = 0 fitness falls below 1e-3; along the ridge it never does
    row0 = sample.fitness[np.argmin(np.abs(ys))]
    assert row0[np.argmin(np.abs(xs - 0.5))] < 1e-3
    ridge = [sample.fitness[:, i][inside[:, i]].max() for i in range(len(xs)) if 0 <= xs[i] <= 1]
    assert min(ridge) > 0.9
    assert np.allclose(plane.coordinates(np.vstack([a, b])), [[0, 0], [1, 0]])


def test_a_plane_through_three_genomes_holds_all_three():
    rng = np.random.default_rng(0)
    a, b, c = rng.uniform(-1, 1, (3, 10))
    plane = plane_through(a, b, c)
    assert np.allclose(plane.off_plane(np.vstack([a, b, c])), 0, atol=1e-12)
    assert plane.u @ plane.v == pytest.approx(0, abs=1e-12) and np.linalg.norm(plane.v) == pytest.approx(1)
    xy = plane.coordinates(c)[0]
    assert np.allclose(plane.genome(*xy), c)


def test_degenerate_planes_are_refused():
    a, b = np.zeros(4), np.ones(4) * 0.5
    with pytest.raises(InputError, match="collinear"):
        plane_through(a, b, 2 * b)
    with pytest.raises(InputError, match="same genome"):
        plane_through(a, a, b)
    with pytest.raises(InputError, match="collinear"):
        plane_along(a, b, b - a)
    with pytest.raises(InputError, match="same length"):
        plane_through(a, b, np.zeros(5))
    with pytest.raises(InputError, match="at least 2"):
        grid_for(plane_through(a, b, np.array([1.0, 0, 0, 0])), 1)


def test_pca_finds_the_axis_the_genomes_vary_along():
    rng = np.random.default_rng(1)
    t = rng.normal(size=300)
    direction = np.array([3.0, 4.0, 0.0, 0.0]) / 5
    g = np.outer(t, direction) + rng.normal(scale=0.01, size=(300, 4))
    proj = fit_pca(g)
    assert abs(proj.components[0] @ direction) == pytest.approx(1, abs=1e-3) and proj.explained[0] > 0.99
    assert np.allclose(np.abs(proj.project(g)[:, 0]), np.abs(t - t.mean()), atol=0.05)
    with pytest.raises(InputError, match="all the same"):
        fit_pca(np.zeros((5, 3)))
    with pytest.raises(InputError, match="fitted on 4"):
        proj.project(np.zeros((2, 5)))


def test_the_figures_are_written(tmp_path):
    from analyses.projection.figure import Chain, plot_chains, plot_plane

    p = bypass_problem()
    ci, mi = p.config.parameters["control_locus"], p.config.parameters["morphology_locus"]
    a, b = np.zeros(3), np.zeros(3)
    a[ci], b[ci] = -0.5, 0.5
    plane = plane_along(a, b, axis(3, mi))
    with Evaluator(p) as ev:
        sample = sample_plane(ev, plane, *grid_for(plane, 11))
    walk = Chain("line", "full", np.linspace(a, b, 5), np.arange(5.0))
    assert plot_plane(sample, tmp_path / "plane.png", points={"A": a}, paths=[walk]).stat().st_size > 10_000
    proj = fit_pca(np.linspace(a, b, 5) + np.random.default_rng(0).normal(scale=0.01, size=(5, 3)))
    other = Chain("back", "control", walk.genomes[::-1], walk.fitness)
    assert plot_chains(proj, [walk, other], tmp_path / "pca.svg").stat().st_size > 5_000
