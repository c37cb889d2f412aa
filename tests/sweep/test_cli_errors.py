"""Mistakes that stop a sweep before Ray starts: exit 2, the file and what is wrong."""

from __future__ import annotations

import subprocess
import sys

from typer.testing import CliRunner

from clothbt.cli import app

from .conftest import ROOT, TREE, small_scene, write_scenes


def _sweep(*args):
    return CliRunner().invoke(app, ["sweep", *map(str, args)])


def test_a_tree_with_an_unknown_node_names_the_file_and_line(tmp_path):
    tree = tmp_path / "t.xml"
    tree.write_text(TREE.replace('<CrashIfScene word="crash"/>', "<IsClothFlatened/>"))
    write_scenes(tmp_path / "s", {"x": small_scene(1)})
    result = _sweep(tree, "--scenes", tmp_path / "s" / "x.yaml", "--out", tmp_path / "o")
    assert result.exit_code == 2
    assert "t.xml:" in result.output and "IsClothFlatened" in result.output
    assert "Traceback" not in result.output and not (tmp_path / "o" / "results.jsonl").exists()


def test_a_bad_robot_file_names_the_field(tmp_path):
    tree = tmp_path / "t.xml"
    tree.write_text(TREE.replace('<CrashIfScene word="crash"/>', ""))
    robot = tmp_path / "robot.yaml"
    robot.write_text((ROOT / "robots" / "a1_gluon.yaml").read_text() + "\nsurprise: 1\n")
    write_scenes(tmp_path / "s", {"x": small_scene(1)})
    result = _sweep(
        tree, "--scenes", tmp_path / "s" / "x.yaml", "--robot", robot, "--out", tmp_path / "o"
    )
    assert result.exit_code == 2 and "--robot " in result.output
    assert "robot.yaml: " in result.output and "surprise: unknown key" in result.output


def test_scenes_or_random_are_needed_and_globs_must_match(tmp_path):
    tree = tmp_path / "t.xml"
    tree.write_text(TREE.replace('<CrashIfScene word="crash"/>', ""))
    result = _sweep(tree, "--out", tmp_path / "o")
    assert result.exit_code == 2 and "--scenes FILE_OR_GLOB or --random N" in result.output
    result = _sweep(tree, "--scenes", tmp_path / "*.yaml", "--out", tmp_path / "o")
    assert result.exit_code == 2 and "no file matches" in result.output
    bad = small_scene(1)
    bad["tolerance"] = -1
    write_scenes(tmp_path / "s", {"only": bad})
    result = _sweep(tree, "--scenes", tmp_path / "s" / "*.yaml", "--out", tmp_path / "o")
    assert result.exit_code == 2
    assert "only.yaml: tolerance: must be in (0, 10] (got -1)" in result.output
    assert "nothing to run" in result.output


def test_a_shell_expanded_glob_is_taken_as_scenes(tmp_path):
    tree = tmp_path / "t.xml"
    tree.write_text(TREE)
    result = _sweep(tree, tmp_path / "stray.yaml", "--out", tmp_path / "o")
    assert result.exit_code == 2 and "give scenes with --scenes" in result.output


def test_clothbt_run_does_not_import_ray(tmp_path):
    code = (
        "import sys; from typer.testing import CliRunner; from clothbt.cli import app;"
        f"r = CliRunner().invoke(app, ['run', {str(ROOT / 'trees' / 'hello.xml')!r}, "
        f"'--backend', 'none', '--clock', 'sim', '--out', {str(tmp_path / 'run')!r}]);"
        "assert r.exit_code == 0, r.output; assert 'ray' not in sys.modules; print('ok')"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.strip() == "ok", result.stderr
