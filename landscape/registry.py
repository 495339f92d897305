"""Problems that rebuild themselves from a description: the recipe every store keeps.

A problem's ``describe()`` gives a JSON-ready dict::

    {"factory": "biped", "args": {"run_set": 2, "config": {...}}, "name": "biped-set2", "genome_length": 63}

``factory`` names a function registered here with :func:`register_problem`, and ``args`` are its
keyword arguments, JSON values only. :func:`rebuild` calls the factory and checks that the problem
it gets has the stored name and genome length, so a store, a cache or a worker process turns the
description back into a problem that evaluates every genome to the same bits
(:func:`landscape.check_problem` checks that round trip).

Built-in factories: ``bypass``, ``rugged`` and ``multilinear`` (:mod:`landscape.synthetic`),
``funnels`` (:mod:`landscape.funnels`), ``subspace`` (:func:`landscape.freeze`) and ``function``
(a :class:`landscape.FunctionProblem` over a function registered with :func:`register_function`)
are registered when ``landscape`` is imported; ``biped`` (:func:`landscape.make_problem`) when
:mod:`landscape.biped` is, which the registry does itself the first time a description names it,
so the core needs no physics and a biped's store still rebuilds with no import by the caller.

A factory may also say what its descriptions hold (:func:`run_set_of`, :func:`physics_of`), so a
store's runs are grouped and their physics stated without rebuilding them, and without asking
which factory made them.

A problem from outside the tree is named by its factory's import path, ``module:factory``: a
factory decorated with :func:`register_problem` (or a fitness function with
:func:`register_function`, the genome's layout then given by ``control`` and ``morphology``
counts), in a module imported from the path or the working directory, or one an installed
package declares in the entry-point group ``landscape.problems`` (found by the entry point's
name). Its description is ``{"factory": "module:factory", "args": ..., "package": ...}``
(:class:`~landscape.imported_problem.ImportedProblem`), so any process rebuilds it by importing
that module, and a reader that cannot says which module is missing and how to get it. Only a
decorated or declared factory is ever called: a store cannot make this process call any other
function of a module it names (importing the module does run its top-level code, as any plugin's).

Descriptions written before the registry (lineage stores of schema version 1: ``name``,
``run_set``, ``genome_length`` and ``config``, no ``factory``) are read as the biped's.
"""

from __future__ import annotations

import importlib
import inspect
import os
import sys
from collections.abc import Callable, Mapping
from importlib import metadata
from typing import Any, TypeVar

from landscape.errors import InputError
from landscape.genome import GenomeLayout
from landscape.imported_problem import ImportedProblem
from landscape.problem import Problem, fitness_unit, summary_columns

F = TypeVar("F", bound=Callable[..., Any])

Reader = Callable[[Mapping[str, Any]], Any]

_FACTORIES: dict[str, Callable[..., Any]] = {}
_READERS: dict[str, dict[str, Reader]] = {}
_FUNCTIONS: dict[str, Callable[..., Any]] = {}
_ELSEWHERE: dict[str, str] = {"biped": "landscape.biped.problem"}
"""Built-in factories registered by a module the core does not import: imported when named."""


def register_problem(name: str | F | None = None, *, run_set: Reader | None = None, physics: Reader | None = None,
                     unit: Reader | None = None, columns: Reader | None = None) -> Any:
    """Registers a problem factory under ``name`` (a decorator, also used bare: ``@register_problem``).

    The factory takes JSON-ready keyword arguments and returns a problem whose ``describe()``
    names ``name`` and those arguments. A factory outside the tree is named on the command line
    and in stores by ``module:factory`` (its import path), whatever its ``name``, and its
    problem's own ``describe()`` is not needed.

    Args:
        name: The factory's name in descriptions (default: ``module:qualname``).
        run_set: For a problem that is one of the paper's run sets: its number, from the args.
        physics: For a simulated problem: its physics settings, JSON-ready, from the args.
        unit: Its fitness unit, from the args (see :func:`landscape.problem.fitness_unit`).
        columns: Its evaluations' summary columns, from the args (:data:`landscape.problem.SUMMARY_COLUMNS`).

    Raises:
        ValueError: If another factory already has the name.
    """
    if callable(name):  # bare @register_problem
        return register_problem()(name)

    def decorate(factory: F) -> F:
        key = function_key(factory) if name is None else name
        if _FACTORIES.get(key, factory) is not factory:
            raise ValueError(f"a problem factory named {key!r} is already registered")
        _FACTORIES[key] = factory
        _READERS[key] = {k: f for k, f in (("run_set", run_set), ("physics", physics), ("unit", unit),
                                           ("columns", columns)) if f is not None}
        return factory

    return decorate


def registered_problems() -> tuple[str, ...]:
    """The names of the registered problem factories (and of the built-in ones not yet imported), sorted."""
    return tuple(sorted({*_FACTORIES, *_ELSEWHERE}))


def _load(name: object) -> bool:
    """Whether a factory of that name is registered, importing a built-in one's module if need be."""
    if isinstance(name, str) and name not in _FACTORIES and name in _ELSEWHERE:
        importlib.import_module(_ELSEWHERE[name])
    return name in _FACTORIES


def function_key(function: Callable[..., Any]) -> str:
    """``module:qualname`` of a function: how a description names it."""
    return f"{getattr(function, '__module__', '?')}:{getattr(function, '__qualname__', '?')}"


def register_function(function: F) -> F:
    """Registers a module-level fitness function, so a FunctionProblem over it can be rebuilt.

    A description names the function by ``module:qualname``; :func:`rebuild` imports the module
    and accepts the function only if it was registered, so a store can never make this process call
    an unregistered function. Importing the module does run its top-level code: rebuild only
    descriptions from stores you trust, as with any plugin.

    Raises:
        ValueError: For a lambda, a nested function, or one defined in the script being run
            (``__main__``), which no other process can import.
    """
    key = function_key(function)
    if "<" in key:
        raise ValueError(f"{key} cannot be registered: only a module-level function can be imported again")
    if key.startswith(("__main__:", "__mp_main__:")):
        raise ValueError(f"{key} cannot be registered: a worker or a later command cannot import the script being "
                         "run; define the function in a module and import it")
    _FUNCTIONS[key] = function
    return function


def is_registered(function: Callable[..., Any]) -> bool:
    """Whether this very function was registered with :func:`register_function`."""
    return _FUNCTIONS.get(function_key(function)) is function


def registered_function(key: str) -> Callable[..., Any]:
    """The function registered as ``module:qualname``, importing its module if need be.

    Raises:
        InputError: If the module cannot be imported or the function was never registered.
    """
    if key not in _FUNCTIONS:
        module = key.partition(":")[0]
        try:
            importlib.import_module(module)
        except ImportError as exc:
            raise InputError(f"function {key} cannot be rebuilt: module {module!r} does not import ({exc})") from None
    if key not in _FUNCTIONS:
        raise InputError(f"function {key} is not registered; decorate it with @landscape.register_function")
    return _FUNCTIONS[key]


def normalize(description: Mapping[str, Any]) -> dict[str, Any]:
    """The description in today's form (a schema-1 biped description gets its factory and args)."""
    d = dict(description)
    if "factory" not in d and "run_set" in d:
        legacy = {"factory": "biped", "args": {"run_set": d["run_set"], "config": d.get("config")}}
        return legacy | {k: d[k] for k in ("name", "genome_length") if k in d}
    return d


ENTRY_POINTS = "landscape.problems"
"""The entry-point group in which an installed package names its problem factories."""


def is_import_path(name: object) -> bool:
    """Whether a factory name is an import path, ``module:factory`` (a problem from outside the tree)."""
    return isinstance(name, str) and ":" in name


def installed_problems() -> dict[str, metadata.EntryPoint]:
    """The problem factories installed packages declare (group ``landscape.problems``), by name."""
    return {ep.name: ep for ep in metadata.entry_points(group=ENTRY_POINTS)}


def _package(ep: metadata.EntryPoint) -> str | None:
    dist = getattr(ep, "dist", None)
    return None if dist is None else dist.name


def resolve(name: str) -> tuple[str, str | None] | None:
    """What a ``--problem`` name is: ``(factory, package)``, or ``None`` if nothing has the name.

    A registered name stands for itself; ``module:factory`` for itself (with the package that
    declares it, if one does); another name is looked up among the installed packages' entry points.
    """
    if is_import_path(name):
        declared = [ep for ep in installed_problems().values() if ep.value.replace(" ", "") == name]
        return name, _package(declared[0]) if declared else None
    if _load(name):
        return name, None
    ep = installed_problems().get(name)
    return None if ep is None else (ep.value.replace(" ", ""), _package(ep))


