"""The bad-input sweep: every command and flag given something wrong, and what each refusal did.

``python -m analyses.cli.badinput`` makes a folder of
small inputs (stores of a synthetic problem and of the biped's run sets 1 and 2, a store whose
tables are gone, a half-made one, junk and empty files, genomes, a trace, study files with every
field wrong (:mod:`analyses.cli.badinput_studies`), report folders with links and a README too
large), four folders deep in a temporary folder that also holds a sentinel folder ``outside``, then
runs each case of :func:`cases` in it and counts, case by case, the house rule for bad input:
exactly one line on stderr, a non-zero exit, no traceback, nothing on stdout, every input
unchanged (hashed before and after), nothing new written (no file, no folder), nothing written
or changed outside the inputs' folder (the whole temporary folder hashed), and a message that
names only flags its command has. Cases run in this process by default (``main(argv)``: fast, as
a command meets them), or each in a fresh process with ``--subprocess`` (slower, what a shell
sees). A case that takes longer than ``--timeout`` seconds started work it should have refused.

The cases of a read-only folder (``ro``) run where one can be made: as a user other than root
(a folder of mode 555), or with ``--read-only DIR`` naming a read-only mount; otherwise they are
counted as skipped.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import io
import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

from analyses.cli.badinput_cases import READ_ONLY_FOLDER, cases
from analyses.cli.badinput_studies import BASE, ENGINE_STUDIES, study_variants

CHECKS = ("one line", "non-zero exit", "no traceback", "quiet stdout", "inputs unchanged", "nothing new",
          "nothing outside", "own flags")


@dataclass(frozen=True)
class Outcome:
    """What one case did.

    Attributes:
        argv: The command line after ``landscape``.
        code: Its exit status.
        stderr: What it printed on stderr.
        stdout: What it printed on stdout (shortened).
        failed: The checks of :data:`CHECKS` it failed.
        seconds: How long it took.
    """

    argv: tuple[str, ...]
    code: int
    stderr: str
    stdout: str
    failed: tuple[str, ...]
    seconds: float


def make_inputs(folder: Path) -> None:
    """Writes the sweep's inputs into ``folder``: stores, broken stores, files, genomes, a trace."""
    from analyses.cli.main import main

    def run(*argv: str) -> None:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            code = main(list(argv))
        if code:
            raise RuntimeError(f"making the sweep's inputs failed: landscape {' '.join(argv)}")

    with _cwd(folder):
        run("evolve", "--problem", "bypass:n_control=3", "--runs", "2", "--population", "8", "--generations", "2",
            "--db", "syn.db", "--workers", "1")
        run("compare", "--runs", "1", "--population", "6", "--generations", "1", "--steps", "10", "--db", "two.db",
            "--workers", "1")
        shutil.copy("syn.db", "corrupt.db")
        with contextlib.closing(sqlite3.connect("corrupt.db")) as con:
            con.execute("DROP TABLE individuals")
            con.commit()
        Path("junk.db").write_bytes(bytes(range(256)) * 8)
        Path("empty.db").write_bytes(b"")
        Path("notes.txt").write_text("not a store\n")
        Path("genome.txt").write_text(" ".join(["0.1"] * 4) + "\n")
        Path("short.txt").write_text("0.1 0.2\n")
        Path("nan.txt").write_text("nan 0 0 0\n")
        Path("trace.txt").write_text("run fitness1 node1 fitness2 node2\n1 0.5 a 0.6 b\n1 0.6 b 0.7 c\n")
        Path("badtrace.txt").write_text("1 x y\n")
        Path("adir").mkdir()
        Path("afile").write_text("a file\n")
        run("evolve", "--run-set", "1", "--population", "4", "--generations", "0", "--db", "bip.db", "--workers", "1")
        shutil.copy("syn.db", "halfmade.db")  # what a creation killed before its runs leaves: every table empty
        with contextlib.closing(sqlite3.connect("halfmade.db")) as con:
            for (table,) in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'").fetchall():
                con.execute(f'DELETE FROM "{table}"')
            con.commit()
        Path("studies").mkdir()
        Path("studies/base.toml").write_text(BASE)
        for name, text in (study_variants() | ENGINE_STUDIES).items():
            Path(f"studies/{name}.toml").write_text(text)
        Path("bigreport").mkdir()
        Path("bigreport/README.md").write_text("# big\n\n" + "word " * 420_000)  # 2.1 MB, above the bound
        Path("loopreport").mkdir()
        os.symlink(".", "loopreport/loop")
        os.symlink(os.path.abspath("afile"), "loopreport/README.md")  # a link is no study
        for p in folder.glob("*.lock"):
            p.unlink()


