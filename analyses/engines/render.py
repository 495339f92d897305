"""The engine report: README.md, summary.json and a figure of the final bests, from an :class:`EnginesResult`.

Written through :func:`analyses.output.staging.staged_folder`, so a report is never half written and the
study file and archives in the same folder are left as they are.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from analyses.engines.study import EngineSide, EnginesResult
from analyses.engines.verdict import Conclusion, counts_text, interval_text
from analyses.output.report_folder import ReportFolder
from analyses.output.settings import physics_text, solver_text

FIGURE = "final-bests.png"


def _clean(x: Any) -> Any:
    """JSON-ready: no NaN or inf (None), numpy scalars as Python's, tuples as lists."""
    if isinstance(x, float | np.floating):
        return float(x) if np.isfinite(x) else None
    if isinstance(x, dict):
        return {str(k): _clean(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_clean(v) for v in x]
    if isinstance(x, np.integer):
        return int(x)
    return x


def _cell(c: Conclusion, which: int) -> str:
    r = c.readings[which]
    return f"{interval_text(r)}: **{c.verdict(r)}**" if r.tested else c.verdict(r)


def conclusion_lines(result: EnginesResult) -> list[str]:
    """The table of conclusions, engine beside engine, and each reading's detail."""
    e = [s.engine for s in result.sides]
    lines = [f"| conclusion | {e[0]} | {e[1]} | on both engines? |", "|---|---|---|---|"]
    lines += [f"| {c.name} | {_cell(c, 0)} | {_cell(c, 1)} | {c.agreement} |" for c in result.conclusions]
    lines += ["", f"Each test at alpha {result.settings.alpha:g} alone (the report asks each conclusion of two "
              "engines and claims no family; the replication report's H1 is Holm-adjusted over its own three "
              "claims), with the smallest effect it could detect at that level beside a test that did not reject; "
              "intervals are 95 % whatever the level. Verdict words only where every set a row reads is at its planned "
              "counts in both studies "
              "(docs/statistics.md, \"Looks\"); before, the row is an interim look: its estimates and intervals, "
              "no verdict.", ""]
    for c in result.conclusions:
        lines.append(f"- **{c.question}**")
        lines += [f"  - {r.engine}: {interval_text(r)}, {counts_text(r)}" + (f"; {r.note}" if r.note else "")
                  + ("" if r.tested else f" ({c.verdict(r)})") for r in c.readings]
    return [*lines, ""]


def walker_lines(result: EnginesResult) -> list[str]:
    """The real walkers under the old rule and the slip rule, set by set and engine by engine."""
    lines = ["## Real walkers, old rule and slip rule", "",
             "Final bests that are real walkers (all steps upright, 4 alternating touchdowns, a foot's length north), "
             "and those whose loaded feet also slide on at most 20 % of their loaded foot-steps (docs/physics.md, "
             "slip_rule; each walker evaluated again with its contacts).", "",
             "| run set | engine | runs | real walkers (old rule) | and the slip rule |", "|---|---|---|---|---|"]
    for i, rs in enumerate(result.pair.run_sets):
        for side in result.sides:
            runs, old, slip = side.walkers[side.labels[i]]
            lines.append(f"| {rs} | {side.engine} | {runs} | {old} | {slip} |")
    return [*lines, ""]


def chaos_lines(result: EnginesResult) -> list[str]:
    """The median spreads of each engine, at 1 start and at K, with their intervals."""
    measured = [s for s in result.sides if s.chaos is not None]
    if not measured:
        return []
    k = result.settings.chaos_starts
    lines = ["## The chaos, engine beside engine", "",
             f"|fitness change| (ul) of each final best under {result.settings.neighbours} Gaussian steps of 1e-4 a "
             f"locus and as many one-gene steps of +-1e-4, its median over the steps; here the median over final "
             f"bests with its 95 % bootstrap interval, at 1 start and over {k} starts.", "",
             f"| engine | final bests | Gaussian, 1 start | Gaussian, {k} starts | one gene, 1 start | "
             f"one gene, {k} starts |", "|---|---|---|---|---|---|"]
    for s in measured:
        assert s.chaos is not None
        m = s.chaos.medians()

        def cell(key: str, m: dict[str, Any] = m) -> str:
            x = m[key]
            return "-" if x["median"] is None else f"{x['median']:.3f}" + (
                "" if x["low"] is None else f" [{x['low']:.3f}, {x['high']:.3f}]")

        lines.append(f"| {s.engine} | {len(s.chaos.bests)} | {cell('gaussian_1')} | {cell(f'gaussian_{k}')} | "
                     f"{cell('one_gene_1')} | {cell(f'one_gene_{k}')} |")
    return [*lines, ""]


def knockout_lines(result: EnginesResult) -> list[str]:
    """The body's share of the improvements' gain on each engine, and the test against the matched null."""
    measured = [s for s in result.sides if s.knocked is not None]
    if not measured:
        return []
    lines = ["## Knockouts: the body's share of the improvements", "",
             "Every best-so-far improvement of the body sets knocked out (its edits undone in every combination): "
             "the share of their summed gain carried by the body edits alone (the Moebius body part) and by the "
             "paper's measure (the child minus the child with its body edits undone); the test against the "
             f"selection-matched null ({result.settings.null_draws} random children of the same parent kept for "
             "beating the previous best, an event) is the conclusion `knockouts` above.", "",
             "| engine | set | improvements | with body and control edits | body share (Moebius) | "
             "body share (paper's measure) |", "|---|---|---|---|---|---|"]
    for side in measured:
        assert side.knocked is not None
        for k in side.knocked.sets:
            m = k.summary
            share = "-" if m.morphology_share is None else f"{m.morphology_share:.2f}"
            paper = "-" if m.paper_morphology_share is None else f"{m.paper_morphology_share:.2f}"
            lines.append(f"| {side.engine} | {k.label} | {m.events} | {m.events_with_both} | {share} | {paper} |")
    return [*lines, ""]


def _figure(result: EnginesResult, folder: ReportFolder) -> bool:
    """The final bests of every shared run set, engine beside engine (a strip of points and their medians)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from analyses.output.figures import save_figure

    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ticks, names = [], []
    rng = np.random.default_rng(0)
    for i, rs in enumerate(result.pair.run_sets):
        for j, side in enumerate(result.sides):
            x = 3 * i + j
            f = side.runs.fitness(side.labels[i])
            ax.scatter(x + rng.uniform(-0.15, 0.15, f.size), f, s=14, color=f"C{j}", alpha=0.8)
            if f.size:
                ax.hlines(np.median(f), x - 0.3, x + 0.3, color="black")
            ticks.append(x)
            names.append(f"set {rs}\n{side.engine}")
    ax.set_xticks(ticks, names)
    ax.set_ylabel("final best (ul north)")
    ax.set_title("Final bests by run set and engine (bars: medians)")
    fig.tight_layout()
    save_figure(fig, folder.file(FIGURE))
    plt.close(fig)
    return True


def physics_words(config: dict[str, Any]) -> str:
    """The physics in words; under MuJoCo its own settings stand where pybullet's solver would."""
    text = physics_text(config)
    if config.get("engine", "pybullet") != "mujoco":
        return text
    mine = ", ".join(f"{k.removeprefix('mujoco_')} {v:g}" if isinstance(v, float) else f"{k.removeprefix('mujoco_')} "
                     f"{v}" for k, v in sorted(config.items()) if k.startswith("mujoco_") and v is not None)
    return text.replace(solver_text(config), f"MuJoCo ({mine}; the rest at its defaults)" if mine else
                        "MuJoCo at its defaults")


def _study_lines(side: EngineSide, role: str) -> list[str]:
    study = side.runs.study
    return [f"- **{side.engine}** ({role}): `{study.path}`, {side.stage}; archives' SHA-256 "
            f"`{side.runs.archives.digest}`. Physics: {physics_words(study.physics.to_dict())}."]


def summary(result: EnginesResult, command: str) -> dict[str, Any]:
    """The report's numbers as JSON."""
    sides = []
    for s in result.sides:
        sides.append({"engine": s.engine, "study": str(s.runs.study.path), "stage": s.stage,
                      "archive_digest": s.runs.archives.digest, "labels": list(s.labels),
                      "walkers": {k: {"runs": v[0], "old_rule": v[1], "slip_rule": v[2]} for k, v in s.walkers.items()},
                      "chaos": None if s.chaos is None else {
                          "medians": s.chaos.medians(), "evaluations": s.chaos.evaluations,
                          "simulated": s.chaos.simulated,
                          "bests": [{"set": b.label, "seed": b.seed, "gaussian": b.gaussian, "one_gene": b.one_gene}
                                    for b in s.chaos.bests]},
                      "knockouts": None if s.knockout_null is None or s.knocked is None else {
                          "evaluations": s.knocked.evaluations + s.knockout_null.evaluations,
                          "summaries": [asdict(k.summary) for k in s.knocked.sets],
                          "sets": [{"set": x.label, "tests": [t.to_dict() for t in x.tests]}
                                   for x in s.knockout_null.sets]},
                      "bypass": None if s.bypass is None else {"bound": s.bypass.bound.to_dict(),
                                                               "median_relative": s.bypass.median_relative,
                                                               "interval": s.bypass.interval}})
    st = result.settings
    return _clean({"command": command, "run_sets": list(result.pair.run_sets),
                   "settings": {"knockouts": st.knockouts, "null_draws": st.null_draws if st.knockouts else None,
                                "chaos": st.chaos, "chaos_starts": st.chaos_starts if st.chaos else None,
                                "neighbours": st.neighbours if st.chaos else None, "bypass_pairs": st.bypass_pairs,
                                "alpha": st.alpha, "seed": st.seed},
                   "conclusions": [c.to_dict() for c in result.conclusions], "sides": sides,
                   "bypass_plans": list(result.bypass_plans), "seconds": result.seconds})


def write_engines(result: EnginesResult, out: str | Path, *, command: str = "") -> list[Path]:
    """Writes README.md, summary.json and the figure into ``out`` (staged: all or nothing); returns them."""
    from analyses.output.staging import staged_folder

    e = [s.engine for s in result.sides]
    command = command or f"landscape report-engines {result.sides[0].runs.study.path}"
    with staged_folder(out) as tmp:
        folder = ReportFolder(tmp)
        drew = _figure(result, folder)
        lines = [f"# Engine robustness: {e[0]} against {e[1]}", "",
                 "Each conclusion of the landscape asked of two simulators: is it shown on both engines, on one, or "
                 "on neither, with its interval. Made from the two studies' archives, run sets "
                 f"{', '.join(map(str, result.pair.run_sets))} (matched by run set), by:", "",
                 "```sh", command, "```", "",
                 *_study_lines(result.sides[0], "the study"), *_study_lines(result.sides[1], "--against"), "",
                 "## The conclusions", "", *conclusion_lines(result),
                 *([f"![final bests]({FIGURE})", ""] if drew else []),
                 *walker_lines(result), *knockout_lines(result), *chaos_lines(result)]
        folder.write_readme(lines)
        folder.write_json("summary.json", summary(result, command))
        names = sorted(p.name for p in tmp.iterdir())
    return [Path(out) / n for n in names]
