"""The command line's parser: one-line errors, exact flag names, and commands whose parsers are built when chosen.

Light by design (argparse and importlib only): ``landscape --help`` and a mistyped command are
answered from this module and :mod:`analyses.cli.main` without importing any command's module, so
without numpy, scipy or pybullet.
"""

from __future__ import annotations

import argparse
import importlib
from typing import Any, NoReturn

EXIT_USAGE = 2


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line, and which takes flags only by their exact names.

    ``allow_abbrev=False``: argparse would take ``--walk`` for ``--walks``, so a typo or a flag of
    another command ran with a meaning nobody typed.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        """Prints the usage error as one line and exits 2."""
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


class Commands(argparse._SubParsersAction):  # type: ignore[type-arg]
    """The commands: each one's line in ``--help`` at once, its parser from its module when first chosen.

    A command's module (``analyses.cli.<module>``, with ``add_command(subparsers)`` and ``run(args)``)
    imports what its flags need (defaults, choices), which can be scipy or pybullet; only the
    command typed pays for them.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._modules: dict[str, str] = {}

    def register(self, name: str, module: str, help: str) -> None:
        """Command ``name``, whose parser ``analyses.cli.<module>.add_command`` builds, shown with ``help``."""
        super().add_parser(name, help=help)  # a placeholder until built
        self._modules[name] = module

    def build(self, name: str) -> None:
        """Builds command ``name``'s parser (once) from its module, in place of its placeholder."""
        module = self._modules.pop(name, None)
        if module is not None:
            importlib.import_module(f"analyses.cli.{module}").add_command(self)

    def build_all(self) -> None:
        """Builds every command's parser (a test, or the bad-input sweep, reads them all)."""
        for name in list(self._modules):
            self.build(name)

    def add_parser(self, name: str, **kwargs: Any) -> Any:
        """A command's parser, called by its module's ``add_command`` (its ``--help`` line was registered)."""
        if "help" in kwargs:
            raise TypeError(f"command {name!r}: its line in landscape --help goes in analyses.cli.main.COMMANDS")
        order = list(self._name_parser_map)
        self._name_parser_map.pop(name, None)  # the placeholder (argparse refuses a name twice)
        parser = super().add_parser(name, **kwargs)
        for key in order:  # the commands stay in help order (``choices`` is this very dict)
            self._name_parser_map[key] = self._name_parser_map.pop(key)
        return parser

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace, values: Any,
                 option_string: str | None = None) -> None:
        """Builds the command chosen, then parses its arguments as argparse does."""
        self.build(values[0])  # argparse refused a name that is not a command before calling this
        super().__call__(parser, namespace, values, option_string)
