"""``ahcc fit``: the whole recipe on rendered scenes (quick preset), its bundle, and bad input."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.pipeline import bundle as B
from ahcc_native.cli.main import main
from ahcc_native.train.fit import PRESETS, ball_free_rects, fit, fit_split
from ahcc_native.data.synth import generate
from support import SAMPLES, SHARED_DATA, needs_shared_data


@pytest.fixture(scope="module")
def scenes(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("scenes") / "white"
    generate(root, 40, "white", seed=5, size=(200, 150), negatives=0.15)
    return root


@pytest.fixture(scope="module")
def fitted(scenes: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    # every step of the recipe, on a small cascade (a 16 x 16 window and few samples: seconds, not minutes)
    out = tmp_path_factory.mktemp("fit") / "model"
    fit([scenes], out, preset="fast", threads=1, progress=None, stages=4, stage_choices=2, score_frames=30,
        bootstrap_stages=2, window=16, num_neg=400, min_positives=200, max_positives=400, border="auto")
    return out


def test_fit_writes_a_complete_bundle(fitted: Path, scenes: Path) -> None:
    b = B.load_bundle(fitted)
    assert b.name == "model" and b.cascade.is_file() and b.params["grouping"] == "greedy" and b.params["box"] == "mean"
    assert 1 <= (b.cascade_stages or 0) <= 4 and b.max_balls >= 1
    v = b.record["validation"]
    assert {"precision", "recall", "f1", "split"} <= set(v) and "validation part" in v["split"]
    # both ranks of the capped bands were run on the validation frames, and the bundle keeps the better
    ranks = v["candidates"]["ranks"]
    assert set(ranks) == {"dense", "compact"} and b.candidates.rank == v["candidates"]["rank"]
    assert ranks[b.candidates.rank]["f1"] >= max(r["f1"] for r in ranks.values()) - 0.05
    # balls below the 16-pixel window: enlarged crops, and tiles for long groups run both ways
    tiles = v["candidates"]["tiles_choice"]
    assert b.candidates.enlarge > 1.0 and set(tiles) == {"off", "on"}
    assert b.candidates.tiles == v["candidates"]["tiles"]
    assert tiles["on" if b.candidates.tiles else "off"]["f1"] >= max(t["f1"] for t in tiles.values()) - 0.05
    names = B.read_trained_on(b)
    assert sorted(names.values()) == sorted(p.name for p in (scenes / "images").iterdir())
    report = (fitted / "report.md").read_text()
    assert report.startswith("# Model model: validation")
    # the report's figures at the operating point are the bundle's validation figures (the same frames, run again)
    assert f"| {v['tp']} | {v['fp']} | {v['fn']} | {100 * v['precision']:.1f} | {100 * v['recall']:.1f} |" in report
    ablation = report.split("## Ablation")[1].split("## ")[0]
    assert [ln.split("|")[1].strip() for ln in ablation.splitlines() if ln.startswith("| ") and "%" not in ln] == [
        "cascade", "hsv + cascade", "hull + hsv + cascade", "hull + hsv + cascade + hough"]
    assert "## Operating points tried (validation)" in report and "## Log" in report
    for png in ("confusion.png", "pr_curve.png"):
        assert (fitted / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # a quarter of the rendered balls are cut by the frame's edge: the frame is scanned inside a border
    border = b.record["fit"]["sizes"]["border"]
    assert border["cut_share"] > 0.02 and b.params["border"] == border["pixels"] == 2 * 16
    boot = b.record["fit"]["bootstrap"]
    assert boot["probe_stages"] == 2 and boot["hard_negatives"] >= 1  # the bootstrapping round ran
    assert not (fitted.parent / "model.work").exists()
    assert [p.name for p in fitted.parent.iterdir()] == ["model"]
    dets = an.Detector(model=str(fitted)).detect(cv2.imread(str(next((scenes / "images").iterdir()))))
    assert all(isinstance(d, an.Detection) for d in dets) and len(dets) <= b.max_balls
    data = b.record["data"]
    assert data["sets"][0]["frames"] == 40 and data["sets"][0]["part"] == "all"


def test_the_cascade_goes_on_from_the_bootstrapping_stages(scenes: Path, tmp_path: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    """The bootstrapping round's stages are the cascade's first stages (trained once, with the cascade's
    own settings), and the stages after them are trained with the hard negatives among the backgrounds."""
    from ahcc_native.train import cascade as T

    calls = []
    real = T.train_cascade

    def spy(pos, neg, out, **kw):  # type: ignore[no-untyped-def]
        r = real(pos, neg, out, **kw)
        stages = [T._read_stage_file(Path(out) / f"stage{k}.xml", k, False)[0] for k in range(len(r.stages))]
        calls.append((Path(out), kw, len(neg), stages))
        return r

    monkeypatch.setattr(T, "train_cascade", spy)
    kw = dict(preset="fast", progress=None, stages=3, stage_choices=1, score_frames=20, bootstrap_stages=2, window=16,
              num_neg=300, min_positives=200, max_positives=300)
    one = fit([scenes], tmp_path / "m1", threads=1, **kw)
    (probe_out, probe_kw, probe_neg, probe_stages), (_, main_kw, main_neg, main_stages) = calls
    assert probe_kw["stages"] == 2 and main_kw["start"] == probe_out and main_kw["stages"] == 3
    assert {k: v for k, v in probe_kw.items() if k not in ("stages", "time_budget_s")} == \
        {k: v for k, v in main_kw.items() if k not in ("stages", "start", "time_budget_s")}
    assert main_stages[:2] == probe_stages and len(main_stages) == 3 and main_neg > probe_neg
    # two threads (the frames of every step run two at a time): the same bundle
    two = fit([scenes], tmp_path / "m2", threads=2, **kw)
    assert (one.bundle / "cascade.xml").read_bytes() == (two.bundle / "cascade.xml").read_bytes()
    a, b = (json.loads((r.bundle / "model.json").read_text()) for r in (one, two))
    for key in ("candidates", "pipeline", "score", "max_balls", "min_score", "cascade_stages"):
        assert a[key] == b[key], key
    assert a["validation"]["choices"] == b["validation"]["choices"]
    assert a["validation"]["candidates"] == b["validation"]["candidates"]


def test_eval_refuses_frames_the_model_was_fitted_on(fitted: Path, scenes: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["eval", str(scenes), "--model", str(fitted), "--part", "all", "--no-progress"]) == 2
    assert "were used to fit model model" in capsys.readouterr().err
    assert main(["eval", str(scenes), "--model", str(fitted), "--part", "all", "--no-progress", "--allow-seen", "--limit", "6"]) == 0
    assert "not held-out figures" in capsys.readouterr().out


def test_split_is_seeded_and_order_free(scenes: Path) -> None:
    items = an.data.datasets.load(scenes).items
    a = fit_split(items, 0.25, 3)
    b = fit_split(list(reversed(items)), 0.25, 3)
    assert {i.path for i in a[1]} == {i.path for i in b[1]} and len(a[1]) == 10
    assert {i.path for i in fit_split(items, 0.25, 4)[1]} != {i.path for i in a[1]}


def test_ball_free_rects_avoid_every_ball() -> None:
    boxes = np.array([[10, 10, 20, 20], [60, 40, 10, 10]])
    rects = ball_free_rects(100, 80, boxes, 0.5, 8)
    assert rects
    for x0, y0, x1, y1 in rects:
        for x, y, w, h in boxes.tolist():
            m = int(np.ceil(0.5 * max(w, h)))
            assert x1 <= x - m or x0 >= x + w + m or y1 <= y - m or y0 >= y + h + m
    cover = np.zeros((80, 100), bool)
    for x0, y0, x1, y1 in rects:
        cover[y0:y1, x0:x1] = True
    assert cover.mean() > 0.5


def _copy(scenes: Path, tmp_path: Path) -> Path:
    d = tmp_path / "set"
    shutil.copytree(scenes, d)
    return d


def test_fit_bad_input(scenes: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    # no labelled ball
    empty = _copy(scenes, tmp_path)
    for f in (empty / "labels").iterdir():
        f.write_text("")
    with pytest.raises(ValueError, match="no labelled ball"):
        fit([empty], out, preset="fast", progress=None)
    shutil.rmtree(empty)
    # a box outside its image
    bad = _copy(scenes, tmp_path)
    lab = next(f for f in sorted((bad / "labels").iterdir()) if f.read_text().strip())
    lab.write_text("0 1.4 1.4 0.2 0.2\n")
    with pytest.raises(ValueError, match=rf"{lab.stem}.txt:1: the ball box lies outside the 200x150 image"):
        fit([bad], out, preset="fast", progress=None)
    shutil.rmtree(bad)
    # an unreadable image
    bad = _copy(scenes, tmp_path)
    img = sorted((bad / "images").iterdir())[3]
    img.write_bytes(img.read_bytes()[:200])
    with pytest.raises(ValueError, match=img.name):
        fit([bad], out, preset="fast", progress=None)
    assert not out.exists() and not (tmp_path / "out.work").exists()
    # not a box set; bad options
    posneg = tmp_path / "posneg"
    for sub in ("positive", "negative"):
        (posneg / sub).mkdir(parents=True)
        shutil.copy(sorted((scenes / "images").iterdir())[0], posneg / sub / "a.png")
    with pytest.raises(ValueError, match="no ball boxes"):
        fit([posneg], out, progress=None)
    with pytest.raises(ValueError, match="val_fraction"):
        fit([scenes], out, val_fraction=0.9, progress=None)
    with pytest.raises(TypeError, match="unknown fit option"):
        fit([scenes], out, hue="red", progress=None)
    with pytest.raises(ValueError, match="colour must be one of auto, table, box, got 'red'"):
        fit([scenes], out, colour="red", progress=None)
    with pytest.raises(ValueError, match="box must be one of best, mean, got 'median'"):
        fit([scenes], out, box="median", progress=None)
    with pytest.raises(ValueError, match="preset"):
        fit([scenes], out, preset="huge", progress=None)
    assert not out.exists()


def test_cli_fit_reports_json(tmp_path: Path, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch) -> None:
    # the command line's path through fit, with the "fast" preset made smaller (the recipe itself: `fitted`)
    monkeypatch.setitem(PRESETS, "fast", dict(PRESETS["fast"], stages=3, window=16, num_neg=300, min_positives=150,
                                              max_positives=300, stage_choices=2))
    small = generate(tmp_path / "s", 16, "orange", seed=2, size=(160, 120), negatives=0.1)
    assert main(["fit", str(small), "--out", str(tmp_path / "m"), "--preset", "fast", "--threads", "1", "--quiet",
                 "--val-fraction", "0.25"]) == 0
    doc = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert doc["bundle"] == str(tmp_path / "m") and "f1" in doc["validation"]
    options = B.load_bundle(tmp_path / "m").record["fit"]["options"]
    assert options["val_fraction"] == 0.25 and options["stages"] == 3 and options["window"] == 16


def test_init_adapts_a_model_without_training(fitted: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    """``init``: the start model's cascade is kept byte for byte; colours, candidates, score and the
    operating point are learned from the new frames (here orange balls, where the start saw white)."""
    new = generate(tmp_path / "orange", 24, "orange", seed=8, size=(200, 150), negatives=0.1)
    assert main(["fit", str(new), "--out", str(tmp_path / "a"), "--init", str(fitted), "--preset", "fast",
                 "--threads", "1", "--quiet"]) == 0
    doc = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    a, start = B.load_bundle(tmp_path / "a"), B.load_bundle(fitted)
    assert a.cascade.read_bytes() == start.cascade.read_bytes()
    casc = a.record["fit"]["cascade"]
    assert casc["stages_trained"] == 0 and casc["init"] == "model" and "kept from model" in casc["stop"]
    assert 1 <= (a.cascade_stages or 0) <= casc["stages"] and "f1" in doc["validation"]
    assert a.record["fit"]["profiles"] != start.record["fit"]["profiles"]  # learned again, from orange balls
    assert "the cascade of model kept (init)" in a.record["description"]
    assert sorted(B.read_trained_on(a).values()) == sorted(p.name for p in (new / "images").iterdir())
    with pytest.raises(FileNotFoundError):
        fit([new], tmp_path / "b", init=str(tmp_path / "missing"), progress=None)


@pytest.mark.parametrize("colour, source", [("box", "box "), ("table", "colour table >= ")])
def test_the_candidates_colour_can_be_chosen(fitted: Path, scenes: Path, tmp_path: Path, colour: str,
                                             source: str) -> None:
    """``--colour box|table``: the candidate rule is judged on that colour alone (the bundle has a colour
    table exactly when the table was asked for); ``auto`` (the default) judges both."""
    assert main(["fit", str(scenes), "--out", str(tmp_path / "m"), "--init", str(fitted), "--preset", "fast",
                 "--threads", "1", "--quiet", "--colour", colour]) == 0
    b = B.load_bundle(tmp_path / "m")
    assert b.record["validation"]["candidates"]["colour_source"].startswith(source)
    assert b.record["fit"]["options"]["colour"] == colour
    assert (b.colour is not None) == (colour == "table")
    assert B.load_bundle(fitted).record["fit"]["options"]["colour"] == "auto"


def test_operating_point_keeps_the_precision_floor_only_where_it_is_cheap() -> None:
    """min_precision 0.95 holds when it costs at most max_f1_cost of F1; a floor met only by the one
    best-scored detection (recall 0.1) gives way to the best-F1 point."""
    from ahcc_native.data.datasets import Item
    from ahcc_native.train.fit import _operating

    truth = [np.array([[10 + 40 * i, 10, 20, 20]]) for i in range(10)]
    items = [Item(Path(f"f{i}.jpg"), t) for i, t in enumerate(truth)]
    empty = np.zeros((0, 3))

    def runs(hit_scores, miss_scores):  # one hit and one false window per frame
        out = []
        for t, hs, ms in zip(truth, hit_scores, miss_scores):
            boxes = np.vstack([t, [[300, 300, 20, 20]]]).astype(np.int32)
            out.append((boxes, np.array([hs, ms], np.float64), empty))
        return out

    # scores that mix hits and misses: precision 0.95 needs the single best-scored hit
    mixed = runs([1.0] + [0.5] * 9, [0.9] * 10)
    op = _operating(mixed, items, None, 0.0, [2], 0.95, max_f1_cost=0.05)
    assert not op["meets_precision"] and op["recall"] == 1.0 and op["precision"] == 0.5
    strict = _operating(mixed, items, None, 0.0, [2], 0.95)  # no cost limit: the old rule, recall 0.1
    assert strict["meets_precision"] and strict["recall"] == pytest.approx(0.1)
    # separable scores: the floor is free and kept
    clean = runs([0.9] * 10, [0.1] * 10)
    op = _operating(clean, items, None, 0.0, [2], 0.95, max_f1_cost=0.05)
    assert op["meets_precision"] and op["precision"] == 1.0 and op["recall"] == 1.0


def test_operating_point_counts_one_detection_per_ball() -> None:
    """The operating point scores the runs as the detector returns them: of a frame's windows, one that
    holds a better one's centre (here a larger window around the ball, just below it in score) is the
    same ball and is dropped before max_balls. Its scores lie among the other frames' balls, so no
    threshold could drop it instead: counted as a second ball it would cost 9 false positives for all
    10 balls; dropped, max_balls 2 finds every ball with no false one. With a learned score the order
    is the learned one."""
    from ahcc_native.data.datasets import Item
    from ahcc_native.train.fit import _operating, _one_per_ball

    truth = [np.array([[10 + 40 * i, 10, 20, 20]]) for i in range(10)]
    items = [Item(Path(f"f{i}.jpg"), t) for i, t in enumerate(truth)]
    empty = np.zeros((0, 3))
    runs = [(np.vstack([t, [[t[0, 0] - 8, 2, 36, 36]]]).astype(np.int32), np.array([0.5 + 0.04 * i, 0.49 + 0.04 * i]), empty)
            for i, t in enumerate(truth)]  # the large window: IoU 0.31 with the ball, its centre on the ball
    op = _operating(runs, items, None, 0.0, [2], 0.95)
    assert op["recall"] == 1.0 and op["precision"] == 1.0 and op["fp"] == 0
    feats = np.array([[0.0], [1.0]])
    learned = [(b, sc, feats) for b, sc, _ in runs]  # a learned score that ranks the large window first
    op = _operating(learned, items, np.array([4.0]), -2.0, [2], 0.95)
    assert op["recall"] == 0.0  # the ball is the same ball as a better window: dropped, and the large one misses
    assert _one_per_ball(runs[0][0], np.array([1, 0])).tolist() == [1]
    far = np.array([[0, 0, 20, 20], [100, 0, 20, 20]], np.int32)
    assert _one_per_ball(far, np.array([1, 0])).tolist() == [1, 0]


def test_operating_point_counts_the_mean_boxes_the_detector_returns() -> None:
    """With ``box="mean"`` the operating point counts each ball at the score-weighted mean of its
    windows (``_ball_boxes``), whatever their scores: here the best window on each ball is too large
    (IoU 0.44), and the ball's two other windows, one of them below every threshold, pull the mean onto
    it (IoU 0.69), so every ball is found with the mean and none with the best window. ``box=None``
    takes the runs as a detector's own balls: nothing dropped, nothing averaged."""
    from ahcc_native.data.datasets import Item
    from ahcc_native.train.fit import _ball_boxes, _operating, _one_per_ball

    truth = [np.array([[10 + 60 * i, 10, 20, 20]]) for i in range(6)]
    items = [Item(Path(f"f{i}.jpg"), t) for i, t in enumerate(truth)]
    empty = np.zeros((0, 3))
    runs = []
    for i, t in enumerate(truth):
        x = int(t[0, 0])
        runs.append((np.array([[x - 5, 5, 30, 30], [x + 1, 11, 18, 18], [x, 10, 19, 19]], np.int32),
                     np.array([0.9, 0.8, 0.01]), empty))
    assert _operating(runs, items, None, 0.0, [1], 0.95, box="best")["recall"] == 0.0
    op = _operating(runs, items, None, 0.0, [1], 0.95, box="mean")
    assert op["recall"] == 1.0 and op["precision"] == 1.0
    bx, sc, _ = runs[0]
    order = np.argsort(-sc, kind="stable")
    keep = _one_per_ball(bx, order)
    assert keep.tolist() == [0]
    # corners: x0 (0.9 * 5 + 0.8 * 11 + 0.01 * 10) / 1.71 = 7.84 -> 8, x1 (0.9 * 35 + 0.8 * 29 + 0.01 * 29) / 1.71 -> 32
    assert _ball_boxes(bx, sc, order, keep)[0].tolist() == [8, 8, 24, 24]
    assert _operating(runs, items, None, 0.0, [3], 0.95, box=None)["fp"] > 0  # three balls a frame, as given


def test_the_precision_floor_is_weighed_against_the_best_f1_of_every_run() -> None:
    """Stage count A's floor point (F1 0.733) is within 0.04 of the other runs' best (B: 0.755) but
    not of A's own best-F1 point (0.783): the rule takes that point, not the floor. (Until 2026-12-21
    the best F1 was taken over the runs' floored points, so A's floor won at 5 points of F1.)"""
    from ahcc_native.train.fit import _by_rule

    def pt(f1: float, precision: float, stages: int) -> dict:
        return {"f1": f1, "precision": precision, "meets_precision": precision >= 0.95, "stages": stages, "min_score": f1}

    a_best, b_best = pt(0.783, 0.86, 18), pt(0.755, 0.84, 14)
    a = dict(pt(0.733, 0.951, 18), best_f1=0.783, unfloored=a_best)
    b = dict(b_best, best_f1=0.755, unfloored=b_best)
    got = _by_rule([a, b], 0.04, lambda c: -c["stages"])
    assert not got["meets_precision"] and got["f1"] == 0.783 and got["stages"] == 18 and got["min_score"] == 0.783
    # within the cost of the best of all, the floor holds
    got = _by_rule([a, b], 0.06, lambda c: -c["stages"])
    assert got["meets_precision"] and got["f1"] == 0.733 and got["precision"] == 0.951
    # ties go to the tie key: fewer stages
    c = dict(pt(0.783, 0.86, 16), best_f1=0.783, unfloored=pt(0.783, 0.86, 16))
    assert _by_rule([a, c], 0.04, lambda c: -c["stages"])["stages"] == 16


