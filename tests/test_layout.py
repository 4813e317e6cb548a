"""The package's layers (DESIGN.md, *Layout*): every import points down, and the reference is independent.

Layers, bottom to top: ``_internal`` (and the compiled ``_core``), ``engine``, ``pipeline``, ``data``,
``evaluate``, ``train`` (``fit`` scores operating points with ``evaluate``), ``stream``, ``cli``.
``reference/`` may use the argument checks, the data types and ``Detector``'s argument handling, but
never a native kernel: it imports neither ``_core`` nor cv2 (``reference/field_mask.py`` excepted: its
hull fill is OpenCV's by name, as in the native code), and it runs with every ``_core`` function broken.
The compiled ``_core`` has one submodule per native layer (``engine``, ``pipeline``, ``train``); a layer
calls only its own and those below it, and the stubs in ``_core/*.pyi`` list exactly what each one has.
"""

from __future__ import annotations

import ast
from pathlib import Path
from typing import Dict, List, Set, Tuple

import cv2
import numpy as np
import pytest

import ahcc_native as an

PKG = Path(an.__file__).resolve().parent
SOURCE_PKG = Path(__file__).resolve().parents[1] / "python" / "ahcc_native"

# What each layer may import (besides itself).
BELOW: Dict[str, Set[str]] = {
    "_internal": set(),
    "engine": {"_internal", "_core"},
    "pipeline": {"_internal", "_core", "engine"},
    "data": {"_internal", "_core", "engine", "pipeline"},
    "evaluate": {"_internal", "_core", "engine", "pipeline", "data"},
    "train": {"_internal", "_core", "engine", "pipeline", "data", "evaluate"},
    "stream": {"_internal", "_core", "engine", "pipeline", "data"},
    "cli": {"_internal", "_core", "engine", "pipeline", "data", "evaluate", "train", "stream"},
    "reference": {"_internal", "engine", "pipeline"},
}


def _imports(path: Path, module: str) -> List[Tuple[int, str]]:
    """(line, absolute ahcc_native module) for every import in ``path`` (module ``module``)."""
    tree = ast.parse(path.read_text(), str(path))
    is_pkg = path.name == "__init__.py"
    base = module.split(".") if is_pkg else module.split(".")[:-1]
    out: List[Tuple[int, str]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names if a.name.startswith("ahcc_native")]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = base[: len(base) - (node.level - 1)] + ([node.module] if node.module else [])
                target = ".".join(parts)
            else:
                target = node.module or ""
            if not target.startswith("ahcc_native"):
                continue
            if target == "ahcc_native":  # from . import x: each name is a module of the package
                out += [(node.lineno, f"ahcc_native.{a.name}") for a in node.names]
            else:
                out.append((node.lineno, target))
    return out


def _modules() -> List[Tuple[Path, str]]:
    root = SOURCE_PKG if SOURCE_PKG.is_dir() else PKG
    out = []
    for p in sorted(root.rglob("*.py")):
        rel = p.relative_to(root).with_suffix("")
        parts = ["ahcc_native", *rel.parts]
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out.append((p, ".".join(parts)))
    return out


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def test_every_layer_has_its_folder() -> None:
    layers = {_layer(m) for p, m in _modules() if p.name == "__init__.py" and m.count(".") == 1}
    assert set(BELOW) <= layers | {"_core"}, sorted(set(BELOW) - layers)
    flat = sorted(p.name for p, m in _modules() if m.count(".") == 1 and p.name != "__init__.py")
    assert flat == ["__main__.py"], f"modules outside the layers: {flat}"


def test_imports_point_down_the_layers() -> None:
    bad = []
    for path, module in _modules():
        own = _layer(module)
        if own not in BELOW:  # the top-level package and __main__ re-export the public API
            continue
        for line, target in _imports(path, module):
            t = _layer(target)
            if t and t != own and t not in BELOW[own]:
                bad.append(f"{path.name}:{line} ({module}) imports {target}")
    assert not bad, "\n".join(bad)


def test_the_checker_sees_an_upward_import(tmp_path: Path) -> None:
    """The check above can fail: an engine module importing the pipeline is reported."""
    p = tmp_path / "cascade.py"
    p.write_text("from ..pipeline.detector import Detector\nfrom .. import _core\n")
    found = [t for _, t in _imports(p, "ahcc_native.engine.cascade")]
    assert found == ["ahcc_native.pipeline.detector", "ahcc_native._core"]
    assert _layer(found[0]) not in BELOW["engine"] and _layer(found[1]) in BELOW["engine"]


NATIVE_LAYERS = ("engine", "pipeline", "train", "stream")


