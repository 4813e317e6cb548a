"""Training positives: OpenCV ``.vec`` files and crops of labelled objects with the paper's augmentation.

``.vec`` layout (opencv_createsamples): a 12-byte header ``int32 count, int32 w*h, int16 0, int16 0``,
then per sample one zero byte and ``w*h`` int16 pixels, row-major, little-endian. The width and height
are not stored, so a reader is told the window (or takes the square one when ``w*h`` is a square).

Crops (``make_samples``): every box of the dataset (``datasets.load``: an OpenCV info file, YOLO
folders, VOC XML or mask images) is grown to the window's aspect ratio around its centre and resized
to the window (area interpolation when shrinking, then one bilinear affine warp). The first copy of
each box is the plain crop (``keep_original``); further copies, up to ``count`` samples cycling over
the boxes, are augmented as the paper describes, each draw from one seeded ``numpy`` generator in
sample order, so the same seed gives the same samples:

* rotation uniform in [-20, 20] degrees about the box centre;
* scale uniform in [0.8, 1.2] (the object's size in the window);
* horizontal flip with probability 0.5;
* contrast factor uniform in [0.85, 1.15] about the crop's mean, then brightness factor in [0.85, 1.15];
* Gaussian noise of sigma 5 grey levels; rounded and clipped to 0..255.

Pixels outside the image are mirrored (``BORDER_REFLECT_101``). With ``border`` > 0 the samples are
made as ``Detector(border=...)`` scans: each image gets ``border`` black pixels around it first, and a
box cut by the image's edge becomes the square window that best covers the ball there
(:func:`whole_ball`), reaching up to ``border`` pixels past the edge.
"""

from __future__ import annotations

import math
import os
import struct
import sys
import tempfile
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

__all__ = ["read_vec", "write_vec", "vec_count", "make_samples", "crop_sample", "Augment", "write_atomic", "whole_ball",
           "is_cut"]

#: A box is cut by the frame's edge when it touches the edge (within this many pixels) and its longer
#: side is more than ``CUT_RATIO`` times its shorter one.
CUT_SLACK = 1
CUT_RATIO = 1.15

PathLike = Union[str, "os.PathLike[str]"]

_HEADER = struct.Struct("<iihh")


def write_atomic(path: PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=str(p.parent))
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; keep the usual file mode
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, p)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _header(path: Path) -> Tuple[int, int]:
    if not path.is_file():
        raise FileNotFoundError(f".vec file {path} does not exist")
    with open(path, "rb") as f:
        head = f.read(_HEADER.size)
    if len(head) < _HEADER.size:
        raise ValueError(f"{path}: not a .vec file (shorter than its 12-byte header)")
    count, size, _, _ = _HEADER.unpack(head)
    if count < 0 or size <= 0:
        raise ValueError(f"{path}: not a .vec file (header count {count}, sample size {size})")
    return count, size


def vec_count(path: PathLike, window: Optional[Tuple[int, int]] = None) -> int:
    """The number of samples a ``.vec`` header announces (checked against ``window`` when given)."""
    p = Path(path)
    count, size = _header(p)
    if window is not None:
        _check_window(p, size, window)
    return count


def _check_window(path: Path, size: int, window: Tuple[int, int]) -> None:
    w, h = window
    if size != w * h:
        side = math.isqrt(size)
        hint = f" (e.g. --width {side} --height {side})" if side * side == size else ""
        raise ValueError(
            f"{path}: its header says {size} pixels per sample, but the window {w}x{h} has {w * h}: "
            f"pass the window the samples were made for{hint}, or recreate the .vec with --width {w} --height {h}")


def read_vec(path: PathLike, window: Optional[Tuple[int, int]] = None) -> np.ndarray:
    """The samples of a ``.vec`` file as uint8 (N, H, W) (values clipped to 0..255).

    Args:
        window: (width, height) of the samples; required unless the sample size is a square.

    Raises:
        FileNotFoundError: no such file.
        ValueError: not a .vec file, truncated, or its sample size disagrees with ``window``.
    """
    p = Path(path)
    count, size = _header(p)
    if window is None:
        side = math.isqrt(size)
        if side * side != size:
            raise ValueError(f"{p}: samples of {size} pixels are not square: pass window=(width, height)")
        window = (side, side)
    _check_window(p, size, window)
    w, h = window
    rec = 1 + 2 * size
    data = p.read_bytes()[_HEADER.size:]
    if len(data) < count * rec:
        raise ValueError(f"{p}: truncated: the header announces {count} samples of {rec} bytes, the file holds {len(data) // rec}")
    raw = np.frombuffer(data, np.uint8, count * rec).reshape(count, rec)
    px = raw[:, 1:].copy().view("<i2").reshape(count, h, w)
    out: np.ndarray = np.clip(px, 0, 255).astype(np.uint8)
    return out