def test_candidate_rule_is_judged_as_the_detector_applies_it() -> None:
    """The candidate rule's recall and windows are those of the capped bands the detector keeps: a
    frame full of ball colour keeps its most compact cells, so its ball still counts, and the choice
    never exceeds the window budget on average."""
    from ahcc_native.data.datasets import Item
    from ahcc_native.pipeline.candidates import candidate_bands
    from ahcc_native.pipeline.color import HsvProfile
    from ahcc_native.train.fit import FRAME_CAP, _Log, _ball_covered, _cand_mask, _choose_candidates, _masks
    from ahcc_native.train.fit import windows_estimate

    rng = np.random.default_rng(3)
    frames, items = [], []
    for k in range(6):
        img = np.zeros((160, 200, 3), np.uint8)
        img[:] = (40, 140, 40)  # field green
        if k % 2:  # a frame crowded with ball colour: a large white wall and white stripes
            img[:60, :] = 235
            img[70:74, :] = 235
        x, y = int(rng.integers(30, 170)), int(rng.integers(95, 140))
        cv2.circle(img, (x, y), 9, (235, 235, 235), -1)
        frames.append(img)
        items.append(Item(Path(f"f{k}.png"), np.array([[x - 9, y - 9, 19, 19]], np.int32), True))
    ball = HsvProfile("white", (0, 0, 200), (179, 40, 255))
    field = HsvProfile("green", (45, 80, 40), (85, 255, 255))
    params = dict(B.PARAM_DEFAULTS, min_radius=6, max_radius=20, scale_factor=1.2, min_neighbors=1)
    base = B.ModelBundle("t", Path("."), None, ball, field, B.CandidateRule(enlarge=2.0), ("hull", "hsv", "cascade"), params)
    budget = 1500.0
    rule, prof, use_hull, fig = _choose_candidates(frames, items, base, [ball], 24, budget, _Log(None))
    pick = fig["chosen"]
    assert pick["windows"] <= budget and rule.max_windows in (budget, FRAME_CAP * budget) and rule.rank == "compact"
    best = max(t["recall"] for t in fig["rules"] if t["windows"] <= budget)
    assert pick["recall"] >= best - 0.005
    # the figures are those of the bands the detector keeps, recomputed here frame by frame
    cov, win, share = 0, 0.0, 0.0
    for img, it in zip(frames, items):
        bm, gm, roi = _masks(img, base, prof)
        cm = _cand_mask(bm, gm, roi, rule.colour, rule.not_field, use_hull)
        bands = candidate_bands(cm, 12, 40, rule.density, 24, 1.2, rule.max_windows, "compact")
        cov += sum(_ball_covered(bands, b, 1.2) for b in it.boxes.tolist())
        win += windows_estimate(bands, 24, 1.2)
        share += float(np.mean(np.any([m > 0 for *_, m in bands], axis=0)))
    assert pick["recall"] == pytest.approx(cov / 6) and pick["windows"] == pytest.approx(win / 6, rel=1e-9)
    assert pick["searched_share"] == pytest.approx(share / 6, rel=1e-9)
    # the crowded frames cost more than the budget uncapped at every density, yet the capped rule keeps their balls
    assert all(t["uncapped_windows"] > budget for t in fig["rules"] if t["colour"] and not t["not_field"] and not t["hull"])
    assert pick["recall"] == 1.0


