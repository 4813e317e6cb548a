"""Readers for labelled ball images, in one module: ``load(path)`` detects the layout.

Layouts (``Dataset.kind``):

``"yolo"``
    ``DIR/images/*`` and ``DIR/labels/<stem>.txt`` with lines ``class cx cy w h`` (normalised to the
    image size). Only the ball class is kept: the index of ``ball`` in ``DIR/classes.txt`` when that
    file exists and names it, else class 0 (or ``ball_class=``). An image without a label file has no
    ball (the Ultralytics convention). Pixel boxes: ``x = round((cx - w/2) W)``, ``w = round(w W)``,
    likewise for y and h (the rule ``scripts/make_proto_cascade.py`` used), clipped to the image; a
    box with no pixel inside the image is an error (naming the label file and line).
``"voc"``
    Pascal VOC XML: ``DIR/Annotations/*.xml`` (images in ``DIR/JPEGImages/`` or ``DIR/images/``; the
    folder names in any case, sub-folders of ``Annotations/`` mirrored there), ``*.xml`` files in
    ``DIR`` with their images beside them, or, when ``DIR`` holds neither, ``*.xml`` files in its
    sub-folders (one recording per folder, say), each with its images beside it. ``<object>`` entries
    whose ``<name>`` contains "ball" (case-insensitive; or ``names=``) are balls. VOC boxes are 1-based
    and inclusive (the VOC devkit's rule): ``x = xmin - 1``, ``w = xmax - xmin + 1``. The image is
    ``<filename>`` (or its last path component) in the image folder or beside the XML; a ``<filename>``
    without an image extension (as public sets write it) is looked up with each extension. Images of
    those folders that no annotation names are ball-free frames.
``"info"``
    An OpenCV ``opencv_createsamples`` info file (a file, not a folder): ``path n x y w h [x y w h ...]``
    per line, paths relative to the info file's folder. Empty lines and lines starting with ``#`` are
    skipped.
``"bg"``
    An OpenCV background (negatives) file: one image path per line, relative to the file's folder
    (absolute paths are kept); empty and ``#`` lines are skipped. Every item has ``label=False``.
``"posneg"``
    ``DIR/positive/`` and ``DIR/negative/`` image folders: image-level labels only (``label`` True or
    False, ``boxes`` empty).
``"masks"``
    ``DIR/images/*`` and ``DIR/masks/<stem>.png`` (any image format; colour masks are read as grey).
    Pixels > 127 are ball; every 8-connected component of at least ``min_area`` pixels (default 16,
    which drops compression specks) is one box. An image without a mask is an error (a missing mask
    is more likely a mistake than a ball-free frame).

Every item of a box layout has ``label = len(boxes) > 0``.

The held-out rule of the project (``split_of``) lives here and nowhere else: within each set, and
separately for each folder of it (``positive/`` and ``negative/`` apart), files sorted by name; the file
at index ``i`` is held out (``"test"``) when ``i % 5 == 4``, else it is ``"train"``.
``scripts/make_proto_cascade.py`` trained the bundled prototype with this rule.
"""

from __future__ import annotations

import math
import struct
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np

__all__ = [
    "IMAGE_SUFFIXES",
    "Item",
    "Dataset",
    "load",
    "split",
    "split_of",
    "read_info",
    "read_bg",
    "read_image",
    "read_yolo",
    "read_voc",
    "read_posneg",
    "read_masks",
    "mask_boxes",
    "image_size",
    "read_images",
    "ON_ERROR",
]

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".pgm", ".ppm")
PARTS = ("train", "test", "all")

PathLike = Union[str, Path]


def _none() -> np.ndarray:
    return np.zeros((0, 4), np.int32)


@dataclass(frozen=True)
class Item:
    """One image: its ``path``, ball ``boxes`` (int32 (N, 4) ``x, y, w, h``, pixels) and ``label``.

    ``label`` is the image-level truth (does a ball show?): for box layouts ``len(boxes) > 0``; for
    ``posneg`` the folder's; ``None`` where unknown.
    """

    path: Path
    boxes: np.ndarray = field(default_factory=_none)
    label: Optional[bool] = None

    def __post_init__(self) -> None:
        b = np.asarray(self.boxes)
        if b.size == 0:
            b = np.zeros((0, 4), np.int32)
        if b.ndim != 2 or b.shape[1] != 4:
            raise ValueError(f"boxes must have shape (N, 4), got {b.shape}")
        object.__setattr__(self, "boxes", b.astype(np.int32))
        object.__setattr__(self, "path", Path(self.path))


