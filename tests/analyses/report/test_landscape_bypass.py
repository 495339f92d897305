"""The landscape report's bypass table shows the barriers its verdicts and test use, and every replicate's."""

import csv

import numpy as np

from analyses.bypass.detector import detect
from analyses.bypass.pairs import pairs_test
from analyses.bypass.path import PathSettings
from analyses.bypass.share import share_bound
from analyses.output.report_folder import ReportFolder
from analyses.report.conclusions import bypass_finding
from analyses.report.landscape import _bypass, _share
from analyses.report.landscape_group import BypassStudy, GroupStudy
from analyses.report.landscape_study import LandscapeSettings
from evolve import Evaluator
from evolve.lineage import Individual
from landscape.synthetic import bypass_family_peaks
from tests.analyses.bypass.run_set_stores import member


def _individual(i, genome):
    return Individual(i, 0, 0, "initial", None, None, None, genome, 1.0, 0, "none", None, ())


def test_the_table_shows_the_best_replicates_and_the_medians_beside(tmp_path):
    p = member("control")
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        d = detect(ev, a, b, replicates=3, settings=PathSettings(budget=300), seed=0)
    assert d.decision is not None and d.decision.frozen < d.frozen_median  # a pair where the two differ
    test = pairs_test([d])
    study = BypassStudy(((_individual(1, a), _individual(2, b), "improvement"),), (d,), test,
                        bypass_finding("x", test, [d.difference]))
    group = GroupStudy("problem x", "x", "x", 2, None, False, 2, (), None, study, (), ())
    lines = _bypass(study, group, LandscapeSettings(budget=300, replicates=3), ReportFolder(tmp_path), None)
    text = "\n".join(lines)
    assert "the best of 3 re-measured searches, as the verdict and the test use them" in text
    assert "median over 3 searches)" not in text and "jagged" not in text  # not simulated: no word on chaos
    (row,) = csv.DictReader((tmp_path / "x-bypass.csv").open())
    assert float(row["frozen"]) == d.decision.frozen == min(d.frozen) and float(row["free"]) == d.decision.free
    assert float(row["frozen median"]) == d.frozen_median == float(np.median(d.frozen))
    reps = list(csv.DictReader((tmp_path / "x-bypass-replicates.csv").open()))
    assert [float(r["frozen"]) for r in reps] == list(d.frozen) and [float(r["free"]) for r in reps] == list(d.free)
    simulated = GroupStudy("run set 2", "y", "y", 2, None, True, 2, (), None, study, (), ())
    assert "jagged" in "\n".join(_bypass(study, simulated, LandscapeSettings(budget=300, replicates=3),
                                         ReportFolder(tmp_path), None))


def test_the_share_is_bounded_at_a_joint_confidence():
    text = _share(0, 7, (20, 20), "3 body loci")
    b = share_bound(0, 7, rate=(20, 20))
    assert f"at most {b.share_upper:.2f} hold a bypass" in text and "together at 95%" in text
    assert f"at most {b.verdict_upper:.2f} of such pairs would get a bypass verdict" in text
    assert b.share_upper > 0.40  # a ratio of two 95 % bounds said 0.40 for 0 of 7 (landscape-structure, first made)
