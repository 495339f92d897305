"""Writing frames as a GIF: what is read back, how long each frame lasts, and paths refused before work."""

import io

import numpy as np
import pytest
from PIL import Image, ImageSequence

from landscape import InputError
from landscape.biped.animation import check_animation_path, encode, frame_milliseconds, write_animation


def _frames(n=4, shape=(24, 32)):
    rng = np.random.default_rng(1)
    colours = rng.integers(0, 256, size=(6, 3))
    return [colours[rng.integers(0, 6, size=shape)].astype(np.uint8) for _ in range(n)]


def test_a_gif_reads_back_as_its_frames_with_their_durations():
    frames = _frames()
    gif = Image.open(io.BytesIO(encode(frames, 12 / 240, "GIF")))
    read = [(np.asarray(f.convert("RGB")), f.info["duration"]) for f in ImageSequence.Iterator(gif)]
    assert len(read) == 4 and gif.info["loop"] == 0
    assert [d for _, d in read] == [50, 50, 50, 2000]  # the last frame held for reading
    assert all(np.array_equal(a, f) for (a, _), f in zip(read, frames, strict=True))  # 6 colours: exact


def test_frame_durations_are_whole_centiseconds_of_at_least_20_ms():
    assert frame_milliseconds(12 / 240) == 50
    assert frame_milliseconds(10 / 240) == 40
    assert frame_milliseconds(1 / 240) == 20


@pytest.mark.parametrize(("name", "says"), [("w.avi", ".avi video needs an encoder"),
                                            ("w.mp4", ".mp4 video needs an encoder"),
                                            ("w.xyz", "unknown animation format '.xyz'"),
                                            ("w", "unknown animation format '(no suffix)'")])
def test_an_unknown_format_is_refused_naming_the_one_it_writes(tmp_path, name, says):
    with pytest.raises(InputError, match=r"name a \.gif file") as err:
        check_animation_path(tmp_path / name)
    assert says in str(err.value)


def test_unwritable_paths_are_refused(tmp_path):
    afile = tmp_path / "a-file"
    afile.write_text("mine")
    (tmp_path / "d.gif").mkdir()
    for bad, says in ((tmp_path / "no" / "w.gif", "does not exist"), (afile / "w.gif", "is a file, not a folder"),
                      (tmp_path / "d.gif", "it is a directory")):
        with pytest.raises(InputError, match=says):
            write_animation(_frames(1), 0.05, bad)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file", "d.gif"] and afile.read_text() == "mine"


def test_an_animation_is_written_whole_and_replaces_an_older_one(tmp_path):
    path = tmp_path / "w.gif"
    path.write_bytes(b"old")
    size = write_animation(_frames(3), 0.05, path)
    assert path.stat().st_size == size and Image.open(path).n_frames == 3
    assert [p.name for p in tmp_path.iterdir()] == ["w.gif"]  # no probe or part file left
    assert path.stat().st_mode & 0o044  # readable by others, not mkstemp's private mode