def _import(module: str, factory: str, package: str | None) -> Any:
    """Imports a factory's module from the path, or else from the working directory; a miss says how to fix it."""
    for attempt in range(2):
        try:
            return importlib.import_module(module)
        except ModuleNotFoundError as exc:
            missing = exc.name or module
            if not (module == missing or module.startswith(missing + ".")):
                raise InputError(f"problem factory {factory}: module {module!r} needs {missing!r}, which is not "
                                 f"installed; install it (pip install {missing.split('.')[0]})") from None
            cwd = os.getcwd()
            if attempt or "" in sys.path or cwd in sys.path:
                break
            sys.path.append(cwd)  # as `python -m` would (spawned workers inherit the path)
            importlib.invalidate_caches()
        except Exception as exc:  # the module's own code failed: its error, in one line
            raise InputError(f"problem factory {factory}: importing module {module!r} failed: "
                             f"{type(exc).__name__}: {exc}") from None
    if package is not None:
        fix = f"install the package {package!r} that provides it (pip install {package})"
    else:
        where = module.replace(".", "/") + ".py"
        fix = (f"run from the folder that holds {where}, or add that folder to PYTHONPATH "
               f"(PYTHONPATH=/path/to/folder landscape ...), or install the package that provides it")
    raise InputError(f"problem factory {factory} cannot be imported: module {module!r} is not found; {fix}")


def _is_factory(obj: object, factory: str) -> bool:
    return any(f is obj for f in _FACTORIES.values()) or any(
        ep.value.replace(" ", "") == factory for ep in installed_problems().values())


def _function_layout(factory: str, args: Mapping[str, Any]) -> list[list[Any]]:
    """The layout of a plain fitness function's genome: ``control`` control loci, then ``morphology`` body loci."""
    unknown = sorted(set(args) - {"control", "morphology"})
    counts = {k: args.get(k, 0) for k in ("control", "morphology")}
    if unknown or any(not isinstance(v, int) or isinstance(v, bool) or v < 0 for v in counts.values()) \
            or sum(counts.values()) < 1:
        raise InputError(f"fitness function {factory} takes control=N,morphology=M (its genome's control and body "
                         f"loci, whole numbers, at least one locus), not {dict(args)}; e.g. {factory}:control=20,"
                         "morphology=2")
    return ([[f"c{i}", "control", -1.0, 1.0] for i in range(counts["control"])]
            + [[f"m{i}", "morphology", -1.0, 1.0] for i in range(counts["morphology"])])


def factory_parameters(factory: str, package: str | None = None) -> dict[str, inspect.Parameter] | None:
    """The keyword arguments an imported factory takes (``None``: any, it takes ``**kwargs``)."""
    obj = _imported(factory, package)
    if is_registered(obj):
        return {k: inspect.Parameter(k, inspect.Parameter.KEYWORD_ONLY, default=0) for k in ("control", "morphology")}
    params = inspect.signature(obj).parameters
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values()):
        return None
    return {k: p for k, p in params.items() if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}


def _imported(factory: str, package: str | None) -> Any:
    """The decorated (or declared) factory or registered function at an import path."""
    module, _, qualname = factory.partition(":")
    obj: Any = _import(module, factory, package)
    for part in qualname.split("."):
        if not hasattr(obj, part):
            raise InputError(f"problem factory {factory}: module {module!r} has no {qualname!r}")
        obj = getattr(obj, part)
    if not (_is_factory(obj, factory) or is_registered(obj)):
        raise InputError(f"{factory} is not marked as a problem: decorate a factory with @landscape.register_problem, "
                         "or a fitness function of a genome with @landscape.register_function (a store can never "
                         "make this process call an unmarked function)")
    return obj