def test_candidate_recall_counts_every_set_alike() -> None:
    """With the items' sets named, a rule's recall is the mean of the sets' recalls (each in
    ``recall_by_set``), not the share of all balls: a set with few balls that a rule loses costs it
    as much as a large one."""
    from ahcc_native.data.datasets import Item
    from ahcc_native.pipeline.color import HsvProfile
    from ahcc_native.train.fit import _Log, _choose_candidates

    frames, items, sets = [], [], []
    for k in range(6):
        img = np.zeros((160, 200, 3), np.uint8)
        img[:] = (40, 140, 40)  # field green
        x, y = 40 + 20 * k, 100
        # set "a" (4 frames): a white ball; set "b" (2 frames): a ball of the field's own colour, which no rule keeps
        cv2.circle(img, (x, y), 9, (235, 235, 235) if k < 4 else (40, 140, 40), -1)
        frames.append(img)
        items.append(Item(Path(f"f{k}.png"), np.array([[x - 9, y - 9, 19, 19]], np.int32), True))
        sets.append("a" if k < 4 else "b")
    ball = HsvProfile("white", (0, 0, 200), (179, 40, 255))
    field = HsvProfile("green", (45, 80, 40), (85, 255, 255))
    params = dict(B.PARAM_DEFAULTS, min_radius=6, max_radius=20, scale_factor=1.2, min_neighbors=1)
    base = B.ModelBundle("t", Path("."), None, ball, field, B.CandidateRule(enlarge=2.0), ("hull", "hsv", "cascade"), params)
    _, _, _, by_set = _choose_candidates(frames, items, base, [ball], 24, 1e9, _Log(None), sets)
    assert _choose_candidates(frames, items, base, [ball], 24, 1e9, _Log(None), sets, threads=2)[3] == by_set
    _, _, _, pooled = _choose_candidates(frames, items, base, [ball], 24, 1e9, _Log(None))
    pick = by_set["chosen"]
    assert pick["recall_by_set"] == {"a": 1.0, "b": 0.0}
    assert pick["recall"] == pytest.approx(0.5) and pick["uncapped_recall"] == pytest.approx(0.5)
    assert all(t["recall"] == pytest.approx(np.mean(list(t["recall_by_set"].values()))) for t in by_set["rules"])
    assert pooled["chosen"]["recall"] == pytest.approx(4 / 6) and "recall_by_set" not in pooled["chosen"]


