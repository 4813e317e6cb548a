"""The HSV grid search, on generated scenes and on the orange_ball training split; profile JSON."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ahcc_native.evaluate import calibrate as cal
from ahcc_native.data import datasets as ds
from ahcc_native.data import synth
from ahcc_native.cli.main import main
from ahcc_native.pipeline.color import HsvProfile, load_profile, save_profile
from support import SHARED_DATA, needs_shared_data


def test_grids() -> None:
    o, w = cal.grid("orange"), cal.grid("white")
    assert len(o) == 256 and len(w) == 25
    assert all(p.lower[0] <= p.upper[0] and p.upper[1:] == (255, 255) for p in o)
    assert all(p.lower[:2] == (0, 0) and p.upper[0] == 179 for p in w)
    with pytest.raises(ValueError, match="ball must be"):
        cal.grid("blue")


def test_calibrate_picks_the_ball_colour(tmp_path: Path) -> None:
    out = synth.generate(tmp_path / "s", 6, "orange", seed=2, negatives=0.0)
    items = ds.load(out).items
    blue = HsvProfile("blue", (100, 80, 50), (130, 255, 255))
    orange = HsvProfile("orange", (0, 80, 50), (35, 255, 255))
    res = cal.calibrate(items, max_fp=100.0, profiles=[blue, orange], show_progress=False)
    assert res.profile == orange and res.met_bound
    scores = {p.name: (r, f) for p, r, f in res.table}
    assert scores["orange"][0] > scores["blue"][0]
    assert res.images == 6 and res.fp_unit == "false positives per image"
    # a bound nothing meets: the fewest false positives wins, and the result says so
    res2 = cal.calibrate(items, max_fp=0.0, profiles=[orange], show_progress=False)
    assert res2.met_bound == (res2.fp == 0.0)
    with pytest.raises(ValueError, match="items must not be empty"):
        cal.calibrate([], profiles=[orange])
    with pytest.raises(ValueError, match="max_fp"):
        cal.calibrate(items, max_fp=-1.0, profiles=[orange])


@needs_shared_data
def test_orange_ball_training_split() -> None:
    train = ds.load(SHARED_DATA / "orange_ball").part("train")
    assert len(train) == 19
    paper = HsvProfile("indoor", (10, 60, 60), (35, 255, 255))
    wrong = HsvProfile("green", (40, 60, 60), (80, 255, 255))
    res = cal.calibrate(train[::3], max_fp=10.0, profiles=[wrong, paper], show_progress=False)
    # the ball colour finds balls (some: the Hough check drops part of them), the wrong colour none
    assert res.profile == paper and res.recall > 0 and dict((p.name, r) for p, r, _ in res.table)["green"] == 0


def test_profile_json_round_trip(tmp_path: Path) -> None:
    p = HsvProfile("mine", (5, 70, 80), (30, 255, 250))
    save_profile(p, tmp_path / "p.json", calibration={"recall": 0.9})
    assert load_profile(tmp_path / "p.json") == p
    assert json.loads((tmp_path / "p.json").read_text())["calibration"]["recall"] == 0.9
    (tmp_path / "bad.json").write_text('{"lower": [1, 2]}')
    with pytest.raises(ValueError, match=r"bad\.json: expected JSON with 'lower' and 'upper'"):
        load_profile(tmp_path / "bad.json")
    (tmp_path / "bad2.json").write_text('{"lower": [1, 2, 3], "upper": [300, 255, 255]}')
    with pytest.raises(ValueError, match="upper H must be in 0..179"):
        load_profile(tmp_path / "bad2.json")
    with pytest.raises(FileNotFoundError):
        load_profile(tmp_path / "absent.json")


def test_cli_calibrate(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = synth.generate(tmp_path / "w", 10, "white", seed=9, size=(320, 240), negatives=0.0)
    js = tmp_path / "white.json"
    assert main(["calibrate", str(out), "--method", "grid", "--ball", "white", "--limit", "4", "--max-fp", "5", "--json",
                 str(js), "--name", "mywhite", "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "training split, 4 of 8 images" in text and "chosen" in text
    prof = load_profile(js)
    assert prof.name == "mywhite" and prof.upper[0] == 179
    doc = json.loads(js.read_text())
    assert doc["calibration"]["split"] == "train" and doc["calibration"]["images"] == 4
    # the CLI tunes on training images only
    assert main(["calibrate", str(out), "--part", "test"]) == 2
    assert "training split only" in capsys.readouterr().err


def test_cli_calibrate_from_labels(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """With boxes, calibrate learns the profiles (and the colour table) from the labelled pixels."""
    out = synth.generate(tmp_path / "w", 10, "white", seed=9, size=(320, 240), negatives=0.0)
    js, lut = tmp_path / "ball.json", tmp_path / "ball.lut"
    assert main(["calibrate", str(out), "--json", str(js), "--colour-table", str(lut), "--name", "w"]) == 0
    text = capsys.readouterr().out
    assert "profiles learned from the labelled pixels of 8 of 8 frames" in text
    ball, fld = load_profile(js), load_profile(tmp_path / "ball_field.json")
    assert ball.name == "w_ball" and fld.name == "w_field"
    # the box keeps the balls, is bright (white panels) and leaves the turf out: which box wins (low
    # saturation, or every hue but the turf's) depends on how the OpenCV build renders the scenes
    doc = json.loads(js.read_text())
    assert doc["method"] == "labels" and doc["learned"]["recall"] >= 0.985 and doc["learned"]["background"] <= 0.3
    assert ball.lower[2] >= 64
    turf = tuple((lo + hi) // 2 for lo, hi in zip(fld.lower, fld.upper))
    hue_in = (ball.lower[0] <= turf[0] <= ball.upper[0] if ball.lower[0] <= ball.upper[0]
              else turf[0] >= ball.lower[0] or turf[0] <= ball.upper[0])
    assert not (hue_in and all(ball.lower[k] <= turf[k] <= ball.upper[k] for k in (1, 2))), (ball, fld)
    assert lut.stat().st_size == 32768
    # an image-level set has no labelled pixels
    (tmp_path / "pn" / "positive").mkdir(parents=True)
    (tmp_path / "pn" / "negative").mkdir()
    first = sorted((out / "images").iterdir())[0]
    for sub in ("positive", "negative"):
        (tmp_path / "pn" / sub / first.name).write_bytes(first.read_bytes())
    assert main(["calibrate", str(tmp_path / "pn"), "--method", "labels"]) == 2
    assert "--method labels needs them" in capsys.readouterr().err
