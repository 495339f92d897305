"""``landscape replay --animation``: the filmed replay gives the logged bits; bad paths are refused before work."""

import json

import pytest
from PIL import Image

from evolve import Lineage
from landscape.biped.simulate import Simulator
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("replay") / "s.db"
    assert main(["evolve", "--run-set", "1", "--population", "10", "--generations", "2", "--steps", "150",
                 "--seed", "3", "--workers", "1", "--db", str(path)]) == 0
    with Lineage(path) as lin:
        best = lin.best(0)
    return path, best


def test_the_filmed_replay_gives_the_same_bits_as_the_plain_one(capsys, store, tmp_path):
    path, best = store
    code, out, _ = run(capsys, "replay", str(path), "--individual", str(best.id), "--json")
    plain = json.loads(out)
    gif = tmp_path / "walk.gif"
    code2, out, _ = run(capsys, "replay", str(path), "--individual", str(best.id), "--json", "--animation", str(gif),
                        "--every", "10", "--size", "96x72")
    filmed = json.loads(out)
    assert code == code2 == 0 and plain["match"] and filmed["match"]
    assert filmed["replayed_fitness"].hex() == plain["replayed_fitness"].hex() == best.fitness.hex()
    frames = -(-best.steps // 10) + 1  # the start, every 10th step, and the last
    image = Image.open(gif)
    assert filmed["animation"]["frames"] == image.n_frames == frames and image.size == (96, 72)
    assert filmed["animation"]["bytes"] == gif.stat().st_size


def test_the_text_output_names_the_file_written(capsys, store, tmp_path):
    path, best = store
    code, out, _ = run(capsys, "replay", str(path), "--individual", str(best.id), "--animation",
                       str(tmp_path / "w.gif"), "--every", "50", "--size", "64x48")
    assert code == 0 and "identical" in out and f"wrote {tmp_path / 'w.gif'}:" in out and "64x48" in out


@pytest.mark.parametrize(("target", "says"), [("missing/w.gif", "does not exist"),
                                              ("a-file/w.gif", "is a file, not a folder"),
                                              ("w.avi", ".avi video needs an encoder"),
                                              ("w.xyz", "unknown animation format '.xyz'"),
                                              ("w.mp4", ".mp4 video needs an encoder")])
def test_a_bad_animation_path_is_one_line_with_nothing_simulated_or_written(capsys, store, tmp_path, monkeypatch,
                                                                             target, says):
    path, best = store
    (tmp_path / "a-file").write_text("mine")

    def no_simulation(*args, **kwargs):
        raise AssertionError("simulated")

    monkeypatch.setattr(Simulator, "run", no_simulation)
    code, out, err = run(capsys, "replay", str(path), "--individual", str(best.id), "--animation",
                         str(tmp_path / target))
    assert code == 2 and one_line_error(err) and says in err and out == ""
    assert [p.name for p in tmp_path.iterdir()] == ["a-file"] and (tmp_path / "a-file").read_text() == "mine"


def test_frame_flags_without_an_animation_are_refused(capsys, store):
    path, best = store
    code, _, err = run(capsys, "replay", str(path), "--individual", str(best.id), "--every", "5")
    assert code == 2 and one_line_error(err) and "pass --animation" in err


def test_a_store_of_a_problem_without_a_body_is_refused_and_nothing_written(capsys, tmp_path):
    db = tmp_path / "b.db"
    assert run(capsys, "evolve", "--problem", "bypass:n_control=8,n_morphology=2", "--population", "8",
               "--generations", "1", "--db", str(db))[0] == 0
    code, _, err = run(capsys, "replay", str(db), "--individual", "1", "--animation", str(tmp_path / "w.gif"))
    assert code == 2 and one_line_error(err) and "no body to film" in err
    assert not (tmp_path / "w.gif").exists()