def build_imported(factory: str, args: Mapping[str, Any], *, package: str | None = None,
                   starts: int | None = None) -> ImportedProblem:
    """The problem an imported factory (or fitness function) makes of ``args``, describing itself by its import path.

    Raises:
        InputError: If the module does not import (saying how to fix it), the factory is not marked,
            it refuses the arguments, or what it returns is not a problem.
    """
    obj = _imported(factory, package)
    if is_registered(obj):
        problem: Any = _FACTORIES["function"](function=factory, layout=_function_layout(factory, args),
                                              name=factory.partition(":")[2], config={})
    else:
        try:
            problem = obj(**args)
        except TypeError as exc:
            raise InputError(f"problem factory {factory} does not take these arguments: {exc}") from None
        except (ValueError, ArithmeticError) as exc:
            raise InputError(f"problem factory {factory} refused {dict(args)}: {exc}") from None
    missing = [a for a in ("name", "layout", "evaluate") if not hasattr(problem, a)]
    if missing or not isinstance(problem.layout, GenomeLayout):
        raise InputError(f"problem factory {factory} returned {type(problem).__name__}, not a problem (it needs a "
                         "name, a GenomeLayout as layout, and evaluate(genome))")
    if starts is not None:
        if not hasattr(problem, "with_starts"):
            raise InputError(f"problem factory {factory}'s problem has no with_starts; it cannot be smoothed")
        problem = problem.with_starts(int(starts))
    return ImportedProblem(problem, factory, dict(args), package=package, starts=starts)


def rebuild(description: Mapping[str, Any]) -> Problem:
    """The problem a description names, built again.

    Raises:
        InputError: If the description names no registered factory, its arguments do not fit the
            factory, or the problem built has another name or genome length than the one stored.
    """
    d = normalize(description)
    name = d.get("factory")
    if name is None:
        raise InputError(f"problem {d.get('name')!r} cannot be rebuilt: it names no factory (a FunctionProblem "
                         "over an unregistered function); register it with @landscape.register_function")
    args = d.get("args", {})
    if not isinstance(args, Mapping):
        raise InputError(f"problem {d.get('name')!r}: its args are {args!r}, not a mapping of keyword arguments")
    found = resolve(name) if isinstance(name, str) else None
    if found is None:
        installed = ", ".join(installed_problems()) or "none"
        raise InputError(f"problem factory {name!r} is not registered; known: {', '.join(registered_problems())} "
                         f"(installed packages' {ENTRY_POINTS}: {installed}); for your own, pass module:factory")
    problem: Any
    if is_import_path(found[0]):
        problem = build_imported(found[0], args, package=d.get("package", found[1]), starts=d.get("starts"))
    else:
        try:
            problem = _FACTORIES[name](**args)
        except TypeError as exc:
            raise InputError(f"problem factory {name!r} does not take these arguments: {exc}") from None
    for key, got in (("name", problem.name), ("genome_length", len(problem.layout))):
        if key in d and d[key] != got:
            raise InputError(f"problem factory {name!r} built {key} {got!r}, but the description says {d[key]!r}")
    return problem


def base_description(description: Mapping[str, Any]) -> dict[str, Any]:
    """The description of the problem under any subspaces (a frozen biped's biped)."""
    d = normalize(description)
    while d.get("factory") == "subspace":
        d = normalize(d["args"]["problem"])
    return d


def _read(description: Mapping[str, Any], what: str) -> Any:
    """What the factory of the problem under any subspaces reads from its args; ``None`` if it says nothing."""
    d = base_description(description)
    name = d.get("factory")
    reader = _READERS.get(name, {}).get(what) if _load(name) else None
    return None if reader is None else reader(d.get("args") or {})


def run_set_of(description: Mapping[str, Any]) -> int | None:
    """The paper's run set of a biped problem (or of a subspace of one); ``None`` for any other problem."""
    return _read(description, "run_set")


def physics_of(description: Mapping[str, Any]) -> dict[str, Any] | None:
    """The stored physics settings (``SimConfig.to_dict``) of a biped problem; ``None`` for any other."""
    return _read(description, "physics")


def reported_of(description: Mapping[str, Any]) -> tuple[str, tuple[str, ...]] | None:
    """The fitness unit and summary columns of a described problem; ``None`` if it cannot be known here.

    The factory says them from its args when it can (the biped: no physics loaded); any other
    problem is rebuilt and asked (:func:`landscape.problem.fitness_unit`); one that cannot be
    rebuilt here (its module is not on this path) gives ``None``.
    """
    d = base_description(description)
    name = d.get("factory")
    if not is_import_path(name) and _load(name) and "unit" in _READERS.get(name, {}):
        readers, args = _READERS[name], d.get("args") or {}
        return readers["unit"](args), tuple(readers["columns"](args)) if "columns" in readers else ()
    try:
        problem = rebuild(description)
    except (InputError, ValueError, TypeError):
        return None
    return fitness_unit(problem), summary_columns(problem)
