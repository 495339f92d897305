"""What reports group runs by, typed: one of the paper's run sets, or any other problem by its name.

A store and a JSON summary hold a group as its plain key (``Lineage.group``: the run set's number
for a biped, the problem's name otherwise), which reads back as JSON does. :func:`group_of` turns
that key into a :class:`RunSetGroup` or a :class:`ProblemGroup` in one place, so a report asks
the group's type and its names instead of whether the key happens to be an ``int``.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class RunSetGroup:
    """The runs of one of the paper's run sets (Table 2).

    Attributes:
        number: 1 to 4 (or any other run set a study names).
    """

    number: int

    @property
    def key(self) -> int:
        """The plain key stores and summaries hold."""
        return self.number

    @property
    def name(self) -> str:
        """``run set 2``."""
        return f"run set {self.number}"

    @property
    def short(self) -> str:
        """``set 2``: the paper's word, where the run set is named beside a run."""
        return f"set {self.number}"

    @property
    def label(self) -> str:
        """``run set 2``: a panel's or a legend's label."""
        return self.name

    @property
    def order(self) -> tuple[int, int | str]:
        """Sort key: run sets first, in number order."""
        return (0, self.number)


@dataclass(frozen=True)
class ProblemGroup:
    """The runs of a problem other than the paper's run sets, by the problem's name.

    Attributes:
        problem: The problem's name, e.g. ``bypass-2c1m``.
    """

    problem: str

    @property
    def key(self) -> str:
        """The plain key stores and summaries hold."""
        return self.problem

    @property
    def name(self) -> str:
        """``problem bypass-2c1m``."""
        return f"problem {self.problem}"

    @property
    def short(self) -> str:
        """As :attr:`name`: a problem has no shorter word."""
        return self.name

    @property
    def label(self) -> str:
        """The problem's name alone: a panel's or a legend's label."""
        return self.problem

    @property
    def order(self) -> tuple[int, int | str]:
        """Sort key: after the run sets, by name."""
        return (1, self.problem)


Group = RunSetGroup | ProblemGroup


def group_of(key: int | str | Group) -> Group:
    """The typed group of a plain key (a run set's number, or a problem's name); a typed one as it is."""
    if isinstance(key, (RunSetGroup, ProblemGroup)):
        return key
    return RunSetGroup(key) if isinstance(key, int) else ProblemGroup(key)
