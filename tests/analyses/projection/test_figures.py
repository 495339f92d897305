"""The projection figures show what they claim: the plane's box, view and colour scale; PCA labels inside."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest

from analyses.projection.figure import Chain, colour_limits, draw_chains, draw_plane_on
from analyses.projection.pca import fit_pca
from analyses.projection.plane import PlaneSample, plane_along


def test_one_spike_does_not_set_the_colour_scale():
    values = np.r_[np.linspace(0.0, 10.0, 99), 500.0]
    lo, hi, extend = colour_limits(values)
    assert (lo, hi) == (values[2], values[97]) and extend == "both"
    small = np.r_[np.nan, np.arange(20.0), 1000.0]  # a plane of 21 cells: the spike still beyond
    assert colour_limits(small) == (1.0, 19.0, "both")
    assert colour_limits(np.full(4, np.nan)) == (0.0, 1.0, "neither")
    assert colour_limits(np.full(5, 7.0))[:2] == (7.0, 8.0)  # a flat plane still has a scale


def _sample():
    a, b = np.zeros(3), np.array([1.0, 0.0, 0.0])
    plane = plane_along(a, b, np.array([0.0, 1.0, 0.0]))
    xs, ys = np.linspace(-1, 2, 13), np.linspace(-1.5, 1.5, 13)
    fitness = np.full((13, 13), np.nan)
    fitness[5:8, 3:10] = np.arange(21.0).reshape(3, 7)  # a strip inside the box, the rest outside it
    fitness[6, 6] = 1000.0  # one spike
    return PlaneSample(plane, xs, ys, fitness, int(np.isfinite(fitness).sum()))


def test_the_plane_shows_its_box_fits_the_data_and_clips_a_spike():
    fig, ax = plt.subplots(layout="constrained")
    sample = _sample()
    draw_plane_on(sample, ax, points={"A": np.zeros(3)}, title="t")
    fig.canvas.draw()
    dy = sample.ys[1] - sample.ys[0]
    assert ax.get_ylim() == pytest.approx((sample.ys[5] - dy / 2, sample.ys[7] + dy / 2))  # the strip, not the grid
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any(x.startswith("outside the genome box") for x in labels)
    mesh = ax.collections[0]
    behind = ax.patches[0]  # the whole frame, hatched, beneath the cells: a blank cell reads as outside
    assert behind.get_hatch() and behind.get_zorder() < mesh.get_zorder()
    assert behind.get_window_extent().bounds == pytest.approx(ax.get_window_extent().bounds, abs=1)
    assert mesh.norm.vmax < 100 and mesh.colorbar.extend in ("max", "both")
    assert "clipped at percentiles 2 and 98" in mesh.colorbar.ax.get_ylabel()
    plt.close(fig)


def test_run_labels_stay_inside_their_panels_and_apart():
    rng = np.random.default_rng(0)
    ends = [np.array([5.0, 5.0]), np.array([5.0, 4.9]), np.array([-5.0, -5.0]), np.array([5.0, -5.0])]
    chains = [Chain(f"run {k} (seed 0)", "run set 2", np.vstack([rng.normal(size=(6, 2)), e]), np.arange(7.0))
              for k, e in enumerate(ends)]
    proj = fit_pca(np.vstack([c.genomes for c in chains]))
    fig = draw_chains(proj, chains, title="best of each generation\nPCA")
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    ax = fig.axes[0]
    frame = ax.get_window_extent(renderer)
    boxes = [t.get_window_extent(renderer) for t in ax.texts]
    assert len(boxes) == 4
    for b in boxes:
        assert frame.x0 <= b.x0 and b.x1 <= frame.x1 and frame.y0 <= b.y0 and b.y1 <= frame.y1
    assert not any(boxes[i].overlaps(boxes[j]) for i in range(4) for j in range(i + 1, 4))
    title = fig._suptitle.get_window_extent(renderer)
    assert title.y1 <= fig.bbox.y1 and title.y0 >= ax.title.get_window_extent(renderer).y1  # not cut, not on a panel
    plt.close(fig)
