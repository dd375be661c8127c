from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from gesticulate.cli import app
from gesticulate.data.layout import scene_paths

runner = CliRunner()


def test_data_check_reports_problems_with_their_files(official_corpus: Path) -> None:
    ok = runner.invoke(app, ["data", "check", str(official_corpus)])
    assert ok.exit_code == 0, ok.output
    assert "no problem" in ok.output and "104" in ok.output and "256" in ok.output
    p = scene_paths(official_corpus, "scene03")
    np.save(p["body"], np.zeros((5, 104), np.float32))
    bad = runner.invoke(app, ["data", "check", str(official_corpus)], terminal_width=400)
    assert bad.exit_code == 1
    assert "scene03_face_expression.npy" in bad.output and "3 problem(s)" in bad.output  # frame counts of face and audio no longer match


def test_render_refuses_motion_of_another_rig(official_corpus: Path, tmp_path: Path) -> None:
    result = runner.invoke(app, ["render", str(official_corpus), "--out", str(tmp_path / "x.mp4")], terminal_width=400)
    assert result.exit_code == 2 and "not for our avatar" in result.output
    assert not (tmp_path / "x.mp4").exists()


def _durations(path: Path) -> dict[str, float]:
    out = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "stream=codec_type,duration", "-of", "json",
                          str(path)], check=True, capture_output=True, text=True).stdout
    return {s["codec_type"]: float(s["duration"]) for s in json.loads(out)["streams"]}


@pytest.mark.slow
def test_synth_check_render_end_to_end(tmp_path: Path) -> None:
    """The foundation's 'done when': synth with takes, a clean check, a ground-truth MP4 with sound."""
    corpus = tmp_path / "c"
    result = runner.invoke(app, ["synth", "--out", str(corpus), "--scenes", "8", "--minutes", "0.5", "--seed", "1",
                                 "--takes", "3"])
    assert result.exit_code == 0, result.output
    check = runner.invoke(app, ["data", "check", str(corpus)])
    assert check.exit_code == 0 and "no problem" in check.output, check.output
    assert len(list((corpus / "takes").glob("*/take02_body_pose.npy"))) == 4  # every test scene, takes 1 and 2
    video = tmp_path / "gt.mp4"
    result = runner.invoke(app, ["render", str(corpus), "--out", str(video), "--seconds", "3", "--size", "256",
                                 "--dyadic"])
    assert result.exit_code == 0, result.output
    durations = _durations(video)
    assert durations["video"] == pytest.approx(3.0, abs=1 / 30) and durations["audio"] == pytest.approx(durations["video"], abs=1 / 30)


@pytest.mark.slow
def test_demo_generates_and_renders_with_the_bundled_model(tmp_path: Path) -> None:
    result = runner.invoke(app, ["demo", "--out", str(tmp_path), "--samples", "2"])
    assert result.exit_code == 0, result.output
    with np.load(tmp_path / "conversation.npz") as motion:
        assert motion["body"].shape == (2, 600, 315) and motion["face"].shape == (2, 600, 52)
        assert np.abs(motion["body"][0] - motion["body"][1]).mean() > 1e-4  # two different takes
    durations = _durations(tmp_path / "conversation.mp4")
    assert durations["video"] == pytest.approx(20.0, abs=1 / 30) and durations["audio"] == pytest.approx(20.0, abs=1 / 30)
