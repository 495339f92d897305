"""The cases of the bad-input sweep (:mod:`analyses.cli.badinput`): every command, every flag, given wrong.

Each case is a command line after ``landscape``, run in the folder :func:`analyses.cli.badinput.make_inputs`
writes: ``syn.db`` (a synthetic bypass problem, 2 runs), ``two.db`` (the biped's run sets 1 and 2, one run
each, 10 steps), ``bip.db`` (run set 1 at the paper's 2000 steps), ``corrupt.db`` (a store whose individuals
table is gone), ``halfmade.db`` (every table empty, as a creation killed early leaves it), ``junk.db``,
``empty.db``, ``notes.txt``, genome files, a trace, a folder ``adir``, a file ``afile``, study files with
every field wrong (``studies/``, :mod:`analyses.cli.badinput_studies`), report folders ``bigreport``
(a README above the bound) and ``loopreport`` (links only), and, where one can be made, a read-only
folder ``ro``. Every case must be refused.
"""

from __future__ import annotations

from analyses.cli.badinput_engine import engine_cases
from analyses.cli.badinput_studies import READ_ONLY, STUDY_COMMANDS, study_variants

READ_ONLY_FOLDER = "ro"
"""The read-only folder of the inputs (its cases run only where one can be made)."""

BAD_COUNTS = ("0", "-1", "abc", "1.5", "nan", "10**9", "99999999999999999999999")
"""What a count is given: zero, negative, words, fractions, NaN, an expression, far too many."""

BAD_STORES = ("missing.db", "junk.db", "empty.db", "corrupt.db", "notes.txt", "adir")
"""What a store is given: nothing there, junk, an empty file, a store whose tables are gone, text, a folder."""

BAD_PROBLEMS = ("nosuch", "bypass:n_control=abc", "bypass:bypass=3", "bypass:n_control=true", "multilinear:order=0",
                "bypass:n_control=1000000000", "bypass:n_control=0", "bypass:foo=1", "rugged:k=0", "bypass:=3",
                "bypass:n_control", "funnels:funnels=3", "bypass:penalty=nan", "bypass:n_control=600,n_morphology=600")
"""What ``--problem`` is given."""

BAD_CACHES = ("notes.txt", "junk.db", "syn.db", "adir", "nodir/c.db")
"""What ``--cache`` is given: text, junk, a lineage store, a folder, a file in a missing folder."""


def _each(base: list[str], flag: str, values: tuple[str, ...] | list[str]) -> list[tuple[str, ...]]:
    return [(*base, flag, v) for v in values]


def _stores(command: list[str], after: list[str] = ()) -> list[tuple[str, ...]]:
    return [(*command, s, *after) for s in BAD_STORES]


def cases(*, read_only: bool = True) -> list[tuple[str, ...]]:
    """Every case, command by command (without those of the read-only folder, unless ``read_only``)."""
    out = _cases() + _study_cases() + _issue_30_cases() + engine_cases() + engines_report_cases()
    if not read_only:
        out = [c for c in out if not any(a.startswith(f"{READ_ONLY_FOLDER}/") or a == READ_ONLY_FOLDER
                                         or any(f"{v}.toml" in a for v in READ_ONLY) for a in c)]
    return out


FOLDER_VARIANTS = ("archive-a-file", "archive-under-a-file", "work-a-file", "work-under-a-file", *READ_ONLY)
"""The study files whose fault is a folder (read whole, refused before a run): ``study digest`` writes no
folder but its archive's DIGESTS, and is left out of them."""


