"""The follow search (issue 29) on small landscapes whose answer is known: it climbs a ridge the
frozen controller misses, and its guard keeps a ridge of the controller alone from passing for a bypass."""

import math

import numpy as np
import pytest

from analyses.bypass.body_curve import body_curve
from analyses.bypass.detector import barrier, detect
from analyses.bypass.follow import FollowSettings, follow, frozen_projection, jitter
from analyses.bypass.path import Path, PathSettings, remeasure
from analyses.bypass.power import DETECTORS, path_budget
from evolve import Evaluator
from landscape.errors import InputError
from landscape.function_problem import FunctionProblem
from landscape.genome import GenomeLayout, Locus
from landscape.registry import register_function
from landscape.synthetic import BypassShape, BypassVerdict, bypass_family_peaks, bypass_family_problem


def _straight(ev, a, b):
    pivots = a + np.linspace(0, 1, 5)[:, None] * (b - a)
    pivots[-1] = b
    return remeasure(ev, Path("frozen", pivots, np.empty((0, a.size)), np.empty(0), 0, 0, 0), 9)


def test_follow_climbs_a_ridge_bent_three_widths_that_the_body_curve_misses():
    # which seeds cross is a matter of the search's draws (seeds 1-4 of 0-5 under the main class's step-size
    # rule, 0 and 1 under the reference's); the rate is the power curve's bend case (docs/bypass.md)
    crossed = 0
    for seed in range(4):
        p = bypass_family_problem(16, 2, kind="ridge", seed=seed, shape=BypassShape(peak_width=0.3, bend=0.3))
        a, b = bypass_family_peaks(p)
        with Evaluator(p) as ev:
            base = _straight(ev, a, b)
            old = remeasure(ev, body_curve(ev, base, tolerance=0.07, budget=1500, seed=seed), 9)
            path = follow(ev, base, tolerance=0.07, budget=1500, seed=seed)
            new = remeasure(ev, path, 9)
        assert barrier(old.fitness).below_lower > 0.9  # the frozen controller misses the crest by 3 widths
        assert path.evaluations <= 1500 and np.array_equal(new.pivots[0], a) and np.array_equal(new.pivots[-1], b)
        if barrier(new.fitness).below_lower < 0.2:
            crossed += 1
            ctrl = p.layout.control_loci
            on_line = a[ctrl] + np.outer((new.pivots[:, ctrl] - a[ctrl]) @ (b - a)[ctrl] / np.sum((b - a)[ctrl] ** 2),
                                         (b - a)[ctrl])
            assert np.max(np.linalg.norm(new.pivots[:, ctrl] - on_line, axis=1)) > 0.1  # it moved the controller
    assert crossed >= 2


def test_without_a_body_ridge_follow_returns_the_frozen_path():
    p = bypass_family_problem(16, 2, kind="none", seed=1, shape=BypassShape(peak_width=0.3))
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        free = follow(ev, base, tolerance=0.07, budget=1500, seed=1)
    assert free.pivots is base.pivots and 0 < free.evaluations <= 1500


_LAYOUT = GenomeLayout.interleaved([Locus(f"c{i}", "control", -1.0, 1.0) for i in range(6)],
                                   [Locus("m0", "morphology", -1.0, 1.0)])
_CTRL, (_M,) = _LAYOUT.control_loci, _LAYOUT.morphology_loci
_A, _B, _SIDE = np.zeros(7), np.zeros(7), np.zeros(7)
_A[_CTRL], _B[_CTRL], _SIDE[_CTRL] = -0.5, 0.5, np.array([1, -1, 1, -1, 0, 0]) / 2.0
_THETA = np.linspace(0, math.pi, 401)
_CREST = _A + ((1 - np.cos(_THETA)) / 2)[:, None] * (_B - _A) + (0.15 * np.sin(_THETA))[:, None] * _SIDE


