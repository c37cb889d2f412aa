"""`clothbt scenes random`: writes a scene that loads, the same bytes for the same seed."""

from __future__ import annotations

from typer.testing import CliRunner

from clothbt.cli import app
from clothbt.config import load_scene
from clothbt.scenegen import SHIPPED_ROBOTS, generate_scene, long_side_standing_pose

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
    # the file keeps the hard promise: middle features beyond reach from both long sides
    middle = [f for f in scene.features if abs(f.uv[1] - 0.5) < 0.1]
    assert len(middle) >= 2
    for feature in middle:
        target = (*scene.target_xy(feature.id), scene.table.height)
        for robot in SHIPPED_ROBOTS:
            assert long_side_standing_pose(scene, target, robot) is None, (feature.id, robot)


def test_scenes_alone_lists_the_shipped_scenes_and_random_is_its_subcommand():
    listing = runner.invoke(app, ["scenes"])
    assert listing.exit_code == 0, listing.output
    assert "scenes/tablecloth.yaml" in listing.output
    assert "scenes/folded_corner.yaml" in listing.output
    assert "random" in runner.invoke(app, ["scenes", "--help"]).output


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
