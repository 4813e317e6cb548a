"""The bundled ball models: ``models()`` lists them, ``model_path(name)`` gives a model's XML file.

The manifest is ``models/models.json``: ``{"models": [entry, ...]}``, each entry with

``name``           the registry name (``"proto"``; ``"orange"`` and ``"white"`` to come);
``file``           the cascade XML, relative to ``models/``;
``profile``        the ball-colour profile to run it with (a ``PROFILES`` name or ``"auto"``);
``status``         ``"prototype"`` or ``"release"`` (a prototype is not fit for a robot);
``training_data``  the sets and what was taken from each;
``licences``       the licence of each set (the model is derived from them);
``split``          which part of each set was held out from training and tuning;
``figures``        measured figures, each naming its data, split, date and machine;
``description``    one paragraph.

``pipeline.DEFAULT_MODEL`` decides what ``detect(frame)`` runs; this registry only describes.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List

__all__ = ["MODELS_DIR", "MANIFEST", "ModelInfo", "models", "model_info", "model_path"]

MODELS_DIR = Path(__file__).resolve().parent / "models"
MANIFEST = MODELS_DIR / "models.json"
_REQUIRED = ("name", "file", "profile", "status", "training_data", "licences", "split", "figures")


@dataclass(frozen=True)
class ModelInfo:
    """One manifest entry (see the module docstring); ``path`` is the XML file's absolute path."""

    name: str
    path: Path
    profile: str
    status: str
    training_data: Any
    licences: Any
    split: str
    figures: Any
    description: str = ""
    extra: Dict[str, Any] = field(default_factory=dict)


def _read(manifest: Path) -> List[ModelInfo]:
    try:
        doc = json.loads(manifest.read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"model manifest {manifest} does not exist") from None
    except json.JSONDecodeError as err:
        raise ValueError(f"model manifest {manifest}: not valid JSON ({err})") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("models"), list):
        raise ValueError(f"model manifest {manifest}: expected an object with a 'models' list")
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
        extra = {key: v for key, v in e.items() if key not in _REQUIRED and key != "description"}
        out.append(ModelInfo(name, (manifest.parent / str(e["file"])).resolve(), str(e["profile"]), str(e["status"]),
                             e["training_data"], e["licences"], str(e["split"]), e["figures"],
                             str(e.get("description", "")), extra))
    return out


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
        ValueError: unknown name. FileNotFoundError: the manifest names a file that is missing.
    """
    m = model_info(name, manifest)
    if not m.path.is_file():
        raise FileNotFoundError(f"model {name!r}: file {m.path} (from {manifest}) does not exist")
    return m.path
