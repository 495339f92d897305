"""Every field of a study file is checked when it is read, with the command line's bounds, importing nothing."""

import sys

import pytest

from evolve.study_file import read_study
from landscape.bounds import MAX_LABEL, MAX_STEPS
from landscape.errors import InputError
from tests.evolve.test_study import STUDY, _study


@pytest.mark.parametrize(("old", "new", "message"), [
    ("[sets.a]", '[sets."/../../../../ext/evil"]', r"sets\.\"/\.\./.*cannot name a file"),
    ("[sets.a]", '[sets."a/b"]', r"cannot name a file"),
    ("[sets.a]", '[sets.".."]', r"cannot name a file"),
    ("[sets.a]", '[sets."a\\u0000b"]', r"cannot name a file"),
    ("[sets.a]", '[sets."a\\nb"]', r"cannot name a file"),
    ("[sets.a]", '[sets.""]', r"cannot name a file"),
    ("[sets.a]", f'[sets.{"x" * 300}]', rf"1 to {MAX_LABEL} letters"),
    ("n_control = 8, k = 3", "n_control = 1000000000, k = 3", r"sets\.a\.problem: .*n_control=1000000000 is out of "
                                                               r"range; expected 0 to 1,000"),
    ("population = 12", "population = 12\ntournament = 1000", r"protocol\.tournament: 1000 is above the 6 elites"),
    ("population = 12", "population = 12\nmutations_mean = 1000", r"protocol\.mutations_mean: 1000 is more than "
                                                                   r"the 9 loci set a's runs mutate"),
    ("[stages]", "[physics]\nmax_steps = 1000000000000\n[stages]", rf"physics\.max_steps: .* above the "
                                                                    rf"{MAX_STEPS:,} allowed"),
    ("[stages]", "[physics]\nstarts = 1.5\n[stages]", r"physics\.starts: 1\.5 is not a whole number"),
    ("[stages]", "[physics]\nself_collision = 1\n[stages]", r"physics\.self_collision: 1 is not true or false"),
    ("[stages]", "[physics]\nsolver = 3\n[stages]", r"physics\.solver: 3 is not a word"),
    ("population = 12", "population = 12.5", r"protocol\.population: 12\.5 is not a whole number"),
    ("population = 12", "population = true", r"protocol\.population: True is not a whole number"),
    ("generations = 4", "generations = -1", r"protocol\.generations: -1 is out of range"),
    ("generations = 4", 'generations = "4"', r"protocol\.generations: '4' is not a whole number"),
    ("population = 12", "population = 12\nelites = 12", r"protocol\.elites: elites is 12"),
    ("population = 12", "population = 12\nreuse_clones = 2", r"protocol\.reuse_clones: 2 is not true or false"),
    ("first = 1", "first = 100000", r"stages\.first: 100000; expected a whole number of runs a set, 1 to 10,000"),
    ('name = "tiny"', 'name = "a\\nb"', r"study\.name: .*one line"),
    ('name = "tiny"', 'name = "tiny"\ndescription = 3', r"study\.description: 3; expected a non-empty string"),
    ('work = "work"', 'work = "w\\u0000"', r"study\.work: .*without NUL"),
    ('work = "work"', 'work = "archive"', r"study\.work: is the archive folder too"),
    ('factory = "rugged"', 'factory = "nosuch"', r"sets\.a\.problem\.factory: 'nosuch' is not a registered"),
])
def test_each_field_is_refused_in_one_line_naming_it(tmp_path, old, new, message):
    assert old in STUDY
    path = _study(tmp_path / "s", STUDY.replace(old, new, 1))
    with pytest.raises(InputError, match=message) as info:
        read_study(path)
    assert "\n" not in str(info.value) and "Traceback" not in str(info.value)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["s", "study.toml"]


def test_a_transplant_of_a_set_without_a_body_is_refused_when_read(tmp_path):
    text = STUDY.replace('problem = {factory = "bypass", args = {n_control = 4}}', "run_set = 1")
    with pytest.raises(InputError, match=r"sets\.bt\.transplant: set b evolves no body"):
        read_study(_study(tmp_path, text))


def test_reading_a_study_file_imports_no_module_of_a_users(tmp_path):
    name = "study_fields_probe_module"
    (tmp_path / f"{name}.py").write_text("import sys\nsys.modules[__name__].imported = True\nraise SystemExit(3)\n")
    sys.path.insert(0, str(tmp_path))
    try:
        text = STUDY.replace('problem = {factory = "rugged", args = {n_control = 8, k = 3}}',
                             f'problem = {{factory = "function", args = {{function = "{name}:x", layout = [], '
                             'name = "f", config = {}}}')
        study = read_study(_study(tmp_path / "s", text))
        assert name not in sys.modules
        assert study.set("a").problem["args"]["function"] == f"{name}:x"
        own = STUDY.replace('factory = "rugged"', f'factory = "{name}:make"')
        assert read_study(_study(tmp_path / "u", own)).set("a").problem["factory"] == f"{name}:make"
        assert name not in sys.modules
        bad = text.replace(f"{name}:x", "not a key")
        with pytest.raises(InputError, match=r"sets\.a\.problem\.args\.function: 'not a key'"):
            read_study(_study(tmp_path / "t", bad))
    finally:
        sys.path.remove(str(tmp_path))
