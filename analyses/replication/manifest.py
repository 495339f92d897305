"""The exact set of archives a replication report was made from, and whether a report is still that set.

A report remade at one stage and read at another says what the archives no longer say (issue 28:
the committed report used 16 set-1 runs while the folder held 17, and H1 moved from p 0.080 to
0.13). So a report records every archive it read, by name and SHA-256 of its bytes, with one
digest over the lot (``summary.json``'s ``archives`` and ``archive_digest``, and the digest in the
README's first lines); :func:`check_report` compares that record with what the folder holds now
and refuses, in one line, a report that omits an archive, names one the folder lacks, or names
one whose bytes have changed.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from evolve.study import check_archives
from evolve.study_file import StudyFile
from landscape.errors import InputError

_BLOCK = 1 << 20


def file_sha256(path: Path) -> str:
    """The SHA-256 of a file's bytes, hex."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(_BLOCK):
            h.update(block)
    return h.hexdigest()


@dataclass(frozen=True)
class ArchiveSet:
    """The archives of a report, by name (``set1-seed1001.lineage``) with each one's SHA-256.

    Attributes:
        archives: ``(name, sha256)`` pairs, sorted by name; a sha256 of ``None`` is a name a report
            recorded without its hash (reports made before hashes were kept).
    """

    archives: tuple[tuple[str, str | None], ...]

    @property
    def names(self) -> tuple[str, ...]:
        """The archives' names, sorted."""
        return tuple(n for n, _ in self.archives)

    @property
    def digest(self) -> str | None:
        """One SHA-256 over every ``name sha256`` line, so a report names its whole set in 64 characters."""
        if any(h is None for _, h in self.archives):
            return None
        return hashlib.sha256("".join(f"{n} {h}\n" for n, h in self.archives).encode()).hexdigest()

    def to_dict(self) -> list[dict[str, str | None]]:
        """JSON-ready: one ``{"name", "sha256"}`` a archive."""
        return [{"name": n, "sha256": h} for n, h in self.archives]


def archive_set(paths: Iterable[Path]) -> ArchiveSet:
    """The set of these archive files, each hashed."""
    return ArchiveSet(tuple(sorted((p.name, file_sha256(p)) for p in paths)))


def study_archives(study: StudyFile) -> ArchiveSet:
    """The set of archives the study's folder holds, each checked against the study file and hashed.

    Raises:
        InputError: If an archive is of no planned run, or contradicts the study file.
    """
    return archive_set(check_archives(study).values())


def recorded_set(summary: Path) -> ArchiveSet | None:
    """The archives a report's ``summary.json`` records; ``None`` when there is no report there.

    A report made before hashes were recorded gives its runs' archive names without hashes.

    Raises:
        InputError: If the file is not a replication report's summary.
    """
    if not summary.is_file():
        return None
    try:
        data = json.loads(summary.read_text())
        if "archives" in data:
            return ArchiveSet(tuple(sorted((a["name"], a["sha256"]) for a in data["archives"])))
        return ArchiveSet(tuple(sorted((r["archive"], None) for r in data["runs"])))
    except (ValueError, KeyError, TypeError) as exc:
        raise InputError(f"{summary} is not a replication report's summary ({exc}); remake the report") from exc


def differences(recorded: ArchiveSet, current: ArchiveSet) -> list[str]:
    """What the recorded set lacks, has beyond, or holds with other bytes than the current one."""
    old, new = dict(recorded.archives), dict(current.archives)
    missing = sorted(set(new) - set(old))
    gone = sorted(set(old) - set(new))
    changed = sorted(n for n in set(old) & set(new) if old[n] is not None and old[n] != new[n])
    out = []
    for what, names in (("omits", missing), ("names archives the folder does not hold:", gone),
                        ("holds other bytes for", changed)):
        if names:
            shown = ", ".join(names[:3]) + (f" and {len(names) - 3} more" if len(names) > 3 else "")
            out.append(f"{what} {shown}")
    return out


def check_report(summary: Path, current: ArchiveSet) -> str:
    """One line saying the report at ``summary`` was made from exactly ``current``.

    Raises:
        InputError: If there is no report, or its recorded archives differ from ``current`` (it
            omits one, names one the folder lacks, or one whose bytes changed), or it records no hashes.
    """
    recorded = recorded_set(summary)
    if recorded is None:
        raise InputError(f"{summary} does not exist: there is no report to check; make it with "
                         "'landscape report-replication FILE'")
    diffs = differences(recorded, current)
    if diffs:
        raise InputError(f"the report in {summary.parent} is stale: made from {len(recorded.archives)} archives, "
                         f"the folder holds {len(current.archives)}; it {'; it '.join(diffs)}; remake it with "
                         "'landscape report-replication FILE'")
    if recorded.digest is None:
        raise InputError(f"the report in {summary.parent} names the {len(current.archives)} archives the folder "
                         "holds but records no hashes of them (it was made before they were kept); remake it")
    return (f"the report in {summary.parent} was made from the {len(current.archives)} archives the folder holds "
            f"(digest {current.digest[:16]})")
