"""A family of bypass landscapes in the biped's dimensions, for measuring a bypass detector's power.

Today's :func:`landscape.synthetic.bypass_problem` puts its two peaks one control locus apart, so a
detector that passes there may still be blind where the paper's question lives: two evolved
genomes differ on every one of 60 control loci. Each member of this family is built from
``(n_control, n_morphology, seed)`` and a ``kind``:

* Peaks **A** and **B** (heights ``height_a <= height_b``) are drawn uniformly in [-0.8, 0.8] on
  every control locus, at least 0.1 apart on each (on the one control locus that a control
  detour takes, both on one side of 0, so that the detour fits in the range), and share one body
  ``p``, each body locus 0.4 to 0.8 from the middle of its range (both peaks hold the
  morphological loci in the same place, as a fixed-morphology population would). They are
  Gaussians of width ``peak_width`` in the whole genome: narrow against ``|B - A|`` (about 5 gene
  units at 60 control loci), so the straight segment from A to B falls into a gulf.
* The **ridge** is a tube of width ``ridge_width`` about a crest curve that leaves A, makes a
  detour of ``detour`` gene units along one locus (the *detour locus*) and comes back at B, its
  height rising from ``height_a`` to ``height_b`` (the arrow of Fig. 6). The crest is Fig. 6's half
  ellipse: at angle ``theta`` from 0 to pi, it has gone a share ``(1 - cos theta) / 2`` of the way
  from A to B in the control loci and ``sin theta`` of the detour, and is bent by ``bend * sin
  theta`` gene units along a random control direction orthogonal to both (0: no bend). With
  ``detour`` at least 1 (half a locus's range of 2) the ridge crosses the middle only where the
  detour locus has moved at least half its range from where the peaks hold it.
* ``kind="ridge"``: the detour locus is a morphological one (an extradimensional bypass);
  ``kind="control"``: it is a control locus, so the controller alone can cross (no bypass
  needed: the right verdict is "control path high"); ``kind="none"``: no ridge at all (the right
  verdict is "barrier in both"). All three share A, B and the background for a given seed.
* A rugged **background** ``noise * r(g)``, with ``r`` in [0, 1] a sum of random Fourier
  features of wavelength about ``wavelength`` gene units, is added everywhere, so the gulf is no
  plateau of exact zeros whose Gaussian tails a search could follow to the ridge (the biped's gulf
  is a mess of falls, not a smooth tail).

The fitness is ``max(peak_A, peak_B, ridge) + noise * r(g)``. The crest lies in the three-
dimensional affine space through A spanned by ``B - A``, the detour locus and the bend direction,
so the distance of a genome from the crest is the distance of its projection there from the crest
(sampled coarsely, then finely about the nearest sample), with the rest of ``g - A`` added in
quadrature.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from enum import StrEnum
from typing import Any

import numpy as np

from landscape.errors import InputError
from landscape.function_problem import FunctionConfig, FunctionProblem
from landscape.genome import GenomeLayout, Locus
from landscape.registry import register_problem
from landscape.seeds import stream

KINDS = ("ridge", "control", "none")
"""The three members of each seed: a bypass, a ridge the controller alone can cross, no ridge."""



class BypassVerdict(StrEnum):
    """What a bypass detector says of a pair; its value is the text reports print.

    Here, beside the family, because the family states its right answer in these terms, and
    ``landscape`` imports nothing from the analyses that give the verdicts.
    """

    BYPASS = "bypass"
    CONTROL_HIGH = "no bypass (control path high)"
    BARRIER_BOTH = "no bypass (barrier in both)"


RIGHT_VERDICT = {"ridge": BypassVerdict.BYPASS, "control": BypassVerdict.CONTROL_HIGH,
                 "none": BypassVerdict.BARRIER_BOTH}
"""The verdict a bypass detector should give between the peaks of each kind."""

_CREST_POINTS = 257  # a coarse sampling of the crest, refined about its nearest point
_REFINE = np.linspace(-1.0, 1.0, 17) * math.pi / (_CREST_POINTS - 1)  # about the nearest sample
_FEATURES = 32


@dataclass(frozen=True)
class BypassShape:
    """The shape shared by every member of the family (sizes and seed apart).

    Attributes:
        height_a: Fitness at peak A (the lower).
        height_b: Fitness at peak B.
        peak_width: Standard deviation of each peak, gene units, over the whole genome.
        ridge_width: Standard deviation of the ridge across its crest, gene units.
        detour: How far the crest's detour locus moves from the peaks' value at the middle.
        bend: How far the crest bends from the plane of A, B and the detour, along a random
            control direction, at the middle.
        noise: Amplitude of the rugged background.
        wavelength: Its wavelength along a feature's direction, gene units.
    """

    height_a: float = 1.0
    height_b: float = 1.5
    peak_width: float = 0.5
    ridge_width: float = 0.1
    detour: float = 1.2
    bend: float = 0.0
    noise: float = 0.005
    wavelength: float = 0.1

    def __post_init__(self) -> None:
        if not 0 < self.height_a <= self.height_b:
            raise InputError(f"peak heights {self.height_a} and {self.height_b}: expected 0 < height_a <= height_b")
        if min(self.peak_width, self.ridge_width, self.wavelength) <= 0:
            raise InputError("peak_width, ridge_width and wavelength must be positive")
        if not 0 < self.detour <= 1.6 or self.bend < 0 or self.noise < 0:
            raise InputError(f"detour {self.detour}, bend {self.bend}, noise {self.noise}: expected 0 < detour <= 1.6 "
                             "(the range of a locus is 2), bend >= 0 and noise >= 0")


class BypassLandscape:
    """One member of the family, as a function of a genome; see the module docstring.

    Args:
        layout: The genome layout (control and morphological loci, all in [-1, 1]).
        kind: ``ridge``, ``control`` or ``none``.
        seed: Seed of the peaks, the detour locus, the bend and the background.
        shape: The shared shape.
    """

    def __init__(self, layout: GenomeLayout, kind: str, seed: int, shape: BypassShape) -> None:
        self.kind, self.shape = kind, shape
        ctrl, morph = layout.control_loci, layout.morphology_loci
        rng = stream(seed, 20)  # one stream per seed, whatever the kind
        n = len(layout)
        a, b = np.zeros(n), np.zeros(n)
        a[ctrl] = rng.uniform(-0.8, 0.8, ctrl.size)
        b[ctrl] = rng.uniform(-0.8, 0.8, ctrl.size)
        for i in ctrl:  # the peaks differ on every control locus, by 0.1 at least
            while abs(b[i] - a[i]) < 0.1:
                b[i] = rng.uniform(-0.8, 0.8)
        a[morph] = b[morph] = rng.uniform(0.4, 0.8, morph.size) * rng.choice([-1.0, 1.0], morph.size)
        body_locus = int(rng.choice(morph))
        least = shape.detour - 0.95  # the body's detour goes towards the other side and must stay in [-1, 1]
        if abs(a[body_locus]) < least:
            a[body_locus] = b[body_locus] = math.copysign(least, a[body_locus])
        # a control detour needs a locus where A and B leave it room on one side: one is drawn so
        control_locus = int(rng.choice(ctrl))
        side = math.copysign(1.0, a[control_locus])
        a[control_locus], b[control_locus] = side * rng.uniform(max(least, 0.3), 0.8, 2)
        while abs(b[control_locus] - a[control_locus]) < 0.1:
            b[control_locus] = side * rng.uniform(max(least, 0.3), 0.8)
        bend = rng.normal(size=n)
        bend[morph] = 0.0
        self.a, self.b = a, b
        self.detour_locus = {"ridge": body_locus, "control": control_locus, "none": None}[kind]
        self.features = rng.normal(size=(_FEATURES, n)) * (2 * math.pi / shape.wavelength / math.sqrt(n))
        self.phases = rng.uniform(0, 2 * math.pi, _FEATURES)
        self._crest(bend)

    def _crest(self, bend: np.ndarray) -> None:
        """The crest sampled finely, in the coordinates of an orthonormal basis of its span through A."""
        a, b, s = self.a, self.b, self.shape
        theta = np.linspace(0.0, math.pi, _CREST_POINTS)
        self.theta = theta
        if self.detour_locus is None:
            self.basis, self.crest = np.zeros((len(a), 0)), np.zeros((_CREST_POINTS, 0))
            return
        i = self.detour_locus
        direction = -math.copysign(1.0, a[i])  # towards the middle of the locus's range, where there is room
        out = np.zeros(len(a))
        out[i] = direction * s.detour
        d = b - a
        span = np.column_stack([d, out])
        bend = bend - span @ np.linalg.lstsq(span, bend, rcond=None)[0]  # orthogonal to B - A and the detour
        bend *= s.bend / max(float(np.linalg.norm(bend)), 1e-12)
        points = (((1 - np.cos(theta)) / 2)[:, None] * d + np.sin(theta)[:, None] * (out + bend))
        basis, _ = np.linalg.qr(np.column_stack([d, out, bend])[:, :3 if s.bend > 0 else 2])
        self.basis, self.crest = basis, points @ basis
        self.crest_norms = np.sum(self.crest**2, axis=1)
        self.crest_genomes = a + points
        self.axes = (d @ basis, (out + bend) @ basis)  # crest(theta) = (1 - cos theta) / 2 * d + sin theta * e

    def nearest(self, y: np.ndarray) -> tuple[float, float]:
        """The crest's angle nearest to coordinates ``y`` and the squared distance (to about 1e-4 of pi)."""
        k = int(np.argmin(self.crest_norms - 2.0 * (self.crest @ y)))
        theta = np.clip(self.theta[k] + _REFINE, 0.0, math.pi)
        fine = np.outer((1 - np.cos(theta)) / 2, self.axes[0]) + np.outer(np.sin(theta), self.axes[1])
        d2 = np.einsum("ij,ij->i", fine - y, fine - y)
        j = int(np.argmin(d2))
        return float(theta[j]), float(d2[j])

    def ridge(self, g: np.ndarray) -> float:
        """The ridge's value at a genome (0 without a ridge)."""
        if self.detour_locus is None:
            return 0.0
        x = g - self.a
        y = x @ self.basis
        rest = max(0.0, float(x @ x - y @ y))
        theta, d2 = self.nearest(y)
        s = self.shape
        height = s.height_a + (s.height_b - s.height_a) * theta / math.pi
        return height * math.exp(-(d2 + rest) / (2 * s.ridge_width**2))

    def background(self, g: np.ndarray) -> float:
        """The rugged background ``r(g)``: mean 0 and variance 1 over random genomes."""
        return float(np.sum(np.cos(self.features @ g + self.phases))) / math.sqrt(_FEATURES / 2)

    def __call__(self, g: np.ndarray) -> float:
        """The fitness of a genome."""
        s = self.shape
        two = 2 * s.peak_width**2
        da, db = g - self.a, g - self.b
        peak_a = s.height_a * math.exp(-float(da @ da) / two)
        peak_b = s.height_b * math.exp(-float(db @ db) / two)
        return max(peak_a, peak_b, self.ridge(g)) + s.noise * self.background(g)


