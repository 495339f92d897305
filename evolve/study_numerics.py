"""A study never mixes what decides its runs' bits: one numerics floor, and one MuJoCo where it uses MuJoCo.

Either, changed midway, would make the study's later runs of another landscape than its first:
the same seeds, other bits. The floor is :mod:`landscape.numerics`'; MuJoCo's version is recorded
with every run (:func:`evolve.provenance.versions`) and decides a MuJoCo run's bits as pybullet's
decides a pybullet run's.
"""

from __future__ import annotations

import json
from contextlib import closing
from pathlib import Path

from evolve.provenance import mujoco_version_of, versions
from evolve.store import open_store
from evolve.study_file import StudyFile
from landscape.errors import InputError
from landscape.numerics import floor_of


def _one(study: StudyFile, what: str, made: dict[str, str]) -> str | None:
    """The one value the archives share (``None`` for none), refused if two archives differ."""
    if len(made) > 1:
        (a, x), (b, y) = list(made.items())[:2]
        raise InputError(f"{study.path.name}: archive {x} was evolved on {what} {a!r} and {y} on {b!r}; a study's "
                         f"runs must share one {what}: move the odd ones out of the archive folder")
    return next(iter(made), None)


def check_floor(study: StudyFile, archives: dict[str, Path]) -> str:
    """The floor the study's runs are on, refused unless it is this machine's, and so is MuJoCo's version.

    Raises:
        InputError: If this machine's floor is not the study file's ``numerics``, or (with none
            pinned) not the floor of the archives already made, or the archives disagree; the same
            for MuJoCo's version among the archives that use MuJoCo.
    """
    floors: dict[str, str] = {}
    engines: dict[str, str] = {}
    for name, path in archives.items():
        with closing(open_store(path, mode="read")) as con:
            text, problem = con.execute("SELECT versions, problem FROM runs WHERE run = 0").fetchone()
        recorded = json.loads(text)
        floors.setdefault(floor_of(recorded), name)
        made = mujoco_version_of(recorded, json.loads(problem))
        if made is not None:
            engines.setdefault(made, name)
    here = versions()
    shared = _one(study, "numerics", floors)
    wanted = study.numerics if study.numerics is not None else shared
    if wanted is not None and here["numerics"] != wanted:
        raise InputError(f"{study.path.name}: this machine evaluates on numerics {here['numerics']!r}, the study's "
                         f"runs on {wanted!r}; evolve its runs on a machine of that floor (x86-64 CPUs with FMA and "
                         "AVX2 under glibc give the FMA variants)")
    engine = _one(study, "MuJoCo", engines)
    if engine is not None and "mujoco" in here and here["mujoco"] != engine:  # none here: the rebuild says so
        raise InputError(f"{study.path.name}: its runs were evolved under MuJoCo {engine} and this machine has "
                         f"{here['mujoco']}; pip install mujoco=={engine} to go on with it")
    return here["numerics"]
