"""Model bundles: reading, writing (atomically), resolving by name or path, and clear errors."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.pipeline import bundle as B
from ahcc_native.pipeline.colour_model import LUT_CELLS, ColourModel


def _bundle(tmp_path: Path, **changes: object) -> B.ModelBundle:
    base = B.resolve_model("proto")
    table = ColourModel(np.tile(np.arange(256, dtype=np.uint8), LUT_CELLS // 256), 200, "test")
    b = base.with_(name="t", candidates=B.CandidateRule(True, True, 0.2, 2.0, tiles=True), stages=("hsv", "cascade", "hough"),
                   params=dict(B.PARAM_DEFAULTS, min_neighbors=2, max_radius=40, grouping="greedy", box="mean"),
                   scorer=B.Scorer(tuple(float(i) for i in range(10)), -3.0), colour=table, max_balls=1, min_score=0.25,
                   record={"description": "a test", "data": {"sets": []}, "validation": {"f1": 0.5},
                           "trained_on": "trained_on.txt"})
    return b.with_(**changes)


def test_round_trip(tmp_path: Path) -> None:
    b = _bundle(tmp_path)
    out = B.write_bundle(tmp_path / "m", b, {"trained_on.txt": b"a.jpg " + b"0" * 40 + b"\n"})
    c = B.load_bundle(out)
    assert (c.name, c.stages, c.max_balls, c.min_score) == ("t", ("hsv", "cascade", "hough"), 1, 0.25)
    assert c.candidates == b.candidates and c.params == b.params and c.scorer == b.scorer
    (tmp_path / "old").mkdir()  # a bundle written before candidates.tiles existed: no tiles
    assert c.candidates.tiles and not B.load_bundle(_write(tmp_path / "old", lambda d: d["candidates"].pop("tiles"))).candidates.tiles
    assert c.colour is not None and c.colour.threshold == 200
    np.testing.assert_array_equal(c.colour.probabilities, b.colour.probabilities)  # type: ignore[union-attr]
    assert c.record["validation"] == {"f1": 0.5} and B.read_trained_on(c) == {"0" * 40: "a.jpg"}
    assert B.load_bundle(out / "model.json").name == "t"
    assert B.resolve_model(str(out)).name == "t"
    d = an.Detector(model=str(out))
    assert (d.min_neighbors, d.max_radius, d.max_balls, d.min_score, d.grouping) == (2, 40, 1, 0.25, "greedy")
    assert d.box == "mean"
    (tmp_path / "nobox").mkdir()  # a bundle written before pipeline.box existed: each ball its best window
    nobox = B.load_bundle(_write(tmp_path / "nobox", lambda d: d["pipeline"].pop("box")))
    assert nobox.params["box"] == "best" and an.Detector(model=nobox).box == "best"
    assert d.colour_model is not None and d.stages == ("hsv", "cascade", "hough")
    # explicit arguments override the bundle; a profile replaces its colour table
    d = an.Detector(model=str(out), min_neighbors=4, max_balls=0, profile="indoor", stages=("cascade",))
    assert (d.min_neighbors, d.max_balls, d.colour_model, d.stages) == (4, 0, None, ("cascade",))


def test_write_is_atomic(tmp_path: Path) -> None:
    b = _bundle(tmp_path)
    out = B.write_bundle(tmp_path / "m", b)
    before = sorted(p.name for p in out.iterdir())
    with pytest.raises(TypeError):
        B.write_bundle(tmp_path / "m", b, {"report.md": "not bytes"})  # type: ignore[dict-item]
    assert sorted(p.name for p in out.iterdir()) == before
    assert [p.name for p in tmp_path.iterdir()] == ["m"]  # no temporary folder left behind


def test_bundled_models_resolve_by_name() -> None:
    for m in an.models():
        b = B.resolve_model(m.name)
        assert b.name == m.name and b.cascade.is_file() and b.path == m.bundle
    assert B.resolve_model(None).name == an.pipeline.registry.DEFAULT_MODEL_NAME
    xml = B.resolve_model(str(an.model_path("proto")))
    assert xml.path is None and xml.params == B.PARAM_DEFAULTS


def test_unknown_model_lists_bundled_names(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"neither a bundled model \(.*proto.*\) nor an existing"):
        B.resolve_model("nope")
    with pytest.raises(TypeError, match="model must be"):
        B.resolve_model(3)  # type: ignore[arg-type]
    (tmp_path / "x.txt").write_text("hi")
    with pytest.raises(B.BundleError, match="expected a bundle folder"):
        B.resolve_model(str(tmp_path / "x.txt"))


def _write(tmp_path: Path, edit: object) -> Path:
    out = B.write_bundle(tmp_path / "m", _bundle(tmp_path), {"trained_on.txt": b""})
    doc = json.loads((out / "model.json").read_text())
    edit(doc)  # type: ignore[operator]
    (out / "model.json").write_text(json.dumps(doc))
    return out


@pytest.mark.parametrize("edit, match", [
    (lambda d: d.update(format="v0"), "format"),
    (lambda d: d.pop("name"), "name: missing"),
    (lambda d: d.update(cascade_stages=0), "cascade_stages"),
    (lambda d: d["profiles"].update(ball="lunar"), "profiles.ball: unknown profile"),
    (lambda d: d["profiles"].update(field={"lower": [1, 2]}), "profiles.field"),
    (lambda d: d["candidates"].update(density=2), "candidates.density"),
    (lambda d: d["candidates"].update(colour=False, not_field=False), "candidates"),
    (lambda d: d["candidates"].update(tiles="yes"), "candidates.tiles must be a bool"),
    (lambda d: d["pipeline"].update(stages=["hull"]), "pipeline.stages"),
    (lambda d: d["pipeline"].update(speed=3), "pipeline.speed: unknown parameter"),
    (lambda d: d["pipeline"].update(min_neighbors=1.5), "pipeline.min_neighbors"),
    (lambda d: d["pipeline"].update(grouping="mean"), "pipeline.grouping"),
    (lambda d: d["pipeline"].update(box="median"), "pipeline.box: expected one of best, mean"),
    (lambda d: d["pipeline"].update(min_radius=50, max_radius=40), "max_radius must be >= min_radius"),
    (lambda d: d["score"].update(weights=[1, 2]), "score"),
    (lambda d: d["colour_model"].update(threshold=0), "colour_model.threshold"),
    (lambda d: d.update(max_balls=-1), "max_balls"),
])
def test_malformed_bundle_names_file_and_key(tmp_path: Path, edit: object, match: str) -> None:
    out = _write(tmp_path, edit)
    with pytest.raises(B.BundleError, match=match) as e:
        B.load_bundle(out)
    assert str(out / "model.json") in str(e.value)


def test_missing_and_corrupt_files(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="model.json does not exist"):
        B.load_bundle(tmp_path)
    out = B.write_bundle(tmp_path / "m", _bundle(tmp_path), {"trained_on.txt": b""})
    (out / "model.json").write_text("{")
    with pytest.raises(B.BundleError, match="not valid JSON"):
        B.load_bundle(out)
    out = B.write_bundle(tmp_path / "m", _bundle(tmp_path), {"trained_on.txt": b""})
    (out / "colour.lut").write_bytes(b"\0" * 10)
    with pytest.raises(ValueError, match=r"colour.lut: expected 32768 bytes"):
        B.load_bundle(out)
    (out / "colour.lut").unlink()
    with pytest.raises(FileNotFoundError, match="colour model .*colour.lut does not exist"):
        B.load_bundle(out)
    out = B.write_bundle(tmp_path / "m", _bundle(tmp_path), {"trained_on.txt": b""})
    (out / "cascade.xml").unlink()
    with pytest.raises(FileNotFoundError, match="cascade file .*cascade.xml does not exist"):
        B.load_bundle(out)
    out = B.write_bundle(tmp_path / "m", _bundle(tmp_path), {"trained_on.txt": b""})
    (out / "cascade.xml").write_text("<opencv_storage><cascade>")
    with pytest.raises(an.CascadeError, match="cascade.xml"):
        an.Detector(model=str(out))
    shutil.rmtree(out)