def _study_cases() -> list[tuple[str, ...]]:
    """Every bad study file given to every command that reads one."""
    out: list[tuple[str, ...]] = []
    for name in study_variants():
        for command in STUDY_COMMANDS:
            if (name in FOLDER_VARIANTS and command == ("study", "digest")) or (
                    name in READ_ONLY and command != ("study", "run")):  # a reader may read a read-only folder
                continue
            out.append((*command, f"studies/{name}.toml"))
    out += [("study", "run", "studies/base.toml", "--max-runs", "0"), ("study", "run", "studies/base.toml",
                                                                        "--stage", "3"),
            ("study", "status", "studies/base.toml", "--stage", "0"), ("study", "run", "junk.db"),
            ("study", "status", "adir"), ("study", "digest", "missing.toml"), ("report-replication", "missing.toml"),
            ("report-replication", "studies/base.toml", "--out", "afile"),
            ("report-replication", "studies/base.toml", "--out", "afile/r"),
            ("report-replication", "studies/base.toml", "--out", f"{READ_ONLY_FOLDER}/r"),
            ("report-replication", "studies/base.toml", "--null-draws", "10"),
            ("report-replication", "studies/base.toml", "--starts", "0"),
            ("report-replication", "studies/base.toml", "--null-journal", "j.jsonl"),
            ("report-replication", "studies/base.toml", "--knockouts", "--null-draws", "5", "--null-journal", "adir"),
            ("report-replication", "studies/base.toml", "--knockouts", "--null-draws", "5", "--null-journal", "afile"),
            ("report-replication", "studies/base.toml", "--knockouts", "--null-draws", "5", "--null-journal",
             "afile/j.jsonl"),
            ("report-replication", "studies/base.toml", "--knockouts", "--null-draws", "5", "--null-journal",
             f"{READ_ONLY_FOLDER}/j.jsonl")]
    return out


def engines_report_cases() -> list[tuple[str, ...]]:
    """``report-engines``: every bad study file on either side, studies that cannot answer each other, flags."""
    base, muj = "studies/base.toml", "studies/engines-mujoco.toml"
    out: list[tuple[str, ...]] = []
    for name in study_variants():
        if name not in READ_ONLY:  # a reader may read a read-only folder
            out += [("report-engines", f"studies/{name}.toml", "--against", muj),
                    ("report-engines", base, "--against", f"studies/{name}.toml")]
    e = ["report-engines", base, "--against", muj]
    out += [("report-engines", base, "--against", base), ("report-engines", base, "--against",
                                                           "studies/engines-other-set.toml"),
            tuple(e), ("report-engines", base), ("report-engines", base, "--against", "studies/engines-protocol.toml"),
            ("report-engines", base, "--against", "studies/engines-steps.toml"),
            ("report-engines", "missing.toml", "--against", muj),
            ("report-engines", base, "--against", "missing.toml"), ("report-engines", base, "--against", "adir"),
            (*e, "--null-draws", "10"), (*e, "--chaos-starts", "3"), (*e, "--neighbours", "2"),
            (*e, "--out", "afile"), (*e, "--out", "afile/r"), (*e, "--out", f"{READ_ONLY_FOLDER}/r")]
    out += _each([*e, "--knockouts"], "--null-draws", BAD_COUNTS) + _each([*e, "--chaos"], "--chaos-starts",
                                                                          ("0", "abc", "100000"))
    out += _each([*e, "--chaos"], "--neighbours", ("0", "1.5", "10**9")) + _each(e, "--bypass-pairs", BAD_COUNTS)
    out += _each(e, "--cache", BAD_CACHES) + _each(e, "--workers", ("0", "abc", "1000"))
    return out


READERS = (("runs",), ("lineage", "--individual", "1"), ("replay", "--individual", "1"),
           ("report-evolution", "--out", "rep"), ("robustness",), ("smoothing",), ("knockout", "--improvements"),
           ("walks", "--final-bests", "--store"), ("project", "--out", "pr"), ("bypass", "--final-bests"),
           ("report-landscape", "--out", "rl"), ("stn", "--out", "st"), ("backup",),
           ("replay", "--all"), ("evolve", "--resume", "--db"), ("compare", "--resume", "--db"))
"""The commands that read a store, with what each needs besides it (the store goes after the flag ending one)."""