def bypass_family_problem(n_control: int = 60, n_morphology: int = 3, *, kind: str = "ridge", seed: int = 0,
                          shape: BypassShape | None = None) -> FunctionProblem:
    """One member of the bypass family as a problem; its peaks are :func:`bypass_family_peaks`.

    Args:
        n_control: Control loci (at least 2).
        n_morphology: Morphological loci (at least 1).
        kind: ``ridge`` (a bypass), ``control`` (a ridge in the control loci) or ``none``.
        seed: Seed of the peaks, the detour loci, the bend and the background.
        shape: Heights and widths; :class:`BypassShape`'s defaults if ``None``.

    Raises:
        InputError: On sizes or a kind out of range.
    """
    if not isinstance(n_control, int) or not isinstance(n_morphology, int) or n_control < 2 or n_morphology < 1:
        raise InputError(f"bypass_family: n_control={n_control!r}, n_morphology={n_morphology!r}: expected whole "
                         "numbers, at least 2 control loci and 1 morphological locus")
    if n_control + n_morphology > 10_000:
        raise InputError(f"bypass_family: {n_control + n_morphology} loci; expected at most 10,000")
    if kind not in KINDS:
        raise InputError(f"bypass_family: kind {kind!r}; expected one of {', '.join(KINDS)}")
    if not isinstance(seed, int) or seed < 0:
        raise InputError(f"bypass_family: seed {seed!r}: expected a whole number, 0 or more")
    s = shape if shape is not None else BypassShape()
    layout = GenomeLayout.interleaved(
        [Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n_control)],
        [Locus(f"m{i}", "morphology", -1.0, 1.0) for i in range(n_morphology)],
    )
    land = BypassLandscape(layout, kind, seed, s)
    config = FunctionConfig(
        description=f"bypass family ({kind}): peaks A and B apart on every control locus, "
                    + {"ridge": "joined by a ridge through a morphological locus's detour",
                       "control": "joined by a ridge through a control locus's detour",
                       "none": "with no ridge between them"}[kind],
        parameters={"kind": kind, "seed": seed, "a": land.a.tolist(), "b": land.b.tolist(),
                    "detour_locus": land.detour_locus, "right_verdict": RIGHT_VERDICT[kind], **asdict(s)},
    )
    recipe = ("bypass_family", {"n_control": n_control, "n_morphology": n_morphology, "kind": kind, "seed": seed,
                                **asdict(s)})
    name = f"bypass-family-{kind}-{n_control}c{n_morphology}m-seed{seed}"
    return FunctionProblem(land, layout, name=name, config=config, recipe=recipe)


