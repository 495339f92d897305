"""The march's body on a chaotic fitness, searched along the end-dip line by neighbourhood means."""

import numpy as np

from analyses.bypass.body_line import along_line


def _tube(share, noise, seed=0):
    """A tube across the line from ``end`` to ``dip`` at ``share``, 0.05 of the line wide, plus white noise a call."""
    end, dip = np.zeros(8), np.linspace(-0.6, 0.8, 8)
    crest = end + share * (dip - end)
    rng = np.random.default_rng(seed)

    def f(xs):
        d2 = np.sum((xs - crest) ** 2, axis=1) / np.sum((dip - end) ** 2)
        return np.exp(-d2 / (2 * 0.05**2)) + noise * rng.standard_normal(len(xs))

    return f, end, dip, crest


def test_the_best_mean_on_the_line_is_at_the_tube_through_noise_a_third_of_its_height():
    f, end, dip, _ = _tube(0.6, noise=0.3)
    guess = end + 0.5 * (dip - end) + np.r_[0.3, -0.3, 0, 0, 0, 0, 0, 0]  # off the line: only its projection counts
    _, body, used = along_line(f, guess, dip, end, points=8, step=0.05, copies=4, rng=np.random.default_rng(1))
    assert used == 8 * 5
    share = float(np.sum((body - end) * (dip - end)) / np.sum((dip - end) ** 2))
    assert abs(share - 0.6) <= 0.05 and np.allclose(body, end + share * (dip - end))  # on the line, at the tube


def test_the_shares_stay_between_the_end_and_the_dip_and_the_draws_are_the_seeds():
    f, end, dip, _ = _tube(0.0, noise=0.0)
    _, body, _ = along_line(f, end - 0.2 * (dip - end), dip, end, points=4, step=0.1, copies=2,
                            rng=np.random.default_rng(0))
    assert np.allclose(body, end)  # the shares below 0 are the end's body itself
    runs = [along_line(_tube(0.4, 0.2, seed=3)[0], dip * 0.4, dip, end, points=6, step=0.05, copies=3,
                       rng=np.random.default_rng(5)) for _ in range(2)]
    assert runs[0][0] == runs[1][0] and np.array_equal(runs[0][1], runs[1][1])
