"""The cascade trainer: features, values and split search against the NumPy reference, small real
training runs whose cascades cv2 4.x and our engine load and run identically, determinism across
thread counts, resume after a kill, and bad input."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Dict, List, Tuple

import cv2
import numpy as np
import pytest

from support import needs_cv2_cascade, photos, rect_set, to_gray

import ahcc_native as an
from ahcc_native import _core
from ahcc_native.train import cascade as train
from ahcc_native.reference import train as ref
from ahcc_native.train.samples import write_vec

WIN = 16
FAST = dict(stages=10, width=WIN, height=WIN, num_pos=150, num_neg=300, max_weak=10)


def synthetic_balls(n: int, win: int, seed: int) -> np.ndarray:
    """Shaded disks of random size, contrast and position jitter on noisy textured backgrounds."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[:win, :win].astype(np.float64)
    out = np.empty((n, win, win), np.uint8)
    for i in range(n):
        r = rng.uniform(0.3, 0.45) * win
        cx, cy = win / 2 + rng.normal(0, 0.7, 2)
        d = np.sqrt((xx - cx) ** 2 + (yy - cy) ** 2)
        bg = rng.uniform(30, 140) + rng.normal(0, 12, (win, win))
        fg = rng.uniform(150, 250) - 60 * (d / r) ** 2
        out[i] = np.clip(np.where(d < r, fg, bg), 0, 255)
    return out


def backgrounds() -> List[np.ndarray]:
    return [np.ascontiguousarray(to_gray(img)) for img in photos().values()]


def frames() -> Dict[str, np.ndarray]:
    return {k: np.ascontiguousarray(to_gray(v)) for k, v in photos().items()}


@pytest.fixture(scope="module")
def fast_run(tmp_path_factory: pytest.TempPathFactory) -> Tuple[Path, train.TrainResult, np.ndarray]:
    out = tmp_path_factory.mktemp("fast") / "run"
    pos = synthetic_balls(200, WIN, 1)
    r = train.train_cascade(pos, backgrounds(), out, threads=2, progress=None, **FAST)  # type: ignore[arg-type]
    return out, r, pos


# --- features and kernels ------------------------------------------------------------------------

@pytest.mark.parametrize("mode,count", [(0, 162336), (1, 210400), (2, 261600)])
def test_haar_feature_counts_24x24(mode: int, count: int) -> None:
    rects, weights, tilted = _core.train.haar_features(24, 24, mode)
    assert len(rects) == count
    assert bool(tilted.any()) == (mode == 2)


def test_lbp_features_fit_the_window() -> None:
    rects, _, _ = _core.train.lbp_features(19, 13)
    r = rects[:, 0]
    assert len(r) > 0 and (r[:, 0] + 3 * r[:, 2] <= 19).all() and (r[:, 1] + 3 * r[:, 3] <= 13).all()
    assert len({tuple(x) for x in r.tolist()}) == len(r)