def _core_uses(path: Path) -> List[Tuple[int, str]]:
    """(line, submodule) for every ``_core.<submodule>`` attribute in ``path``."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "_core":
            out.append((node.lineno, node.attr))
        elif isinstance(node, ast.ImportFrom) and (node.module or "").endswith("_core"):
            out += [(node.lineno, a.name) for a in node.names]
    return out


def test_native_calls_point_down_the_layers() -> None:
    """``_core.pipeline`` is called from the pipeline and above, never from the engine; ``_core.train``
    only from train (and the layers above it)."""
    bad, seen = [], set()
    for path, module in _modules():
        own = _layer(module)
        for line, sub in _core_uses(path):
            seen.add(sub)
            if own in BELOW and sub in NATIVE_LAYERS and sub != own and sub not in BELOW[own]:
                bad.append(f"{path.name}:{line} ({module}) calls _core.{sub}")
    assert not bad, "\n".join(bad)
    assert set(NATIVE_LAYERS) <= seen, "the check saw no call of some native layer: is it reading the sources?"


def test_the_native_call_checker_sees_an_upward_call(tmp_path: Path) -> None:
    p = tmp_path / "cascade.py"
    p.write_text("from .. import _core\nx = _core.pipeline.hsv_mask\nfrom .._core import train\n")
    assert sorted(_core_uses(p)) == [(2, "pipeline"), (3, "train")]
    assert all(sub not in BELOW["engine"] and sub != "engine" for _, sub in _core_uses(p))


def _stub_names(path: Path) -> Set[str]:
    tree = ast.parse(path.read_text(), str(path))
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.ImportFrom) and node.level == 1 and node.module is None:
            names |= {a.asname or a.name for a in node.names}
    return {n for n in names if not n.startswith("_")}


def test_stubs_list_exactly_the_compiled_names() -> None:
    """``_core/__init__.pyi`` and one stub per submodule: each names every public function and class the
    compiled module has, and nothing it lacks (so mypy checks every call against a real signature)."""
    from ahcc_native import _core

    stubs = PKG / "_core"
    if not stubs.is_dir():
        stubs = SOURCE_PKG / "_core"
    compiled = {n for n in dir(_core) if not n.startswith("_")}
    assert _stub_names(stubs / "__init__.pyi") == compiled
    assert set(NATIVE_LAYERS) <= compiled
    for sub in NATIVE_LAYERS:
        mod = getattr(_core, sub)
        assert _stub_names(stubs / f"{sub}.pyi") == {n for n in dir(mod) if not n.startswith("_")}, sub


def test_reference_imports_no_native_kernel() -> None:
    bad = []
    for path, module in _modules():
        if _layer(module) != "reference":
            continue
        for line, target in _imports(path, module):
            if target.startswith("ahcc_native._core"):
                bad.append(f"{path.name}:{line} imports {target}")
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = [a.name for a in node.names] if isinstance(node, (ast.Import, ast.ImportFrom)) else []
            mod = node.module if isinstance(node, ast.ImportFrom) else None
            if ("cv2" in names or mod == "cv2") and path.name != "field_mask.py":
                bad.append(f"{path.name}:{node.lineno} imports cv2")
    assert not bad, "\n".join(bad)


def test_reference_pipeline_runs_with_every_native_kernel_broken(monkeypatch: pytest.MonkeyPatch) -> None:
    """Nothing native runs under the reference Detector: with every ``_core`` function replaced by one that
    raises, it still gives the native pipeline's detections (computed before the break)."""
    from ahcc_native import _core
    from ahcc_native import reference as ref
    from support import SAMPLES

    img = cv2.imread(str(SAMPLES / "orange_ball" / "68.jpg"))
    img = np.ascontiguousarray(cv2.resize(img, (160, 120), interpolation=cv2.INTER_AREA))
    kw = dict(model="orange", min_neighbors=1)
    want = an.Detector(**kw).detect(img)
    assert want, "the frame must give the native pipeline a ball, or the comparison below says little"

    def broken(*args: object, **kwargs: object) -> None:
        raise AssertionError("a native kernel ran under the reference pipeline")

    for mod in [_core] + [getattr(_core, sub) for sub in NATIVE_LAYERS]:
        for name in dir(mod):
            fn = getattr(mod, name)
            if not name.startswith("__") and callable(fn) and not isinstance(fn, type):
                monkeypatch.setattr(mod, name, broken)
    with pytest.raises(AssertionError, match="native kernel ran"):
        an.Detector(**kw).detect(img)
    assert ref.Detector(**kw).detect(img) == want