@dataclass
class Dataset:
    """The items of one labelled set, ``kind`` one of yolo, voc, info, bg, posneg, masks."""

    kind: str
    root: Path
    items: List[Item]

    def __len__(self) -> int:
        return len(self.items)

    def part(self, part: str) -> List[Item]:
        """``split(self.items, part)``."""
        return split(self.items, part)


# --- the held-out rule ---------------------------------------------------------------------------

def split_of(index: int) -> str:
    """``"test"`` for the file at ``index`` of its name-sorted folder when ``index % 5 == 4``, else ``"train"``."""
    return "test" if index % 5 == 4 else "train"


def split(items: Sequence[Item], part: str) -> List[Item]:
    """The items of ``part`` (``"train"``, ``"test"`` or ``"all"``) under the project's held-out rule.

    Items are grouped by folder (``item.path.parent``); inside a folder they are sorted by file name
    and the one at index ``i`` belongs to ``split_of(i)``. The result keeps the input order.
    """
    if not isinstance(part, str):
        raise TypeError(f"part must be a str, got {type(part).__name__}")
    if part not in PARTS:
        raise ValueError(f"part must be one of {', '.join(PARTS)}, got {part!r}")
    items = list(items)
    if part == "all":
        return items
    groups: Dict[Path, List[int]] = {}
    for k, it in enumerate(items):
        if not isinstance(it, Item):
            raise TypeError(f"items must hold Item, got {type(it).__name__}")
        groups.setdefault(it.path.parent, []).append(k)
    keep = set()
    for idx in groups.values():
        for i, k in enumerate(sorted(idx, key=lambda k: items[k].path.name)):
            if split_of(i) == part:
                keep.add(k)
    return [it for k, it in enumerate(items) if k in keep]


# --- images --------------------------------------------------------------------------------------

def _is_file(p: Path) -> bool:
    """``p.is_file()``, False also for a name the system cannot look up (too long, a NUL byte): such
    names come from label files and must be reported as missing, not raise OSError."""
    try:
        return p.is_file()
    except (OSError, ValueError):
        return False


def read_image(path: PathLike, grey: bool = False) -> np.ndarray:
    """A BGR uint8 (H, W, 3) image (grey (H, W) with ``grey=True``).

    Raises:
        FileNotFoundError: no such file.
        ValueError: the file is not an image OpenCV can decode (names the file).
    """
    import cv2

    p = Path(path)
    if not _is_file(p):
        raise FileNotFoundError(f"image {p} does not exist")
    try:
        with open(p, "rb") as f:
            head = f.read(8)
            f.seek(max(0, f.seek(0, 2) - 64))
            tail = f.read()
    except OSError as e:
        raise ValueError(f"image {p} cannot be read ({e.strerror or e})") from None
    cut = _truncation(head, tail)
    if cut:
        raise ValueError(f"image {p} cannot be read: truncated ({cut})")
    img = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE if grey else cv2.IMREAD_COLOR)
    if img is None:
        raise ValueError(f"image {p} cannot be read (not an image, or a format OpenCV cannot decode)")
    return np.asarray(img)


def _truncation(head: bytes, tail: bytes) -> str:
    """Why a JPEG or PNG file (its first 8 and last 64 bytes) is cut short ("" when whole or another
    format). OpenCV decodes a truncated JPEG without an error (the missing rows come out grey), so
    the end marker is checked: JPEG must end with EOI (FF D9; trailing padding allowed), PNG with
    its IEND chunk."""
    if head[:2] == b"\xff\xd8":
        return "" if b"\xff\xd9" in tail else "no JPEG end-of-image marker"
    if head[:8] == b"\x89PNG\r\n\x1a\n":
        return "" if b"IEND" in tail else "no PNG IEND chunk"
    return ""


ON_ERROR = ("raise", "skip")


