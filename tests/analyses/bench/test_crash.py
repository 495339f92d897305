"""The crash audit, at a tiny scale: kills as a store is made, as a pool starts and at random, all taken out whole."""

from analyses.bench.crash import MOMENTS, crash_test, format_crash_test

TINY = ("--run-set", "2", "--steps", "60", "--population", "8", "--generations", "3", "--seed", "2")


def test_every_kind_of_kill_is_taken_out_identical_with_no_orphan():
    result = crash_test(4, worker_kills=1, seed=1, evolution=TINY)
    kills = result["kills"]
    assert [k["moment"] for k in kills] == list(MOMENTS[:4]) and [k["workers"] for k in kills] == [1, 2, 1, 2]
    for k in kills:
        assert k["identical"] and k["orphans"] == 0, k
        assert (k["state"] == "absent") == (k["way_out"] == "rerun"), k
        assert k["way_out"] != "force" or k["refusal"], k
    pool = kills[1]
    assert pool["children"] >= 2  # it had its workers (and the resource tracker) when it was killed
    assert result["worker_kills"] == [{"after_s": result["worker_kills"][0]["after_s"], "finished": True,
                                       "identical": True}]
    text = format_crash_test(result)
    assert "identical after the way out: 4/4" in text and "orphans 60 s after their kill: 0 of" in text
    assert "finished by itself 1/1, identical 1/1" in text
