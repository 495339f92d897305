"""Each conclusion's reading from synthetic results: the direction a test must reject in, and why one is untested."""

from dataclasses import dataclass, field

import numpy as np
import pytest

from analyses.engines.conclusions import chaos_reading, h1_reading, knockout_reading
from analyses.knockout.matched_null import MatchedNull, NullEvent, NullSettings
from analyses.knockout.run_level import run_level_test
from analyses.replication.selected_null import TESTS, KnockoutNull, SetNull


@dataclass
class FakeRuns:
    """What a reading asks of a study's runs: the fitness and count of each set, and the planned counts."""

    fitnesses: dict[str, list[float]]
    planned: dict[str, int] = field(default_factory=dict)

    def of(self, label):
        return self.fitnesses[label]

    def fitness(self, label):
        return np.array(self.fitnesses[label], dtype=float)


def _null(shift: float, runs: int = 8) -> KnockoutNull:
    """Body-only events, one a run, whose real body part is ``shift`` above its kept random children's."""
    rng = np.random.default_rng(1)
    events = []
    for i in range(runs):
        null = tuple(float(x) for x in rng.normal(0.5, 0.1, 5))
        real = float(np.mean(null)) + shift + 0.01 * (-1) ** i * (i + 1)
        events.append(NullEvent(run=f"r{i}", kind="body", gain=real, threshold_gain=0.0,
                                real={"body": real, "paper": real, "control": 0.0},
                                null={"body": null, "paper": null, "control": (0.0,) * 5}, tries=50))
    settings = NullSettings(draws=5)
    tests = tuple(run_level_test(events, m, k, name="set 2") for m, k in TESTS)
    whole = MatchedNull(settings=settings, events=tuple(events), evaluations=0)
    return KnockoutNull(settings=settings, sets=(SetNull("2", whole, tests),), contrast=None, family=None,
                        evaluations=0, simulated=0, seconds=0.0)


@pytest.mark.parametrize(("shift", "holds"), [(1.0, True), (-1.0, False), (0.0, False)])
def test_the_knockouts_hold_only_when_the_body_edits_beat_the_selected_null(shift, holds):
    runs = FakeRuns({"2": [0.0] * 8}, {"2": 8})
    r = knockout_reading("mujoco", runs, "2", _null(shift))
    assert r.holds is holds and r.n == (8,) and not r.interim
    assert (r.estimate > 0) == (shift > 0) and r.low <= r.estimate <= r.high
    assert ("the other way" in r.note) == (shift < 0)  # rejected, but body edits below the null: not the conclusion
    assert ("detectable |r_rb|" in r.note) == (shift == 0)  # beside a non-rejection, the smallest it could detect


def test_the_knockouts_are_judged_at_the_reports_alpha_with_the_detectable_effect_at_it():
    runs = FakeRuns({"2": [0.0] * 8}, {"2": 8})
    null = _null(1.0)
    p = null.sets[0].primary.test.p  # 8 runs all one way: the exact two-sided p, 2/256
    assert knockout_reading("x", runs, "2", null, alpha=0.05).holds
    strict = knockout_reading("x", runs, "2", null, alpha=p / 2)
    assert not strict.holds and "alpha" in strict.note
    assert "none at 8 runs" in strict.note  # 8 runs cannot reach a level below their smallest p


def test_an_unasked_or_too_thin_knockout_part_says_why():
    runs = FakeRuns({"2": [0.0] * 8}, {"2": 10})
    assert knockout_reading("x", runs, "2", None).why == "not asked for (--knockouts)"
    assert "fewer than 2 runs" in knockout_reading("x", runs, "2", _null(1.0, runs=1)).why
    assert knockout_reading("x", runs, None, None).why.startswith("the studies share no set")
    assert knockout_reading("x", runs, "2", _null(1.0)).interim  # 8 of the 10 planned


def test_h1_is_the_one_sided_mann_whitney_with_the_detectable_a12_at_the_planned_counts():
    high = FakeRuns({"2": [5.0, 6.0, 7.0, 8.0, 9.0], "1": [1.0, 2.0, 3.0, 4.0, 4.5]}, {"2": 5, "1": 5})
    r = h1_reading("pybullet", high, ("2", "1"))
    assert r.holds and r.estimate == 1.0 and r.p == pytest.approx(1 / 252)  # the exact p of a full separation
    assert "at the planned 5/5" in r.note
    low = FakeRuns({"2": high.fitnesses["1"], "1": high.fitnesses["2"]}, {"2": 5, "1": 5})
    assert h1_reading("pybullet", low, ("2", "1")).holds is False
    assert h1_reading("x", FakeRuns({"2": [1.0], "1": [1.0, 2.0]}, {"2": 2, "1": 2}), ("2", "1")).why
    assert h1_reading("x", high, None).why == "the studies do not share run sets 1 and 2"


def _chaos(raw: list[float], smooth: list[float]):
    from analyses.engines.chaos import BestChaos, ChaosSettings, StudyChaos
    from analyses.stats import compare_pairs

    bests = tuple(BestChaos("2", i, (r, s), (r, s)) for i, (r, s) in enumerate(zip(raw, smooth, strict=True)))
    test = compare_pairs(raw, smooth, names=("single start", "5 starts"), alternative="greater", seed=0)
    return StudyChaos(ChaosSettings(), bests, test, evaluations=0)


def test_smoothing_tempers_the_chaos_only_when_the_single_start_spreads_are_higher_at_the_reports_alpha():
    runs = FakeRuns({"2": [0.0] * 8}, {"2": 8})
    raw = [2.0 + 0.1 * i for i in range(8)]
    tempered = _chaos(raw, [r / 4 for r in raw])  # every best's spread 4 times smaller smoothed
    r = chaos_reading("x", runs, ("2",), tempered)
    assert r.holds and r.estimate > 0.9 and "detectable" not in r.note and "8 final bests" in r.note
    p = tempered.test.p  # 8 pairs all one way: the exact one-sided p, 1/256
    strict = chaos_reading("x", runs, ("2",), tempered, alpha=p / 2)
    assert not strict.holds and "detectable |r_rb|" in strict.note and "alpha" in strict.note
    untempered = _chaos(raw, [r + 0.05 * (-1) ** i for i, r in enumerate(raw)])  # smoothing changes nothing
    r = chaos_reading("x", runs, ("2",), untempered)
    assert not r.holds and "detectable |r_rb|" in r.note
    assert chaos_reading("x", runs, ("2",), None).why == "not asked for (--chaos)"
    from dataclasses import replace

    one = replace(_chaos(raw[:2], raw[:2]), bests=tempered.bests[:1], test=None)
    assert "fewer than 2 final bests" in chaos_reading("x", runs, ("2",), one).why