def read_images(items: Iterable[Item], grey: bool = False, on_error: str = "raise",
                log: Optional[Any] = None) -> Iterator[Tuple[Item, np.ndarray]]:
    """``(item, image)`` for each item, decoded with :func:`read_image` (truncated files refused).

    ``on_error="raise"`` (default): an image that is missing, truncated or undecodable raises
    (FileNotFoundError / ValueError naming the file). ``on_error="skip"``: it is reported, one line
    ``skipped <file>: <reason>`` on ``log`` (default ``sys.stderr``), and left out; never used.
    """
    import sys

    if on_error not in ON_ERROR:
        raise ValueError(f"on_error must be 'raise' or 'skip', got {on_error!r}")
    for it in items:
        try:
            img = read_image(it.path, grey)
        except (FileNotFoundError, ValueError) as e:
            if on_error == "raise":
                raise
            print(f"skipped {it.path}: {e}", file=log if log is not None else sys.stderr, flush=True)
            continue
        yield it, img


def _jpeg_size(data: bytes) -> Optional[Tuple[int, int]]:
    i = 2
    while i + 9 < len(data):
        if data[i] != 0xFF:
            return None
        marker = data[i + 1]
        if marker == 0xFF:
            i += 1
            continue
        if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7:
            i += 2
            continue
        (length,) = struct.unpack(">H", data[i + 2:i + 4])
        if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
            h, w = struct.unpack(">HH", data[i + 5:i + 9])
            return int(w), int(h)
        i += 2 + length
    return None


def image_size(path: PathLike) -> Tuple[int, int]:
    """``(width, height)`` of an image, from the PNG/JPEG header when possible (else by decoding it)."""
    p = Path(path)
    with open(p, "rb") as f:
        head = f.read(65536)
    if head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR":
        w, h = struct.unpack(">II", head[16:24])
        return int(w), int(h)
    if head[:2] == b"\xff\xd8":
        got = _jpeg_size(head)
        if got is None:  # a header longer than 64 KiB (big EXIF thumbnails)
            got = _jpeg_size(p.read_bytes())
        if got is not None:
            return got
    img = read_image(p, grey=True)
    return int(img.shape[1]), int(img.shape[0])


def _images(folder: Path) -> List[Path]:
    return sorted((f for f in folder.iterdir() if f.is_file() and f.suffix.lower() in IMAGE_SUFFIXES),
                  key=lambda f: f.name)


def _clip_box(x: int, y: int, w: int, h: int, size: Tuple[int, int]) -> Optional[Tuple[int, int, int, int]]:
    W, H = size
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, W), min(y + h, H)
    if x1 <= x0 or y1 <= y0:
        return None
    return x0, y0, x1 - x0, y1 - y0


def _boxes(rows: Iterable[Sequence[int]]) -> np.ndarray:
    return np.asarray(list(rows), np.int32).reshape(-1, 4)


# --- YOLO ----------------------------------------------------------------------------------------

def _ball_class(root: Path) -> int:
    names = root / "classes.txt"
    if names.is_file():
        lines = [ln.strip().lower() for ln in names.read_text().splitlines()]
        if "ball" in lines:
            return lines.index("ball")
    return 0


def read_yolo(root: PathLike, ball_class: Optional[int] = None) -> List[Item]:
    """Items of a YOLO folder (``images/`` + ``labels/``); see the module docstring."""
    root = Path(root)
    cls = _ball_class(root) if ball_class is None else int(ball_class)
    items = []
    for img in _images(root / "images"):
        lab = root / "labels" / (img.stem + ".txt")
        rows: List[Tuple[int, int, int, int]] = []
        if lab.is_file():
            size: Optional[Tuple[int, int]] = None
            for n, line in enumerate(lab.read_text().splitlines(), 1):
                p = line.split()
                if not p:
                    continue
                try:
                    c = int(p[0])
                    vals = [float(v) for v in p[1:5]]
                except ValueError:
                    raise ValueError(f"{lab}:{n}: expected 'class cx cy w h' (numbers), got {line.strip()!r}") from None
                if len(p) < 5 or not all(math.isfinite(v) for v in vals):
                    raise ValueError(f"{lab}:{n}: expected 'class cx cy w h' (numbers), got {line.strip()!r}")
                if not all(abs(v) <= 1e3 for v in vals):  # normalised: pixel values would overflow int32
                    raise ValueError(f"{lab}:{n}: cx cy w h must be normalised to the image size, got {line.strip()[:200]!r}")
                if c != cls:
                    continue
                if size is None:
                    size = image_size(img)
                W, H = size
                cx, cy, w, h = vals
                b = _clip_box(int(round((cx - w / 2) * W)), int(round((cy - h / 2) * H)),
                              int(round(w * W)), int(round(h * H)), size)
                if b is None:
                    raise ValueError(f"{lab}:{n}: the ball box lies outside the {W}x{H} image {img.name} "
                                     f"({line.strip()!r})")
                rows.append(b)
        boxes = _boxes(rows)
        items.append(Item(img, boxes, len(boxes) > 0))
    return items