def _issue_30_cases() -> list[tuple[str, ...]]:
    """What issue 30's audit found.

    Outputs under files, films and power curves beyond their bounds, the same file twice, reports of links
    and of a README too large, remedies naming flags a command lacks.
    """
    out: list[tuple[str, ...]] = []
    for command in READERS:  # a half-made store: each says how to make it again, in its own flags
        name, *rest = command
        if rest and rest[-1] in ("--store", "--db"):
            out.append((name, *rest, "halfmade.db"))
        elif name == "backup":
            out.append(("backup", "halfmade.db", "copy.db"))
        else:
            out.append((name, "halfmade.db", *rest))
    rp = ["replay", "bip.db", "--individual", "1"]
    out += [(*rp, "--animation", "x.gif", "--trajectory", "x.gif"), (*rp, "--animation", "x.gif", "--trajectory",
                                                                     "./x.gif"),
            (*rp, "--trajectory", "bip.db"), (*rp, "--animation", "x.gif", "--every", "1", "--size", "1920x1080"),
            (*rp, "--animation", "x.gif", "--every", "2", "--size", "4096x4096"),
            (*rp, "--animation", "x.gif", "--every", str(10**9)), (*rp, "--animation", "x.gif", "--every", "1000000"),
            (*rp, "--animation", "x.gif", "--every", "-1"), (*rp, "--animation", "afile/x.gif"),
            (*rp, "--trajectory", "afile/x.csv"), (*rp, "--animation", f"{READ_ONLY_FOLDER}/x.gif"),
            (*rp, "--size", "10x10", "--animation", "x.gif"), (*rp, "--size", "1920", "--animation", "x.gif")]
    out += [("bypass-power", "--seeds", s) for s in (str(10**9), str(10**6), "1001", "0", "abc")]
    out += [("bypass-power", "--seeds", "1000", "--budgets", "2000000"),
            ("bypass-power", "--first-seed", str(2**63 - 1), "--seeds", "2"), ("bypass-power", "--out", "afile"),
            ("bypass-power", "--out", "afile/p"), ("bypass-power", "--budgets", "0"),
            ("bypass-power", "--family", "n_control=1000000000"), ("bypass-power", "--detector", "nosuch"),
            ("bypass-power", "--kinds", "sideways")]
    where = {"lon": ["lon", "--problem", "bypass:n_control=8", "--runs", "2", "--budget", "20"],
             "bypass": ["bypass", "syn.db", "--final-bests"], "report-landscape": ["report-landscape", "syn.db"],
             "report-networks": ["report-networks", "--problem", "bypass:n_control=8", "--runs", "2", "--budget",
                                 "20"],
             "knockout": ["knockout", "syn.db", "--improvements"], "project": ["project", "syn.db"],
             "stn": ["stn", "syn.db"], "report-evolution": ["report-evolution", "syn.db"]}
    for name, base in where.items():  # outputs under a file, or in a read-only folder: refused before the plan
        flag = "--out"
        if name in ("knockout",):
            out += [(*base, "--out", "afile/k.csv"), (*base, "--out", f"{READ_ONLY_FOLDER}/k.csv"),
                    (*base, "--report", "afile/r.md"), (*base, "--plot", f"{READ_ONLY_FOLDER}/f.png")]
        else:
            out += [(*base, flag, "afile/o"), (*base, flag, f"{READ_ONLY_FOLDER}/o"), (*base, flag, "afile/o/p")]
        if name not in ("stn", "report-evolution", "project", "knockout"):
            out += [(*base, "--out", "o", "--cache", "afile/c.db"), (*base, "--out", "o", "--cache",
                                                                      f"{READ_ONLY_FOLDER}/c.db")]
    out += [("knockout", "syn.db", "--improvements", "--cache", f"{READ_ONLY_FOLDER}/c.db"),
            ("knockout", "syn.db", "--improvements", "--cache", "afile/c.db")]
    wb = ["walks", "--length", "3", "--problem", "bypass"]
    out += [(*wb, "--csv", "afile/w"), (*wb, "--csv", f"{READ_ONLY_FOLDER}/w"), (*wb, "--cache", "afile/c.db"),
            (*wb, "--cache", f"{READ_ONLY_FOLDER}/c.db"), (*wb, "--csv", "w", "--cache", "syn.db")]
    out += [("report", "bigreport"), ("report", "loopreport"), ("report", "adir", "--out", "afile/p.html"),
            ("report", "bigreport", "--out", f"{READ_ONLY_FOLDER}/p.html")]
    out += [("evolve", "--db", "afile/x.db", "--problem", "bypass"), ("evolve", "--db", f"{READ_ONLY_FOLDER}/x.db",
                                                                      "--problem", "bypass"),
            ("evolve", "--problem", "bypass", "--db", "n.db", "--physics", "max_steps=1000000000000"),
            ("evolve", "--db", "n.db", "--physics", "starts=100000"),
            ("evolve", "--db", "n.db", "--tournament", "1000"),
            ("evolve", "--db", "n.db", "--mutations", "1000"), ("backup", "syn.db", f"{READ_ONLY_FOLDER}/c.db"),
            ("backup", "syn.db", "afile/c.db")]
    return out