def test_the_operating_point_search_scores_what_the_detector_returns() -> None:
    """The search runs its detectors without the one-detection-per-ball rule and applies it itself in
    the learned score's order: on real frames (``msl`` at min_neighbors 1, the bundled robocup_msl and
    soccer_posneg samples), its figures at every max_balls equal those of the detector that carries
    that score and applies the rule itself; the score's own windows are those of a detector without a
    score. The rule matters on these frames: the unsuppressed runs hold more windows. (On these three
    frames the plain scores' order happens to give the same figures; the robocup_msl frames of the next
    test, which need shared/data, are ones where it does not.)"""
    from ahcc_native.data.datasets import Item, read_image
    from ahcc_native.train.fit import _by_plain_score, _operating, _run

    names = ["robocup_msl/20190606_r2_cam0_20190606_204236.jpg", "soccer_posneg/file0Ts34c.jpg", "soccer_posneg/1.jpg"]
    frames = [read_image(SAMPLES / n) for n in names]
    boxes = [np.array([[194, 470, 22, 33]]), np.zeros((0, 4), np.int64), np.zeros((0, 4), np.int64)]
    items = [Item(SAMPLES / n, bx) for n, bx in zip(names, boxes)]
    b = B.resolve_model("msl")
    b = b.with_(max_balls=0, min_score=-1e12, params=dict(b.params, min_neighbors=1))
    search = an.Detector(model=b.with_(scorer=None))
    search._one_per_ball = False
    runs = _run(search, frames)
    # the score is learned on the windows themselves (their features), each ball's best, not on mean boxes
    plain = _run(an.Detector(model=b.with_(scorer=None), box="best"), frames)
    exact = _run(an.Detector(model=b), frames)
    assert sum(len(r[0]) for r in runs) > sum(len(r[0]) for r in plain) >= 10
    assert b.scorer is not None
    w, bias = np.asarray(b.scorer.weights), b.scorer.bias
    assert b.params["box"] == "mean"  # counted at the balls' mean boxes, as the detector returns them
    for mb in (1, 2, 3):
        got = _operating(runs, items, w, bias, [mb], 0.95, box="mean")
        want = _operating(exact, items, None, 0.0, [mb], 0.95, box=None)
        for k in ("precision", "recall", "f1", "tp", "fp", "fn", "max_balls"):
            assert got[k] == want[k], (mb, k)
        assert got["min_score"] == pytest.approx(want["min_score"], rel=1e-12)
    for (b1, s1, f1), (b2, s2, f2) in zip(_by_plain_score(runs), plain):
        np.testing.assert_array_equal(b1, b2)
        np.testing.assert_array_equal(s1, s2)
        np.testing.assert_array_equal(f1, f2)


