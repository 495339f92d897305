"""The replication's real looks and its tests' error over them: a verdict only at the planned counts holds its level."""

from pathlib import Path

from analyses.replication.looks import H1_LOOKS, H1_NAMED, H4_LOOKS, H4_NAMED, looks_table, replication_looks
from evolve.study_file import read_study

STUDY = Path(__file__).parents[3] / "reports" / "replication" / "study.toml"


def test_the_looks_end_at_the_studys_planned_counts():
    planned = {s.label: len(s.seeds) for s in read_study(STUDY).sets}
    assert H1_LOOKS[-1] == H1_NAMED[-1] == (planned["2"], planned["1"])
    assert H4_LOOKS[-1] == H4_NAMED[-1] == (planned["4"], planned["3"])
    assert set(H1_NAMED) <= set(H1_LOOKS) and set(H4_NAMED) <= set(H4_LOOKS)


def test_a_verdict_at_every_look_errs_more_than_one_at_the_planned_counts():
    result = replication_looks(draws=600, seed=1)
    rows = dict(result.rows)
    h1 = rows["H1, exact Mann-Whitney, every look, alpha 0.05"]
    assert h1.final <= 0.05 + 3 * (0.05 * 0.95 / 600) ** 0.5 < h1.any_look
    assert rows["H1, exact Mann-Whitney, every look, alpha 0.05/3"].any_look <= h1.any_look
    assert all(e.any_look >= e.final for e in rows.values())
    table = looks_table(result)
    assert len(table) == 2 + len(result.rows) and f"{h1.any_look:.4f}" in table[2]
