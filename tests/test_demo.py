"""``ahcc demo`` (what ``make demo`` runs): every bundled sample frame, each with the model made for its
folder's ball unless ``--model`` names one, annotated frames and a panel written."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from ahcc_native.cli.main import DEMO_MODELS, main
from ahcc_native.data import sample_frames
from ahcc_native.pipeline.registry import DEFAULT_MODEL_NAME, models

LINE = re.compile(r"^  (\S+) \[(\w+)\]: (\d+)x(\d+), searched [\d.]+ % of the frame, \d+ windows, (\d+) balls .*, [\d.]+ ms$")


def _run(capsys: pytest.CaptureFixture, *args: str) -> dict:
    assert main(["demo", *args]) == 0
    out = capsys.readouterr().out
    return {m.group(1): (m.group(2), int(m.group(5))) for m in map(LINE.match, out.splitlines()) if m}


def test_each_sample_folder_runs_with_its_own_model(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert set(DEMO_MODELS.values()) <= {m.name for m in models()}
    frames = sample_frames()
    lines = _run(capsys, "--out", str(tmp_path))
    assert len(lines) == len(frames) == 8
    for f in frames:
        name = f.name if f.parent.name == "samples" else f"{f.parent.name}/{f.name}"
        model, _balls = lines[name]
        assert model == DEMO_MODELS.get(f.parent.name, DEFAULT_MODEL_NAME), name
        assert (tmp_path / f"{f.stem}_balls.jpg").stat().st_size > 0
    # the two orange-ball frames, each run with the orange model, find their ball: the demo shows a detector
    assert lines["orange_ball/68.jpg"][1] >= 1 and lines["orange_ball/144.jpg"][1] >= 1
    assert (tmp_path / "panel.jpg").stat().st_size > 0


def test_model_option_runs_one_model_on_every_frame(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    lines = _run(capsys, "--out", str(tmp_path), "--model", "white")
    assert len(lines) == 8 and {m for m, _ in lines.values()} == {"white"}