# --- VOC -----------------------------------------------------------------------------------------

def _is_ball(name: str, names: Optional[Sequence[str]]) -> bool:
    if names is None:
        return "ball" in name.lower()
    return name in names


def _child(folder: Path, *names: str) -> Optional[Path]:
    """The sub-folder of ``folder`` whose name is one of ``names`` in any case (the first by name)."""
    for c in sorted(folder.iterdir(), key=lambda f: f.name):
        if c.is_dir() and c.name.lower() in names:
            return c
    return None


def _voc_image(x: Path, folders: Sequence[Path], fn: str) -> Path:
    """The image an annotation names: ``<filename>`` (or its last path component: some tools write the
    labeller's path) in the first of ``folders`` that has it; public sets often write it without the
    extension, so a name without one is also tried with each image suffix (lower and upper case)."""
    stems = list(dict.fromkeys([fn, fn.replace("\\", "/").rsplit("/", 1)[-1]]))
    names = []
    for stem in stems:
        names.append(stem)
        if not Path(stem).suffix or Path(stem).suffix.lower() not in IMAGE_SUFFIXES:
            names += [stem + suf for suf in IMAGE_SUFFIXES] + [stem + suf.upper() for suf in IMAGE_SUFFIXES]
    for folder in folders:
        for n in names:
            if n and _is_file(folder / n):
                return folder / n
    raise FileNotFoundError(f"{x}: image {folders[0] / fn} (annotation/filename) does not exist"
                            + ("" if len(names) == 1 else f" (tried the extensions {', '.join(IMAGE_SUFFIXES)})"))


def _voc_files(path: Path) -> Tuple[List[Path], Callable[[Path], List[Path]]]:
    """The annotation files of a VOC folder and, per file, the folders its image may lie in."""
    ann = _child(path, "annotations")
    if ann is not None:
        imgs = _child(path, "jpegimages", "images")
        xmls = sorted(ann.rglob("*.xml"), key=lambda f: f.relative_to(ann).as_posix())

        def folders(x: Path) -> List[Path]:
            sub = x.parent.relative_to(ann)
            return ([imgs / sub, imgs] if imgs is not None else []) + [x.parent]

        return xmls, folders
    xmls = sorted(path.glob("*.xml"), key=lambda f: f.name)
    if not xmls:  # one folder per recording, say
        xmls = sorted(path.rglob("*.xml"), key=lambda f: f.relative_to(path).as_posix())
    return xmls, lambda x: [x.parent]


