"""The study file: a TOML a person writes and reads, naming every run of a study.

A study is a set of run sets, each a list of seeds; every run is one lineage store of one run,
evolved from its seed under the study's protocol and physics, and archived when it completes
(:mod:`evolve.archive`). The file is the whole recipe: the same file gives the same runs, bit for
bit, on any machine and any executor. An example, the paper's Table 2 at its own scale::

    [study]
    name = "replication"
    archive = "archive"                  # compact archives, beside this file (committed)
    work = "../../scratch/replication"   # full stores (generated data, not committed)

    [protocol]                           # GAConfig.scaled(population, **the rest)
    population = 300
    generations = 299

    [physics]                            # SimConfig settings; the rest take the defaults
    solver_iterations = 20

    [stages]
    first = 10                           # stage 1: the first 10 seeds of every set

    [sets.1]
    run_set = 1
    seeds = "1001-1030"

    [sets."1t"]                          # set 1': the body of each final best of set 2, fixed
    transplant = "2"
    seeds = "5001-5030"                  # the i-th seed takes the body of set 2's i-th run

A set names what it evolves by one of ``run_set`` (the biped of Table 2, under ``[physics]``),
``problem`` (any registered problem: ``{factory = "rugged", args = {n = 8, n_optima = 3}}``) or
``transplant`` (another set whose final bests' bodies are frozen, one run per body; listed after
that set). Seeds are unique over the whole study, so no two runs share a random stream.
"""

from __future__ import annotations

import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from evolve.config import GAConfig
from evolve.study_fields import MAX_RUNS, check_label, fail, ga_of, physics_of, problem_of, seeds_of, table, text
from landscape.biped.config import SimConfig
from landscape.errors import InputError
from landscape.numerics import FMA_FLOOR, PLAIN_FLOOR

_TOP = {"study", "protocol", "physics", "stages", "sets"}
_STUDY = {"name", "description", "archive", "work", "numerics"}
_SET = {"run_set", "problem", "transplant", "seeds"}


@dataclass(frozen=True)
class RunSetPlan:
    """One set of a study: what it evolves and from which seeds.

    Attributes:
        label: The set's name in the file (``"1"``, ``"1t"``).
        seeds: Its seeds, in the file's order (the i-th run of the set).
        run_set: The biped's run set (Table 2), or ``None``.
        problem: A problem description (``{"factory", "args"}``), or ``None``.
        transplant: The label of the set whose final-best bodies this set fixes, or ``None``.
    """

    label: str
    seeds: tuple[int, ...]
    run_set: int | None = None
    problem: dict[str, Any] | None = None
    transplant: str | None = None


@dataclass(frozen=True)
class StudyFile:
    """A parsed study file (see the module docstring); paths are resolved against the file's folder.

    Attributes:
        path: The file.
        name: The study's name.
        description: A sentence for the report.
        archive: The folder of archives (committed with the study).
        work: The folder of full stores (not committed).
        ga: The protocol every run follows.
        physics: The biped's physics, whole (every setting, defaults filled in when parsed).
        sets: The sets, in the file's order.
        first_stage: Runs a set in stage 1 (``None``: one stage).
        numerics: The numerics floor every run must be evolved on (:mod:`landscape.numerics`), or
            ``None`` (any floor, but one for all the study's runs: the first archive's).
    """

    path: Path
    name: str
    description: str
    archive: Path
    work: Path
    ga: GAConfig
    physics: SimConfig
    sets: tuple[RunSetPlan, ...]
    first_stage: int | None = None
    numerics: str | None = None

    def set(self, label: str) -> RunSetPlan:
        """The set of that label."""
        return next(s for s in self.sets if s.label == label)


def _set(path: Path, label: str, value: Any, earlier: list[str]) -> tuple[RunSetPlan, Any]:
    """A set, and the problem it evolves when that can be built now (``None``: a transplant or a user's function)."""
    check_label(path, label)
    where = f"sets.{label}"
    table_ = table(path, where, value, _SET)
    if "seeds" not in table_:
        raise fail(path, where, "no seeds; add e.g. seeds = \"1001-1010\"")
    seeds = seeds_of(path, f"{where}.seeds", table_["seeds"])
    kinds = [k for k in ("run_set", "problem", "transplant") if k in table_]
    if len(kinds) != 1:
        raise fail(path, where, "give exactly one of run_set (the biped), problem or transplant"
                   + (f"; it gives {' and '.join(kinds)}" if kinds else ""))
    kind = kinds[0]
    value = table_[kind]
    if kind == "run_set":
        if not isinstance(value, int) or isinstance(value, bool) or value not in (1, 2, 3, 4):
            raise fail(path, f"{where}.run_set", f"unknown run set {value!r}; expected 1, 2, 3 or 4 (Table 2)")
        return RunSetPlan(label, seeds, run_set=value), None
    if kind == "problem":
        description, problem = problem_of(path, f"{where}.problem", value)
        return RunSetPlan(label, seeds, problem=description), problem
    if not isinstance(value, str) or value not in earlier:
        raise fail(path, f"{where}.transplant", f"{value!r} names no set listed before it; expected one of "
                   f"{', '.join(earlier) or '(none)'}")
    return RunSetPlan(label, seeds, transplant=value), None