@register_problem("bypass_family")
def _bypass_family(n_control: int = 60, n_morphology: int = 3, kind: str = "ridge", seed: int = 0,
                   **shape: Any) -> FunctionProblem:
    unknown = sorted(set(shape) - set(BypassShape.__dataclass_fields__))
    if unknown:
        raise InputError(f"bypass_family: unknown argument {unknown[0]!r}; expected n_control, n_morphology, kind, "
                         f"seed or {', '.join(BypassShape.__dataclass_fields__)}")
    try:
        values = {k: float(v) for k, v in shape.items()}
    except (TypeError, ValueError):
        raise InputError(f"bypass_family: {shape}: the shape's values must be numbers") from None
    return bypass_family_problem(n_control, n_morphology, kind=kind, seed=seed, shape=BypassShape(**values))


def bypass_family_peaks(problem: FunctionProblem) -> tuple[np.ndarray, np.ndarray]:
    """Peaks A and B of a :func:`bypass_family_problem`, the pair a detector is asked about.

    Raises:
        InputError: For a problem that is not of the family.
    """
    params = problem.config.parameters if isinstance(problem, FunctionProblem) else {}
    if "right_verdict" not in params:
        raise InputError(f"{getattr(problem, 'name', problem)!r} is not of the bypass family: it has no planted peaks")
    return np.array(params["a"], dtype=float), np.array(params["b"], dtype=float)
