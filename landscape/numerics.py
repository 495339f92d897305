"""The numerics floor: what decides an evaluation's bits that the project cannot fix in code.

The evaluation path does its own sums in a fixed order (:mod:`landscape.fixed_order`), so the
BLAS kernel and numpy's SIMD dispatch cannot move a fitness. What remains is the C library's
``sin``, ``cos``, ``exp``, ``atan2``, ``tanh`` ... that Python's ``math`` and pybullet call: glibc
on x86-64 picks, at load time, variants built for FMA and AVX2 when the CPU has them, and those
round about one input in 1,500 differently from the plain ones (enough to move a chaotic gait).

:func:`numerics_floor` names the floor this process runs on, from a few inputs on which the two
glibc variants are known to differ: every store of this project so far was written on
:data:`FMA_FLOOR`. Runs record it (``versions["numerics"]``); a run is resumed only on its own
floor, workers must share the coordinator's, and caches keep other floors' entries apart. A
library that agrees with neither variant on these inputs is named by a digest of its answers:
evaluations there are repeatable on that machine, not comparable with ours.
"""

from __future__ import annotations

import functools
import hashlib
import math
from collections.abc import Callable, Mapping

FMA_FLOOR = "x86-64 glibc libm, FMA variants"
"""The floor of every store written before the floor was recorded (CPUs with FMA and AVX2)."""

PLAIN_FLOOR = "x86-64 glibc libm, without FMA"
"""glibc on a CPU without FMA or AVX2 (or with ``GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA``)."""

_FUNCTIONS: dict[str, Callable[[float], float]] = {
    "sin": math.sin,
    "cos": math.cos,
    "exp": math.exp,
    "atan": math.atan,
    "atan2": lambda x: math.atan2(x, 0.7),
    "asin": lambda x: math.asin(x / 4),
    "pow": lambda x: math.pow(abs(x) + 0.1, 1.37),
    "tanh": math.tanh,
    "log": lambda x: math.log(abs(x) + 1e-3),
}

_CANARIES: tuple[tuple[str, str, str, str], ...] = (
    # function, input, glibc's FMA variant, glibc's plain variant (found by comparing the two on
    # 200,000 random inputs in -3.9..3.9)
    ("sin", "0x1.cd8df31984efdp+1", "-0x1.ca8bb95ecb1d6p-2", "-0x1.ca8bb95ecb1d5p-2"),
    ("sin", "0x1.6160b226179cdp+1", "0x1.7c9c69ae39eebp-2", "0x1.7c9c69ae39eecp-2"),
    ("cos", "-0x1.4edf35a900a9cp-1", "0x1.9656720a92296p-1", "0x1.9656720a92295p-1"),
    ("cos", "0x1.6cca280c4b946p+0", "0x1.299dab94b2e63p-3", "0x1.299dab94b2e64p-3"),
    ("exp", "0x1.0b3d25af86bc9p+1", "0x1.02264faa70175p+3", "0x1.02264faa70176p+3"),
    ("exp", "0x1.9ba3c6ebc2d3cp-1", "0x1.1e01a2dfdfa27p+1", "0x1.1e01a2dfdfa26p+1"),
    ("atan", "-0x1.188325e146f3cp+1", "-0x1.2488950c68e5bp+0", "-0x1.2488950c68e5cp+0"),
    ("atan", "0x1.249ef76bbfcf4p-1", "0x1.09d71414ada65p-1", "0x1.09d71414ada66p-1"),
    ("atan2", "-0x1.f3dbb4cfff4e0p-3", "-0x1.578b5a98a229fp-2", "-0x1.578b5a98a22a0p-2"),
    ("atan2", "0x1.66b07a08107bep+0", "0x1.1b833fdd8f269p+0", "0x1.1b833fdd8f26ap+0"),
    ("asin", "-0x1.6de302955e5a1p+1", "-0x1.97985fe62f110p-1", "-0x1.97985fe62f10fp-1"),
    ("asin", "-0x1.8e9c6c49aa280p-1", "-0x1.912bf18952ccbp-3", "-0x1.912bf18952cccp-3"),
    ("pow", "-0x1.c48c32714592cp+1", "0x1.771be956863b7p+2", "0x1.771be956863b6p+2"),
    ("pow", "0x1.c78bc514099ecp-1", "0x1.f8d0d08088d8bp-1", "0x1.f8d0d08088d8ap-1"),
    ("tanh", "0x1.f65a155993020p-4", "0x1.f3d9247f1f25ap-4", "0x1.f3d9247f1f259p-4"),
    ("tanh", "0x1.33adf1d6d3890p-3", "0x1.3162a7f9d2dc5p-3", "0x1.3162a7f9d2dc6p-3"),
    ("log", "0x1.13f2e774f9d72p+0", "0x1.37276d69fbcc2p-4", "0x1.37276d69fbcc3p-4"),
    ("log", "-0x1.d2f443375dc8cp-1", "-0x1.74b9fccb77045p-4", "-0x1.74b9fccb77044p-4"),
)


def libm_answers() -> tuple[str, ...]:
    """This process's answers on the canary inputs, as hex."""
    return tuple(_FUNCTIONS[name](float.fromhex(x)).hex() for name, x, _, _ in _CANARIES)


@functools.cache
def numerics_floor() -> str:
    """The floor this process evaluates on: :data:`FMA_FLOOR`, :data:`PLAIN_FLOOR` or a digest."""
    answers = libm_answers()
    if answers == tuple(c[2] for c in _CANARIES):
        return FMA_FLOOR
    if answers == tuple(c[3] for c in _CANARIES):
        return PLAIN_FLOOR
    return "libm " + hashlib.sha256(" ".join(answers).encode()).hexdigest()[:12]


def floor_of(versions: Mapping[str, str]) -> str:
    """The floor a run recorded; a run from before the floor was recorded is on :data:`FMA_FLOOR`.

    Every store and archive written before then replays to the bit on that floor
    (``docs/physics.md``, section numerics), and on no other.
    """
    return versions.get("numerics", FMA_FLOOR)
