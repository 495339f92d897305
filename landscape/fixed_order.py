"""Sums whose bits depend on nothing but their inputs: no BLAS kernel, no SIMD dispatch.

numpy's ``@`` hands small products to OpenBLAS, which picks a kernel for the CPU it runs on
(``OPENBLAS_CORETYPE`` overrides the pick). The kernels differ in their rounding: the SkylakeX
build of ``dgemv_n`` contracts its multiply-adds into fused ones, the Haswell, Zen, Sandybridge
and Prescott builds do not. A body with mass blocks (run sets 3 and 4) has segments of two parts,
whose mass-weighted centre therefore differed by an ulp from one kernel to another, and with it a
chaotic gait's fitness (``docs/physics.md``, section numerics).

The evaluation path computes those sums here instead, in plain Python floats, in one fixed order:
the order and rounding of the SkylakeX kernel, under which every store and archive of this
project so far was written. So they replay to the bit on every machine, and a new run is the
same on every machine. :func:`weighted_sum` is that kernel's arithmetic (checked against the
kernel itself, called through ctypes, in ``tests/landscape/test_fixed_order.py``);
:func:`numpy_sum` is numpy's ``add.reduce`` order for a 1-d float64 array, for the sums the
evaluation path took from numpy.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from fractions import Fraction

import numpy as np

_PAIRWISE_BLOCK = 128  # numpy's PW_BLOCKSIZE


def fma(a: float, b: float, c: float) -> float:
    """``a * b + c`` rounded once, as a fused multiply-add does (exact integer arithmetic).

    Each operand is an integer times a power of two (:func:`math.frexp`), so the exact value is
    one integer ``n * 2**e``; Python rounds ``float(n)`` correctly (to nearest, ties to even), and
    scaling by ``2**e`` is exact where the result is a normal number. Operands far apart, zeros,
    subnormal results and non-finite values take the slower rational route.
    """
    if hasattr(math, "fma"):  # Python 3.13 and newer
        return math.fma(a, b, c)
    ma, ea = math.frexp(a)
    mb, eb = math.frexp(b)
    mc, ec = math.frexp(c)
    ep, ec = ea + eb - 106, ec - 53
    if a and b and c and math.isfinite(a * b) and math.isfinite(c) and abs(ep - ec) < 900:
        e = min(ep, ec)
        n = (int(ma * 2**53) * int(mb * 2**53) << (ep - e)) + (int(mc * 2**53) << (ec - e))
        if n:
            r = float(n)  # one correct rounding to 53 bits; huge n is refused by the checks above
            out = math.ldexp(r, e)
            if abs(out) >= 2.2250738585072014e-308 and math.isfinite(out):
                return out
    return _fma_rational(a, b, c)


def _fma_rational(a: float, b: float, c: float) -> float:
    if not (math.isfinite(a) and math.isfinite(b) and math.isfinite(c)):
        return a * b + c
    exact = Fraction(a) * Fraction(b) + Fraction(c)
    if exact == 0:
        return a * b + c  # the sign of zero, as IEEE's fma gives it
    try:
        return float(exact)
    except OverflowError:
        return math.inf if exact > 0 else -math.inf


def weighted_sum(weights: Sequence[float], rows: Sequence[Sequence[float]]) -> list[float]:
    """``sum_i weights[i] * rows[i][j]`` for each column ``j``, in the SkylakeX ``dgemv_n`` order.

    Per column, from ``t = 0``: each block of four rows adds ``fma(r0, w0, r1 * w1)`` then
    ``fma(r2, w2, r3 * w3)`` to ``t``; each remaining row makes ``t = fma(r, w, t)``. That is what
    ``weights @ rows`` gave under OpenBLAS 0.3.31's SkylakeX kernel for three columns, the only
    shape the evaluation path uses (one to a few dozen rows).
    """
    n = len(weights)
    if len(rows) != n:
        raise ValueError(f"{n} weights for {len(rows)} rows")
    width = len(rows[0]) if n else 0
    w = [float(x) for x in weights]
    out = []
    for j in range(width):
        col = [float(r[j]) for r in rows]
        t = 0.0
        i = 0
        while i + 4 <= n:
            t = t + fma(col[i], w[i], col[i + 1] * w[i + 1])
            t = t + fma(col[i + 2], w[i + 2], col[i + 3] * w[i + 3])
            i += 4
        while i < n:
            # from t == 0 the fused and the plain product round alike (+ 0.0 turns -0 into +0, as fma does)
            t = col[i] * w[i] + 0.0 if t == 0.0 else fma(col[i], w[i], t)
            i += 1
        out.append(t)
    return out


def dot(a: Sequence[float], b: Sequence[float]) -> float:
    """``sum_i a[i] * b[i]``, each product rounded, added left to right from 0."""
    if len(a) != len(b):
        raise ValueError(f"vectors of {len(a)} and {len(b)} elements")
    t = 0.0
    for x, y in zip(a, b, strict=True):
        t = t + float(x) * float(y)
    return t


def norm(x: np.ndarray) -> float:
    """The Euclidean length of a 1-d float64 array, without BLAS.

    ``np.linalg.norm`` of a vector is a BLAS dot, whose rounding differs between OpenBLAS kernels;
    numpy's own pairwise sum does not.
    """
    v = np.asarray(x, dtype=np.float64).ravel()
    return math.sqrt(float(np.add.reduce(v * v)))


def numpy_sum(values: Sequence[float]) -> float:
    """``np.add.reduce`` of a contiguous 1-d float64 array, in numpy's order, in Python floats.

    numpy sums pairwise from -0.0: blocks of up to 128 halved recursively, eight accumulators
    within a block; ``tests/landscape/test_fixed_order.py``
    checks it against numpy for every length to 300.
    """
    v = [float(x) for x in values]
    return _pairwise(v, 0, len(v)) if v else 0.0


def _pairwise(v: list[float], start: int, n: int) -> float:
    if n < 8:
        res = -0.0
        for i in range(start, start + n):
            res += v[i]
        return res
    if n <= _PAIRWISE_BLOCK:
        r = v[start : start + 8]
        i = 8
        while i < n - (n % 8):
            for k in range(8):
                r[k] += v[start + i + k]
            i += 8
        res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
        while i < n:
            res += v[start + i]
            i += 1
        return res
    half = n // 2
    half -= half % 8
    return _pairwise(v, start, half) + _pairwise(v, start + half, n - half)


def libm_map(fn: Callable[..., float], *arrays: np.ndarray | float) -> np.ndarray:
    """``fn`` (a ``math`` function) element by element over broadcast arrays, as a float64 array.

    numpy's own ``exp``, ``cos``, ``arctan2`` ... dispatch on the CPU's SIMD (AVX-512 builds round
    their own way); the C library's are the numerics floor every evaluation already stands on
    (:mod:`landscape.numerics`), so the synthetic problems call those.
    """
    args = np.broadcast_arrays(*[np.asarray(a, dtype=np.float64) for a in arrays])
    flat = [a.ravel().tolist() for a in args]
    return np.array([fn(*xs) for xs in zip(*flat, strict=True)], dtype=np.float64).reshape(args[0].shape)
