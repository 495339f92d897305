"""A conclusion on two engines: both, one or neither, and no verdict words at an interim look."""

import pytest

from analyses.engines.verdict import DOES_NOT_HOLD, HOLDS, INTERIM, Conclusion, EngineReading, not_tested


def _reading(engine, holds, n=(20, 20), planned=(20, 20)):
    return EngineReading(engine=engine, statistic="A12", estimate=0.8 if holds else 0.55, low=0.6, high=0.9,
                         p=0.01 if holds else 0.3, n=n, planned=planned, holds=holds)


@pytest.mark.parametrize(("a", "b", "agreement"), [(True, True, "both"), (True, False, "one (pybullet)"),
                                                   (False, True, "one (mujoco)"), (False, False, "neither")])
def test_the_agreement_names_the_engines_it_holds_on(a, b, agreement):
    c = Conclusion("H1", "set 2 above set 1", (_reading("pybullet", a), _reading("mujoco", b)))
    assert c.final and c.agreement == agreement
    assert [c.verdict(r) for r in c.readings] == [HOLDS if a else DOES_NOT_HOLD, HOLDS if b else DOES_NOT_HOLD]
    assert c.to_dict()["agreement"] == agreement


def test_an_interim_look_on_either_engine_gives_no_verdict_words_on_both():
    short = _reading("mujoco", True, n=(12, 20))
    c = Conclusion("H1", "q", (_reading("pybullet", True), short))
    assert short.interim and not c.final
    assert [c.verdict(r) for r in c.readings] == [INTERIM, INTERIM] and c.agreement == INTERIM
    words = " ".join([c.agreement, *(c.verdict(r) for r in c.readings)])
    assert HOLDS not in words.split() and "both" not in words and "neither" not in words
    d = c.to_dict()
    assert d["final"] is False and [r["interim"] for r in d["readings"]] == [False, True]
    assert d["readings"][1]["estimate"] == 0.8  # the estimate stays, only the verdict goes


def test_more_runs_than_planned_is_not_interim_and_every_set_counts():
    assert not _reading("x", True, n=(21, 20)).interim
    assert _reading("x", True, n=(20, 19)).interim  # one set short is enough


def test_an_untested_engine_says_why_and_the_row_has_no_answer():
    c = Conclusion("knockouts", "q", (_reading("pybullet", True), not_tested("mujoco", "r_rb", "not asked for")))
    assert c.verdict(c.readings[1]) == "not tested: not asked for"
    assert c.verdict(c.readings[0]) == HOLDS  # the tested engine keeps its verdict
    assert c.agreement == "no answer: not tested on mujoco"
    # an untested reading at its counts leaves the tested one its verdict; one short of them makes it interim
    # (else the tested engine's verdict would be given at 1 run of the other's, withheld at 2 and given again)
    c2 = Conclusion("k", "q", (_reading("pybullet", False), not_tested("mujoco", "r_rb", "why", n=(2,), planned=(2,))))
    assert c2.final and c2.verdict(c2.readings[0]) == DOES_NOT_HOLD
    c3 = Conclusion("k", "q", (_reading("pybullet", True), not_tested("mujoco", "r_rb", "why", n=(1,), planned=(2,))))
    assert not c3.final and c3.verdict(c3.readings[0]) == INTERIM
    assert c3.verdict(c3.readings[1]) == "not tested: why" and c3.agreement == "no answer: not tested on mujoco"
    assert not Conclusion("k", "q", (not_tested("a", "r", "no body set"), _reading("b", True))).readings[0].interim
