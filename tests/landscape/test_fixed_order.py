"""The evaluation path's sums: fixed order, the SkylakeX kernel's bits, independent of the kernel in use."""

import ctypes
import glob
import json
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from landscape.biped.body import JOINT_RANGES
from landscape.biped.controller import Controller
from landscape.biped.morphology import Blocks, Morphology
from landscape.fixed_order import fma, numpy_sum, weighted_sum

_CASES = json.loads((Path(__file__).parent / "data" / "skylakex_dgemv_n.json").read_text())["cases"]


def _skylakex_kernel():
    """OpenBLAS's SkylakeX dgemv_n from numpy's own library, or None (its scalar path runs on any x86-64 with FMA)."""
    libs = glob.glob(str(Path(np.__file__).parent.parent / "numpy.libs" / "*openblas*.so*"))
    if not libs:
        return None
    try:
        f = ctypes.CDLL(libs[0]).dgemv_n_SKYLAKEX
    except (OSError, AttributeError):
        return None
    i64, ptr = ctypes.c_int64, ctypes.POINTER(ctypes.c_double)
    f.argtypes = [i64, i64, i64, ctypes.c_double, ptr, i64, ptr, i64, ptr, i64, ptr]

    def call(weights: np.ndarray, rows: np.ndarray) -> list[float]:
        y, buf = np.zeros(3), np.zeros(64)
        a, x = np.ascontiguousarray(rows, dtype=np.float64), np.ascontiguousarray(weights, dtype=np.float64)
        f(3, len(x), 0, 1.0, a.ctypes.data_as(ptr), 3, x.ctypes.data_as(ptr), 1, y.ctypes.data_as(ptr), 1,
          buf.ctypes.data_as(ptr))
        return y.tolist()

    return call


def test_fma_rounds_once():
    a, b, c = 1.0 + 2.0**-30, 1.0 - 2.0**-30, -1.0
    assert fma(a, b, c) == -(2.0**-60)  # a * b rounds to 1.0 first, so a * b + c would give 0
    assert a * b + c == 0.0
    rng = np.random.default_rng(0)
    wide = rng.standard_normal((3000, 3)) * 10.0 ** rng.integers(-30, 30, (3000, 3))
    for x, y, z in wide.tolist():
        assert fma(x, y, z) == float(Fraction(x) * Fraction(y) + Fraction(z))
    for x, y in rng.standard_normal((3000, 2)).tolist():  # near cancellation, where one rounding matters most
        z = -(x * y) * (1 + int(rng.integers(-3, 4)) * 2.0**-52)
        assert fma(x, y, z) == float(Fraction(x) * Fraction(y) + Fraction(z))
    assert math.isnan(fma(math.inf, 0.0, 1.0))
    assert fma(1e308, 10.0, -1e308) == math.inf and fma(1e-160, 1e-160, 1e-310) == float(
        Fraction(1e-160) ** 2 + Fraction(1e-310))
    assert str(fma(-0.0, 1.0, 0.0)) == "0.0" and str(fma(-0.0, 1.0, -0.0)) == "-0.0"


@pytest.mark.parametrize("case", _CASES, ids=lambda c: f"{len(c['weights'])} rows")
def test_weighted_sum_gives_the_skylakex_kernels_bits(case):
    weights = [float.fromhex(x) for x in case["weights"]]
    rows = [[float.fromhex(x) for x in row] for row in case["rows"]]
    assert [v.hex() for v in weighted_sum(weights, rows)] == case["sums"]
    assert [v.hex() for v in _plain_kernel(weights, rows)] != case["sums"]  # a case where the kernels differ


def _plain_kernel(w: list[float], rows: list[list[float]]) -> list[float]:
    """The same order without fused multiply-adds: the Haswell, Zen and Sandybridge kernels' rounding."""
    out = []
    for j in range(3):
        c, t, i = [r[j] for r in rows], 0.0, 0
        while i + 4 <= len(w):
            t = t + (c[i] * w[i] + c[i + 1] * w[i + 1])
            t = t + (c[i + 2] * w[i + 2] + c[i + 3] * w[i + 3])
            i += 4
        for k in range(i, len(w)):
            t = t + c[k] * w[k]
        out.append(t)
    return out