def write_vec(path: PathLike, samples: np.ndarray) -> None:
    """Write uint8 (N, H, W) samples as a ``.vec`` file (atomically)."""
    s = np.asarray(samples)
    if s.dtype != np.uint8:
        raise TypeError(f"samples must have dtype uint8, got {s.dtype}")
    if s.ndim != 3 or s.shape[1] < 1 or s.shape[2] < 1:
        raise ValueError(f"samples must have shape (N, H, W), got {s.shape}")
    n, h, w = s.shape
    rec = np.zeros((n, 1 + 2 * h * w), np.uint8)
    rec[:, 1:] = s.reshape(n, -1).astype("<i2").view(np.uint8).reshape(n, -1)
    write_atomic(path, _HEADER.pack(n, w * h, 0, 0) + rec.tobytes())


class Augment:
    """The paper's augmentation ranges (see the module docstring); ``Augment.none()`` for plain crops."""

    def __init__(self, rotation: float = 20.0, scale: Tuple[float, float] = (0.8, 1.2), flip: float = 0.5,
                 brightness: float = 0.15, contrast: float = 0.15, noise: float = 5.0) -> None:
        self.rotation, self.scale, self.flip = rotation, scale, flip
        self.brightness, self.contrast, self.noise = brightness, contrast, noise

    @staticmethod
    def none() -> "Augment":
        return Augment(0.0, (1.0, 1.0), 0.0, 0.0, 0.0, 0.0)


def crop_sample(grey: np.ndarray, box: Union[Sequence[int], np.ndarray], window: Tuple[int, int], angle: float = 0.0, scale: float = 1.0,
                flip: bool = False) -> np.ndarray:
    """The box grown to the window's aspect ratio, rotated by ``angle`` degrees about its centre, the
    object scaled by ``scale`` in the window, optionally mirrored: uint8 (H, W)."""
    import cv2

    W, H = window
    x, y, w, h = (float(v) for v in box)
    cx, cy = x + w / 2.0, y + h / 2.0
    side_w = max(w, h * W / H)  # source pixels that map onto the window's width
    k = W * scale / side_w  # window pixels per source pixel
    src = grey
    if k < 1.0:
        # shrink a patch around the box first (area interpolation), so the warp does not alias
        r = int(math.ceil(max(side_w, side_w * H / W) / scale * 0.75)) + 2
        x0, y0 = int(math.floor(cx)) - r, int(math.floor(cy)) - r
        patch = cv2.copyMakeBorder(grey, r, r, r, r, cv2.BORDER_REFLECT_101)[y0 + r:y0 + 3 * r, x0 + r:x0 + 3 * r]
        size = max(1, int(round(2 * r * k)))
        src = cv2.resize(patch, (size, size), interpolation=cv2.INTER_AREA)
        f = size / (2.0 * r)
        cx, cy, k = (cx - x0) * f, (cy - y0) * f, k / f
    M = cv2.getRotationMatrix2D((cx, cy), angle, k)
    M[0, 2] += W / 2.0 - cx
    M[1, 2] += H / 2.0 - cy
    out = cv2.warpAffine(src, M, (W, H), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT_101)
    res: np.ndarray = np.ascontiguousarray(out[:, ::-1]) if flip else out
    return res


def is_cut(box: Union[Sequence[int], np.ndarray], width: int, height: int) -> bool:
    """Whether a box (x, y, w, h) is a ball cut by the edge of a ``width`` x ``height`` frame: it touches
    the edge across its shorter side, and that side is clearly the shorter."""
    x, y, w, h = (int(v) for v in box)
    if max(w, h) <= CUT_RATIO * max(min(w, h), 1):
        return False
    if w < h:
        return (x <= CUT_SLACK) != (x + w >= width - CUT_SLACK)
    return (y <= CUT_SLACK) != (y + h >= height - CUT_SLACK)


def whole_ball(box: Union[Sequence[int], np.ndarray], width: int, height: int,
               reach: Optional[int] = None) -> Tuple[int, int, int, int]:
    """For a box cut by the frame's edge (:func:`is_cut`), the square of the ball's diameter (its longer
    side) on the far side of the cut, reaching at most ``reach`` pixels past the edge (None: no limit;
    the square then shrinks to ``visible + reach``, centred on the box along the edge). Other boxes
    are returned as they are."""
    x, y, w, h = (int(v) for v in box)
    if not is_cut((x, y, w, h), width, height):
        return x, y, w, h
    d = max(w, h)
    if w < h:  # cut at the left or the right edge
        s = d if reach is None else min(d, w + int(reach))
        y0 = y + (h - s) // 2
        return (x + w - s if x <= CUT_SLACK else x), y0, s, s
    s = d if reach is None else min(d, h + int(reach))
    x0 = x + (w - s) // 2
    return x0, (y + h - s if y <= CUT_SLACK else y), s, s


def _photometric(c: np.ndarray, rng: np.random.Generator, a: Augment) -> np.ndarray:
    v = c.astype(np.float64)
    ct = 1.0 + rng.uniform(-a.contrast, a.contrast)
    br = 1.0 + rng.uniform(-a.brightness, a.brightness)
    m = v.mean()
    v = ((v - m) * ct + m) * br
    if a.noise > 0:
        v = v + rng.normal(0.0, a.noise, v.shape)
    out: np.ndarray = np.clip(np.rint(v), 0, 255).astype(np.uint8)
    return out