def _windows(n: int, w: int, h: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    s = rng.integers(0, 256, (n, h, w), dtype=np.uint8)
    s[0] = 77  # flat: normalisation factor 0 -> value 0
    g = frames()["astronaut"]
    for i in range(1, min(n, 12)):
        s[i] = g[40 * i:40 * i + h, 30 * i:30 * i + w]
    return np.ascontiguousarray(s)


@pytest.mark.parametrize("mode", [0, 1, 2])
def test_haar_values_match_reference(mode: int) -> None:
    s = _windows(23, 11, 13, mode)
    rects, weights, tilted = _core.train.haar_features(11, 13, mode)
    got = _core.train.feature_values(s, rects, weights, tilted, False, 2)
    want = ref.feature_values(s, rects, weights, tilted, False)
    np.testing.assert_array_equal(got, want)
    assert (got[:, 0] == 0).all()


def test_lbp_values_match_reference() -> None:
    s = _windows(31, 13, 12, 5)
    rects, weights, tilted = _core.train.lbp_features(13, 12)
    got = _core.train.feature_values(s, rects, weights, tilted, True, 1)
    np.testing.assert_array_equal(got, ref.feature_values(s, rects, weights, tilted, True))
    assert got.max() <= 255 and len(np.unique(got)) > 20


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_best_split_matches_reference(seed: int) -> None:
    rng = np.random.default_rng(seed)
    s = _windows(64, 12, 12, seed)
    rects, weights, tilted = _core.train.haar_features(12, 12, 0)
    y = np.where(rng.random(64) < 0.4, 1.0, -1.0).astype(np.float32)
    w = rng.random(64)
    w[rng.random(64) < 0.15] = 0.0  # trimmed samples take no part
    w /= w.sum()
    want = ref.best_split(s, rects, weights, tilted, False, y, w)
    for threads in (1, 2, 3):
        got = _core.train.best_split(s, rects, weights, tilted, False, y, w, threads)
        assert got == want, (threads, got, want)
    assert want[0] >= 0


# --- training runs -------------------------------------------------------------------------------

def test_fast_run_stage_semantics(fast_run: Tuple[Path, train.TrainResult, np.ndarray]) -> None:
    out, r, _ = fast_run
    # either every stage, or an early stop on the acceptance ratio (0.5 ** 10): both traincascade's rules
    assert len(r.stages) >= 3, r.stop
    assert len(r.stages) == FAST["stages"] or "acceptance ratio" in r.stop
    for s in r.stages:
        assert s.hit_rate >= 0.995
        assert s.false_alarm <= 0.5 or s.weak == FAST["max_weak"]
        assert s.num_pos == FAST["num_pos"]
        assert s.num_neg == FAST["num_neg"]
    n = len(r.stages)
    assert sorted(p.name for p in out.iterdir()) == sorted(["cascade.xml", "params.xml"] + [f"stage{k}.xml" for k in range(n)])
    m = an.load_cascade(out / "cascade.xml")
    assert m.num_stages == n and m.window_size == (WIN, WIN)
    # only the used features are written, renumbered in their original order
    root = ET.parse(out / "cascade.xml").getroot()[0]
    used = [int(n.split()[2]) for n in (e.text or "" for e in root.iter("internalNodes"))]
    assert sorted(set(used)) == list(range(m.num_features))


@needs_cv2_cascade
@pytest.mark.parametrize("min_neighbors", [0, 3])
def test_fast_run_cv2_and_engine_identical_on_real_frames(fast_run: Tuple[Path, train.TrainResult, np.ndarray],
                                                          min_neighbors: int) -> None:
    out, _, _ = fast_run
    xml = str(out / "cascade.xml")
    c = cv2.CascadeClassifier(xml)
    assert not c.empty()
    ours = an.CascadeClassifier(xml)
    total = 0
    for name, g in frames().items():
        a = rect_set(c.detectMultiScale(g, 1.1, min_neighbors, minSize=(WIN, WIN)))
        b = rect_set(ours.detect_multi_scale(g, 1.1, min_neighbors, (WIN, WIN)))
        assert a == b, name
        total += len(a)
    assert total > 0


def test_positives_pass_and_negatives_are_rejected(fast_run: Tuple[Path, train.TrainResult, np.ndarray]) -> None:
    """The cascade is a detector of what it was trained on: fresh positives pass, fresh noise does not."""
    out, _, _ = fast_run
    ours = an.CascadeClassifier(out / "cascade.xml")
    fresh = synthetic_balls(100, WIN, 99)
    hits = sum(len(ours.detect_multi_scale(np.ascontiguousarray(np.pad(p, 2, mode="edge")), 1.1, 0)) > 0 for p in fresh)
    assert hits >= 80


def test_threads_do_not_change_the_result(fast_run: Tuple[Path, train.TrainResult, np.ndarray], tmp_path: Path) -> None:
    out, _, pos = fast_run
    train.train_cascade(pos, backgrounds(), tmp_path / "one", threads=1, progress=None, **FAST)  # type: ignore[arg-type]
    assert (tmp_path / "one" / "cascade.xml").read_bytes() == (out / "cascade.xml").read_bytes()


def test_vector_root_search_does_not_change_the_result(fast_run: Tuple[Path, train.TrainResult, np.ndarray],
                                                       tmp_path: Path) -> None:
    """Every tree root is searched by the AVX2 / AVX-512 kernel where the CPU has one: the scalar
    search must train the same cascade byte for byte."""
    out, _, pos = fast_run
    if _core.best_simd_level() == "scalar":
        pytest.skip("this CPU has no AVX2: only the scalar search exists here (the fixture's run used it)")
    was = _core.simd_level()
    try:
        _core.set_simd_level("scalar")
        train.train_cascade(pos, backgrounds(), tmp_path / "scalar", threads=2, progress=None, **FAST)  # type: ignore[arg-type]
    finally:
        _core.set_simd_level(was)
    assert (tmp_path / "scalar" / "cascade.xml").read_bytes() == (out / "cascade.xml").read_bytes()


@pytest.mark.parametrize("n,trimmed", [(37, 0.0), (300, 0.3), (1000, 0.6)])
def test_split_search_is_the_same_at_every_simd_level(n: int, trimmed: float) -> None:
    """The vector root search (eight features per register) against the scalar one, on real windows
    with trimmed (zero-weight) samples, a feature count that is not a multiple of eight, 1 and 2 threads."""
    rng = np.random.default_rng(n)
    rects, weights, tilted = _core.train.haar_features(WIN, WIN, 0)
    keep = np.sort(rng.choice(len(rects), 2005, replace=False))
    rects, weights, tilted = rects[keep], weights[keep], tilted[keep]
    s = _windows(n, WIN, WIN, n)
    y = np.where(rng.random(n) < 0.3, 1.0, -1.0).astype(np.float32)
    w = rng.random(n) * np.where(rng.random(n) < trimmed, 0.0, 1.0)
    w /= w.sum()
    was = _core.simd_level()
    got = {}
    try:
        for level in ("scalar", "avx2", "avx512"):
            if _core.set_simd_level(level) != level:
                continue
            for threads in (1, 2):
                got[(level, threads)] = _core.train.best_split(s, rects, weights, tilted, False, y, w, threads)
    finally:
        _core.set_simd_level(was)
    assert len(set(got.values())) == 1, got
    assert got[("scalar", 1)] == ref.best_split(s, rects, weights, tilted, False, y, w)


def _mining_images() -> List[np.ndarray]:
    """Real grey images of several sizes (small, so the reader wraps round often) and one smaller
    than the window, which the reader must skip."""
    out = []
    for i, g in enumerate(list(frames().values())[:5]):
        out.append(np.ascontiguousarray(cv2.resize(g, (g.shape[1] // (4 + i), g.shape[0] // (5 + i)), interpolation=cv2.INTER_AREA)))
    out.insert(2, np.full((WIN - 1, 90), 128, np.uint8))
    return out


def _trainer(threads: int) -> "_core.train.CascadeTrainer":
    p = train.TrainParams(**FAST)  # type: ignore[arg-type]
    rects, weights, tilted = train.features(p)
    return _core.train.CascadeTrainer(rects, weights, tilted, False, WIN, WIN, train.BOOSTS.index(p.boost), p.min_hit_rate,
                                p.max_false_alarm, p.weight_trim_rate, p.max_depth, p.max_weak, threads)


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("stages", [0, 2])
def test_mining_follows_the_reference_reader(fast_run: Tuple[Path, train.TrainResult, np.ndarray], threads: int,
                                             stages: int) -> None:
    """Mined windows, consumed counts and reader states equal reference.neg_reader's, call after call
    (early stops on the acceptance ratio, wrap-rounds, a resume from a saved state); the cascade's
    verdict inside a level equals passes() on the cropped window."""
    from ahcc_native.reference import neg_reader

    out, _, _ = fast_run
    images = _mining_images()
    t = _trainer(threads)
    t.set_backgrounds(images)
    for k in range(stages):
        t.add_stage(train._read_stage_file(out / f"stage{k}.xml", k, False)[0])
    reader = neg_reader.NegReader(images, WIN, WIN)
    accepts = lambda win: bool(t.passes(np.ascontiguousarray(win)[None])[0])  # noqa: E731
    rounds = set()
    for count, min_acc in [(1, 0.0), (37, 0.0), (400, 0.0), (150, 0.45), (5, 0.0), (900, 0.0), (300, 0.2)]:
        got, consumed = t.mine(count, min_acc)
        want, want_consumed = neg_reader.mine(reader, count, min_acc, accepts)
        assert (consumed, t.neg_state()) == (want_consumed, reader.state()), (count, min_acc)
        np.testing.assert_array_equal(got, want)
        rounds.add(reader.round)
    assert len(rounds) > 2  # the offsets rotated
    resumed = _trainer(threads)
    resumed.set_backgrounds(images)
    for k in range(stages):
        resumed.add_stage(train._read_stage_file(out / f"stage{k}.xml", k, False)[0])
    resumed.set_neg_state(t.neg_state())
    got, consumed = resumed.mine(250, 0.0)
    want, want_consumed = neg_reader.mine(reader, 250, 0.0, accepts)
    assert (consumed, resumed.neg_state()) == (want_consumed, reader.state())
    np.testing.assert_array_equal(got, want)


def test_too_large_a_window_is_refused() -> None:
    with pytest.raises(ValueError, match="300x300 is too large"):
        train.TrainParams(width=300, height=300).check()


_CHILD = r"""
import sys, time
import numpy as np
from ahcc_native.train import cascade as train
pos = np.load(sys.argv[1])
bg = np.load(sys.argv[2])
bgs = [bg[k] for k in sorted(bg.files, key=lambda s: int(s[1:]))]
def on_stage(rep):
    if rep.stage == 1:
        print("stage1", flush=True)
        time.sleep(120)  # killed here
train.train_cascade(pos, bgs, sys.argv[3], threads=2, progress=None, on_stage=on_stage, **eval(sys.argv[4]))
"""


def test_killed_run_resumes_to_the_same_cascade(fast_run: Tuple[Path, train.TrainResult, np.ndarray], tmp_path: Path) -> None:
    out, _, pos = fast_run
    np.save(tmp_path / "pos.npy", pos)
    np.savez(tmp_path / "bg.npz", **{f"b{k}": b for k, b in enumerate(backgrounds())})
    run = tmp_path / "run"
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).parent))
    child = subprocess.Popen([sys.executable, "-c", _CHILD, str(tmp_path / "pos.npy"), str(tmp_path / "bg.npz"), str(run),
                              repr(FAST)], stdout=subprocess.PIPE, env=env)
    try:
        assert child.stdout is not None
        line = child.stdout.readline()
        assert line.strip() == b"stage1", line
        child.send_signal(signal.SIGKILL)
        child.wait(30)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
        if child.stdout is not None:
            child.stdout.close()
    assert (run / "stage1.xml").exists() and not (run / "stage2.xml").exists()
    assert not [p for p in run.iterdir() if p.name.endswith(".tmp")]
    r = train.train_cascade(pos, backgrounds(), run, threads=2, progress=None, **FAST)  # type: ignore[arg-type]
    assert r.resumed_from == 2 and len(r.stages) == len(fast_run[1].stages)
    assert (run / "cascade.xml").read_bytes() == (out / "cascade.xml").read_bytes()


def test_other_parameters_in_out_are_refused(fast_run: Tuple[Path, train.TrainResult, np.ndarray]) -> None:
    out, _, pos = fast_run
    with pytest.raises(ValueError, match="other parameters"):
        train.train_cascade(pos, backgrounds(), out, progress=None, **dict(FAST, max_weak=9))  # type: ignore[arg-type]


def test_time_budget_stops_between_stages(tmp_path: Path) -> None:
    """No stage starts once the budget is spent: with 0 s, one stage is trained and the stop says why."""
    win = 12
    pos = synthetic_balls(120, win, 3)
    r = train.train_cascade(pos, backgrounds()[:4], tmp_path, threads=1, progress=None, stages=3, width=win, height=win,
                            num_pos=100, num_neg=200, max_weak=6, time_budget_s=0.0)
    assert len(r.stages) == 1 and r.stop.startswith("time budget") and "before stage 1" in r.stop
    assert an.CascadeClassifier(tmp_path / "cascade.xml").num_stages == 1


def test_a_run_may_start_from_another_runs_stages(tmp_path: Path) -> None:
    """``start``: the other run's finished stages begin the cascade as they are, the later stages mine
    this run's negatives from their start, a stopped run resumes to the same cascade, and a start with
    other stage parameters is refused, naming it."""
    win = 12
    pos = synthetic_balls(120, win, 3)
    bgs = backgrounds()
    kw = dict(threads=1, progress=None, width=win, height=win, num_pos=100, num_neg=200, max_weak=1)
    a = train.train_cascade(pos, bgs[:6], tmp_path / "a", stages=2, **kw)  # type: ignore[arg-type]
    other = bgs[6:] + bgs[:6]
    b = train.train_cascade(pos, other, tmp_path / "b", stages=3, start=tmp_path / "a", **kw)  # type: ignore[arg-type]
    assert len(a.stages) == 2 and len(b.stages) == 3 and b.resumed_from == 2
    for k in range(2):
        assert (train._read_stage_file(tmp_path / "b" / f"stage{k}.xml", k, False)[0]
                == train._read_stage_file(tmp_path / "a" / f"stage{k}.xml", k, False)[0])
    fresh = train.train_cascade(pos, other, tmp_path / "fresh", stages=3, **kw)  # type: ignore[arg-type]
    assert (tmp_path / "fresh" / "cascade.xml").read_bytes() != (tmp_path / "b" / "cascade.xml").read_bytes()
    # stopped after the copied stages (a spent time budget), then resumed: the same cascade
    c = train.train_cascade(pos, other, tmp_path / "c", stages=3, start=tmp_path / "a", time_budget_s=0.0,
                            **kw)  # type: ignore[arg-type]
    assert len(c.stages) == 2 and c.stop.startswith("time budget")
    c = train.train_cascade(pos, other, tmp_path / "c", stages=3, start=tmp_path / "a", **kw)  # type: ignore[arg-type]
    assert (tmp_path / "c" / "cascade.xml").read_bytes() == (tmp_path / "b" / "cascade.xml").read_bytes()
    # the stage-2 negatives come from the start of this run's images, not from where run a's reader stopped
    assert (train._read_stage_file(tmp_path / "b" / "stage1.xml", 1, False)[1]
            != train._read_stage_file(tmp_path / "a" / "stage1.xml", 1, False)[1])
    with pytest.raises(ValueError, match="start: .*other features or stage parameters"):
        train.train_cascade(pos, other, tmp_path / "d", stages=3, start=tmp_path / "a",
                            **dict(kw, max_weak=2))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="start: .*no params.xml"):
        train.train_cascade(pos, other, tmp_path / "e", stages=3, start=tmp_path / "missing", **kw)  # type: ignore[arg-type]


@needs_cv2_cascade
@pytest.mark.parametrize("opts", [
    dict(feature="LBP"),
    dict(mode="ALL", boost="DAB"),
    dict(mode="CORE", boost="RAB", max_depth=2),
    dict(feature="LBP", boost="RAB", max_depth=2),
], ids=["lbp", "all-dab", "core-rab-depth2", "lbp-rab-depth2"])
def test_variants_load_identically(opts: dict, tmp_path: Path) -> None:
    win = 12
    pos = synthetic_balls(120, win, 3)
    p = dict(stages=2, width=win, height=win, num_pos=100, num_neg=200, max_weak=6)
    p.update(opts)
    r = train.train_cascade(pos, backgrounds()[:4], tmp_path, threads=2, progress=None, **p)  # type: ignore[arg-type]
    assert len(r.stages) == 2 or "acceptance ratio" in r.stop
    xml = str(tmp_path / "cascade.xml")
    c = cv2.CascadeClassifier(xml)
    assert not c.empty()
    ours = an.CascadeClassifier(xml)
    for name, g in list(frames().items())[:4]:
        g = cv2.resize(g, (g.shape[1] // 3, g.shape[0] // 3))
        assert rect_set(c.detectMultiScale(g, 1.2, 2)) == rect_set(ours.detect_multi_scale(g, 1.2, 2)), name


def test_progress_and_summary(tmp_path: Path) -> None:
    import io

    buf = io.StringIO()
    pos = synthetic_balls(60, 12, 4)
    train.train_cascade(pos, backgrounds()[:3], tmp_path, stages=2, width=12, height=12, num_pos=50, num_neg=60,
                        max_weak=5, threads=1, progress=buf)
    text = buf.getvalue()
    assert "stage  1/2" in text and "HR " in text and "FA " in text and "summary: " in text
    assert "\r" not in text  # not a terminal: log lines only, no bar


def test_progress_bar_on_a_terminal(tmp_path: Path) -> None:
    import io

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    buf = Terminal()
    pos = synthetic_balls(60, 12, 4)
    train.train_cascade(pos, backgrounds()[:3], tmp_path, stages=2, width=12, height=12, num_pos=50, num_neg=60,
                        max_weak=5, threads=1, progress=buf)
    text = buf.getvalue()
    assert "\r" in text and "weak" in text  # tqdm drew the stage's bar in place
    assert "stage  1/2 weak" in text and "summary: " in text


# --- bad input -----------------------------------------------------------------------------------

def test_bg_file_missing_and_unreadable_images_name_file_and_line(tmp_path: Path) -> None:
    good = tmp_path / "a.png"
    cv2.imwrite(str(good), backgrounds()[0])
    bad = tmp_path / "broken.jpg"
    bad.write_text("not an image")
    pos = synthetic_balls(60, 12, 4)
    bg = tmp_path / "bg.txt"
    bg.write_text("# negatives\na.png\nmissing.png\n")
    with pytest.raises(FileNotFoundError, match=r"bg\.txt:3"):
        train.train_cascade(pos, bg, tmp_path / "o", stages=1, width=12, height=12, progress=None)
    bg.write_text("a.png\n\nbroken.jpg\n")
    with pytest.raises(ValueError, match=r"bg\.txt:3.*broken\.jpg"):
        train.train_cascade(pos, bg, tmp_path / "o", stages=1, width=12, height=12, progress=None)


def test_vec_window_mismatch_fails_before_training(tmp_path: Path) -> None:
    write_vec(tmp_path / "p.vec", synthetic_balls(50, 20, 1))  # 20x20 samples, trainer default 24x24
    with pytest.raises(ValueError, match=r"400 pixels per sample.*24x24.*--width 20 --height 20"):
        train.train_cascade(tmp_path / "p.vec", backgrounds()[:2], tmp_path / "o", progress=None)
    assert not (tmp_path / "o").exists()


def test_too_few_positives_fails_before_training(tmp_path: Path) -> None:
    write_vec(tmp_path / "p.vec", synthetic_balls(100, 12, 1))
    with pytest.raises(ValueError, match=r"100 positives are too few for --num-pos 100 over 20 stages.*--num-pos 91 or less"):
        train.train_cascade(tmp_path / "p.vec", backgrounds()[:2], tmp_path / "o", width=12, height=12, num_pos=100,
                            progress=None)
    assert not (tmp_path / "o").exists()


def test_cli_train_reports_bad_input(tmp_path: Path) -> None:
    write_vec(tmp_path / "p.vec", synthetic_balls(50, 20, 1))
    r = subprocess.run([sys.executable, "-m", "ahcc_native", "train", "--pos", str(tmp_path / "p.vec"), "--neg",
                        str(tmp_path), "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 2 and "--width 20 --height 20" in r.stderr


def test_cli_train_small_run(tmp_path: Path) -> None:
    write_vec(tmp_path / "p.vec", synthetic_balls(80, 12, 2))
    for k, b in enumerate(backgrounds()[:3]):
        cv2.imwrite(str(tmp_path / f"n{k}.png"), b)
    (tmp_path / "bg.txt").write_text("".join(f"n{k}.png\n" for k in range(3)))
    r = subprocess.run([sys.executable, "-m", "ahcc_native", "train", "--pos", str(tmp_path / "p.vec"), "--neg",
                        str(tmp_path / "bg.txt"), "--out", str(tmp_path / "o"), "--stages", "2", "--width", "12",
                        "--height", "12", "--num-pos", "70", "--num-neg", "80", "--max-weak", "5", "--threads", "2"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "o" / "cascade.xml").exists() and an.load_cascade(tmp_path / "o" / "cascade.xml").num_stages >= 1
