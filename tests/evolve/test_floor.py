"""The numerics floor: named by each machine, recorded with each run, never mixed in a run or a study."""

import hashlib
import json
import os
import platform
import subprocess
import sys
from pathlib import Path

import pytest

import evolve.runs
import evolve.study
from evolve import SerialExecutor, open_store
from evolve.cache import problem_key
from evolve.provenance import versions
from evolve.study_file import read_study
from evolve.study_numerics import check_floor
from landscape.errors import InputError
from landscape.numerics import FMA_FLOOR, PLAIN_FLOOR, floor_of, numerics_floor
from landscape.registry import normalize
from tests.evolve.helpers import GA, SYNTHETIC, dump, evolve_store

_GLIBC_FMA = (platform.machine() == "x86_64" and platform.libc_ver()[0] == "glibc"
              and " fma " in Path("/proc/cpuinfo").read_text().replace("\n", " ") + " ")


@pytest.mark.skipif(not _GLIBC_FMA, reason="the two glibc variants are those of x86-64 CPUs with FMA")
def test_this_machine_and_its_plain_variant_are_told_apart():
    assert numerics_floor() == FMA_FLOOR
    env = {**os.environ, "GLIBC_TUNABLES": "glibc.cpu.hwcaps=-FMA"}
    out = subprocess.run([sys.executable, "-c", "from landscape.numerics import numerics_floor as f; print(f())"],
                         env=env, capture_output=True, text=True, check=True).stdout.strip()
    assert out == PLAIN_FLOOR


def test_a_run_records_its_floor_and_old_runs_read_as_the_fma_floor(tmp_path):
    evolve_store(tmp_path / "s.db", SerialExecutor(SYNTHETIC), problem=SYNTHETIC, ga=GA)
    con = open_store(tmp_path / "s.db", mode="read")
    (text,) = con.execute("SELECT versions FROM runs").fetchone()
    con.close()
    assert json.loads(text)["numerics"] == numerics_floor() == versions()["numerics"]
    assert floor_of({"numpy": "2.4.6"}) == FMA_FLOOR


def test_a_run_is_not_continued_on_another_floor(tmp_path, monkeypatch):
    path = tmp_path / "s.db"
    evolve_store(path, SerialExecutor(SYNTHETIC), problem=SYNTHETIC, ga=GA)
    con = open_store(path, mode="append")
    with con:
        con.execute("UPDATE runs SET status = 'stopped'")
    con.close()
    before = dump(path)
    monkeypatch.setattr(evolve.runs, "versions", lambda: {**versions(), "numerics": "libm 0123456789ab"})
    con = open_store(path, mode="append")
    with pytest.raises(InputError, match=r"run 0 was evolved on numerics .* resume it on a machine of its floor"):
        evolve.runs.evolve_runs(con, [0], lambda p: SerialExecutor(p))
    con.close()
    assert dump(path) == before


_STUDY = """
[study]
name = "tiny"
archive = "archive"
work = "work"
{numerics}

[protocol]
population = 12
generations = 2

[sets.a]
problem = {{factory = "rugged", args = {{n_control = 8, k = 3}}}}
seeds = [1]
"""


def test_a_study_pinned_to_another_floor_is_refused_before_any_run(tmp_path):
    f = tmp_path / "s.toml"
    other = PLAIN_FLOOR if numerics_floor() != PLAIN_FLOOR else FMA_FLOOR
    f.write_text(_STUDY.format(numerics=f'numerics = "{other}"'))
    study = read_study(f)
    with pytest.raises(InputError, match="this machine evaluates on numerics"):
        evolve.study.run_study(study, lambda p: SerialExecutor(p))
    assert not (tmp_path / "archive").exists() and not (tmp_path / "work").exists()
    f.write_text(_STUDY.format(numerics=f'numerics = "{numerics_floor()}"'))
    assert check_floor(read_study(f), {}) == numerics_floor()


def test_a_bad_pinned_floor_is_one_line(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text(_STUDY.format(numerics='numerics = "fast"'))
    with pytest.raises(InputError, match=r"study.numerics: 'fast'; expected"):
        read_study(f)


def test_caches_of_the_fma_floor_keep_their_keys(monkeypatch):
    # the key of every cache written before floors were recorded: the problem and two versions
    v = versions()
    old = hashlib.sha256(json.dumps({"problem": normalize(SYNTHETIC.describe()), "pybullet": v["pybullet"],
                                     "numpy": v["numpy"]}, sort_keys=True).encode()).hexdigest()
    import evolve.provenance
    monkeypatch.setattr(evolve.provenance, "numerics_floor", lambda: FMA_FLOOR)
    assert problem_key(SYNTHETIC.describe()) == old
    monkeypatch.setattr(evolve.provenance, "numerics_floor", lambda: PLAIN_FLOOR)
    assert problem_key(SYNTHETIC.describe()) != old
