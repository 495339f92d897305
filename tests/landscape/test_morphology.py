import itertools

import numpy as np
import pytest

from landscape.biped.morphology import RADIUS_RANGE, SEGMENTS, Blocks, Morphology


def test_default_body_com_ratio_and_mass():
    body = Morphology()
    assert body.com_height_ratio == pytest.approx(0.541, abs=5e-4)
    assert body.total_mass == pytest.approx(7.25)
    assert body.height == 19.0


def test_com_ratio_spans_paper_range_over_radius_box():
    grid = np.linspace(*RADIUS_RANGE, 7)
    ratios = [Morphology(a, b, c).com_height_ratio for a, b, c in itertools.product(grid, repeat=3)]
    assert min(ratios) == pytest.approx(0.494, abs=5e-4)
    assert max(ratios) == pytest.approx(0.592, abs=5e-4)
    # the extremes sit where the paper's numbers say: heavy shanks, light thighs and waist
    assert Morphology(0.8, 0.2, 0.2).com_height_ratio == pytest.approx(min(ratios))
    assert Morphology(0.2, 0.8, 0.8).com_height_ratio == pytest.approx(max(ratios))


def test_segment_mass_scales_with_radius_squared():
    assert Morphology(lower_leg_radius=0.5).segment_inertia("left_shank", (0, 0, 0))[0] == pytest.approx(0.25)
    assert Morphology(lower_leg_radius=0.8).segment_inertia("left_shank", (0, 0, 0))[0] == pytest.approx(0.64)


def test_blocks_change_inertia_but_not_mass():
    small = Morphology(blocks=Blocks(lower_block_width=0.2, lower_block_length=0.4))
    big = Morphology(blocks=Blocks(lower_block_width=3.0, lower_block_length=3.6))
    assert small.total_mass == pytest.approx(7.25 + 0.512)
    assert big.total_mass == pytest.approx(small.total_mass)
    assert big.segment_inertia("left_shank", (0, 0, 0))[2][0] > small.segment_inertia("left_shank", (0, 0, 0))[2][0]


def test_block_position_moves_the_centre_of_mass():
    low = Morphology(blocks=Blocks(lower_block_position=0.8, upper_block_position=0.8))
    high = Morphology(blocks=Blocks(lower_block_position=7.2, upper_block_position=7.2))
    assert high.com_height_ratio > low.com_height_ratio
    # each of the four leg blocks moves 6.4 ul: the body's centre rises by 4 * m * 6.4 / M
    rise = 4 * 0.1024 * 6.4 / high.total_mass
    assert (high.centre_of_mass[2] - low.centre_of_mass[2]) == pytest.approx(rise)


def test_segment_inertia_matches_point_cloud():
    """The parallel-axis sum against a brute-force sample of the solids' volumes."""
    body = Morphology(blocks=Blocks())
    mass, com, inertia = body.segment_inertia("left_thigh", (0.0, 0.0, 0.0))
    rng = np.random.default_rng(0)
    pts, w = [], []
    for p in body.parts():
        if p.segment != "left_thigh":
            continue
        n = 40000
        if p.shape == "sphere":
            v = rng.normal(size=(n, 3))
            v *= (p.size[0] * rng.uniform(size=n) ** (1 / 3) / np.linalg.norm(v, axis=1))[:, None]
        elif p.shape == "box":
            v = rng.uniform(-0.5, 0.5, size=(n, 3)) * np.array(p.size)
        else:
            r, length = p.size
            rad = r * np.sqrt(rng.uniform(size=n))
            ang = rng.uniform(0, 2 * np.pi, n)
            v = np.column_stack([rad * np.cos(ang), rad * np.sin(ang), rng.uniform(-length / 2, length / 2, n)])
        pts.append(v + np.array(p.centre))
        w.append(np.full(n, p.mass / n))
    x, m = np.vstack(pts), np.concatenate(w)
    c = m @ x / m.sum()
    d = x - c
    sq = d**2
    brute = np.array([m @ (sq[:, 1] + sq[:, 2]), m @ (sq[:, 0] + sq[:, 2]), m @ (sq[:, 0] + sq[:, 1])])
    assert mass == pytest.approx(m.sum())
    assert com == pytest.approx(c, abs=1e-2)
    assert inertia == pytest.approx(brute, rel=0.03)


def test_every_segment_has_parts_and_unknown_names_are_refused():
    body = Morphology(blocks=Blocks())
    for s in SEGMENTS:
        assert body.segment_inertia(s, (0, 0, 0))[0] > 0
    with pytest.raises(ValueError, match="unknown segment"):
        body.segment_inertia("tail", (0, 0, 0))
    with pytest.raises(ValueError, match="unknown body parameters"):
        Morphology.from_parameters({"tail_length": 1.0}, blocks=False)
