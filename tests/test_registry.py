"""The model registry: the bundled manifest, and clear errors for bad manifests and names."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import ahcc_native as an
from ahcc_native.pipeline import registry
from ahcc_native.pipeline.detector import DEFAULT_MODEL


def test_bundled_manifest() -> None:
    ms = an.models()
    names = [m.name for m in ms]
    assert {"orange", "msl", "white", "proto"} <= set(names) and len(set(names)) == len(names)
    proto = registry.model_info("proto")
    assert proto.status == "prototype" and proto.path.is_file()
    assert an.model_path("orange") == DEFAULT_MODEL.resolve()
    assert registry.model_info("white").profile == "white_ball" and registry.model_info("orange").profile == "orange_ball"  # learned by ahcc fit
    assert set(proto.licences) == {"orange_ball", "robocup_msl", "soccer_posneg"}
    assert "index % 5 == 4" in proto.split
    for m in ms:
        assert m.path.is_file(), f"model {m.name}: {m.path} missing"
        for fig in m.figures:  # every figure names its data, split, date and machine
            assert {"data", "split", "date", "machine"} <= set(fig), fig
    an.CascadeClassifier(str(an.model_path("proto")))  # loads


def test_unknown_and_bad_names() -> None:
    with pytest.raises(ValueError, match=r"model 'nope' is unknown; bundled models: .*proto"):
        an.model_path("nope")
    with pytest.raises(TypeError, match="name must be a str"):
        an.model_path(3)  # type: ignore[arg-type]


def _manifest(tmp_path: Path, doc: object) -> Path:
    p = tmp_path / "models.json"
    p.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return p


def test_bad_manifests(tmp_path: Path) -> None:
    import shutil

    shutil.copytree(registry.model_info("proto").bundle, tmp_path / "a")
    entry = {"name": "a", "bundle": "a", "status": "prototype", "training_data": [], "licences": {}, "split": "s",
             "figures": []}
    with pytest.raises(ValueError, match="not valid JSON"):
        registry.models(_manifest(tmp_path, "{"))
    with pytest.raises(ValueError, match="expected an object with a 'models' list"):
        registry.models(_manifest(tmp_path, {"x": 1}))
    with pytest.raises(ValueError, match=r"models\[0\] lacks licences, split"):
        registry.models(_manifest(tmp_path, {"models": [{k: v for k, v in entry.items() if k not in ("licences", "split")}]}))
    with pytest.raises(ValueError, match=r"models\[1\]: name must be a unique"):
        registry.models(_manifest(tmp_path, {"models": [entry, entry]}))
    with pytest.raises(FileNotFoundError, match="does not exist"):
        registry.models(tmp_path / "absent.json")
    m = _manifest(tmp_path, {"models": [entry]})
    assert registry.models(m)[0].path == (tmp_path / "a" / "cascade.xml").resolve()
    assert registry.model_bundle("a", m).name == "a"
    (tmp_path / "a" / "cascade.xml").unlink()
    m.write_text(json.dumps({"models": [entry], "touched": 1}))  # a new manifest: not the cached one
    with pytest.raises(FileNotFoundError, match=r"cascade file .*a/cascade\.xml does not exist"):
        registry.model_path("a", m)


def test_cli_models(capsys: pytest.CaptureFixture[str]) -> None:
    from ahcc_native.cli.main import main

    assert main(["models", "-v"]) == 0
    out = capsys.readouterr().out
    assert "proto: " in out and "(prototype" in out and "robocup_msl" in out


def test_white_takes_the_bright_neutral_whites() -> None:
    """The bundled ``white``'s colour table holds the neutral whites S <= 20, V >= 150 besides what it
    learned (scripts/make_models.py, WHITE_NEUTRAL): grey-white ball panels, which the learned table
    leaves to lines and robots, reach the cascade. A saturated green stays out."""
    from ahcc_native.pipeline.bundle import resolve_model

    colour = resolve_model("white").colour
    assert colour is not None and "neutral_white" in colour.name
    greys = np.array([[[v, v, v] for v in (160, 190, 220, 250)] + [[200, 205, 210], [40, 160, 40]]], np.uint8)
    assert (colour.mask(greys) > 0).tolist() == [[True] * 5 + [False]]