@contextlib.contextmanager
def _cwd(path: Path) -> Iterator[None]:
    old = Path.cwd()
    os.chdir(path)
    try:
        yield
    finally:
        os.chdir(old)


def snapshot(folder: Path, *, leave_out: Path | None = None) -> dict[str, str]:
    """Every file and folder under ``folder`` (hidden ones too) with its content's hash.

    A folder is "dir", a link "link to X" (links are not followed); ``leave_out`` and what it holds are left out.
    """
    out: dict[str, str] = {}
    for root, dirs, files in os.walk(folder):
        dirs[:] = [d for d in dirs if leave_out is None or Path(root, d) != leave_out]
        for name in (*dirs, *files):
            p = os.path.join(root, name)
            key = os.path.relpath(p, folder)
            if os.path.islink(p):
                out[key] = f"link to {os.readlink(p)}"
            elif os.path.isdir(p):
                out[key] = "dir"
            else:
                with open(p, "rb") as fh:
                    out[key] = hashlib.sha256(fh.read()).hexdigest()
    return out


class _TimeoutError(Exception):
    pass


def _in_process(argv: list[str], timeout: float) -> tuple[int, str, str]:
    from analyses.cli.main import main

    err, out = io.StringIO(), io.StringIO()

    def alarm(signum: int, frame: object) -> None:
        raise _TimeoutError

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(argv)
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 1
    except _TimeoutError:
        return 124, err.getvalue() + f"(timed out after {timeout:g} s: work began)\n", out.getvalue()
    except BaseException:  # what escapes main is what a user would see as a traceback
        return 1, err.getvalue() + traceback.format_exc(), out.getvalue()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    return int(code or 0), err.getvalue(), out.getvalue()


