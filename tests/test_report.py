"""``ahcc eval``: the CLI on the real orange_ball held-out split and on small generated sets, the
report files, the ablation rows, and errors."""

from __future__ import annotations

import io
import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from ahcc_native.data import synth
from ahcc_native.cli.main import main
from ahcc_native.pipeline.detector import ABLATION
from support import SHARED_DATA, needs_shared_data


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_bar_drawn_on_a_terminal_only() -> None:
    from ahcc_native.evaluate.metrics import progress

    tty, log = _Terminal(), io.StringIO()
    assert list(progress(range(7), "work", tty)) == list(range(7))
    assert list(progress(iter(range(3)), "work", log, total=3)) == [0, 1, 2]
    assert "work" in tty.getvalue() and "7/7" in tty.getvalue()
    assert log.getvalue() == ""


@needs_shared_data
def test_eval_orange_ball_held_out_with_report(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rep, js = tmp_path / "rep", tmp_path / "r.json"
    assert main(["eval", str(SHARED_DATA / "orange_ball"), "--report", str(rep), "--json", str(js)]) == 0
    out = capsys.readouterr()
    assert "4 of 4 images" in out.out and "4/4" not in out.err  # no bar: stderr is not a terminal here
    doc = json.loads(js.read_text())
    s = doc["rows"][0]
    assert doc["header"]["split"].startswith("test") and s["images"] == 4
    assert s["image"]["tp"] + s["image"]["fn"] == 4 and s["object"]["balls"] == 4
    assert s["object"]["tp"] + s["object"]["fp"] == s["object"]["detections"]
    md = (rep / "report.md").read_text()
    assert "| image level |" in md and "object level (IoU >= 0.5)" in md and "machine:" in md
    for f in ("confusion.png", "pr_curve.png", "summary.json"):
        assert (rep / f).stat().st_size > 500
    frames = sorted((rep / "frames").iterdir())
    assert len(frames) == 4 and cv2.imread(str(frames[0])) is not None


def _posneg(root: Path, n: int = 5) -> Path:
    for k in range(n):
        img, _ = synth.render_scene(np.random.default_rng([3, k]), "orange", (96, 72), max_r=12)
        (root / "positive").mkdir(parents=True, exist_ok=True)
        cv2.imwrite(str(root / "positive" / f"p{k}.png"), img)
        neg, _ = synth.render_scene(np.random.default_rng([4, k]), "orange", (96, 72), negative=True)
        (root / "negative").mkdir(parents=True, exist_ok=True)
        cv2.imwrite(str(root / "negative" / f"n{k}.png"), neg)
    return root


def test_ablation_rows_and_report(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    data = _posneg(tmp_path / "pn")
    js = tmp_path / "a.json"
    assert main(["eval", str(data), "--part", "all", "--ablation", "--report", str(tmp_path / "rep"),
                 "--json", str(js), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "Ablation (the paper's Table 4" in out
    rows = json.loads(js.read_text())["rows"]
    assert [tuple(r["stages"]) for r in rows] == list(ABLATION)
    for r in rows:
        assert r["image"]["images"] == 10 and r["object"] is None  # image-level labels only
    md = (tmp_path / "rep" / "report.md").read_text()
    assert "## Ablation" in md and "| cascade |" in md and "| hull + hsv + cascade + hough |" in md
    assert not (tmp_path / "rep" / "pr_curve.png").exists()


def test_eval_options(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    data = _posneg(tmp_path / "pn")
    assert main(["eval", str(data), "--part", "train", "--limit", "3", "--stages", "hsv", "hough",
                 "--profile", "white", "--no-progress", "--jobs", "2"]) == 0
    out = capsys.readouterr().out
    assert "3 of 8 images (evenly spaced subset)" in out and "stages hsv + hough" in out and "profile white" in out
    prof = tmp_path / "p.json"
    prof.write_text('{"name": "mine", "lower": [0, 80, 50], "upper": [35, 255, 255]}')
    assert main(["eval", str(data), "--profile", str(prof), "--model", "proto", "--no-progress"]) == 0
    assert "profile mine (0, 80, 50)..(35, 255, 255)" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["--model", "nomodel"], "neither a bundled model"),
    (["--profile", "purple"], "--profile 'purple': expected 'auto'"),
    (["--stages", "hough"], "stages must include 'cascade' or 'hsv'"),
])
def test_eval_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list, message: str) -> None:
    data = _posneg(tmp_path / "pn", 1)
    assert main(["eval", str(data), "--no-progress", *argv]) == 2
    assert message in capsys.readouterr().err


def test_eval_bad_dataset(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["eval", str(tmp_path)]) == 2
    assert "cannot tell the layout" in capsys.readouterr().err
    data = _posneg(tmp_path / "pn", 1)  # 1 positive + 1 negative: no held-out image
    assert main(["eval", str(data), "--no-progress"]) == 2
    assert "the 'test' part is empty" in capsys.readouterr().err
