"""The bundled ball models: ``models()`` lists them, ``model_bundle(name)`` loads one.

Each bundled model is a model bundle (``ahcc_native.pipeline.bundle``) in ``models/<folder>/``. The index
``models/models.json`` is ``{"default": name, "models": [entry, ...]}``, each entry with

``name``           the registry name (``"orange"``, ``"msl"``, ``"white"``, ``"proto"``);
``bundle``         the bundle's folder, relative to ``models/``;
``status``         ``"prototype"`` or ``"release"`` (a prototype is not fit for a robot);
``training_data``  the sets and what was taken from each;
``licences``       the licence of each set (the model is derived from them);
``split``          which part of each set was held out from training and tuning;
``figures``        figures measured on the held-out parts, each naming its data, split, date and machine;
``description``    one paragraph.

``models.json``'s ``default`` is what ``detect(frame)`` and ``Detector()`` run.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Dict, List, Tuple

__all__ = ["MODELS_DIR", "MANIFEST", "DEFAULT_MODEL_NAME", "ModelInfo", "models", "model_info", "model_path",
           "model_bundle"]

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
MANIFEST = MODELS_DIR / "models.json"
_REQUIRED = ("name", "bundle", "status", "training_data", "licences", "split", "figures")


@dataclass(frozen=True)
class ModelInfo:
    """One index entry (see the module docstring): ``bundle`` is the bundle's folder, ``path`` its
    cascade XML file and ``profile`` the name of its ball-colour profile."""

    name: str
    bundle: Path
    path: Path
    profile: str
    status: str
    training_data: Any
    licences: Any
    split: str
    figures: Any
    description: str = ""
    extra: Dict[str, Any] = field(default_factory=dict)


def _read_doc(manifest: Path) -> Dict[str, Any]:
    try:
        doc = json.loads(manifest.read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"model manifest {manifest} does not exist") from None
    except json.JSONDecodeError as err:
        raise ValueError(f"model manifest {manifest}: not valid JSON ({err})") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("models"), list):
        raise ValueError(f"model manifest {manifest}: expected an object with a 'models' list")
    return doc


@lru_cache(maxsize=8)
def _read_cached(manifest: Path, stamp: Tuple[int, int]) -> Tuple[ModelInfo, ...]:
    from .bundle import load_bundle

    doc = _read_doc(manifest)
    out: List[ModelInfo] = []
    seen = set()
    for k, entry in enumerate(doc["models"]):
        e: Any = entry
        where = f"model manifest {manifest}: models[{k}]"
        if not isinstance(e, dict):
            raise ValueError(f"{where} must be an object")
        missing = [f for f in _REQUIRED if f not in e]
        if missing:
            raise ValueError(f"{where} lacks {', '.join(missing)}")
        name = e["name"]
        if not isinstance(name, str) or not name or name in seen:
            raise ValueError(f"{where}: name must be a unique non-empty string, got {name!r}")
        seen.add(name)
        folder = (manifest.parent / str(e["bundle"])).resolve()
        b = load_bundle(folder)
        prof = b.ball if isinstance(b.ball, str) else b.ball.name
        extra = {key: v for key, v in e.items() if key not in _REQUIRED and key != "description"}
        out.append(ModelInfo(name, folder, b.cascade, prof, str(e["status"]), e["training_data"], e["licences"],
                             str(e["split"]), e["figures"], str(e.get("description", "")), extra))
    return tuple(out)


def _read(manifest: Path) -> List[ModelInfo]:
    try:
        st = manifest.stat()
    except FileNotFoundError:
        raise FileNotFoundError(f"model manifest {manifest} does not exist") from None
    return list(_read_cached(manifest.resolve(), (st.st_mtime_ns, st.st_size)))


def _default_name() -> str:
    name = _read_doc(MANIFEST).get("default")
    if not isinstance(name, str):
        raise ValueError(f"model manifest {MANIFEST}: 'default' must name a model")
    return name


#: The bundled model that ``detect(frame)`` and ``Detector()`` run.
DEFAULT_MODEL_NAME = _default_name()


def models(manifest: Path = MANIFEST) -> List[ModelInfo]:
    """The bundled models, in manifest order."""
    return _read(Path(manifest))


def model_info(name: str, manifest: Path = MANIFEST) -> ModelInfo:
    """The manifest entry of ``name``.

    Raises:
        TypeError: ``name`` is not a str.
        ValueError: no such model (the message lists the known names).
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a str, got {type(name).__name__}")
    known = _read(Path(manifest))
    for m in known:
        if m.name == name:
            return m
    raise ValueError(f"model {name!r} is unknown; bundled models: {', '.join(m.name for m in known) or 'none'}")


def model_path(name: str, manifest: Path = MANIFEST) -> Path:
    """The cascade XML of the bundled model ``name``.

    Raises:
        ValueError: unknown name. FileNotFoundError: the bundle names a file that is missing.
    """
    m = model_info(name, manifest)
    if not m.path.is_file():
        raise FileNotFoundError(f"model {name!r}: file {m.path} (from {manifest}) does not exist")
    return m.path


def model_bundle(name: str, manifest: Path = MANIFEST) -> Any:
    """The bundled model ``name`` as a ``bundle.ModelBundle`` (its name set to the registry's)."""
    from .bundle import load_bundle

    return load_bundle(model_info(name, manifest).bundle).with_(name=name)
