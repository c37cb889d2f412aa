"""`clothbt scenes random`: writes a scene that loads, the same bytes for the same seed."""

from __future__ import annotations

from typer.testing import CliRunner

from clothbt.cli import app
from clothbt.config import load_scene
from clothbt.scenegen import generate_scene

runner = CliRunner()


def test_random_writes_a_scene_that_loads_and_repeats(tmp_path):
    out = tmp_path / "scene.yaml"
    result = runner.invoke(app, ["scenes", "random", "--seed", "11", "--difficulty", "hard",
                                 "--out", str(out)])  # fmt: skip
    assert result.exit_code == 0, result.output
    assert "wrote" in result.output and "fold" in result.output
    scene = load_scene(out)
    expected = generate_scene(11, "hard")
    assert scene.cloth.size == tuple(expected["cloth"]["size"])
    kinds = [p["kind"] for p in expected["cloth"]["initial"]]
    assert [p.kind for p in scene.cloth.initial] == kinds
    assert out.read_text().startswith("# clothbt scenes random --seed 11 --difficulty hard")
    again = tmp_path / "again.yaml"
    runner.invoke(app, ["scenes", "random", "--seed", "11", "--difficulty", "hard",
                        "--out", str(again)])  # fmt: skip
    assert again.read_bytes() == out.read_bytes()


def test_random_defaults_to_normal_and_refuses_bad_arguments(tmp_path):
    out = tmp_path / "scene.yaml"
    assert runner.invoke(app, ["scenes", "random", "--seed", "2", "--out", str(out)]).exit_code == 0
    assert "normal" in load_scene(out).description
    missing = runner.invoke(app, ["scenes", "random", "--seed", "2",
                                  "--out", str(tmp_path / "no" / "x.yaml")])  # fmt: skip
    assert missing.exit_code == 2 and "does not exist" in missing.output
    folder = runner.invoke(app, ["scenes", "random", "--seed", "2", "--out", str(tmp_path)])
    assert folder.exit_code == 2
    easy = runner.invoke(app, ["scenes", "random", "--seed", "2", "--difficulty", "easy",
                               "--out", str(out)])  # fmt: skip
    assert easy.exit_code == 2 and "easy" in easy.output
