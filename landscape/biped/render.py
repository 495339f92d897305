"""A biped's evaluation filmed headless: the frames of the very simulation that gives its fitness.

The frames come from pybullet's software renderer (``getCameraImage`` with ``ER_TINY_RENDERER``
in a DIRECT client, so no display is needed). The filming client keeps the renderer plugin that
:class:`~landscape.biped.simulate.Simulator` unloads for speed (it only draws: the physics is the same
to the bit, ``tests/landscape/test_render.py``), and the frames are taken by an observer of the
simulator's own loop (:data:`~landscape.biped.simulate.StepObserver`). So the film is the evaluation
itself, not a re-enactment of it: its last frame's distance is the fitness, bit for bit.

Under several starts (``SimConfig.starts``) a genome's fitness is that of its lower-median start
(:mod:`landscape.biped.starts`); the starts are run unfilmed to find it, and that start is filmed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol, runtime_checkable

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from landscape.biped._pybullet import pb
from landscape.biped.animation import check_animation_path, write_animation
from landscape.biped.body import BipedHandle
from landscape.biped.config import SimConfig
from landscape.biped.controller import Controller
from landscape.biped.morphology import Morphology
from landscape.biped.simulate import Simulator, StartPose
from landscape.biped.starts import lower_median, start_poses
from landscape.biped.units import UL_IN_M
from landscape.errors import InputError
from landscape.evaluation import Evaluation

LEFT_COLOUR = (0.90, 0.45, 0.10, 1.0)
"""The left leg: orange, so that the two legs can be told apart from any side."""

RIGHT_COLOUR = (0.15, 0.50, 0.25, 1.0)
"""The right leg: green."""

WAIST_COLOUR = (0.35, 0.35, 0.40, 1.0)
"""The waist, with any mass block on it: dark grey."""


@runtime_checkable
class Embodied(Protocol):
    """A problem whose genomes build a body and a controller for the simulator: one that can be filmed."""

    config: SimConfig

    def morphology(self, genome: object) -> Morphology:
        """The body a genome encodes."""

    def controller(self, genome: object) -> Controller:
        """The network a genome encodes."""


@dataclass(frozen=True)
class Camera:
    """A camera that follows the body over the ground, and the frames it takes.

    It looks at the point above the body's centre of mass, whose northern displacement is the
    fitness: the body stays in the middle of the frame as the ground moves under it, and a fall
    does not carry it out of the frame, as following the waist would (the legs trail behind).

    Attributes:
        width: Frame width, pixels.
        height: Frame height, pixels.
        distance: From the camera to the point it looks at, ul (the standing biped is 19 ul tall).
        yaw: Degrees about the vertical; 120 looks at the walker from its right and a little
            ahead, so that it walks to the right across the frame, its right (green) leg nearer.
        pitch: Degrees; negative looks down on the ground.
        height_looked_at: Height of the point looked at, ul; it stays there (above the centre of
            mass's track on the ground) so the horizon does not bob with the gait or drop in a fall.
        fov: Vertical field of view, degrees.
    """

    width: int = 320
    height: int = 240
    distance: float = 48.0
    yaw: float = 120.0
    pitch: float = -12.0
    height_looked_at: float = 9.0
    fov: float = 45.0

    def __post_init__(self) -> None:
        for name in ("width", "height"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or not 32 <= value <= 4096:
                raise InputError(f"camera {name} {value!r} is not a whole number of pixels in 32-4096; "
                                 "give e.g. 320x240")
        if not self.distance > 0 or not 0 < self.fov < 180:
            raise InputError(f"camera distance {self.distance} ul and field of view {self.fov} degrees must be "
                             "positive, the field of view below 180")

    def view(self, centre: tuple[float, float, float]) -> list[float]:
        """The view matrix looking at the place (m) of the body's centre of mass from this camera."""
        target = (centre[0], centre[1], self.height_looked_at * UL_IN_M)
        return pb.computeViewMatrixFromYawPitchRoll(target, self.distance * UL_IN_M, self.yaw, self.pitch, 0.0, 2)

    def projection(self) -> list[float]:
        """The projection matrix of this camera's lens."""
        return pb.computeProjectionMatrixFOV(self.fov, self.width / self.height, 0.1 * UL_IN_M, 1000 * UL_IN_M)


@dataclass(frozen=True)
class Film:
    """The frames of one evaluation, and what they show.

    Attributes:
        frames: RGB images, ``(height, width, 3)`` uint8, with the time and distance drawn on.
        steps: The physics step each frame shows (0: the start; the last frame: the last step).
        distances: The centre of mass's northern displacement at each frame, ul; the last is the
            evaluation's fitness, bit for bit (but for a blow-up, whose fitness is set to 0).
        frame_seconds: Simulated seconds between frames (``every`` steps).
        evaluation: The filmed simulation's evaluation.
        start: The start filmed (``None``: standing still), the scoring one under several starts.
        seconds: Wall-clock seconds it took, simulations and rendering.
    """

    frames: tuple[np.ndarray, ...] = field(repr=False)
    steps: tuple[int, ...]
    distances: tuple[float, ...]
    frame_seconds: float
    evaluation: Evaluation
    start: StartPose | None
    seconds: float


class _FilmingSimulator(Simulator):
    """A simulator whose client keeps the software renderer, and whose legs are coloured apart."""

    @property
    def client(self) -> int:
        if self._client is None:
            self._client = pb.connect(pb.DIRECT)
        return self._client

    def build_world(
        self, morphology: Morphology, start: StartPose | None = None, *, fixed_base: bool = False
    ) -> tuple[int, BipedHandle]:
        plane, h = super().build_world(morphology, start, fixed_base=fixed_base)
        c = self.client
        left, right = (*h.joints[:3], h.feet[0]), (*h.joints[3:], h.feet[1])
        for links, colour in ((left, LEFT_COLOUR), (right, RIGHT_COLOUR), ((-1,), WAIST_COLOUR)):
            for link in links:
                pb.changeVisualShape(h.body, link, rgbaColor=colour, physicsClientId=c)
        return plane, h


def film(
    problem: Embodied,
    genome: object,
    *,
    every: int = 12,
    camera: Camera | None = None,
    title: str | None = None,
    trajectory: bool = False,
) -> Film:
    """Films one genome's evaluation: a frame at the start, every ``every`` steps, and at the last step.

    Args:
        problem: The biped problem (anything :class:`Embodied`).
        genome: Its genome, validated by the problem.
        every: Physics steps between frames; 12 at the default 1/240 s step is 20 frames a second.
        camera: The camera; :class:`Camera`'s defaults if ``None``.
        title: A line drawn at the foot of every frame (e.g. which individual it is).
        trajectory: Also keep the filmed run's centre of mass path in its evaluation.

    Raises:
        InputError: If the problem has no body to film, or ``every`` is not a positive whole number.
    """
    if not isinstance(problem, Embodied):
        raise InputError(f"problem {getattr(problem, 'name', problem)!r} has no body to film; only the biped's "
                         "problems (run sets 1-4) can be animated")
    if isinstance(every, bool) or not isinstance(every, int) or every < 1:
        raise InputError(f"every {every!r} is not a positive whole number of steps between frames")
    if getattr(problem.config, "engine", "pybullet") != "pybullet":
        raise InputError("filming uses pybullet's renderer; an evaluation under the mujoco engine cannot be "
                         "filmed yet")
    cam = camera if camera is not None else Camera()
    body, policy = problem.morphology(genome), problem.controller(genome)
    clock = time.perf_counter()
    sim = _FilmingSimulator(problem.config)
    try:
        poses = start_poses(problem.config)
        start, expected = poses[0], None
        if len(poses) > 1:  # the scoring start, found unfilmed (each start is its own fresh world)
            evaluations = [sim.run(body, policy, start=pose) for pose in poses]
            expected = lower_median(evaluations)
            start = poses[next(i for i, e in enumerate(evaluations) if e is expected)]
        camera_man = _CameraMan(sim, cam, every)
        evaluation = sim.run(body, policy, trajectory=trajectory, start=start, observer=camera_man.observe)
        camera_man.last(evaluation.steps)
    finally:
        sim.close()
    if expected is not None and expected.fitness != evaluation.fitness:
        raise RuntimeError(f"the filmed start gave {evaluation.fitness!r}, unfilmed {expected.fitness!r}")
    dt, n = problem.config.time_step, len(camera_man.images)
    frames = tuple(
        _label(image, step * dt, distance, evaluation.halt if i == n - 1 else None, title)
        for i, (step, distance, image) in enumerate(zip(camera_man.steps, camera_man.distances, camera_man.images,
                                                        strict=True))
    )
    return Film(frames=frames, steps=tuple(camera_man.steps), distances=tuple(camera_man.distances),
                frame_seconds=every * dt, evaluation=evaluation, start=start, seconds=time.perf_counter() - clock)


def animate(
    problem: Embodied,
    genome: object,
    path: str | Path,
    *,
    every: int = 12,
    camera: Camera | None = None,
    title: str | None = None,
) -> Film:
    """Films one genome's evaluation (:func:`film`) and writes it as a GIF (:mod:`landscape.biped.animation`).

    The path is checked before anything is simulated, and the file is written whole or not at all.

    Raises:
        InputError: On a path that cannot take an animation, or what :func:`film` refuses.
    """
    check_animation_path(path)
    result = film(problem, genome, every=every, camera=camera, title=title)
    write_animation(result.frames, result.frame_seconds, path)
    return result


class _CameraMan:
    """Takes a frame every ``every`` steps of one run, and the distance walked by then."""

    def __init__(self, sim: Simulator, camera: Camera, every: int) -> None:
        self.sim, self.camera, self.every = sim, camera, every
        self.projection = camera.projection()
        self.steps: list[int] = []
        self.distances: list[float] = []
        self.images: list[np.ndarray] = []
        self.biped: BipedHandle | None = None
        self.start_north = 0.0

    def observe(self, step: int, biped: BipedHandle) -> None:
        """The simulator's observer (:data:`landscape.biped.simulate.StepObserver`)."""
        if step == 0:
            self.biped, self.start_north = biped, self.sim.centre_of_mass(biped)[1]
        if step % self.every == 0:
            self.shoot(step)

    def last(self, step: int) -> None:
        """The run's last step, if no frame shows it yet: the world is as the run left it."""
        if self.steps[-1] != step:
            self.shoot(step)

    def shoot(self, step: int) -> None:
        """One frame of the world as it is, and the centre of mass's northern displacement, ul."""
        assert self.biped is not None
        c, cam = self.sim.client, self.camera
        com = self.sim.centre_of_mass(self.biped)
        _, _, rgba, _, _ = pb.getCameraImage(cam.width, cam.height, cam.view(com), self.projection,
                                             renderer=pb.ER_TINY_RENDERER, physicsClientId=c)
        self.steps.append(step)
        self.distances.append((com[1] - self.start_north) / UL_IN_M)  # as Simulator.run computes fitness
        self.images.append(np.reshape(np.asarray(rgba, dtype=np.uint8), (cam.height, cam.width, 4))[:, :, :3].copy())


def _label(image: np.ndarray, seconds: float, distance: float, halt: str | None, title: str | None) -> np.ndarray:
    """The frame with the time and the distance so far on a band at its top (and the halt on the last)."""
    frame = Image.fromarray(image)
    height = frame.height
    size = max(10, height // 16)
    font = ImageFont.load_default(size=size)
    draw = ImageDraw.Draw(frame, "RGBA")
    text = f"t = {seconds:5.2f} s    distance {distance:+7.2f} ul"
    if halt is not None:
        text += f"    {halt.replace('_', ' ')}"
    pad = max(2, size // 4)
    draw.rectangle((0, 0, frame.width, size + 2 * pad), fill=(0, 0, 0, 160))
    draw.text((pad, pad), text, fill=(255, 255, 255), font=font)
    if title:
        draw.rectangle((0, height - size - 2 * pad, frame.width, height), fill=(0, 0, 0, 160))
        draw.text((pad, height - size - pad), title, fill=(255, 255, 255), font=font)
    return np.asarray(frame)
