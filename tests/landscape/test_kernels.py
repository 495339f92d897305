"""The golden, fixed-order and exactness tests under every BLAS kernel and with numpy's SIMD off.

(The exactness test that starts a process of its own runs once, in the suite itself.)

The evaluation path calls no BLAS (:mod:`landscape.fixed_order`), so the kernel OpenBLAS picks
for the CPU, or ``OPENBLAS_CORETYPE`` forces, must change no bit. Each variant runs those tests
in a fresh process; SkylakeX is forced even on a CPU without AVX-512 (a path that called BLAS
would then die of an illegal instruction rather than pass).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

_ROOT = Path(__file__).resolve().parents[2]
_FILES = ["tests/landscape/test_golden.py", "tests/landscape/test_fixed_order.py", "tests/landscape/test_exactness.py"]
_VARIANTS = {
    "Haswell": {"OPENBLAS_CORETYPE": "Haswell"},
    "SkylakeX": {"OPENBLAS_CORETYPE": "SkylakeX"},
    "Zen": {"OPENBLAS_CORETYPE": "Zen"},
    "Prescott": {"OPENBLAS_CORETYPE": "Prescott"},
    "Sandybridge": {"OPENBLAS_CORETYPE": "Sandybridge"},
    "numpy without SIMD": {"NPY_DISABLE_CPU_FEATURES": "AVX512F AVX512_SKX AVX2 FMA3 F16C AVX"},
}


@pytest.mark.parametrize("variant", list(_VARIANTS))
def test_the_bits_do_not_depend_on_the_kernel(variant):
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")}
    env.update(_VARIANTS[variant])
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *_FILES, "--deselect",
                           "tests/landscape/test_exactness.py::test_another_problem_instance_and_another_process_agree"],
                          cwd=_ROOT,
                          env=env, capture_output=True, text=True, timeout=1800)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert " passed" in done.stdout and "failed" not in done.stdout


_SYNTHETIC = [{"factory": "bypass", "args": {"n_control": 60, "n_morphology": 3}},
              {"factory": "rugged", "args": {"n_control": 8, "k": 3}},
              {"factory": "funnels", "args": {"n_control": 20}},
              {"factory": "multilinear", "args": {}},
              {"factory": "bypass_family", "args": {}}]
_SYNTHETIC_CODE = """
import json, sys
import numpy as np
from landscape.registry import rebuild
out = []
for d in json.loads(sys.argv[1]):
    p, rng = rebuild(d), np.random.default_rng(0)
    out.append([p.evaluate(p.layout.random(rng)).fitness.hex() for _ in range(50)])
print(json.dumps(out))
"""


def _synthetic_bits(env):
    done = subprocess.run([sys.executable, "-c", _SYNTHETIC_CODE, json.dumps(_SYNTHETIC)], cwd=_ROOT, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout)


def test_the_synthetic_problems_do_not_depend_on_the_kernel():
    base = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")}
    here = _synthetic_bits(base)
    for variant, extra in _VARIANTS.items():
        assert _synthetic_bits({**base, **extra}) == here, variant


_DETECTION_CODE = """
import json
from analyses.bypass.detector import detect
from analyses.bypass.path import PathSettings
from evolve import Evaluator
from landscape.synthetic import BypassShape, bypass_family_peaks, bypass_family_problem
out = []
for white, search in ((0.0, "follow"), (0.5, "follow"), (0.0, "random")):
    p = bypass_family_problem(60, 3, kind="ridge", seed=2, shape=BypassShape(white=white))
    a, b = bypass_family_peaks(p)
    with Evaluator(p) as ev:
        d = detect(ev, a, b, replicates=1, settings=PathSettings(budget=500), search=search, seed=3)
    out.append([d.verdict.value, *[x.hex() for x in (*d.frozen, *d.free)], d.evaluations])
print(json.dumps(out))
"""


def test_a_bypass_detection_does_not_depend_on_the_kernel():
    # the search decides which genomes are evaluated: its lengths (spacing, segment points, alignment) are
    # fixed-order sums, not BLAS dots, so every kernel evaluates the same genomes and reaches the same bits
    base = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")}

    def bits(env):
        done = subprocess.run([sys.executable, "-c", _DETECTION_CODE], cwd=_ROOT, env=env, capture_output=True,
                              text=True, timeout=900)
        assert done.returncode == 0, done.stderr[-2000:]
        return json.loads(done.stdout)

    here = bits(base)
    for variant, extra in _VARIANTS.items():
        assert bits({**base, **extra}) == here, variant