def _subprocess(argv: list[str], timeout: float) -> tuple[int, str, str]:
    try:
        done = subprocess.run([sys.executable, "-m", "analyses.cli", *argv], capture_output=True, text=True,
                              timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired as exc:
        err = exc.stderr.decode() if isinstance(exc.stderr, bytes) else exc.stderr or ""
        return 124, err + f"(timed out after {timeout:g} s: work began)\n", ""
    return done.returncode, done.stderr, done.stdout


def foreign_flags(argv: tuple[str, ...], stderr: str) -> list[str]:
    """The flags a message names that its command does not have (quoted commands and the argv's own excepted)."""
    from analyses.cli.main import build_parser, command_flags

    text = re.sub(r"'[^']*'|\"[^\"]*\"|`[^`]*`", "", stderr)
    named = set(re.findall(r"(?<![\w-])--[a-z][a-z-]*", text))
    given = {a.split("=")[0] for a in argv}
    return sorted(named - command_flags(build_parser(), argv) - given)


def judge(argv: tuple[str, ...], code: int, stderr: str, stdout: str, before: dict[str, str],
          after: dict[str, str], seconds: float, outside: tuple[dict[str, str], dict[str, str]] = ({}, {}),
          ) -> Outcome:
    """The outcome of a case against each check of :data:`CHECKS`.

    ``outside`` is the temporary folder around the inputs, hashed before and after (the inputs left out).
    """
    lines = [line for line in stderr.splitlines() if line.strip()]
    changed = [k for k in before if after.get(k) != before[k]]
    new = [k for k in after if k not in before]
    out_before, out_after = outside
    escaped = sorted(k for k in set(out_before) | set(out_after) if out_before.get(k) != out_after.get(k))
    foreign = foreign_flags(argv, stderr)
    failed = [name for name, ok in (("one line", len(lines) == 1), ("non-zero exit", code != 0),
                                    ("no traceback", "Traceback" not in stderr), ("quiet stdout", not stdout.strip()),
                                    ("inputs unchanged", not changed), ("nothing new", not new),
                                    ("nothing outside", not escaped), ("own flags", not foreign)) if not ok]
    extra = ("".join(f"\n  changed: {k}" for k in changed) + "".join(f"\n  new: {k}" for k in new)
             + "".join(f"\n  outside the inputs: {k}" for k in escaped)
             + (f"\n  names flags the command lacks: {', '.join(foreign)}" if foreign else ""))
    return Outcome(argv, code, stderr + extra, stdout[:400], tuple(failed), seconds)


DEPTH = 4
"""Folders between the temporary folder and the inputs: a path that climbs out (``../../x``) lands in it."""


def _read_only(folder: Path, given: str | None) -> bool:
    """Makes ``folder/ro`` read-only (a link to ``given``, or a folder of mode 555 for a user other than root)."""
    ro = folder / READ_ONLY_FOLDER
    if given is not None:
        os.symlink(os.path.abspath(given), ro)
        return not os.access(ro, os.W_OK)
    if os.geteuid() == 0:  # root writes a folder of any mode: only a read-only mount is read-only to it
        return False
    ro.mkdir()
    ro.chmod(0o555)
    return True


def sweep(*, fresh_process: bool = False, timeout: float = 60.0, only: str | None = None,
          progress: Callable[[int], None] | None = None, read_only: str | None = None) -> list[Outcome]:
    """Runs every case (those of one command with ``only``) in a folder of inputs made for the sweep.

    ``read_only`` names a read-only folder for the cases that need one (see the module docstring).
    """
    env = {"LANDSCAPE_WORKERS": "1", "LANDSCAPE_PROGRESS_SECONDS": "100000"}
    saved = {k: os.environ.get(k) for k in (*env, "LANDSCAPE_MAX_WORKERS")}
    os.environ.pop("LANDSCAPE_MAX_WORKERS", None)  # the cap is the cores, as a user meets it
    os.environ.update(env)
    outcomes = []
    with tempfile.TemporaryDirectory(prefix="badinput-") as tmp:
        root = Path(tmp)
        folder = root.joinpath(*[f"d{i}" for i in range(DEPTH)], "inputs")
        folder.mkdir(parents=True)
        (root / "outside").mkdir()
        (root / "outside" / "sentinel.txt").write_text("nothing may touch this\n")
        try:
            make_inputs(folder)
            has_read_only = _read_only(folder, read_only)
            run = _subprocess if fresh_process else _in_process
            for argv in cases(read_only=has_read_only):
                if only is not None and argv[:1] != (only,):
                    continue
                before, around = snapshot(folder), _around(root, folder)
                started = time.perf_counter()
                with _cwd(folder), _no_children_left():
                    code, err, out = run(list(argv), timeout)
                after = snapshot(folder)
                outcomes.append(judge(argv, code, err, out, before, after, time.perf_counter() - started,
                                      (around, _around(root, folder))))
                _restore(folder, before, after)
                _restore_around(root, folder, around)
                if progress is not None:
                    progress(1)
        finally:
            ro = folder / READ_ONLY_FOLDER
            if ro.is_dir() and not ro.is_symlink():
                ro.chmod(0o755)
            for k, v in saved.items():
                os.environ.pop(k, None) if v is None else os.environ.__setitem__(k, v)
    return outcomes


def _around(root: Path, folder: Path) -> dict[str, str]:
    """The temporary folder hashed, the inputs' folder left out (its own snapshot judges it)."""
    return snapshot(root, leave_out=folder)


def _restore_around(root: Path, folder: Path, before: dict[str, str]) -> None:
    """Removes what a case left outside the inputs, so the next case is judged on its own."""
    after = _around(root, folder)
    _restore(root, before, after)


@contextlib.contextmanager
def _no_children_left() -> Iterator[None]:
    """Ends any process a case started and left (a pool that a refusal should never have started)."""
    try:
        import psutil
    except ImportError:  # the sweep still runs; a leak then shows in the process table
        yield
        return
    me = psutil.Process()
    before = {p.pid for p in me.children(recursive=True)}
    try:
        yield
    finally:
        left = [p for p in me.children(recursive=True) if p.pid not in before and not _tracker(p)]
        for p in left:
            with contextlib.suppress(psutil.Error):
                p.kill()
        psutil.wait_procs(left, timeout=5)


def _tracker(process: object) -> bool:
    """Whether a child is multiprocessing's resource tracker (shared by every pool of this process: it stays)."""
    try:
        return "resource_tracker" in " ".join(process.cmdline())  # type: ignore[attr-defined]
    except Exception:  # gone already, or not ours to read
        return False


def _restore(folder: Path, before: dict[str, str], after: dict[str, str]) -> None:
    """Removes what a failed case left, so the next case meets the same inputs (changed inputs stay changed)."""
    for k in sorted((k for k in after if k not in before), key=len, reverse=True):
        p = folder / k
        shutil.rmtree(p, ignore_errors=True) if p.is_dir() and not p.is_symlink() else p.unlink(missing_ok=True)


def format_sweep(outcomes: list[Outcome]) -> str:
    """Counts per check and per command, then each failing case with its output."""
    n = len(outcomes)
    skipped = len(cases(read_only=True)) - len(cases(read_only=False))
    ran_read_only = any(READ_ONLY_FOLDER + "/" in " ".join(o.argv) for o in outcomes)
    lines = [f"{n} bad-input cases; passed every check: {sum(not o.failed for o in outcomes)}"
             + ("" if ran_read_only else f" ({skipped} cases of a read-only folder skipped: none could be made)")]
    lines += [f"  {c:<17} {sum(c not in o.failed for o in outcomes):>4} of {n}" for c in CHECKS]
    def command(o: Outcome) -> str:
        return o.argv[0] if o.argv else "(none)"

    lines.append("per command (cases, passed):")
    for c in sorted({command(o) for o in outcomes}):
        mine = [o for o in outcomes if command(o) == c]
        lines.append(f"  {c:<17} {len(mine):>4} {sum(not o.failed for o in mine):>4}")
    for o in outcomes:
        if o.failed:
            text = "\n    ".join(o.stderr.strip().splitlines()[-6:]) or "(nothing on stderr)"
            lines.append(f"FAIL [{', '.join(o.failed)}] exit {o.code}: landscape {' '.join(o.argv)}\n    {text}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Runs the sweep and prints its counts; exit 1 if any case failed a check."""
    p = argparse.ArgumentParser(prog="python -m analyses.cli.badinput", description=__doc__.splitlines()[0])
    p.add_argument("--subprocess", action="store_true", help="run each case in a fresh process")
    p.add_argument("--timeout", type=float, default=60.0, help="seconds a case may take (default 60)")
    p.add_argument("--only", metavar="COMMAND", help="only the cases of this command")
    p.add_argument("--json", metavar="FILE", help="also write every outcome as JSON")
    p.add_argument("--read-only", metavar="DIR", help="a read-only folder (a read-only mount, for root) for the "
                   "cases that need one")
    args = p.parse_args(argv)
    outcomes = sweep(fresh_process=args.subprocess, timeout=args.timeout, only=args.only, read_only=args.read_only)
    print(format_sweep(outcomes))
    if args.json:
        Path(args.json).write_text(json.dumps([asdict(o) for o in outcomes], indent=2) + "\n")
    return 1 if any(o.failed for o in outcomes) else 0


if __name__ == "__main__":
    sys.exit(main())