def _cases() -> list[tuple[str, ...]]:
    """The cases of the sweep's first audit (issue 27), command by command."""
    out: list[tuple[str, ...]] = []
    # agents, evaluate
    out += _each(["agents"], "--samples", BAD_COUNTS) + _each(["agents"], "--seed", ("-1", "abc", str(2**64)))
    out += _each(["agents"], "--steps", ("0", "abc", "10**9"))
    ev = ["evaluate", "--run-set", "2"]
    out += _each(["evaluate", "--random", "1"], "--run-set", ("0", "5", "abc"))
    out += _each(ev, "--genome", ("missing.txt", "short.txt", "nan.txt", "adir", "notes.txt"))
    out += _each([*ev, "--random", "1"], "--steps", ("0", "abc")) + _each(ev, "--random", ("-1", "abc"))
    out += _each([*ev, "--random", "1"], "--physics", ("junk", "servo_force=abc", "nokey=1", "starts=0",
                                                       "fall_rule=sideways"))
    out += _each([*ev, "--random", "1"], "--trajectory", ("adir", "nodir/x.csv"))
    out += [("evaluate", "--random", "1")]
    # evolve and compare
    new = ["evolve", "--db", "new.db", "--generations", "1", "--population", "8"]
    for flag, values in (("--population", ("0", "3", "abc", "10**9", "999999999999")), ("--generations", ("-1", "abc")),
                         ("--elites", ("0", "8", "1000")), ("--crossover-pairs", ("-1", "1000")),
                         ("--tournament", ("0", "5", "1000")), ("--mutations", ("0", "nan", "inf", "1000")),
                         ("--runs", ("0", "1000000000")), ("--seed", ("-1", str(10**30))),
                         ("--workers", ("0", "1000", "abc")), ("--dask-workers", ("0", "1000"))):
        out += _each(["evolve", "--db", "new.db", "--problem", "bypass", "--population", "8"], flag, values)
    out += _each(new, "--problem", BAD_PROBLEMS)
    out += [(*new, "--problem", "bypass", "--steps", "10"), (*new, "--physics", "junk"),
            (*new, "--run-set", "9"), ("evolve", "--db", "syn.db", "--problem", "bypass"),
            ("evolve", "--db", "missing.db", "--resume"), ("evolve", "--db", "syn.db", "--resume", "--seed", "5"),
            ("evolve", "--db", "syn.db", "--resume", "--force"), ("evolve", "--db", "corrupt.db", "--resume"),
            ("evolve", "--db", "junk.db", "--resume"), ("evolve", "--db", "empty.db", "--resume"),
            ("evolve", "--db", "adir", "--problem", "bypass"), ("evolve", "--db", "nodir/x.db", "--problem", "bypass"),
            ("evolve", "--db", "syn.db", "--resume", "--generations", "0"),
            ("evolve", "--db", "syn.db", "--resume", "--problem", "rugged"), ("evolve", "--problem", "bypass")]
    out += _each(["compare", "--db", "new.db"], "--run-sets", ("0", "1,1", "abc", "1,5"))
    out += [*_each(["compare", "--db", "new.db"], "--runs", ("0", "10**9")), ("compare", "--db", "syn.db")]
    out += [*_each(["compare", "--db", "new.db"], "--workers", ("0", "1000")),
            ("compare", "--db", "missing.db", "--resume")]
    out += [("compare", "--db", "new.db", "--population", "3"), ("compare", "--db", "new.db", "--tournament", "1000")]
    # the readers of one store
    for command in ("runs", "lineage", "replay"):
        after = [] if command == "runs" else ["--individual", "1"]
        out += _stores([command], after)
    out += _each(["runs", "two.db"], "--run-set", ("3", "9", "abc"))
    for command in ("lineage", "replay"):
        out += _each([command, "syn.db"], "--individual", ("-1", "99999", "abc"))
    out += [("replay", "syn.db", "--individual", "1", "--trajectory", "adir"),
            ("replay", "syn.db", "--individual", "1", "--animation", "nodir/x.gif"),
            ("replay", "syn.db", "--individual", "1", "--animation", "x.xyz")]
    # report-evolution, robustness, smoothing
    out += [*_stores(["report-evolution"], ["--out", "rep"]),
            ("report-evolution", "syn.db", "--out", "afile"),
            ("report-evolution", "syn.db", "syn.db", "--out", "rep"),
            ("report-evolution", "two.db", "--out", "rep", "--run-set", "3"),
            ("report-evolution", "syn.db", "./syn.db", "--out", "r")]
    out += _stores(["robustness"]) + _each(["robustness", "two.db"], "--lean", ("0", "1", "abc", "nan"))
    out += [("robustness", "two.db", "--run-set", "3"), ("robustness", "two.db", "--individual", "99999"),
            ("robustness", "syn.db", "two.db", "--individual", "1"), ("robustness", "syn.db")]
    out += _stores(["smoothing"]) + _each(["smoothing", "two.db"], "--starts", ("0", "abc", "100000", "1,-3"))
    out += _each(["smoothing", "two.db"], "--sigma", ("0", "-1", "nan")) + _each(["smoothing", "two.db"],
                                                                                  "--neighbours", ("0", "10**9"))
    out += [*_each(["smoothing", "two.db"], "--cache", BAD_CACHES),
            ("smoothing", "two.db", "--run-set", "3"),
            ("smoothing", "two.db", "--plateau", "0"),
            ("smoothing", "two.db", "--seed", "-1"),
            ("smoothing", "syn.db")]
    # knockout
    ko = ["knockout", "syn.db", "--improvements"]
    out += [*_stores(["knockout"], ["--improvements"]), ("knockout", "syn.db")]
    out += _each(["knockout", "syn.db"], "--individual", ("99999", "0", "abc", "-1"))
    out += [("knockout", "syn.db", "two.db", "--individual", "9"), ("knockout", "two.db", "--improvements",
                                                                     "--run-set", "3")]
    out += _each(ko, "--plot", ("adir", "nodir/f.png")) + _each(ko, "--report", ("afile",))
    out += _each(ko, "--out", ("adir", "nodir/e.csv")) + _each(ko, "--cache", BAD_CACHES)
    out += _each(ko, "--max-subset-edits", ("-1", "100", "abc")) + _each(ko, "--workers", ("0", "1000"))
    # walks
    w = ["walks", "--length", "3"]
    out += _each(w, "--problem", BAD_PROBLEMS) + _each(w, "--run-set", ("0", "5"))
    out += _each([*w, "--problem", "bypass"], "--walks", BAD_COUNTS)
    out += _each(["walks", "--problem", "bypass"], "--length", BAD_COUNTS)
    out += _each([*w, "--problem", "bypass"], "--step", ("gaussian", "gaussian:0", "gaussian:-1", "replace:0",
                                                         "replace:abc", "foo:1", "uniform:2", "uniform", "replace:99"))
    wb = [*w, "--problem", "bypass"]
    out += [(*wb, "--share", "0.5"), (*wb, "--patience", "5"), (*wb, "--kind", "ridge", "--share", "0"),
            (*wb, "--kind", "sideways"), (*wb, "--space", "nowhere"),
            ("walks", "--length", "3", "--problem", "rugged:n_morphology=0", "--space", "control")]
    out += _each(wb, "--budget", ("1", "abc", "0")) + _each(wb, "--batch", ("0", "abc"))
    out += _each(wb, "--starts", ("0", "10**9", "100000")) + _each(wb, "--seed", ("-1", str(2**64)))
    out += _each(wb, "--csv", ("afile",)) + _each(wb, "--cache", BAD_CACHES)
    out += _each(wb, "--workers", ("0", "1000")) + _each(wb, "--dask-workers", ("1000",))
    out += [(*wb, "--steps", "10"), (*wb, "--physics", "servo_force=1"), (*wb, "--walks", "100000",
                                                                            "--length", "1000000")]
    out += [("walks", "--store", s, "--final-bests") for s in BAD_STORES]
    out += [("walks", "--store", "syn.db"), ("walks", "--store", "syn.db", "--individual", "99999"),
            ("walks", "--store", "two.db", "--final-bests"), ("walks", "--store", "two.db", "--final-bests",
                                                              "--run-set", "3"),
            ("walks", "--store", "two.db", "--individual", "1", "--run-set", "2"),
            ("walks", "--store", "syn.db", "--final-bests", "--problem", "bypass"),
            ("walks", "--store", "syn.db", "--final-bests", "--walks", "3"),
            ("walks", "--store", "syn.db", "--final-bests", "--start", "genome.txt"),
            ("walks", "--individual", "1"), ("walks", "--final-bests")]
    out += _each(wb, "--start", ("missing.txt", "short.txt", "nan.txt", "adir", "notes.txt"))
    # project
    pr = ["project", "syn.db", "--out", "pr"]
    out += [*_stores(["project"], ["--out", "pr"]), ("project", "syn.db", "--out", "afile"), ("project", "syn.db")]
    out += _each(pr, "--plane", ("1", "1,2,3,4", "a,b", "-1,2", "99998,99999"))
    out += [(*pr, "--plane", "14,15"), (*pr, "--plane", "14,15,16", "--axis", "0"), (*pr, "--axis", "0"),
            (*pr, "--grid", "5"), (*pr, "--height", "1"), (*pr, "--budget", "5"), (*pr, "--starts", "3"),
            (*pr, "--cache", "c.db"), (*pr, "--plane", "14,15", "--axis", "nosuch"),
            (*pr, "--plane", "14,15", "--axis", "999"), (*pr, "--plane", "14,15,16", "--generations", "0"),
            (*pr, "--plane", "14,15,16", "--budget", "3"), ("project", "two.db", "--out", "pr", "--plane", "3,9,10"),
            ("project", "two.db", "--out", "pr", "--run-set", "3")]
    out += _each([*pr, "--plane", "14,15,16"], "--grid", ("1", "1000000", "abc"))
    out += _each([*pr, "--plane", "14,15,16"], "--height", ("0", "-1", "nan"))
    out += _each([*pr, "--plane", "14,15,16"], "--cache", BAD_CACHES)
    out += _each(pr, "--generations", ("abc", "-1", "999"))
    # bypass
    bp = ["bypass", "syn.db", "--final-bests"]
    out += [*_stores(["bypass"], ["--final-bests"]), ("bypass", "syn.db"), ("bypass", "two.db", "--final-bests")]
    out += _each(["bypass", "syn.db"], "--pair", ("1,1", "a,b", "1", "99998,99999"))
    out += _each(bp, "--budget", ("0", "abc", "10**9")) + _each(bp, "--replicates", ("0", "10**9"))
    out += _each(bp, "--quantile", ("0.5", "-1", "abc")) + _each(bp, "--out", ("afile",))
    out += _each(bp, "--starts", ("0",)) + _each(bp, "--improvements", ("0", "-1")) + _each(bp, "--workers", ("1000",))
    out += _each([*bp, "--out", "bpo"], "--cache", BAD_CACHES)
    # report-landscape
    rl = ["report-landscape", "syn.db", "--out", "rl"]
    out += [*_stores(["report-landscape"], ["--out", "rl"]), ("report-landscape", "syn.db", "--out", "afile")]
    for flag, values in (("--grid", ("1", "abc", "100000")), ("--walks", ("0", "10**9")), ("--budget", ("0", "abc")),
                         ("--replicates", ("0",)), ("--improvements", ("-1",)), ("--starts", ("0", "abc")),
                         ("--choose", ("0",)), ("--cache", BAD_CACHES), ("--ridge-sigma", ("0", "nan")),
                         ("--seed", ("-1",)), ("--run-set", ("3",)), ("--workers", ("1000",)),
                         ("--length", ("0", "10**9"))):
        out += _each(rl, flag, values)
    # report-networks and lon
    rn = ["report-networks", "--problem", "bypass", "--out", "rn", "--runs", "2", "--budget", "20"]
    out += [(*rn, "--stores", s) for s in BAD_STORES] + [(*rn[:-4], "--out", "afile"), (*rn, "--body", "3"),
                                                         (*rn, "--body-store", "syn.db", "--body", "99999"),
                                                         (*rn, "--body-store", "junk.db", "--body", "1")]
    out += _each([*rn[:1], "--out", "rn"], "--problem", BAD_PROBLEMS[:6])
    for flag, values in (("--runs", ("0", "1000000000")), ("--budget", ("1", "abc")), ("--precision", ("-1", "99")),
                         ("--cache", BAD_CACHES), ("--starts", ("0",)), ("--stn-precision", ("-1",)),
                         ("--stn-grids", ("1",)), ("--resamples", ("0",)), ("--climb", ("gaussian", "foo")),
                         ("--kick", ("foo:1",)), ("--seed", ("-1",))):
        out += _each(rn, flag, values)
    lo = ["lon", "--problem", "bypass", "--out", "lo", "--runs", "2", "--budget", "20"]
    for flag, values in (("--runs", ("0", "1000000000")), ("--budget", ("1", "abc")), ("--precision", ("-1", "99")),
                         ("--cache", BAD_CACHES[:3]), ("--batch", ("0",)), ("--starts", ("0",)),
                         ("--climb", ("gaussian", "foo")), ("--kick", ("nope",)), ("--space", ("foo", "body")),
                         ("--workers", ("1000",))):
        out += _each(lo, flag, values)
    out += _each(["lon", "--out", "lo"], "--problem", BAD_PROBLEMS[:6])
    out += [("lon", "--trace", "missing.txt"), ("lon", "--trace", "badtrace.txt"), ("lon", "--problem", "bypass"),
            ("lon", "--trace", "trace.txt", "--problem", "bypass"), (*lo, "--minimize"),
            ("lon", "--trace", "trace.txt", "--out", "afile"), ("lon", "--trace", "trace.txt", "--runs", "5")]
    # stn
    st = ["stn", "syn.db", "--out", "st"]
    out += [*_stores(["stn"], ["--out", "st"]),
            ("stn", "syn.db", "--out", "afile"),
            ("stn", "syn.db", "syn.db", "--out", "st")]
    out += _each(st, "--precision", ("-1", "99", "abc")) + _each(st, "--pca-grid", ("1", "1000000", "abc"))
    out += [(*st, "--precision", "1", "--pca-grid", "5"), (*st, "--budget", "1"), ("stn", "two.db", "--out", "st",
                                                                                   "--run-set", "3")]
    out += _each(st, "--precisions", ("abc", "-1")) + _each(st, "--grids", ("1", "abc")) + _each(st, "--budget",
                                                                                                ("0", "abc"))
    # backup, study, report, bench
    out += [("backup", s, "copy.db") for s in BAD_STORES] + [("backup", "syn.db", "afile"),
                                                             ("backup", "syn.db", "adir"),
                                                             ("backup", "syn.db", "nodir/x.db"),
                                                             ("backup", "syn.db", "syn.db")]
    out += [("study", "run", "missing.toml"), ("study", "status", "notes.txt"), ("study", "run", "adir"),
            ("report", "adir"), ("report", "missing"), ("report", "afile")]
    out += _each(["bench"], "--part", ("foo",)) + _each(["bench", "--part", "simulation"], "--genomes", ("0", "abc"))
    out += _each(["bench", "--part", "simulation"], "--repeats", ("0",)) + _each(["bench", "--part", "ga"],
                                                                                 "--executors", ("foo", ""))
    out += [("bench", "--part", "fidelity", "--store", "junk.db"), ("bench", "--part", "fidelity", "--figure",
                                                                    "nodir/x.png"),
            ("bench", "--part", "fidelity", "--candidate", "bad"), ("bench", "--part", "crash", "--kills", "0"),
            ("bench", "--part", "ga", "--workers", "1000"), ("bench", "--part", "ga", "--population", "3"),
            ("nosuchcommand",), ()]
    out += _each(["bench", "--part", "fidelity"], "--from-summary", ("missing.json", "notes.txt", "junk.db", "adir"))
    out += [("bench", "--part", "ga", "--from-summary", "notes.txt")]
    out += _each(["test-bypass", "syn.db"], "--journal", ("adir", "nodir/j.jsonl", "notes.txt", "junk.db"))
    out += [(name, "--no-such-flag") for name in registered_commands()]  # every command, those added since included
    return out


def registered_commands() -> list[str]:
    """Every registered command, read from the parser."""
    import argparse

    from analyses.cli.main import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return sorted(sub.choices)
