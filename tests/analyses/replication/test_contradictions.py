"""A study file that contradicts its archives is refused by the report in one line, as ``study status`` refuses it.

Issue 30 section 2 item 2: with its sets swapped the report labelled the data by the file (H1
with the sets reversed). The report reads its archives through ``evolve.study.check_archives``.
"""

import shutil

import pytest

from analyses.cli.main import main
from analyses.replication.study_result import replicate
from evolve import SerialExecutor
from evolve.study import run_study
from evolve.study_file import read_study
from landscape.errors import InputError

SYNTHETIC = """
[study]
name = "synthetic"
archive = "archive"
work = "work"
[protocol]
population = 10
generations = 3
[sets.1]
problem = {factory = "rugged", args = {n_control = 6, k = 3}}
seeds = "1-3"
[sets.2]
problem = {factory = "bypass", args = {n_control = 6}}
seeds = "11-13"
[sets.3]
problem = {factory = "rugged", args = {n_control = 6, k = 3, slope = 0.2}}
seeds = "31-33"
[sets.4]
problem = {factory = "bypass", args = {n_control = 5}}
seeds = "41-43"
[sets.1t]
transplant = "2"
seeds = "51-53"
"""

BIPED = """
[study]
name = "biped"
archive = "archive"
work = "work"
[protocol]
population = 6
generations = 1
[physics]
max_steps = 60
[sets.1]
run_set = 1
seeds = [1]
[sets.2]
run_set = 2
seeds = [2]
"""

RUGGED, BYPASS = 'problem = {factory = "rugged", args = {n_control = 6, k = 3}}', \
    'problem = {factory = "bypass", args = {n_control = 6}}'
SLOPED, BYPASS5 = 'problem = {factory = "rugged", args = {n_control = 6, k = 3, slope = 0.2}}', \
    'problem = {factory = "bypass", args = {n_control = 5}}'


def _swap(text: str, a: str, b: str) -> str:
    return text.replace(a, "\0").replace(b, a).replace("\0", b)


SYNTHETIC_CASES = {
    "sets 1 and 2 swapped": _swap(SYNTHETIC, RUGGED, BYPASS),
    "sets 3 and 4 swapped": _swap(SYNTHETIC, SLOPED, BYPASS5),
    "another population": SYNTHETIC.replace("population = 10", "population = 12"),
    "another number of generations": SYNTHETIC.replace("generations = 3", "generations = 4"),
    "other elites": SYNTHETIC.replace("generations = 3", "generations = 3\nelites = 4"),
    "another mutation rate": SYNTHETIC.replace("generations = 3", "generations = 3\nmutations_mean = 2.0"),
    "another problem's arguments": SYNTHETIC.replace("n_control = 6, k = 3}", "n_control = 7, k = 3}", 1),
    "another problem": SYNTHETIC.replace('factory = "rugged", args = {n_control = 6, k = 3}}',
                                         'factory = "bypass", args = {n_control = 6}}', 1),
    "a seed the archives do not hold": SYNTHETIC.replace('seeds = "1-3"', "seeds = [1, 2, 4]"),
    "another transplant source": SYNTHETIC.replace('transplant = "2"', 'transplant = "4"'),
}
BIPED_CASES = {
    "another physics": BIPED.replace("max_steps = 60", "max_steps = 61"),
    "another run set": BIPED.replace("run_set = 2", "run_set = 4"),
    "biped sets swapped": _swap(BIPED, "run_set = 1", "run_set = 2"),
}


@pytest.fixture(scope="module")
def studies(tmp_path_factory):
    out = {}
    for name, text in (("synthetic", SYNTHETIC), ("biped", BIPED)):
        folder = tmp_path_factory.mktemp(name)
        (folder / "study.toml").write_text(text)
        run_study(read_study(folder / "study.toml"), SerialExecutor)
        out[name] = folder
    return out


@pytest.mark.parametrize("case", [*SYNTHETIC_CASES, *BIPED_CASES])
def test_a_study_file_that_contradicts_its_archives_is_refused_in_one_line(case, studies, tmp_path, capsys):
    source = studies["biped" if case in BIPED_CASES else "synthetic"]
    text = BIPED_CASES.get(case) or SYNTHETIC_CASES[case]
    folder = tmp_path / "study"
    shutil.copytree(source / "archive", folder / "archive")
    (folder / "study.toml").write_text(text)
    before = sorted(p.name for p in folder.rglob("*"))
    with pytest.raises(InputError):
        replicate(read_study(folder / "study.toml"), rescoring=False)
    assert main(["study", "status", str(folder / "study.toml")]) != 0  # the same file refused by status
    capsys.readouterr()
    code = main(["report-replication", str(folder / "study.toml"), "--no-rescore"])
    err = capsys.readouterr().err
    assert code != 0 and len(err.strip().splitlines()) == 1 and ("contradicts" in err or "does not name" in err)
    assert sorted(p.name for p in folder.rglob("*")) == before  # nothing written


def test_the_study_file_the_archives_were_made_by_is_read(studies):
    result = replicate(read_study(studies["synthetic"] / "study.toml"), rescoring=False)
    assert [len(result.runs.of(x)) for x in ("1", "2", "3", "4", "1t")] == [3, 3, 3, 3, 3]