def make_samples(source: Any, window: Tuple[int, int] = (24, 24), count: Optional[int] = None, seed: int = 0,
                 augment: Optional[Augment] = None, keep_original: bool = True, part: str = "all",
                 min_size: int = 8, on_error: str = "raise", log: Optional[Any] = None, border: int = 0) -> np.ndarray:
    """Positives (uint8 (N, H, W)) from a dataset path (``datasets.load``) or a list of ``datasets.Item``.

    Args:
        count: samples to make (default: one per box); boxes are cycled, copies after the first
            augmented.
        augment: the ranges (default the paper's); ``Augment.none()`` makes every copy a plain crop.
        part: ``"train"``, ``"test"`` or ``"all"`` items of the set (the project's held-out rule).
        min_size: boxes whose longer side is below this (pixels) are skipped.
        on_error: ``"raise"`` (default): an image that is missing, truncated or undecodable is fatal;
            ``"skip"``: its boxes are left out and it is reported (``skipped <file>: <reason>`` on
            ``log``, default stderr). Skipping reads each image once more up front.
        border: black pixels around each image, as ``Detector(border=...)`` scans (module docstring).

    Raises:
        FileNotFoundError / ValueError: as ``datasets.load``; an image that cannot be read names the
            file (and the line, for info files); no usable box.
    """
    W, H = window
    if W < 3 or H < 3:
        raise ValueError(f"window must be at least 3x3, got {window}")
    if isinstance(border, bool) or not isinstance(border, (int, np.integer)) or border < 0:
        raise ValueError(f"border must be an int >= 0, got {border!r}")
    P = int(border)
    items, lines = _items(source, part)
    a = Augment() if augment is None else augment
    boxes: List[Tuple[int, np.ndarray]] = []
    for k, it in enumerate(items):
        for b in it.boxes:
            if max(int(b[2]), int(b[3])) >= min_size:
                boxes.append((k, b))
    if on_error not in ("raise", "skip"):
        raise ValueError(f"on_error must be 'raise' or 'skip', got {on_error!r}")
    if on_error == "skip":
        bad = set()
        for k in sorted({k for k, _ in boxes}):
            try:
                _read_grey(items[k].path, lines[k] if lines else None)
            except (FileNotFoundError, ValueError) as e:
                print(f"skipped {e}" if lines else f"skipped {items[k].path}: {e}", file=log if log is not None else sys.stderr,
                      flush=True)
                bad.add(k)
        boxes = [(k, b) for k, b in boxes if k not in bad]
    if not boxes:
        raise ValueError(f"{_name(source)}: no box with a side of at least {min_size} pixels to crop")
    n = len(boxes) if count is None else int(count)
    if n < 1:
        raise ValueError(f"count must be >= 1, got {count}")
    rng = np.random.default_rng(seed)
    greys: Dict[int, np.ndarray] = {}
    out = np.empty((n, H, W), np.uint8)
    for j in range(n):
        k, b = boxes[j % len(boxes)]
        if k not in greys:
            greys.clear()  # items come in order: keep one image in memory
            g0 = _read_grey(items[k].path, lines[k] if lines else None)
            if P:
                g0 = np.pad(g0, P)
            greys[k] = g0
        g = greys[k]
        if P:
            bx, by, bw, bh = whole_ball(b, g.shape[1] - 2 * P, g.shape[0] - 2 * P, reach=P)
            b = np.asarray([bx + P, by + P, bw, bh])
        if keep_original and j < len(boxes):
            out[j] = crop_sample(g, b, window)
            continue
        angle = rng.uniform(-a.rotation, a.rotation)
        s = rng.uniform(a.scale[0], a.scale[1])
        flip = bool(rng.random() < a.flip)
        out[j] = _photometric(crop_sample(g, b, window, angle, s, flip), rng, a)
    return out


def _name(source: Any) -> str:
    return str(source) if isinstance(source, (str, Path)) else "items"


def _items(source: Any, part: str) -> Tuple[List[Any], Optional[List[str]]]:
    """(items, "file:line" of each item for info/bg files, else None)."""
    from ..data import datasets

    if isinstance(source, (str, Path)):
        ds = datasets.load(source)
        items = list(ds.items)
        lines = None
        if ds.kind in ("info", "bg"):
            lines = [f"{Path(source)}:{n}" for n, _ in datasets._data_lines(Path(source))]
        if part != "all":
            keep = {id(it) for it in datasets.split(items, part)}
            sel = [i for i, it in enumerate(items) if id(it) in keep]
            return [items[i] for i in sel], ([lines[i] for i in sel] if lines else None)
        return items, lines
    items = list(source)
    return (datasets.split(items, part) if part != "all" else items), None


def _read_grey(path: Path, where: Optional[str]) -> np.ndarray:
    from ..data import datasets

    try:
        return datasets.read_image(path, grey=True)
    except (FileNotFoundError, ValueError) as e:
        if where is None:
            raise
        raise type(e)(f"{where}: {e}") from None