@needs_shared_data
def test_the_search_order_of_one_detection_per_ball_is_the_learned_one() -> None:
    """On robocup_msl frames where it matters (training split; ``msl`` at min_neighbors 1): suppressed
    in the plain scores' order, a frame keeps a window the learned score would have dropped (a 61-pixel
    window on a ball of 70x76 instead of the 87-pixel one the detector returns), so the search must
    suppress in the learned score's order itself; so it does, with the detector's result top for top."""
    from ahcc_native.data import datasets
    from ahcc_native.train.fit import _ball_boxes, _one_per_ball, _run

    root = SHARED_DATA / "robocup_msl"
    by_name = {it.path.name: it for it in datasets.load(root).items}
    its = [by_name[n] for n in ("20220716_r6_cam0_20220716_071223.jpg", "20220715_r7_cam0_20220715_171127.jpg")]
    frames = [datasets.read_image(it.path) for it in its]
    b = B.resolve_model("msl")
    b = b.with_(max_balls=0, min_score=-1e12, params=dict(b.params, min_neighbors=1))
    assert b.scorer is not None
    w, bias = np.asarray(b.scorer.weights), b.scorer.bias
    search = an.Detector(model=b.with_(scorer=None))
    search._one_per_ball = False
    plain = _run(an.Detector(model=b.with_(scorer=None)), frames)
    exact = _run(an.Detector(model=b), frames)
    differs = False
    for (bu, _, fu), (bp, _, fp), (be, _, _) in zip(_run(search, frames), plain, exact):
        learned = 1.0 / (1.0 + np.exp(-(fu @ w + bias)))
        order = np.argsort(-learned, kind="stable")
        keep = _one_per_ball(bu, order)
        assert b.params["box"] == "mean"  # the boxes too: the score-weighted means of the balls' windows
        np.testing.assert_array_equal(_ball_boxes(bu, learned, order, keep)[keep], be)
        assert not np.array_equal(bu[keep], be) or len(keep) == len(bu)
        lp = 1.0 / (1.0 + np.exp(-(fp @ w + bias)))
        differs = differs or bp[np.argsort(-lp, kind="stable")][:3].tolist() != be[:3].tolist()
    assert differs, "the frames must show the plain order's suppression going wrong"


def test_the_vectorised_same_ball_matrix_is_the_rule() -> None:
    """``fit._same_ball_matrix`` (the search's vectorised rule) agrees with ``same_ball`` on every pair
    of 300 random windows, sizes 1-60, with many exact ties of edges and centres."""
    from ahcc_native.pipeline.detector import same_ball
    from ahcc_native.train.fit import _same_ball_matrix

    rng = np.random.default_rng(5)
    bx = np.c_[rng.integers(0, 40, (300, 2)), rng.integers(1, 30, (300, 1)).repeat(2, 1) * rng.integers(1, 3, (300, 2))]
    m = _same_ball_matrix(bx)
    rows = bx.tolist()
    want = np.array([[same_ball(a, b) for b in rows] for a in rows])
    np.testing.assert_array_equal(m, want)
    assert 0.05 < want.mean() < 0.95
