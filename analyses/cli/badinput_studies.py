"""The study files of the bad-input sweep (:mod:`analyses.cli.badinput`): every field of a study file, given wrong.

:data:`BASE` is a valid study (a synthetic set, a biped set and a transplant of it); each variant of
:func:`study_variants` changes one field to something a study must refuse when the file is read,
before any run: a label that names another folder or no file, a number of the wrong type or beyond
the command line's bound, a folder that is a file, a module that is not there. The sweep writes
each to ``studies/NAME.toml`` and gives it to every command that reads a study file.
"""

from __future__ import annotations

from landscape.biped.config import SimConfig

BASE = """[study]
name = "sweep"
archive = "archive"
work = "work"

[protocol]
population = 8
generations = 1

[physics]
max_steps = 100

[stages]
first = 1

[sets.a]
problem = {factory = "bypass", args = {n_control = 3}}
seeds = "1-2"

[sets.b]
run_set = 2
seeds = [11]

[sets.bt]
transplant = "b"
seeds = [21]
"""

STUDY_COMMANDS = (("study", "run"), ("study", "status"), ("study", "digest"), ("report-replication",))
"""Every command that reads a study file."""

_WRONG_TYPE = {bool: "1", int: "1.5", float: '"x"', str: "3"}
"""A value of the wrong type for a setting whose default is of each type."""

_PHYSICS_RANGE = {
    "max_steps": ("0", "1000000000000"), "time_step": ("1.0", "0.0"), "solver_iterations": ("0",),
    "solver": ('"newton"',), "solver_inner_iterations": ("0",), "solver_residual_threshold": ("-1.0",),
    "global_cfm": ("-1.0",), "servo_mode": ('"velocity"',), "servo_damping": ("0.0",), "gravity": ("nan", "inf"),
    "spinning_friction": ("-1.0",), "servo_force": ("0.0",), "servo_time_constant": ("-1.0",),
    "weight_scale": ("0.0",), "fall_rule": ('"sideways"',), "starts": ("0", "100000"), "start_lean": ("1.0", "0.0"),
    "friction": ("inf",), "blowup_limit": ("nan",),
}
"""Values out of each physics setting's range (the command line's ``--physics`` bounds)."""

_MUJOCO_RANGE = {
    "mujoco_substeps": ("0", "65"), "mujoco_iterations": ("0",), "mujoco_tolerance": ("-1.0",),
    "mujoco_contact_timeconst": ("0.001",), "mujoco_contact_dampratio": ("0.0",), "mujoco_contact_dmin": ("0.99",),
    "mujoco_contact_dmax": ("1.0",), "mujoco_contact_width": ("0.0",), "mujoco_impratio": ("0.5",),
    "mujoco_noslip_iterations": ("-1",), "mujoco_cone": ('"round"',), "mujoco_servo": ('"spring"',),
    "solver": ('"dantzig"',),
}
"""Values refused under ``engine = "mujoco"`` (out of range, or pybullet's solver given to MuJoCo)."""

_TO_PYBULLET = {"mujoco_substeps": "8", "mujoco_cone": '"elliptic"', "mujoco_impratio": "10.0"}
"""Valid MuJoCo settings, refused in a study of the default engine, pybullet."""

_PROTOCOL = {
    "population": ("12.5", "true", '"8"', "3", "1000000000", "-1"), "generations": ("-1", "1.5", "1000000"),
    "elites": ("0", "8", "1.5"), "crossover_pairs": ("-1", "100"), "mutants": ("-1",),
    "tournament": ("0", "1000", "true"), "mutations_mean": ("0", "nan", "inf", "1000", '"5"'),
    "reuse_clones": ("2", '"yes"'), "populaton": ("8",),
}
"""Bad values of each protocol key (and a misspelt key)."""

_LABELS = ("/../../../../../ext/evil2", "a/b", "..", ".hidden", "a\\u0000b", "a\\nb", "", "x" * 300, "a b", "..a",
           "a..b", "é")
"""Set labels that cannot name a file of the study's folder."""

_SEEDS = ('""', '"5-1"', '"a"', "[1.5]", "[-1]", '"1-20000"', "[true]", "[1, 1]", "[11]", "3", "[]")
"""Bad seeds of set a (``[11]`` is set b's seed)."""

_PROBLEMS = ('{factory = "bypass", args = {n_control = 1000000000}}', '{factory = "nosuch"}',
             '{factory = "bypass", args = 3}', '{factory = "bypass", args = {n_control = 3}, extra = 1}',
             '{factory = "bypass", args = {nope = 1}}', '{factory = "bypass", args = {n_control = "abc"}}',
             '{factory = "bypass", args = {n_control = 600, n_morphology = 600}}', '{factory = 3}', '"bypass"',
             '{factory = "function", args = {function = "not a key", layout = [], name = "f", config = {}}}',
             '{factory = "function", args = {function = "no_such_module_here:f", layout = [], name = "f", '
             'config = {}}}', '{factory = "no_such_module_here:make"}', '{factory = "x:"}',
             '{factory = "rugged", args = {k = 0}}', '{factory = "multilinear", args = {order = 0}}')
"""Bad problems of set a: bounds, names, forms, and modules that are not there (found, never imported)."""


def _replace(old: str, new: str) -> str:
    assert old in BASE, old
    return BASE.replace(old, new, 1)