def read_voc(path: PathLike, names: Optional[Sequence[str]] = None) -> List[Item]:
    """Items of a VOC set: a folder (see the module docstring) or one XML file. In a folder, images of
    the image and annotation folders that no annotation names are ball-free frames (public sets
    publish those without XML)."""
    path = Path(path)
    where: Callable[[Path], List[Path]]
    if path.is_file():
        xmls, where = [path], (lambda x: [x.parent])
    else:
        xmls, where = _voc_files(path)
    items = []
    for x in xmls:
        try:
            root = ET.parse(x).getroot()
        except ET.ParseError as e:
            raise ValueError(f"{x}: not a well-formed VOC XML file ({e})") from None
        if root.tag != "annotation":
            raise ValueError(f"{x}: expected a VOC <annotation> root element, got <{root.tag}>")
        fn = root.findtext("filename")
        if not fn or not fn.strip():
            raise ValueError(f"{x}: annotation/filename is missing")
        img = _voc_image(x, where(x), fn.strip())
        rows = []
        for k, obj in enumerate(root.findall("object")):
            if not _is_ball((obj.findtext("name") or "").strip(), names):
                continue
            try:
                bb = obj.find("bndbox")
                if bb is None:
                    raise ValueError("no bndbox")
                vals = [float(bb.findtext(t) or "") for t in ("xmin", "ymin", "xmax", "ymax")]
                if not all(abs(v) < 2**31 - 1 for v in vals):  # NaN and infinities too
                    raise ValueError("out of range")
                x0, y0, x1, y1 = (int(round(v)) for v in vals)
            except ValueError:
                raise ValueError(f"{x}: annotation/object[{k}]/bndbox must hold numeric xmin, ymin, xmax, ymax "
                                 "(within int32)") from None
            if x1 < x0 or y1 < y0:
                raise ValueError(f"{x}: annotation/object[{k}]/bndbox has xmax < xmin or ymax < ymin")
            rows.append((x0 - 1, y0 - 1, x1 - x0 + 1, y1 - y0 + 1))
        boxes = _boxes(rows)
        items.append(Item(img, boxes, len(boxes) > 0))
    if not path.is_file():
        named = {it.path.resolve() for it in items}
        folders = sorted({f for x in xmls for f in where(x) if f.is_dir()})
        for folder in folders:
            for f in _images(folder):
                if f.resolve() not in named:
                    items.append(Item(f, _none(), False))
                    named.add(f.resolve())
    return items


# --- OpenCV info / bg files ----------------------------------------------------------------------

def _data_lines(path: Path) -> List[Tuple[int, str]]:
    if not path.is_file():
        raise FileNotFoundError(f"{path} does not exist")
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a text file") from None
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if s and not s.startswith("#"):
            out.append((n, s))
    return out


def _resolve(base: Path, name: str, where: str) -> Path:
    p = Path(name)
    p = p if p.is_absolute() else base / p
    if not _is_file(p):
        raise FileNotFoundError(f"{where}: image {p} does not exist")
    return p


def read_info(path: PathLike) -> List[Item]:
    """Items of an OpenCV info file (``path n x y w h ...`` per line; see the module docstring).

    Raises:
        FileNotFoundError: the file, or an image it names, does not exist (names file and line).
        ValueError: a malformed line (names the file and the line number).
    """
    path = Path(path)
    items = []
    for n, s in _data_lines(path):
        where = f"{path}:{n}"
        p = s.split()
        try:
            count = int(p[1]) if len(p) > 1 else -1
            nums = [int(v) for v in p[2:]]
        except ValueError:
            raise ValueError(f"{where}: expected 'path n x y w h ...' with integers, got {s!r}") from None
        if count < 0 or len(nums) != 4 * count:
            raise ValueError(f"{where}: expected 'path n' followed by 4*n integers (x y w h per object), got {s!r}")
        if any(not -(2**31) <= v < 2**31 for v in nums):
            raise ValueError(f"{where}: box values must fit in int32, got {s[:200]!r}")
        boxes = _boxes(tuple(nums[4 * k:4 * k + 4]) for k in range(count))
        if len(boxes) and ((boxes[:, 2] <= 0).any() or (boxes[:, 3] <= 0).any() or (boxes[:, :2] < 0).any()):
            raise ValueError(f"{where}: boxes need x, y >= 0 and w, h > 0, got {s!r}")
        items.append(Item(_resolve(path.parent, p[0], where), boxes, count > 0))
    return items


def read_bg(path: PathLike) -> List[Item]:
    """Items (``label=False``, no boxes) of an OpenCV background file: one image path per line.

    Raises:
        FileNotFoundError: the file, or an image it names, does not exist (names file and line).
    """
    path = Path(path)
    return [Item(_resolve(path.parent, s, f"{path}:{n}"), _none(), False)
            for n, s in _data_lines(path)]