@register_function
def _control_ridge_and_a_body_bump(g: np.ndarray) -> float:
    """Peaks apart on 6 control loci, joined by a ridge of the controller alone, bent 1.5 widths off the
    straight line; a small bump of the body, the same everywhere, lifts every point a little."""
    c = np.array(g, dtype=float)
    c[_M] = 0.0  # the ridge is the controller's: the body does not enter it
    d2 = np.sum((_CREST - c) ** 2, axis=1)
    k = int(np.argmin(d2))
    peaks = max(math.exp(-float(np.sum((g - _A) ** 2)) / 0.18), 1.5 * math.exp(-float(np.sum((g - _B) ** 2)) / 0.18))
    ridge = (1 + 0.5 * float(_THETA[k]) / math.pi) * math.exp(-float(d2[k]) / 0.02)
    return max(peaks, ridge) + 0.02 * math.exp(-(g[_M] - 0.6) ** 2 / 0.02)


def test_the_guard_a_ridge_the_controller_alone_crosses_is_no_bypass():
    p = FunctionProblem(_control_ridge_and_a_body_bump, _LAYOUT, name="control-ridge-and-body-bump")
    a, b = _A, _B
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        free = remeasure(ev, follow(ev, base, tolerance=0.075, budget=1500, seed=0), 9)
        projected = remeasure(ev, frozen_projection(free, a, b, p.layout.morphology_loci), 9)
        d = detect(ev, a, b, replicates=1, settings=PathSettings(budget=200), seed=0, search="follow", tolerance=0.075)
        plain = detect(ev, a, b, replicates=1, settings=PathSettings(budget=200), seed=0, search="body",
                       tolerance=0.075)
    # the follow search found a free path over the controller's ridge (grazing it through the body's bump) ...
    assert barrier(base.fitness).below_lower > 0.5 and barrier(free.fitness).below_lower < 0.1
    # ... and the same controller with the body frozen crosses too: a frozen path, so no bypass
    assert np.all(projected.pivots[:, p.layout.morphology_loci] == 0)
    assert barrier(projected.fitness).below_lower < 0.1
    assert d.verdict == BypassVerdict.CONTROL_HIGH and d.decision.free < 0.1
    # the frozen search alone did not find that controller path: the guard's projection did
    assert plain.frozen[0] > 0.2 and d.frozen[0] < 0.075


def test_jitter_is_zero_on_a_smooth_fitness_and_the_noise_on_a_white_one():
    smooth = bypass_family_problem(16, 2, kind="ridge", seed=0)
    white = bypass_family_problem(16, 2, kind="ridge", seed=0, shape=BypassShape(white=0.2))
    a, b = bypass_family_peaks(smooth)
    with Evaluator(smooth) as ev:
        quiet, used = jitter(ev, [a, b], per_genome=8)
    with Evaluator(white) as ev:
        loud, _ = jitter(ev, [a, b], per_genome=32)
    assert used == 18 and quiet < 1e-3
    assert 0.12 < loud < 0.3  # 64 draws of a standard deviation of 0.2


def test_bad_settings_are_one_line():
    with pytest.raises(InputError, match="power of 2"):
        FollowSettings(sobol_max=1000)
    with pytest.raises(InputError, match="step_min"):
        FollowSettings(step=0.5, step_max=0.1)


def test_the_noise_margin_grows_with_the_noise_and_the_profiles_lengths():
    from analyses.bypass.detector import noise_margin

    assert noise_margin(0.0, 2000, 40) == 0.0  # a smooth fitness: the tolerance alone
    assert noise_margin(0.2, 100, 100) == pytest.approx(0.24)  # equal lengths: two spreads of the minima
    assert noise_margin(0.2, 2000, 40) > noise_margin(0.2, 200, 40) > noise_margin(0.2, 40, 40)
    # the difference of the minima of 2,000 and 40 normal draws, measured, stays within it in 95 % of draws
    rng = np.random.default_rng(0)
    gaps = rng.normal(0, 0.2, (2000, 2000)).min(axis=1) - rng.normal(0, 0.2, (2000, 40)).min(axis=1)
    assert np.quantile(-gaps, 0.95) < noise_margin(0.2, 2000, 40) < np.quantile(-gaps, 0.995)