def study_variants() -> dict[str, str]:
    """Each bad study file by a name of its own (the file is ``studies/NAME.toml``)."""
    out: dict[str, str] = {}
    for i, label in enumerate(_LABELS):
        out[f"label{i}"] = _replace("[sets.a]", f'[sets."{label}"]')
    for key, values in _PROTOCOL.items():
        for i, v in enumerate(values):
            out[f"protocol-{key}{i}"] = _replace("generations = 1\n", f"generations = 1\n{key} = {v}\n")
    defaults = SimConfig.settings()
    for key, default in defaults.items():
        wrong = _WRONG_TYPE[float] if default is None else _WRONG_TYPE[type(default)]
        for i, v in enumerate((wrong, *_PHYSICS_RANGE.get(key, ()))):
            line = f"{key} = {v}\n"
            out[f"physics-{key}{i}"] = (_replace("max_steps = 100\n", line) if key == "max_steps" else
                                        _replace("max_steps = 100\n", "max_steps = 100\n" + line))
    out["physics-unknown"] = _replace("max_steps = 100\n", "max_steps = 100\nsteps = 3\n")
    out["physics-engine-unknown"] = _replace("max_steps = 100\n", 'max_steps = 100\nengine = "ode"\n')
    for key, v in _TO_PYBULLET.items():
        out[f"physics-pybullet-{key}"] = _replace("max_steps = 100\n", f"max_steps = 100\n{key} = {v}\n")
    for key, values in _MUJOCO_RANGE.items():
        for i, v in enumerate(values):
            out[f"physics-mujoco-{key}{i}"] = _replace("max_steps = 100\n",
                                                       f'max_steps = 100\nengine = "mujoco"\n{key} = {v}\n')
    for i, v in enumerate(_SEEDS):
        out[f"seeds{i}"] = _replace('seeds = "1-2"', f"seeds = {v}")
    out["seeds-missing"] = _replace('seeds = "1-2"\n', "")
    for i, v in enumerate(_PROBLEMS):
        out[f"problem{i}"] = _replace('problem = {factory = "bypass", args = {n_control = 3}}', f"problem = {v}")
    for i, v in enumerate(("0", "5", '"1"', "1.5", "true")):
        out[f"run_set{i}"] = _replace("run_set = 2", f"run_set = {v}")
    out["kinds-two"] = _replace("run_set = 2", 'run_set = 2\nproblem = {factory = "bypass"}')
    out["kinds-none"] = _replace("run_set = 2\n", "")
    for i, v in enumerate(('"z"', '"bt"', "3", '"b/../a"')):
        out[f"transplant{i}"] = _replace('transplant = "b"', f"transplant = {v}")
    out["transplant-no-body"] = _replace("run_set = 2", "run_set = 1")
    out["transplant-more-seeds"] = _replace("seeds = [21]", "seeds = [21, 22]")
    for i, v in enumerate(("0", "1.5", "100000", '"1"')):
        out[f"stages{i}"] = _replace("first = 1", f"first = {v}")
    out["stages-unknown"] = _replace("first = 1", "first = 1\nsecond = 2")
    for key, values in (("name", ('""', "3", '"a\\nb"', f'"{"n" * 300}"')), ("archive", ('""', "3", '"a\\u0000"')),
                        ("work", ('""', '"archive"', '"w\\u0000"'))):
        for i, v in enumerate(values):
            out[f"study-{key}{i}"] = _replace(f'{key} = "{"sweep" if key == "name" else key}"', f"{key} = {v}")
    for key in ("name", "archive", "work"):
        out[f"study-{key}-missing"] = _replace(f'{key} = "{"sweep" if key == "name" else key}"\n', "")
    out["study-description"] = _replace('name = "sweep"', 'name = "sweep"\ndescription = 3')
    out["study-numerics0"] = _replace('name = "sweep"', 'name = "sweep"\nnumerics = "fast"')
    out["study-numerics1"] = _replace('name = "sweep"', 'name = "sweep"\nnumerics = 3')
    out["study-unknown"] = _replace('name = "sweep"', 'name = "sweep"\nowner = "me"')
    out["archive-a-file"] = _replace('archive = "archive"', 'archive = "../afile"')
    out["archive-under-a-file"] = _replace('archive = "archive"', 'archive = "../afile/a"')
    out["work-a-file"] = _replace('work = "work"', 'work = "../afile"')
    out["work-under-a-file"] = _replace('work = "work"', 'work = "../afile/w"')
    out["archive-read-only"] = _replace('archive = "archive"', 'archive = "../ro/archive"')
    out["work-read-only"] = _replace('work = "work"', 'work = "../ro"')
    out["top-unknown"] = BASE + "\n[extra]\nx = 1\n"
    out["no-sets"] = BASE[:BASE.index("[sets.a]")]
    out["sets-not-a-table"] = BASE[:BASE.index("[sets.a]")] + "sets = 3\n"
    out["protocol-not-a-table"] = _replace("[protocol]\npopulation = 8\ngenerations = 1\n", "protocol = 3\n")
    out["toml-syntax"] = _replace("[stages]", "[stages")
    out["empty"] = ""
    return out


ENGINE_STUDIES = {
    "engines-mujoco": BASE.replace("max_steps = 100\n", 'max_steps = 100\nengine = "mujoco"\n'),
    "engines-other-set": BASE[:BASE.index("[sets.bt]")].replace("max_steps = 100\n", 'max_steps = 100\nengine = '
                                                                '"mujoco"\n').replace("run_set = 2", "run_set = 1"),
    "engines-protocol": BASE.replace("max_steps = 100\n", 'max_steps = 100\nengine = "mujoco"\n').replace(
        "population = 8", "population = 10"),
    "engines-steps": BASE.replace("max_steps = 100\n", 'max_steps = 90\nengine = "mujoco"\n'),
}
"""Valid study files for ``report-engines``: the base under MuJoCo (no archive yet), MuJoCo with only run set 1
(none in common with the base's run set 2), at another population, and at other steps."""

READ_ONLY = ("archive-read-only", "work-read-only")
"""The variants that need a read-only folder ``ro`` beside ``studies`` (not made where none can be)."""
