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
  verdict is "barrier in both"); ``kind="split"`` (issue 29): two half ridges, one from A to the
  middle through the detour and one from the middle to B through another body (another locus, or
  another random direction), so the body lifts the middle of the way but no path crosses (the
  right verdict is "barrier in both"). All kinds share A, B and the background for a given seed.
* ``detour_loci`` spreads the detour over that many loci, along a random direction (run set 4's
  body has 8 loci, and its ridges need not follow one of them); ``white`` adds a deterministic
  white noise (a hash of the genome's bits), chaotic as the biped's single start is.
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

import hashlib
import math
from dataclasses import asdict, dataclass
from enum import StrEnum
from statistics import NormalDist
from typing import Any

import numpy as np

from landscape.crest import CrestPiece, gram_schmidt, orthogonal
from landscape.errors import InputError
from landscape.fixed_order import libm_map
from landscape.function_problem import FunctionConfig, FunctionProblem
from landscape.genome import GenomeLayout, Locus
from landscape.registry import register_problem
from landscape.seeds import stream

KINDS = ("ridge", "control", "none", "split")
"""The members of each seed: a bypass, a ridge the controller alone can cross, no ridge, and two half
ridges through mirror-image bodies that lift the middle but do not join (issue 29's split twin)."""



class BypassVerdict(StrEnum):
    """What a bypass detector says of a pair; its value is the text reports print.

    Here, beside the family, because the family states its right answer in these terms, and
    ``landscape`` imports nothing from the analyses that give the verdicts.
    """

    BYPASS = "bypass"
    CONTROL_HIGH = "no bypass (control path high)"
    BARRIER_BOTH = "no bypass (barrier in both)"


RIGHT_VERDICT = {"ridge": BypassVerdict.BYPASS, "control": BypassVerdict.CONTROL_HIGH,
                 "none": BypassVerdict.BARRIER_BOTH, "split": BypassVerdict.BARRIER_BOTH}
"""The verdict a bypass detector should give between the peaks of each kind."""

_CREST_POINTS = 257  # a coarse sampling of the crest, refined about its nearest point
_REFINE = np.linspace(-1.0, 1.0, 17) * math.pi / (_CREST_POINTS - 1)  # about the nearest sample
_FEATURES = 32
_NORMAL = NormalDist()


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
        detour_loci: Over how many loci the detour spreads (body loci for ``ridge`` and
            ``split``, control loci for ``control``): 1 is one locus; more is a random direction
            over that many loci (at most all of them), each moving towards the middle of its range.
        white: Standard deviation of a white noise added to every genome: a normal deviate drawn
            from a hash of the genome's bits, so deterministic, yet any change of any gene, however
            small, draws a new one (a chaotic fitness, as the biped's single start).
        starts: The white noise's starts: the deviate is the lower median of this many, drawn from
            hashes of the genome's bits and each start's index, as the biped smoothed over K starts
            is scored by the lower median of K starts (1: one deviate; its standard deviation falls
            about as ``1.25 / sqrt(starts)``). Without white noise it changes nothing.
    """

    height_a: float = 1.0
    height_b: float = 1.5
    peak_width: float = 0.5
    ridge_width: float = 0.1
    detour: float = 1.2
    bend: float = 0.0
    noise: float = 0.005
    wavelength: float = 0.1
    detour_loci: float = 1.0
    white: float = 0.0
    starts: float = 1.0

    def __post_init__(self) -> None:
        if not 0 < self.height_a <= self.height_b:
            raise InputError(f"peak heights {self.height_a} and {self.height_b}: expected 0 < height_a <= height_b")
        if min(self.peak_width, self.ridge_width, self.wavelength) <= 0:
            raise InputError("peak_width, ridge_width and wavelength must be positive")
        if not 0 < self.detour <= 1.6 or self.bend < 0 or self.noise < 0:
            raise InputError(f"detour {self.detour}, bend {self.bend}, noise {self.noise}: expected 0 < detour <= 1.6 "
                             "(the range of a locus is 2), bend >= 0 and noise >= 0")
        if self.detour_loci < 1 or self.detour_loci != int(self.detour_loci) or not 0 <= self.white < 10:
            raise InputError(f"detour_loci {self.detour_loci}, white {self.white}: expected a whole number of loci, "
                             "at least 1, and a white noise of 0 or more (below 10)")
        if not 1 <= self.starts <= 1000 or self.starts != int(self.starts):
            raise InputError(f"starts {self.starts}: expected a whole number of starts from 1 to 1,000")


class BypassLandscape:
    """One member of the family, as a function of a genome; see the module docstring.

    Args:
        layout: The genome layout (control and morphological loci, all in [-1, 1]).
        kind: ``ridge``, ``control``, ``none`` or ``split``.
        seed: Seed of the peaks, the detour loci, the bend and the background.
        shape: The shared shape.
    """

    def __init__(self, layout: GenomeLayout, kind: str, seed: int, shape: BypassShape) -> None:
        self.kind, self.shape, self.seed = kind, shape, seed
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
        self._one_side(a, b, control_locus, least, rng)
        bend = rng.normal(size=n)
        bend[morph] = 0.0
        self.features = rng.normal(size=(_FEATURES, n)) * (2 * math.pi / shape.wavelength / math.sqrt(n))
        self.phases = rng.uniform(0, 2 * math.pi, _FEATURES)
        # issue 29's draws come from a stream of their own, so that the members above keep their bits
        more = stream(seed, 21)
        k = int(shape.detour_loci)
        others = [int(i) for i in morph if i != body_locus]
        second = int(more.choice(others)) if others else None  # the split twin's other half ridge
        if second is not None and abs(a[second]) < least:
            a[second] = b[second] = math.copysign(least, a[second])
        spread_ctrl = [control_locus, *[int(i) for i in more.permutation([i for i in ctrl if i != control_locus])]][:k]
        for i in spread_ctrl[1:]:
            self._one_side(a, b, i, least, more)
        spread_body = [body_locus, *[int(i) for i in more.permutation(others)]][:k]
        self.a, self.b = a, b
        outs: list[np.ndarray] = []
        if kind == "ridge":
            outs = [self._out(spread_body, shape.detour, more)]
        elif kind == "control":
            outs = [self._out(spread_ctrl, shape.detour, more)]
        elif kind == "split":
            if second is None:
                raise InputError("bypass_family: the split twin needs at least 2 morphological loci")
            one = self._out(spread_body, shape.detour, more)
            other = ([second, *[int(i) for i in more.permutation([i for i in morph if i != second])]][:k])
            two = self._out(other, shape.detour, more)
            while k > 1 and float(np.sum((one - two) ** 2)) < 0.25:  # the half ridges' bodies well apart
                two = self._out(other, shape.detour, more)
            outs = [one, two]
        self.detour_locus = {"ridge": body_locus, "control": control_locus, "none": None, "split": body_locus}[kind]
        self.detour_loci = {"ridge": spread_body, "control": spread_ctrl, "none": [], "split": spread_body}[kind]
        self._crest(bend, outs)

    @staticmethod
    def _one_side(a: np.ndarray, b: np.ndarray, i: int, least: float, rng: np.random.Generator) -> None:
        """A and B on one side of 0 at control locus ``i``, with room for a detour towards the middle."""
        side = math.copysign(1.0, a[i])
        a[i], b[i] = side * rng.uniform(max(least, 0.3), 0.8, 2)
        while abs(b[i] - a[i]) < 0.1:
            b[i] = side * rng.uniform(max(least, 0.3), 0.8)

    def _out(self, loci: list[int], detour: float, rng: np.random.Generator) -> np.ndarray:
        """A detour of length ``detour`` over ``loci`` (one: along it), each towards the middle of its range."""
        out = np.zeros(len(self.a))
        toward = -np.sign(self.a[loci])
        toward[toward == 0] = 1.0
        if len(loci) == 1:
            out[loci] = toward * detour
            return out
        for _ in range(1000):  # a direction whose every locus stays in range on the way
            size = np.abs(rng.normal(size=len(loci)))
            size *= detour / math.sqrt(float(np.sum(size * size)))
            if np.all(np.abs(self.a[loci] + toward * size) <= 0.95):
                break
        out[loci] = toward * size
        return out

    def _crest(self, bend: np.ndarray, outs: list[np.ndarray]) -> None:
        """Each piece of crest sampled finely, in the coordinates of an orthonormal basis of its span through A.

        A ridge has one piece (``theta`` from 0 to pi); the split twin two, from A to the middle with
        the first detour and from the middle to B with the second. The bases come from Gram-Schmidt
        in fixed-order sums, not LAPACK, so that they have the same bits on every machine.
        """
        a, b, s = self.a, self.b, self.shape
        self.pieces: list[CrestPiece] = []
        self.crest_genomes = np.zeros((0, len(a)))
        if not outs:
            return
        d = b - a
        bend = orthogonal(bend, [d, *outs])
        bend *= s.bend / max(math.sqrt(float(np.sum(bend * bend))), 1e-12)
        ranges = [(0.0, math.pi)] if len(outs) == 1 else [(0.0, math.pi / 2), (math.pi / 2, math.pi)]
        genomes = []
        for out, (lo, hi) in zip(outs, ranges, strict=True):
            theta = np.linspace(lo, hi, _CREST_POINTS if len(outs) == 1 else _CREST_POINTS // 2 + 1)
            e = out + bend
            points = ((1 - libm_map(math.cos, theta)) / 2)[:, None] * d + libm_map(math.sin, theta)[:, None] * e
            basis = gram_schmidt([d, e] if s.bend == 0 else [d, out, bend])
            crest = np.stack([np.sum(points * basis[:, j], axis=1) for j in range(basis.shape[1])], axis=1)
            axes = (np.sum(d[:, None] * basis, axis=0), np.sum(e[:, None] * basis, axis=0))
            piece = CrestPiece(lo, hi, theta, basis, crest, np.sum(crest**2, axis=1), axes, _REFINE)
            self.pieces.append(piece)
            genomes.append(a + points)
        self.crest_genomes = np.vstack(genomes)

    def ridge(self, g: np.ndarray) -> float:
        """The ridge's value at a genome (0 without a ridge): the highest of its pieces."""
        if not self.pieces:
            return 0.0
        x = g - self.a
        xx = float((x * x).sum())
        s = self.shape
        best = 0.0
        for piece in self.pieces:
            y = (piece.basis_t * x).sum(axis=1)
            rest = max(0.0, xx - float((y * y).sum()))
            theta, d2 = piece.nearest(y)
            height = s.height_a + (s.height_b - s.height_a) * theta / math.pi
            best = max(best, height * math.exp(-(d2 + rest) / (2 * s.ridge_width**2)))
        return best

    def nearest(self, y: np.ndarray) -> tuple[float, float]:
        """The first piece's crest angle nearest to coordinates ``y`` and the squared distance."""
        return self.pieces[0].nearest(y)

    def background(self, g: np.ndarray) -> float:
        """The rugged background ``r(g)``: mean 0 and variance 1 over random genomes."""
        return float(libm_map(math.cos, (self.features * g).sum(axis=1) + self.phases).sum()) / math.sqrt(_FEATURES / 2)

    def white(self, g: np.ndarray) -> float:
        """A standard normal deviate from a hash of the genome's bits and the seed (0 without white noise).

        With ``starts`` above 1, the lower median of that many, one hash a start.
        """
        if self.shape.white == 0:
            return 0.0
        bits = np.ascontiguousarray(g, dtype="<f8").tobytes()
        draws = []
        for k in range(int(self.shape.starts)):
            key = f"bypass-family-{self.seed}" + (f"-start{k}" if k else "")
            digest = hashlib.blake2b(bits, digest_size=8, key=key.encode()).digest()
            draws.append(_NORMAL.inv_cdf((int.from_bytes(digest[:7], "little") + 0.5) / 2.0**56))
        draws.sort()
        return draws[(len(draws) - 1) // 2]

    def __call__(self, g: np.ndarray) -> float:
        """The fitness of a genome."""
        s = self.shape
        two = 2 * s.peak_width**2
        da, db = g - self.a, g - self.b
        peak_a = s.height_a * math.exp(-float((da * da).sum()) / two)
        peak_b = s.height_b * math.exp(-float((db * db).sum()) / two)
        value = max(peak_a, peak_b, self.ridge(g)) + s.noise * self.background(g)
        return value + s.white * self.white(g) if s.white else value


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
                       "none": "with no ridge between them",
                       "split": "with two half ridges through different bodies that meet nowhere"}[kind],
        parameters={"kind": kind, "seed": seed, "a": land.a.tolist(), "b": land.b.tolist(),
                    "detour_locus": land.detour_locus, "detour_loci": land.detour_loci,
                    "right_verdict": RIGHT_VERDICT[kind], **asdict(s)},
    )
    recipe = ("bypass_family", {"n_control": n_control, "n_morphology": n_morphology, "kind": kind, "seed": seed,
                                **asdict(s)})
    name = f"bypass-family-{kind}-{n_control}c{n_morphology}m-seed{seed}"
    if s.starts > 1:
        name += f"-starts{int(s.starts)}"
    return BypassFamilyProblem(land, layout, name=name, config=config, recipe=recipe)


class BypassFamilyProblem(FunctionProblem):
    """A member of the family; with white noise, it can be smoothed over starts as the biped can."""

    def with_starts(self, starts: int) -> FunctionProblem:
        """The same member with its white noise the lower median of ``starts`` deviates.

        Raises:
            InputError: On fewer than 1 start.
        """
        if starts < 1:
            raise InputError(f"--starts {starts}: expected 1 or more")
        _, args = self.recipe
        return rebuild_member(args | {"starts": float(starts)})


def rebuild_member(args: dict[str, Any]) -> FunctionProblem:
    """The member of these recipe arguments (sizes, kind, seed and shape)."""
    shape = {k: v for k, v in args.items() if k in BypassShape.__dataclass_fields__}
    return bypass_family_problem(args["n_control"], args["n_morphology"], kind=args["kind"], seed=args["seed"],
                                 shape=BypassShape(**shape))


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