def test_on_a_narrow_straight_ridge_the_march_stops_correcting_the_controller_once_it_does_not_pay():
    # width 0.05: the march's steps fail for the body's sake; each correction costs a gradient over the
    # 60 control loci, so the march keeps its budget for steps after `futile` corrections in a row that fail
    p = bypass_family_problem(60, 3, kind="ridge", seed=1, shape=BypassShape(ridge_width=0.05))
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        paths = {f: follow(ev, base, tolerance=0.075, budget=2961, seed=1, settings=FollowSettings(futile=f))
                 for f in (2, 10 ** 6)}
    assert paths[2].proposals > paths[10 ** 6].proposals + 10  # more march steps for the same budget
    assert paths[2].accepted > paths[10 ** 6].accepted + 10  # and more of the way kept
    # (whether a path then crosses this narrow ridge is a matter of its seed: the power curve's
    # width 0.05 case gives the rate, docs/bypass.md)
    with pytest.raises(InputError, match="futile 0"):
        FollowSettings(futile=0)


def test_on_a_fitness_as_chaotic_as_the_biped_the_march_judges_segments_by_their_means():
    # the twin at white=0.5 searched over 5 starts (docs/bypass.md: its tiny steps move it as today's biped's do):
    # judged by their means, the march's segments stay on the ridge, as 15 starts then measure it. A single
    # path is a matter of its seed (seeds 0-5 of 0-7 on the ridge; the power curve's runs give the rates)
    on = 0
    for seed in range(3):
        p = bypass_family_problem(60, 3, kind="ridge", seed=seed, shape=BypassShape(white=0.5)).with_starts(5)
        a, b = bypass_family_peaks(p)
        smooth = p.with_starts(15)
        with Evaluator(p) as ev, Evaluator(smooth) as mv:
            base = _straight(ev, a, b)
            noise, _ = jitter(ev, [a, b], seed=seed)
            path = follow(ev, base, tolerance=0.1, budget=2961, seed=seed + 1, noise=noise)
            low = float(np.quantile(remeasure(mv, path, 9).fitness, 0.05))
            straight = float(np.quantile(remeasure(mv, base, 9).fitness, 0.05))
        assert 2.5 * noise > 0.05 and straight < 0.0  # the noisy rule applies; the straight segment is in the gulf
        on += low > 0.3
    assert on >= 2  # on the ridge by the means


def test_on_a_chaotic_fitness_the_follow_search_starts_from_the_straight_segment():
    # the frozen random search's gains there are the noise's, and its controller drifts off the crest: on the
    # white=0.5 twin with 8 body loci (seed 1) it handed a controller 0.36 gene units off the straight line at
    # its dip, where the ridge was 0.007 of its height; the straight segment's dip holds it (issue 29)
    import analyses.bypass.detector as detector

    bases = []

    def spy(evaluator, base, **kw):
        bases.append(base)
        return Path("free", base.pivots, base.points, base.fitness, 0, 0, 0)

    original = detector.follow
    detector.follow = spy
    try:
        for white, starts in ((0.5, 5), (0.0, 1)):
            p = bypass_family_problem(60, 8, kind="ridge", seed=1, shape=BypassShape(white=white)).with_starts(starts)
            a, b = bypass_family_peaks(p)
            with Evaluator(p) as ev:
                detect(ev, a, b, replicates=1, settings=PathSettings(budget=2961), search="follow", seed=1)
    finally:
        detector.follow = original
    straight = a + np.linspace(0, 1, len(bases[0].pivots))[:, None] * (b - a)
    assert len(bases) == 2 and bases[0].space == "straight"  # chaotic: the straight segment
    assert np.allclose(bases[0].pivots[1:-1], straight[1:-1])
    assert bases[1].space == "straight"  # smooth: the frozen path only where it beats the segment, not here


