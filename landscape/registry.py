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

Descriptions written before the registry (lineage stores of schema version 1: ``name``,
``run_set``, ``genome_length`` and ``config``, no ``factory``) are read as the biped's.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

from landscape.errors import InputError
from landscape.problem import Problem

F = TypeVar("F", bound=Callable[..., Any])

Reader = Callable[[Mapping[str, Any]], Any]

_FACTORIES: dict[str, Callable[..., Any]] = {}
_READERS: dict[str, dict[str, Reader]] = {}
_FUNCTIONS: dict[str, Callable[..., Any]] = {}
_ELSEWHERE: dict[str, str] = {"biped": "landscape.biped.problem"}
"""Built-in factories registered by a module the core does not import: imported when named."""


def register_problem(name: str, *, run_set: Reader | None = None, physics: Reader | None = None) -> Callable[[F], F]:
    """Registers a problem factory under ``name`` (a decorator).

    The factory takes JSON-ready keyword arguments and returns a problem whose ``describe()``
    names ``name`` and those arguments.

    Args:
        name: The factory's name in descriptions.
        run_set: For a problem that is one of the paper's run sets: its number, from the args.
        physics: For a simulated problem: its physics settings, JSON-ready, from the args.

    Raises:
        ValueError: If another factory already has the name.
    """

    def decorate(factory: F) -> F:
        if _FACTORIES.get(name, factory) is not factory:
            raise ValueError(f"a problem factory named {name!r} is already registered")
        _FACTORIES[name] = factory
        _READERS[name] = {k: f for k, f in (("run_set", run_set), ("physics", physics)) if f is not None}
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
    if not _load(name):
        raise InputError(f"problem factory {name!r} is not registered; known: {', '.join(registered_problems())}")
    args = d.get("args", {})
    if not isinstance(args, Mapping):
        raise InputError(f"problem {d.get('name')!r}: its args are {args!r}, not a mapping of keyword arguments")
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