def test_weighted_sum_equals_the_kernel_itself_where_it_can_be_called():
    kernel = _skylakex_kernel()
    if kernel is None:
        pytest.skip("numpy's OpenBLAS has no dgemv_n_SKYLAKEX symbol here")
    rng = np.random.default_rng(1)
    for n in (1, 2, 3, 4, 5, 7, 8, 9, 16, 21):
        for _ in range(100):
            w, rows = rng.uniform(0.05, 3.0, n), rng.uniform(-5.0, 20.0, (n, 3))
            assert weighted_sum(w.tolist(), rows.tolist()) == kernel(w, rows)


def test_the_plain_kernel_is_what_numpy_gives_under_a_plain_kernel():
    import subprocess
    import sys
    if _skylakex_kernel() is None:
        pytest.skip("numpy's OpenBLAS here is not the x86-64 DYNAMIC_ARCH build these kernels belong to")
    code = ("import numpy as np, json; r = np.random.default_rng(4); out = []\n"
            "for n in (2, 3, 5, 8, 13):\n"
            "    w, rows = r.uniform(0.05, 3.0, n), r.uniform(-5.0, 20.0, (n, 3))\n"
            "    out.append([w.tolist(), rows.tolist(), (w @ rows).tolist()])\n"
            "print(json.dumps(out))")
    for kernel in ("Haswell", "Sandybridge"):
        done = subprocess.run([sys.executable, "-c", code], env={**__import__("os").environ,
                              "OPENBLAS_CORETYPE": kernel}, capture_output=True, text=True, check=True)
        for w, rows, got in json.loads(done.stdout):
            if len(w) < 5 or kernel == "Haswell":  # Sandybridge's own kernel blocks differently above 4 rows
                assert _plain_kernel(w, rows) == got


def test_numpy_sum_is_numpys_order():
    rng = np.random.default_rng(2)
    for n in range(0, 301):
        a = rng.standard_normal(n) * 10.0 ** rng.uniform(-6, 6, n)
        assert numpy_sum(a.tolist()).hex() == float(a.sum()).hex()


def test_the_controllers_fold_is_what_blas_gave():
    # the joint midpoints are 0 but at the knees, so any kernel's order gives these bits; the fold
    # is now Python floats, so no kernel is asked
    rng = np.random.default_rng(3)
    mid = np.array([0.5 * (lo + hi) for lo, hi in JOINT_RANGES])
    scale = np.array([2.0 / (hi - lo) for lo, hi in JOINT_RANGES])
    for _ in range(200):
        w = rng.uniform(-4.0, 4.0, 60)
        hidden = (w * 0.5)[:36].reshape(3, 12)
        folded = hidden[:, 2:8] * scale
        blas = hidden[:, 8] - folded @ mid
        c = Controller(w, JOINT_RANGES)
        assert [row[8] for row in c.hidden_weights] == blas.tolist()


def test_segment_centres_use_the_fixed_order():
    body = Morphology(blocks=Blocks(upper_block_position=7.1, lower_block_position=0.9))
    for segment in ("waist", "left_thigh", "right_shank"):
        mass, com, _ = body.segment_inertia(segment, (0.0, 0.0, 0.0))
        parts = [p for p in body.parts() if p.segment == segment]
        want = weighted_sum([p.mass for p in parts], [p.centre for p in parts])
        assert com.tolist() == [v / mass for v in want]


def test_norm_is_numpys_pairwise_sum_not_a_blas_dot():
    import math

    from landscape.fixed_order import norm, numpy_sum

    rng = np.random.default_rng(5)
    for n in (1, 3, 63, 68, 130):
        x = rng.uniform(-1, 1, n)
        assert norm(x) == math.sqrt(numpy_sum(x * x))  # the order numpy_sum reproduces, on every machine
    assert norm(np.array([3.0, 4.0])) == 5.0