def test_on_a_chaotic_fitness_a_march_step_keeps_cma_es_body_only_if_its_neighbourhood_beats_the_prediction(
        monkeypatch):
    # the march's CMA-ES runs are made to return the luckiest of 24 draws around one body far off the ridge, as a
    # run that found only noise would: judged by its neighbourhood (the steady rule, on with the means rule) it
    # mostly loses to the prediction (3 of 12 pivots keep it); believed, it is kept at nearly every step (18 of 19)
    import analyses.bypass.follow as fl
    import analyses.bypass.march as mr

    true_maximise = mr.maximise
    lucky = np.array([-0.99, 0.99])

    def march_returns_luck(f, x0, sigma, budget, rng, *, popsize=None):
        if popsize != 6:  # the dip's runs are CMA-ES's own
            return true_maximise(f, x0, sigma, budget, rng, popsize=popsize)
        near = np.clip(lucky + rng.normal(0.0, 1e-4, (24, lucky.size)), -1.0, 1.0)
        values = f(near)
        k = int(np.argmax(values))
        return float(values[k]), near[k].copy(), len(near)

    monkeypatch.setattr(mr, "maximise", march_returns_luck)  # the march's; the dip's CMA-ES is its own
    p = bypass_family_problem(16, 2, kind="ridge", seed=0,
                              shape=BypassShape(peak_width=0.3, white=0.5)).with_starts(5)
    a, b = bypass_family_peaks(p)
    share = {}
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        noise, _ = jitter(ev, [a, b], seed=0)
        for means in (True, False):
            path = fl.follow(ev, base, tolerance=0.07, budget=3000, seed=0, noise=noise,
                             settings=FollowSettings(means=means))
            bodies = path.pivots[1:-1, p.layout.morphology_loci]
            share[means] = (int(np.sum(np.all(np.abs(bodies - lucky) < 1e-3, axis=1))), len(bodies))
    (kept, pivots), (believed, steps) = share[True], share[False]
    assert kept <= pivots / 2 and believed >= 0.8 * steps


def test_in_eight_body_loci_on_a_chaotic_fitness_the_march_holds_the_crest_along_the_end_dip_line():
    # CMA-ES over 8 body loci drives the 7 the ridge does not use off the tube under the chaos (the crest's height
    # decayed 1.23, 1.24, 0.95, 0.33, 0.11 in this seed); along the line from the end's body to the dip's the body
    # is one share, judged by neighbourhood means (on seeds 0-5: 5 of 6 paths on the ridge, none with CMA-ES)
    p = bypass_family_problem(60, 8, kind="ridge", seed=1, shape=BypassShape(white=0.5)).with_starts(5)
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev, Evaluator(p.with_starts(15)) as mv:
        base = _straight(ev, a, b)
        noise, _ = jitter(ev, [a, b], seed=1)
        lows = {}
        for along in (8, 0):
            path = follow(ev, base, tolerance=0.1, budget=2961, seed=2, noise=noise,
                          settings=FollowSettings(along=along))
            lows[along] = float(np.quantile(remeasure(mv, path, 9).fitness, 0.05))
        straight = float(np.quantile(remeasure(mv, base, 9).fitness, 0.05))
    assert lows[8] > 0.5 > 0.0 > max(lows[0], straight)
    with pytest.raises(InputError, match="along_loci"):
        FollowSettings(along_loci=0)


def test_in_eight_body_loci_on_a_smooth_fitness_the_march_reaches_the_ends_along_the_end_dip_line():
    # a step's CMA-ES over 8 body loci costs 80 evaluations, and the march ran out before the ends (lowest point
    # 0.061 of the ridge's 1 in this seed, 0.003-0.089 on seeds 0-4); on the line it costs 8 and the path crosses
    p = bypass_family_problem(60, 8, kind="ridge", seed=0)
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        low = {line: float(follow(ev, base, tolerance=0.075, budget=2961, seed=0,
                                  settings=FollowSettings(along_smooth=line)).fitness.min()) for line in (True, False)}
    assert low[True] > 0.9 > 0.2 > low[False] > float(base.fitness.min())


