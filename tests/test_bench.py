"""``ahcc bench``: the protocol's bookkeeping on a few flat frames (fast), JSON, histogram, errors."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from ahcc_native.evaluate import bench
from ahcc_native.cli.main import main
from support import HAS_CV2_CASCADE


def _frames(tmp_path: Path, n: int = 3) -> Path:
    d = tmp_path / "frames"
    d.mkdir()
    for k in range(n):
        cv2.imwrite(str(d / f"{k}.png"), np.full((240, 320, 3), 60 + 40 * k, np.uint8))
    return d


def test_load_frames(tmp_path: Path) -> None:
    fr = bench.load_frames(str(_frames(tmp_path)))
    assert len(fr) == 3 and all(f.shape == (480, 640, 3) for f in fr)
    s = bench.load_frames("samples")
    assert len(s) >= 4 and all(f.shape == (480, 640, 3) for f in s)
    with pytest.raises(FileNotFoundError, match="does not exist"):
        bench.load_frames(str(tmp_path / "absent"))
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="no images found"):
        bench.load_frames(str(tmp_path / "empty"))


def test_measure_protocol_bookkeeping() -> None:
    calls = []
    frames = [np.zeros((4, 4, 3), np.uint8)] * 2
    r = bench.measure(lambda f: calls.append(1), frames, n_frames=8, trials=3, warmup=5)
    assert len(calls) == 5 + 24 and r["timed_frames"] == 24 and not r["truncated"]
    assert len(r["trial_means_ms"]) == 3 and len(r["times_ms"]) == 24
    assert r["rss_mb"] > 1 and 0 < r["rss_percent"] < 100 and r["fps"] > 0
    t = bench.measure(lambda f: None, frames, n_frames=10_000_000, trials=3, warmup=0, budget_s=0.05)
    assert t["truncated"] and 0 < t["timed_frames"] < 10_000_000
    w = bench.measure(lambda f: None, frames, n_frames=5, trials=1, warmup=10_000_000, budget_s=0.05)
    assert w["truncated"] and 0 < w["warmup"] < 10_000_000
    with pytest.raises(ValueError, match="need frames >= 1"):
        bench.measure(lambda f: None, frames, n_frames=0)


def test_run_bench_and_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _frames(tmp_path)
    out = tmp_path / "out"
    assert main(["bench", "--source", str(src), "--frames", "4", "--trials", "2", "--warmup", "1",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    doc = json.loads((out / "bench.json").read_text())
    assert set(doc["methods"]) == {"hcc", "ahcc", "cv2_ahcc"} and doc["machine"]
    for name in ("hcc", "ahcc"):
        r = doc["methods"][name]
        assert r["timed_frames"] == 8 and r["size"] == [640, 480] and r["rss_mb"] > 10
        assert name in text
    if HAS_CV2_CASCADE:
        assert doc["methods"]["cv2_ahcc"]["timed_frames"] == 8 and "ahcc_over_cv2_ahcc" in doc
    else:
        assert "OpenCV 5" in doc["methods"]["cv2_ahcc"]["skipped"]
    assert (out / "latency_hist.png").stat().st_size > 1000
    with pytest.raises(ValueError, match="unknown method"):
        bench.run_bench(["yolo"], str(src))