def _looks_like_info(path: Path) -> bool:
    lines = _data_lines(path)
    if not lines:
        return False
    p = lines[0][1].split()
    return len(p) >= 2 and p[1].isdigit() and len(p) == 2 + 4 * int(p[1])


# --- positive/ + negative/ -----------------------------------------------------------------------

def read_posneg(root: PathLike) -> List[Item]:
    """Items of ``positive/`` (label True) then ``negative/`` (label False); no boxes."""
    root = Path(root)
    return ([Item(f, _none(), True) for f in _images(root / "positive")]
            + [Item(f, _none(), False) for f in _images(root / "negative")])


# --- masks ---------------------------------------------------------------------------------------

def mask_boxes(mask: np.ndarray, min_area: int = 16) -> np.ndarray:
    """Bounding boxes (int32 (N, 4)) of the 8-connected components of ``mask > 127`` with at least
    ``min_area`` pixels, in OpenCV's label order (top to bottom). A colour mask uses its first channel."""
    import cv2

    m = np.asarray(mask)
    if m.ndim == 3:
        m = m[..., 0]
    n, _, stats, _ = cv2.connectedComponentsWithStats((m > 127).astype(np.uint8), connectivity=8)
    return _boxes(tuple(int(v) for v in stats[i, :4]) for i in range(1, n)
                  if stats[i, cv2.CC_STAT_AREA] >= min_area)


def read_masks(root: PathLike, min_area: int = 16) -> List[Item]:
    """Items of ``images/`` + ``masks/<stem>.*`` (see the module docstring)."""
    root = Path(root)
    masks = {f.stem: f for f in _images(root / "masks")}
    items = []
    for img in _images(root / "images"):
        mf = masks.get(img.stem)
        if mf is None:
            raise FileNotFoundError(f"image {img} has no mask (expected {root / 'masks' / (img.stem + '.png')})")
        boxes = mask_boxes(read_image(mf, grey=True), min_area)
        items.append(Item(img, boxes, len(boxes) > 0))
    return items


# --- detection -----------------------------------------------------------------------------------

_EXPECTED = ("expected one of: images/ + labels/ (YOLO), images/ + masks/ (masks), positive/ + negative/ "
             "(image-level), Annotations/ or *.xml files in it or its sub-folders (VOC), or an OpenCV info or bg file")


def load(path: PathLike, **options: Any) -> Dataset:
    """The labelled set at ``path``, its layout detected (see the module docstring).

    ``options`` go to the layout's reader: ``ball_class`` (yolo), ``names`` (voc), ``min_area`` (masks).

    Raises:
        FileNotFoundError: ``path`` does not exist.
        ValueError: no known layout (the message lists what was expected), or malformed labels.
    """
    if not isinstance(path, (str, Path)):
        raise TypeError(f"path must be a str or Path, got {type(path).__name__}")
    p = Path(path)
    if not p.exists():
        raise FileNotFoundError(f"dataset {p} does not exist")
    kind: str
    if p.is_file():
        if p.suffix.lower() == ".xml":
            kind, items = "voc", read_voc(p, **options)
        elif _looks_like_info(p):
            kind, items = "info", read_info(p)
        elif _data_lines(p):
            kind, items = "bg", read_bg(p)
        else:
            raise ValueError(f"cannot tell the layout of {p}: it is empty; {_EXPECTED}")
    elif (p / "images").is_dir() and (p / "labels").is_dir():
        kind, items = "yolo", read_yolo(p, **options)
    elif (p / "images").is_dir() and (p / "masks").is_dir():
        kind, items = "masks", read_masks(p, **options)
    elif (p / "positive").is_dir() and (p / "negative").is_dir():
        kind, items = "posneg", read_posneg(p)
    elif _child(p, "annotations") is not None or any(p.glob("*.xml")) or any(p.glob("*/**/*.xml")):
        kind, items = "voc", read_voc(p, **options)
    else:
        found = sorted(c.name + ("/" if c.is_dir() else "") for c in p.iterdir())[:8]
        raise ValueError(f"cannot tell the layout of {p} (it holds {', '.join(found) or 'nothing'}); {_EXPECTED}")
    if not items:
        raise ValueError(f"dataset {p} ({kind}) holds no images")
    return Dataset(kind, p, items)
