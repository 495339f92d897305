"""The bad-input sweep covers every command and every study-file field with 600+ cases, each judged by the house
rule, and the whole sweep passes (the slow lane runs it)."""

import os

from analyses.cli.badinput import CHECKS, judge, sweep
from analyses.cli.badinput_cases import cases, registered_commands
from analyses.cli.badinput_engine import PHYSICS_COMMANDS, PHYSICS_SHORT
from analyses.cli.badinput_studies import study_variants
from analyses.cli.main import COMMANDS
from evolve.config import GAConfig
from landscape.biped.config import SimConfig


def test_the_cases_cover_every_command():
    argvs = cases()
    assert len(argvs) >= 600
    names = set(registered_commands())
    assert len(names) >= len(COMMANDS) and names <= {a[0] for a in argvs if a}


def test_the_study_files_get_every_field_wrong():
    variants = study_variants()
    for key in SimConfig().to_dict():
        assert f"physics-{key}0" in variants, key
    for key in GAConfig().to_dict():
        assert any(v.startswith(f"protocol-{key}") for v in variants) or key == "mutants", key
    for field in ("label", "seeds", "problem", "run_set", "transplant", "stages", "study-name", "study-archive",
                  "study-work", "study-numerics", "study-description"):
        assert any(v.startswith(field) for v in variants), field
    assert sum(1 for a in cases() if a[:1] in (("study",), ("report-replication",))) >= len(variants) * 3


def test_the_engine_is_given_wrong_to_every_command_that_takes_physics_and_to_the_bench_parts():
    argvs = cases()
    for command in PHYSICS_COMMANDS:
        for value in PHYSICS_SHORT:  # a mujoco key to pybullet, an unknown engine, out of range, wrong type, ...
            assert any(a[:len(command)] == command and a[-1] == value for a in argvs), (command, value)
    for part in ("slip", "chaos"):
        assert ("bench", "--part", part) in argvs and ("bench", "--part", part, "--store", "syn.db") in argvs
    assert ("bench", "--part", "chaos", "--store", "two.db", "--neighbours", "0") in argvs
    assert ("bench", "--part", "ga", "--engines", "pybullet,mujoco") in argvs
    variants = study_variants()
    assert {"physics-engine-unknown", "physics-pybullet-mujoco_substeps", "physics-mujoco-mujoco_substeps0"} <= set(
        variants)
    assert 'engine = "mujoco"' in variants["physics-mujoco-mujoco_cone0"]


def test_a_case_fails_each_check_it_breaks():
    before = {"s.db": "h1"}
    good = judge(("runs", "x.db"), 2, "landscape runs: error: no such store\n", "", before, before, 0.1)
    assert good.failed == ()
    bad = judge(("walks",), 0, "Traceback (most recent call last):\nboom; pass --force\n", "rows", before,
                {"s.db": "h2", "out": "dir"}, 0.1, ({}, {"../evil": "h3"}))
    assert bad.failed == CHECKS and "changed: s.db" in bad.stderr and "new: out" in bad.stderr
    assert "outside the inputs: ../evil" in bad.stderr and "lacks: --force" in bad.stderr
    quoted = judge(("runs", "x.db"), 2, "landscape runs: error: make it with 'landscape evolve --db x.db'\n", "",
                   before, before, 0.1)
    assert quoted.failed == ()


def test_the_sweep_of_one_command_passes():
    outcomes = sweep(only="runs")
    assert len(outcomes) >= 8 and all(not o.failed for o in outcomes), [o for o in outcomes if o.failed]


def test_the_whole_sweep_passes_every_check():
    outcomes = sweep(read_only=os.environ.get("LANDSCAPE_SWEEP_READ_ONLY"))
    failed = [f"{' '.join(o.argv)}: {', '.join(o.failed)}: {o.stderr.strip()[-300:]}" for o in outcomes if o.failed]
    assert len(outcomes) >= 600 and not failed, "\n".join(failed[:20])
