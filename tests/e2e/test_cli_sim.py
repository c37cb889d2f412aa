"""`clothbt run --backend sim` from the command line: the run folder and the video."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import pytest
from typer.testing import CliRunner

from clothbt.cli import app

ROOT = Path(__file__).resolve().parents[2]
SCENE = Path(__file__).parent / "scenes" / "small_condition.yaml"


@pytest.mark.slow
def test_sim_run_folder_with_video_and_a_time_limit(tmp_path):
    out = tmp_path / "run"
    result = CliRunner().invoke(app, [
        "run", str(ROOT / "trees/deformation_control.xml"), "--scene", str(SCENE),
        "--features", "ground_truth", "--max-time", "3", "--video", "--out", str(out),
    ])  # fmt: skip
    assert result.exit_code == 1, result.output  # stopped by --max-time
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "TIMEOUT" and summary["sim_time_s"] >= 3.0
    assert "max_time" in summary["error"]
    for name in ("robot.yaml", "scene.yaml", "tree.xml", "time_series.csv", "top_down.png"):
        assert (out / name).is_file(), name
    video = cv2.VideoCapture(str(out / "overhead.mp4"))
    frames = 0
    while video.read()[0]:
        frames += 1
    assert frames >= 25  # 10 frames per second of simulated time
    import imageio_ffmpeg

    meta = next(imageio_ffmpeg.read_frames(str(out / "overhead.mp4")))
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p")  # browsers play it
    assert "sim time" in result.output and "run folder" in result.output
    assert "building the simulated world" in result.output  # start-up says what it does
    assert "TIMEOUT" in result.output and "the time limit" in result.output


def test_bad_scene_file_is_exit_2_with_file_and_field(tmp_path):
    scene = tmp_path / "bad.yaml"
    scene.write_text(SCENE.read_text().replace("size: [0.72, 0.35]", "size: [-0.72, 0.35]"))
    result = CliRunner().invoke(app, ["run", str(ROOT / "trees/deformation_control.xml"),
                                      "--scene", str(scene)])  # fmt: skip
    assert result.exit_code == 2
    assert "bad.yaml" in result.output and "cloth.size[0]" in result.output
    assert "Traceback" not in result.output