def _loci(path: Path, sets: list[RunSetPlan], built: dict[str, Any], physics: SimConfig) -> dict[str, int]:
    """The loci each set's runs mutate (a transplant's: its donor's control loci), where known before any run."""
    from landscape.biped.problem import make_problem

    loci: dict[str, int] = {}
    for plan in sets:
        problem = make_problem(plan.run_set, physics) if plan.run_set is not None else built.get(plan.label)
        if plan.transplant is not None:
            donor = built.get(plan.transplant)
            if donor is None:
                continue
            morphology = int(donor.layout.morphology_loci.size)
            if morphology == 0:
                raise fail(path, f"sets.{plan.label}.transplant", f"set {plan.transplant} evolves no body "
                           f"({donor.name} is control-only); a transplant takes its bodies from a set that does")
            loci[plan.label] = len(donor.layout) - morphology
        elif problem is not None:
            loci[plan.label] = len(problem.layout)
        built[plan.label] = problem
    return loci


def read_study(path: str | Path) -> StudyFile:
    """Reads and checks a study file, every field, before any run; every fault is one line naming the field.

    Reading imports nothing of a user's (a problem over a registered function is built when a run needs it).

    Raises:
        InputError: If the file is missing, not TOML, or a field is unknown, missing, of the wrong type or
            out of the bounds the command line's flags have.
    """
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text())
    except FileNotFoundError:
        raise InputError(f"{p}: no such study file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{p}: cannot read it ({exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{p}: not valid TOML: {exc}") from None
    table(p, "", data, _TOP)
    study = table(p, "study", data.get("study", {}), _STUDY)
    if not isinstance(study.get("name"), str) or not study["name"]:
        raise fail(p, "study.name", "missing; name the study, e.g. name = \"replication\"")
    name = text(p, "study.name", study["name"], most=200, required=True)
    description = text(p, "study.description", study.get("description"), most=10_000, required=False)
    for key in ("archive", "work"):
        if not isinstance(study.get(key), str) or not study[key]:
            raise fail(p, f"study.{key}", "missing; give a folder relative to the study file")
        text(p, f"study.{key}", study[key], most=1000, required=True)
    numerics = study.get("numerics")
    if numerics is not None and (not isinstance(numerics, str) or not (
            numerics in (FMA_FLOOR, PLAIN_FLOOR) or re.fullmatch(r"libm [0-9a-f]{12}", numerics))):
        raise fail(p, "study.numerics", f"{numerics!r}; expected {FMA_FLOOR!r}, {PLAIN_FLOOR!r} or the 'libm "
                   "<digest>' that 'landscape --version' prints for another machine")
    folder = p.resolve().parent
    protocol = dict(table(p, "protocol", data.get("protocol", {}), set(GAConfig().to_dict())))
    ga = ga_of(p, dict(protocol))
    config = physics_of(p, dict(table(p, "physics", data.get("physics", {}), set(SimConfig.settings()))))
    stages = table(p, "stages", data.get("stages", {}), {"first"})
    first = stages.get("first")
    if first is not None and (not isinstance(first, int) or isinstance(first, bool) or not 1 <= first <= MAX_RUNS):
        raise fail(p, "stages.first", f"{first!r}; expected a whole number of runs a set, 1 to {MAX_RUNS:,}")
    raw_sets = data.get("sets")
    if not isinstance(raw_sets, dict) or not raw_sets:
        raise fail(p, "sets", "no sets; add at least one, e.g. [sets.1] with run_set = 1 and seeds")
    sets: list[RunSetPlan] = []
    built: dict[str, Any] = {}
    owner: dict[int, str] = {}
    for label, value in raw_sets.items():
        plan, problem = _set(p, label, value, [s.label for s in sets])
        built[label] = problem
        for seed in plan.seeds:
            if seed in owner:
                where = "the same set" if owner[seed] == label else f"sets.{owner[seed]}"
                raise fail(p, f"sets.{label}.seeds", f"seed {seed} is given twice (also in {where}); every run "
                           "needs a seed of its own")
            owner[seed] = label
        sets.append(plan)
    for plan in sets:
        if plan.transplant is not None and len(plan.seeds) > len(next(s for s in sets if s.label == plan.transplant)
                                                                  .seeds):
            raise fail(p, f"sets.{plan.label}.seeds", f"{len(plan.seeds)} seeds, but set {plan.transplant} has "
                       "fewer runs to take bodies from")
    for label, n in _loci(p, sets, built, config).items():
        if "mutations_mean" in protocol and ga.mutations_mean > n:  # as --mutations: at most the genome's loci
            raise fail(p, "protocol.mutations_mean", f"{ga.mutations_mean:g} is more than the {n} loci set {label}'s "
                       f"runs mutate; expected at most {n}")
    archive, work = (folder / study["archive"]).resolve(), (folder / study["work"]).resolve()
    if archive == work:
        raise fail(p, "study.work", "is the archive folder too; give the full stores a folder of their own")
    return StudyFile(path=p, name=name, description=description, archive=archive, work=work,
                     ga=ga, physics=config, sets=tuple(sets), first_stage=first, numerics=numerics)


def check_folders(study: StudyFile, *, write: bool) -> None:
    """The archive and work folders are folders (or can be made), and writable for ``run``: before any run.

    Raises:
        InputError: Naming the field, the file in the way or the folder that cannot be written.
    """
    for key, folder in (("archive", study.archive), ("work", study.work)):
        there = folder
        while not there.exists() and there != there.parent:
            there = there.parent
        if not there.is_dir():
            raise InputError(f"{study.path}: study.{key}: {folder} cannot be a folder: {there} is a file; move it "
                             f"or give study.{key} another folder")
        if write and not os.access(there, os.W_OK | os.X_OK):
            raise InputError(f"{study.path}: study.{key}: {there} is read-only, so {folder} cannot be written; "
                             f"make it writable or give study.{key} another folder")