def test_where_the_dip_shows_only_the_background_the_search_starts_where_a_bent_crest_nears_the_line():
    # the widened family's bend of 3 widths, seed 6, as its power curve tries it at 20,000 a detection: at the
    # dip the crest lifts the frozen path by no more than the background's ripple, so a search that samples
    # bodies only there climbs the ripple and stops; a quarter of the way along, the peaks have fallen and the
    # crest is nearer the straight line
    p = bypass_family_problem(60, 3, kind="ridge", seed=6, shape=BypassShape(bend=0.3))
    a, b = bypass_family_peaks(p)
    per_path = path_budget(20_000, DETECTORS["follow"])
    verdicts = []
    for sites in ((), (0.25, 0.75)):
        with Evaluator(p) as ev:
            d = detect(ev, a, b, replicates=3, settings=PathSettings(budget=per_path), seed=6, search="follow",
                       chase=FollowSettings(sites=sites))
        verdicts.append(d.verdict)
        assert d.evaluations <= 21_000
    assert verdicts == [BypassVerdict.BARRIER_BOTH, BypassVerdict.BYPASS]

def test_the_sites_change_nothing_where_the_dip_is_followed():
    p = bypass_family_problem(16, 2, kind="ridge", seed=1, shape=BypassShape(peak_width=0.3, bend=0.3))
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        runs = [follow(ev, base, tolerance=0.07, budget=1500, seed=1, settings=FollowSettings(sites=s))
                for s in ((), (0.25, 0.75))]
    assert runs[0].pivots is not base.pivots
    assert np.array_equal(runs[0].points, runs[1].points) and np.array_equal(runs[0].fitness, runs[1].fitness)


def test_sites_off_the_path_are_refused():
    for bad in ({"sites": (0.0, 0.5)}, {"sites": (1.2,)}, {"site_share": 0.0}):
        with pytest.raises(InputError, match="sites"):
            FollowSettings(**bad)


def test_the_dips_seed_takes_its_share_of_the_budget_smooth_or_chaotic():
    # on a smooth fitness the dip's seed is smaller (a ridge the dip shows is found with fewer bodies, and a
    # narrow one's march needs the steps); where the dip shows nothing, the search ends after its seed
    p = bypass_family_problem(16, 2, kind="none", seed=1, shape=BypassShape(peak_width=0.3))
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        spent = {share: follow(ev, base, tolerance=0.07, budget=3000, seed=1,
                               settings=FollowSettings(sites=(), smooth_seed_share=share)).evaluations
                 for share in (0.1, 0.3)}
        chaotic = follow(ev, base, tolerance=0.07, budget=3000, seed=1, noise=0.05,
                         settings=FollowSettings(sites=(), smooth_seed_share=0.1)).evaluations
    # the share caps the seed (CMA-ES may stop before it); a correction or two may follow a graze
    assert 0 < spent[0.1] <= 300 + 2 * (p.layout.control_loci.size + 6) and spent[0.1] < 0.7 * spent[0.3] <= 630
    assert chaotic > 1.5 * spent[0.1]  # the chaotic fitness's seed is its third, whatever the smooth share


def test_on_a_chaotic_fitness_the_sites_are_not_tried():
    # under the means rule the sites were never measured (the chaotic twin's dip always held a body to follow)
    p = bypass_family_problem(16, 2, kind="none", seed=1, shape=BypassShape(peak_width=0.3))
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        base = _straight(ev, a, b)
        spent = [follow(ev, base, tolerance=0.07, budget=3000, seed=1, noise=0.05,
                        settings=FollowSettings(sites=sites)).evaluations for sites in ((), (0.25, 0.75))]
        smooth = [follow(ev, base, tolerance=0.07, budget=3000, seed=1,
                         settings=FollowSettings(sites=sites)).evaluations for sites in ((), (0.25, 0.75))]
    assert spent[0] == spent[1] and smooth[1] > smooth[0]


def test_a_journal_keys_along_smooth_only_where_the_line_can_act():
    # run set 2's body has 3 loci: the lines its test journaled before the field existed keep serving
    old = {k: v for k, v in FollowSettings().keyed(8).items() if k != "along_smooth"}
    assert FollowSettings().keyed(3) == FollowSettings(along_smooth=False).keyed(3) == old
    assert FollowSettings(along=0).keyed(8) == FollowSettings(along=0, along_smooth=False).keyed(8)
    assert FollowSettings().keyed(8) != FollowSettings(along_smooth=False).keyed(8)
    assert FollowSettings().keyed(8)["along_smooth"] is True
