"""A film's frames as an animated GIF (Pillow), the path checked before any work.

Pillow comes with matplotlib and writes GIF with no system library; MP4 and the other video
formats need an encoder (ffmpeg) that this project does not install, so they are refused with the
format it can write. (Pillow's animated WebP, lossy or lossless, came out larger than the GIF on
the biped's films, whose checkered ground moves under the camera, so it is not offered.)

Each frame lasts ``frame_seconds`` rounded to the 10 ms a GIF counts in (at least 20 ms, the
shortest delay browsers honour), so a film plays at real time when that is a multiple of 10 ms;
the last frame is held 2 s so that the fitness can be read.
"""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image

from landscape.errors import InputError

FORMATS: dict[str, str] = {".gif": "GIF"}
"""File suffix to Pillow format, for every format an animation can be written in."""

_VIDEO = (".mp4", ".m4v", ".mov", ".avi", ".mkv", ".webm")

HOLD_LAST_SECONDS = 2.0
"""How long the last frame stays, before a viewer loops back to the start."""


def animation_format(path: str | Path) -> str:
    """The Pillow format a path's suffix names.

    Raises:
        InputError: On a suffix that names no format it can write.
    """
    suffix = Path(path).suffix.lower()
    if suffix in FORMATS:
        return FORMATS[suffix]
    formats = " or ".join(FORMATS)
    if suffix in _VIDEO:
        raise InputError(f"cannot write {path}: {suffix} video needs an encoder (ffmpeg) that is not installed; "
                         f"name a {formats} file")
    raise InputError(f"cannot write {path}: unknown animation format {suffix or '(no suffix)'!r}; "
                     f"name a {formats} file")


def check_animation_path(path: str | Path) -> str:
    """An animation can be written at ``path``: its format is known and its folder takes a file.

    Probed by making (and removing) an empty file beside it, which is the only test that holds on
    read-only mounts and for users whom permission bits do not stop.

    Returns:
        Its Pillow format.

    Raises:
        InputError: On an unknown format, a directory, or a folder that is missing or not writable.
    """
    fmt = animation_format(path)
    p = Path(path)
    if p.is_dir():
        raise InputError(f"cannot write {p}: it is a directory; name a file")
    if p.parent.exists() and not p.parent.is_dir():
        raise InputError(f"cannot write {p}: {p.parent} is a file, not a folder; name a file in a folder")
    if not p.parent.is_dir():
        raise InputError(f"cannot write {p}: its folder {p.parent} does not exist; make it or name another")
    try:
        with tempfile.NamedTemporaryFile(dir=p.parent, prefix=f".{p.name}.", suffix=".probe"):
            pass
    except OSError as exc:
        raise InputError(f"cannot write {p}: {exc.strerror or exc}; name a file in a folder you can write") from None
    return fmt


def frame_milliseconds(frame_seconds: float) -> int:
    """How long a frame shows: ``frame_seconds`` to the nearest 10 ms, at least 20 ms."""
    return max(20, 10 * round(frame_seconds * 100))


def encode(frames: Sequence[np.ndarray], frame_seconds: float, fmt: str) -> bytes:
    """The frames as one looping animation in Pillow format ``fmt`` (one of :data:`FORMATS`).

    Raises:
        ValueError: On no frames or an unknown format.
    """
    if not frames:
        raise ValueError("an animation needs at least one frame")
    if fmt not in FORMATS.values():
        raise ValueError(f"unknown animation format {fmt!r}; expected one of {', '.join(FORMATS.values())}")
    # A fast octree per frame, undithered, keeps the renderer's flat colours; Pillow's own
    # conversion of RGB frames (median cut) was measured slower and its files larger.
    images = [Image.fromarray(np.asarray(f, dtype=np.uint8)).quantize(256, Image.Quantize.FASTOCTREE,
                                                                      dither=Image.Dither.NONE) for f in frames]
    step = frame_milliseconds(frame_seconds)
    durations = [step] * (len(images) - 1) + [max(step, round(HOLD_LAST_SECONDS * 1000))]
    out = io.BytesIO()
    images[0].save(out, format=fmt, save_all=True, append_images=images[1:], duration=durations, loop=0)
    return out.getvalue()


def write_animation(frames: Sequence[np.ndarray], frame_seconds: float, path: str | Path) -> int:
    """Writes the frames as an animation whose format the suffix names, whole or not at all.

    The file is written beside ``path`` under a temporary name and moved into place, so an
    interrupted write leaves any earlier file there as it was.

    Returns:
        The bytes written.

    Raises:
        InputError: If the path cannot take an animation (:func:`check_animation_path`).
    """
    fmt = check_animation_path(path)
    data = encode(frames, frame_seconds, fmt)
    p = Path(path)
    fd, tmp = tempfile.mkstemp(dir=p.parent, prefix=f".{p.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp's file is private; an animation is for showing
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return len(data)


def _umask() -> int:
    """The process's file-creation mask (read by setting it, then set back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask
