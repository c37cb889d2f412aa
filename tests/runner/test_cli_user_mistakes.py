"""Every user mistake is one message and exit 2 from `clothbt run`, never a traceback."""

from __future__ import annotations

import pytest
import yaml
from typer.testing import CliRunner

from clothbt.cli import app

from ._helpers import ROOT, SMALL_SCENE

HELLO = str(ROOT / "trees" / "hello.xml")


def invoke(*args: str):
    result = CliRunner().invoke(app, ["run", *args])
    assert "Traceback" not in result.output
    return result


def test_urdf_names_that_do_not_match_the_robot_file(tmp_path):
    data = yaml.safe_load((ROOT / "robots" / "husky_xarm6.yaml").read_text())
    data["base"]["root_link"] = "basse_link"
    data["arm"]["urdf"] = data["arm"]["urdf"]  # pybullet_data paths need no fixing
    robot = tmp_path / "robot.yaml"
    robot.write_text(yaml.safe_dump(data))
    result = invoke(HELLO, "--robot", str(robot), "--scene", str(SMALL_SCENE),
                    "--out", str(tmp_path / "r"))  # fmt: skip
    assert result.exit_code == 2
    assert f"{robot}: base.root_link: the URDF's root link is" in result.output
    assert not (tmp_path / "r").exists()  # found before anything was built


def test_gui_without_a_display(tmp_path, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    result = invoke(HELLO, "--gui", "--scene", str(SMALL_SCENE), "--out", str(tmp_path / "r"))
    assert result.exit_code == 2
    assert "--gui needs a display and DISPLAY is not set" in result.output


@pytest.mark.parametrize("where", ["under_a_file", "too_long", "proc"])
def test_an_output_folder_that_cannot_be_written(tmp_path, where):
    (tmp_path / "file").write_text("")
    out = {"under_a_file": tmp_path / "file" / "run", "too_long": tmp_path / ("x" * 300),
           "proc": "/proc/clothbt-run"}[where]  # fmt: skip
    result = invoke(HELLO, "--backend", "none", "--out", str(out))
    assert result.exit_code == 2
    assert "cannot create the run folder" in result.output
    expected = {"under_a_file": "Not a directory", "too_long": "File name too long; use a "
                "shorter name", "proc": "choose another folder"}[where]  # fmt: skip
    assert expected in result.output
    assert max(len(line) for line in result.output.splitlines()) < 300


def test_a_long_tree_name_gets_a_short_default_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    tree = tmp_path / ("t" * 200 + ".xml")
    tree.write_text('<root BTCPP_format="4"><BehaviorTree ID="T"><AlwaysSuccess/>'
                    "</BehaviorTree></root>")  # fmt: skip
    result = invoke(str(tree), "--backend", "none")
    assert result.exit_code == 0, result.output
    (folder,) = (tmp_path / "runs").iterdir()
    assert len(folder.name) < 100 and (folder / "summary.json").is_file()


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (["--seed", "-1"], "--seed"),
        (["--seed", "99999999999"], "--seed"),
        (["--rate", "1e-9"], "--rate: must be in [0.01, 10000] Hz"),
        (["--rate", "nan"], "--rate: must be a finite number"),
        (["--max-time", "inf"], "--max-time: must be a finite number"),
        (["--tick-timeout", "-1"], "--tick-timeout: must be in (0, 86400] s"),
        (["--tree", "Nope"], "BehaviorTree 'Nope' is not registered (known: Hello)"),
        (["--video"], "--video needs --backend sim"),
    ],
)
def test_bad_options(tmp_path, args, expected):
    result = invoke(HELLO, "--backend", "none", "--out", str(tmp_path / "r"), *args)
    assert result.exit_code == 2
    assert expected in result.output


def test_a_hardware_section_that_is_missing_is_exit_2_with_the_folder(tmp_path):
    result = invoke(HELLO, "--backend", "hardware", "--scene", str(SMALL_SCENE),
                    "--out", str(tmp_path / "r"))  # fmt: skip
    assert result.exit_code == 2
    assert "docs/hardware-adapters.md" in result.output
    assert f"run folder: {tmp_path / 'r'}" in result.output


@pytest.mark.parametrize("which", ["tree", "scene", "plugins"])
def test_input_file_names_too_long(tmp_path, which):
    long = str(tmp_path / ("y" * 300))
    args = {"tree": [long + ".xml", "--backend", "none"],
            "scene": [HELLO, "--scene", long + ".yaml"],
            "plugins": [HELLO, "--backend", "none", "--plugins", long]}[which]  # fmt: skip
    result = invoke(*args, "--out", str(tmp_path / "r"))
    assert result.exit_code == 2
    assert "File name too long" in result.output
