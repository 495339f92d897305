"""The biped's neural controller (Fig. 1c): 9 inputs, 3 recurrent hidden neurons, 6 outputs.

Inputs, in order: touch sensors T1, T2 (left, right foot: +1 in contact with the ground, -1
otherwise), the six joint angles P1-P6 scaled onto [-1, 1] over their joint's range (joint order
of :data:`landscape.biped.body.JOINT_NAMES`), and the bias B1 (+1). Each hidden neuron takes all nine
inputs and the previous values of all three hidden neurons. Each output takes the three hidden
neurons and the second bias B2 (+1). Every neuron applies ``2 / (1 + exp(-a)) - 1``; outputs are
mapped linearly onto their joint's range as the servo's desired angle.

That is 9x3 + 3x3 + 4x6 = 60 synapses, the paper's genome length (SPEC: its "eight neurons in the
output layer" contradicts that count and Fig. 1, so there are six). Weight order in a genome's
control loci: for each hidden neuron ``j`` its 9 input weights then its 3 recurrent weights
(``in->h`` then ``h->h``, 36 in all), then for each output ``k`` its 3 hidden weights and its
bias weight (24). :data:`WEIGHT_NAMES` spells them out.

The activation is computed as ``tanh(a / 2)``, which equals ``2 / (1 + exp(-a)) - 1`` exactly in
real arithmetic; the halving is folded into the stored weights (exact in floating point). The
step is plain Python floats: for 60 weights that is faster than numpy's per-call overhead.
The proprioceptive scaling is folded into the hidden weights too (see ``__init__``), which is
exact in real arithmetic and changes only the rounding; the fold's sums are
:func:`landscape.fixed_order.dot`, not BLAS, so no kernel choice can move them.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence

import numpy as np

from landscape.fixed_order import dot

N_INPUTS = 9
N_HIDDEN = 3
N_OUTPUTS = 6
N_WEIGHTS = N_INPUTS * N_HIDDEN + N_HIDDEN * N_HIDDEN + (N_HIDDEN + 1) * N_OUTPUTS

INPUT_NAMES = ("T1", "T2", "P1", "P2", "P3", "P4", "P5", "P6", "B1")

WEIGHT_NAMES: tuple[str, ...] = tuple(
    [
        name
        for j in range(N_HIDDEN)
        for name in [f"{i}->H{j + 1}" for i in INPUT_NAMES] + [f"H{i + 1}->H{j + 1}" for i in range(N_HIDDEN)]
    ]
    + [
        name
        for k in range(N_OUTPUTS)
        for name in [f"H{i + 1}->M{k + 1}" for i in range(N_HIDDEN)] + [f"B2->M{k + 1}"]
    ]
)
"""Names of the 60 synapses, in genome order."""


class Controller:
    """The recurrent network, holding its hidden state between steps.

    Args:
        weights: The 60 synapse weights in genome order (already scaled).
        ranges: ``(low, high)`` of each of the six joints, for sensing and acting.

    Attributes:
        act: ``act(touch_left, touch_right, angles) -> targets``, one network update: the touch
            inputs are +1.0 (foot on the ground) or -1.0, ``angles`` the six joint angles in
            radians; it returns the six desired joint angles, each inside its joint's range.
        reset: ``reset()`` clears the hidden state (all neurons at 0).
        hidden_weights: Each hidden neuron's 12 weights as the step uses them (halved, the
            proprioceptive scaling folded in).
    """

    act: Callable[[float, float, Sequence[float]], list[float]]
    reset: Callable[[], None]

    def __init__(self, weights: Sequence[float], ranges: Sequence[tuple[float, float]]) -> None:
        w = np.asarray(weights, dtype=np.float64)
        if w.shape != (N_WEIGHTS,):
            raise ValueError(f"controller needs {N_WEIGHTS} weights; got shape {w.shape}")
        if len(ranges) != N_OUTPUTS:
            raise ValueError(f"controller needs {N_OUTPUTS} joint ranges; got {len(ranges)}")
        half_w = w * 0.5
        n_hid = (N_INPUTS + N_HIDDEN) * N_HIDDEN
        hidden = half_w[:n_hid].reshape(N_HIDDEN, N_INPUTS + N_HIDDEN)
        output = half_w[n_hid:].reshape(N_OUTPUTS, N_HIDDEN + 1)
        # Fold the proprioceptive scaling p = (q - mid) * 2 / (high - low) into the hidden
        # weights, so the step reads raw joint angles: w p = (w s) q - (w s) mid.
        mid = np.array([0.5 * (lo + hi) for lo, hi in ranges])
        scale = np.array([2.0 / (hi - lo) for lo, hi in ranges])
        folded = hidden.copy()
        folded[:, 2:8] = hidden[:, 2:8] * scale
        folded[:, 8] = hidden[:, 8] - np.array([dot(row, mid) for row in folded[:, 2:8].tolist()])
        outputs = [
            (*row, 0.5 * (lo + hi), 0.5 * (hi - lo)) for row, (lo, hi) in zip(output.tolist(), ranges, strict=True)
        ]
        self.hidden_weights: tuple[tuple[float, ...], ...] = tuple(tuple(row) for row in folded.tolist())
        self.act, self.reset, self._hidden = _network(folded.tolist(), outputs)

    @property
    def hidden(self) -> list[float]:
        """The three hidden neurons' current values."""
        return self._hidden()


def _network(
    hidden: list[list[float]], outputs: list[tuple[float, ...]]
) -> tuple[Callable[[float, float, Sequence[float]], list[float]], Callable[[], None], Callable[[], list[float]]]:
    """The network step as a closure over its 60 weights (the hot path, kept flat).

    Every weight, and the hidden state, is a variable of the closure, so one step is
    straight-line float arithmetic without indexing or attribute lookups.

    Returns:
        ``(act, reset, state)``: one update, clearing the hidden state, and reading it.
    """
    (a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11) = hidden[0]
    (b0, b1, b2, b3, b4, b5, b6, b7, b8, b9, b10, b11) = hidden[1]
    (c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11) = hidden[2]
    ((u0, v0, w0, x0, m0, s0), (u1, v1, w1, x1, m1, s1), (u2, v2, w2, x2, m2, s2),
     (u3, v3, w3, x3, m3, s3), (u4, v4, w4, x4, m4, s4), (u5, v5, w5, x5, m5, s5)) = outputs
    tanh = math.tanh
    h0 = h1 = h2 = 0.0

    def act(tl: float, tr: float, angles: Sequence[float]) -> list[float]:
        nonlocal h0, h1, h2
        q0, q1, q2, q3, q4, q5 = angles
        n0 = tanh(a0 * tl + a1 * tr + a2 * q0 + a3 * q1 + a4 * q2 + a5 * q3 + a6 * q4 + a7 * q5 + a8
                  + a9 * h0 + a10 * h1 + a11 * h2)
        n1 = tanh(b0 * tl + b1 * tr + b2 * q0 + b3 * q1 + b4 * q2 + b5 * q3 + b6 * q4 + b7 * q5 + b8
                  + b9 * h0 + b10 * h1 + b11 * h2)
        n2 = tanh(c0 * tl + c1 * tr + c2 * q0 + c3 * q1 + c4 * q2 + c5 * q3 + c6 * q4 + c7 * q5 + c8
                  + c9 * h0 + c10 * h1 + c11 * h2)
        h0, h1, h2 = n0, n1, n2
        return [
            m0 + s0 * tanh(u0 * n0 + v0 * n1 + w0 * n2 + x0),
            m1 + s1 * tanh(u1 * n0 + v1 * n1 + w1 * n2 + x1),
            m2 + s2 * tanh(u2 * n0 + v2 * n1 + w2 * n2 + x2),
            m3 + s3 * tanh(u3 * n0 + v3 * n1 + w3 * n2 + x3),
            m4 + s4 * tanh(u4 * n0 + v4 * n1 + w4 * n2 + x4),
            m5 + s5 * tanh(u5 * n0 + v5 * n1 + w5 * n2 + x5),
        ]

    def reset() -> None:
        nonlocal h0, h1, h2
        h0 = h1 = h2 = 0.0

    def state() -> list[float]:
        return [h0, h1, h2]

    return act, reset, state


HIDDEN_PERMUTATIONS: tuple[tuple[int, ...], ...] = tuple(itertools.permutations(range(N_HIDDEN)))
"""The 3! relabellings of the hidden neurons; each leaves the network's function unchanged."""


def permuted_weight_order(perm: Sequence[int]) -> np.ndarray:
    """Indices ``idx`` such that ``weights[idx]`` is the network with hidden neuron ``j`` renamed ``perm[j]``.

    Neuron ``perm[j]`` of the new network has neuron ``j``'s incoming weights (from the inputs and
    from the hidden neurons, relabelled too) and its outgoing weights to the motors, so the
    outputs are the same in real arithmetic; in floating point only the order of a few sums
    changes.

    Raises:
        ValueError: If ``perm`` is not a permutation of the hidden neurons.
    """
    if sorted(perm) != list(range(N_HIDDEN)):
        raise ValueError(f"{perm!r} is not a permutation of the {N_HIDDEN} hidden neurons")
    rename = {f"H{j + 1}": f"H{perm[j] + 1}" for j in range(N_HIDDEN)}
    index = {name: i for i, name in enumerate(WEIGHT_NAMES)}

    def renamed(name: str) -> str:
        src, dst = name.split("->")
        return f"{rename.get(src, src)}->{rename.get(dst, dst)}"

    # new[index[renamed(name)]] = old[index[name]]  <=>  new = old[order]
    order = np.empty(N_WEIGHTS, dtype=np.intp)
    for name, i in index.items():
        order[index[renamed(name)]] = i
    return order
