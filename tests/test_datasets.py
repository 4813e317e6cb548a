"""Dataset readers: the real shared sets and small generated files for every layout and error."""

from __future__ import annotations

from pathlib import Path
from typing import List

import cv2
import numpy as np
import pytest

from ahcc_native.data import datasets as ds
from support import SHARED_DATA, needs_shared_data


def _img(path: Path, w: int = 40, h: int = 30, value: int = 90) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    assert cv2.imwrite(str(path), np.full((h, w, 3), value, np.uint8))
    return path


# --- the held-out rule --------------------------------------------------------------------------

def test_split_of() -> None:
    assert [ds.split_of(i) for i in range(10)] == ["train"] * 4 + ["test"] + ["train"] * 4 + ["test"]


def test_split_per_folder_sorted_by_name(tmp_path: Path) -> None:
    a = [ds.Item(tmp_path / "a" / f"{n}.jpg", label=True) for n in ["9", "10", "1", "5", "3", "7", "2"]]
    b = [ds.Item(tmp_path / "b" / f"f{n}.jpg", label=False) for n in range(6)]
    items = b + a
    test = ds.split(items, "test")
    train = ds.split(items, "train")
    # a sorted by name: 1 10 2 3 5 7 9 -> index 4 is "5"; b: f0..f5 -> index 4 is f4
    assert [it.path.name for it in test] == ["f4.jpg", "5.jpg"]
    assert len(train) == len(items) - 2 and not set(map(id, train)) & set(map(id, test))
    assert ds.split(items, "all") == items
    # order of the input does not change membership
    assert {it.path for it in ds.split(items[::-1], "test")} == {it.path for it in test}


def test_split_bad_part() -> None:
    with pytest.raises(ValueError, match="part must be one of"):
        ds.split([], "val")
    with pytest.raises(TypeError, match="part"):
        ds.split([], 4)  # type: ignore[arg-type]


def test_item_boxes_shape() -> None:
    assert ds.Item(Path("x.jpg")).boxes.shape == (0, 4)
    assert ds.Item(Path("x.jpg"), np.array([[1, 2, 3, 4]], np.int64)).boxes.dtype == np.int32
    with pytest.raises(ValueError, match="boxes must have shape"):
        ds.Item(Path("x.jpg"), np.zeros((2, 3)))


# --- real data ----------------------------------------------------------------------------------

@needs_shared_data
def test_robocup_msl_yolo() -> None:
    d = ds.load(SHARED_DATA / "robocup_msl")
    assert d.kind == "yolo" and len(d.items) == 796
    n_boxes = sum(len(it.boxes) for it in d.items)
    assert n_boxes == 831  # data/README.md: 831 class-0 boxes
    for it in d.items[:50]:
        assert it.boxes.dtype == np.int32 and it.boxes.shape[1] == 4
        assert it.label == (len(it.boxes) > 0)
        if len(it.boxes):
            w, h = ds.image_size(it.path)
            assert (w, h) == (608, 800)
            assert (it.boxes[:, 0] >= 0).all() and (it.boxes[:, 0] + it.boxes[:, 2] <= w).all()
            assert (it.boxes[:, 1] >= 0).all() and (it.boxes[:, 1] + it.boxes[:, 3] <= h).all()
    # the first labelled file's first class-0 line, converted by hand
    f = d.items[0]
    lines = [ln.split() for ln in (SHARED_DATA / "robocup_msl" / "labels" / (f.path.stem + ".txt")).read_text().splitlines()]
    balls = [[float(v) for v in p[1:]] for p in lines if p and p[0] == "0"]
    assert len(balls) == len(f.boxes)
    if balls:
        cx, cy, w, h = balls[0]
        assert f.boxes[0].tolist() == [round((cx - w / 2) * 608), round((cy - h / 2) * 800), round(w * 608), round(h * 800)]
    test = d.part("test")
    assert len(test) == 796 // 5 and len(d.part("train")) == 796 - 796 // 5


@needs_shared_data
def test_soccer_posneg() -> None:
    d = ds.load(SHARED_DATA / "soccer_posneg")
    assert d.kind == "posneg"
    pos = [it for it in d.items if it.label]
    neg = [it for it in d.items if it.label is False]
    assert (len(pos), len(neg)) == (621, 162)
    assert all(len(it.boxes) == 0 for it in d.items)
    test = d.part("test")
    # per folder: 621 // 5 positives and 162 // 5 negatives
    assert sum(1 for it in test if it.label) == 124 and sum(1 for it in test if not it.label) == 32


@needs_shared_data
def test_orange_ball_masks() -> None:
    d = ds.load(SHARED_DATA / "orange_ball")
    assert d.kind == "masks" and len(d.items) == 23
    assert all(len(it.boxes) == 1 and it.label for it in d.items)
    for it in d.items:
        m = cv2.imread(str(SHARED_DATA / "orange_ball" / "masks" / (it.path.stem + ".png")), cv2.IMREAD_GRAYSCALE)
        ys, xs = np.nonzero(m > 127)
        assert it.boxes[0].tolist() == [xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1]
    # the file name is the distance in cm: nearer balls are larger
    by_dist = sorted(d.items, key=lambda it: int(it.path.stem))
    assert by_dist[0].boxes[0, 2] > by_dist[-1].boxes[0, 2]
    assert [it.path.name for it in d.part("test")] == [sorted(p.path.name for p in d.items)[i] for i in (4, 9, 14, 19)]


@needs_shared_data
def test_read_image_real() -> None:
    f = sorted((SHARED_DATA / "orange_ball" / "images").glob("*.jpg"))[0]
    img = ds.read_image(f)
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert ds.image_size(f) == (img.shape[1], img.shape[0])


# --- generated files ----------------------------------------------------------------------------

def test_yolo_generated(tmp_path: Path) -> None:
    _img(tmp_path / "images" / "a.jpg", 100, 50)
    _img(tmp_path / "images" / "b.png", 100, 50)
    _img(tmp_path / "images" / "c.jpg", 100, 50)  # no label file: background
    (tmp_path / "labels").mkdir()
    (tmp_path / "labels" / "a.txt").write_text("0 0.5 0.5 0.2 0.4\n1 0.1 0.1 0.1 0.1\n\n0 0.98 0.5 0.1 0.2\n")
    (tmp_path / "labels" / "b.txt").write_text("1 0.5 0.5 0.2 0.2\n")
    d = ds.load(tmp_path)
    assert d.kind == "yolo"
    by = {it.path.name: it for it in d.items}
    assert by["a.jpg"].boxes.tolist() == [[40, 15, 20, 20], [93, 20, 7, 10]]  # second clipped at x = 100
    assert by["a.jpg"].label is True and by["b.png"].label is False and by["c.jpg"].label is False
    assert ds.load(tmp_path, ball_class=1).items[1].boxes.tolist() == [[40, 20, 20, 10]]


def test_yolo_classes_txt(tmp_path: Path) -> None:
    _img(tmp_path / "images" / "a.jpg", 100, 100)
    (tmp_path / "labels").mkdir()
    (tmp_path / "labels" / "a.txt").write_text("0 0.5 0.5 0.2 0.2\n2 0.2 0.2 0.1 0.1\n")
    (tmp_path / "classes.txt").write_text("robot\ngoal\nball\n")
    assert ds.load(tmp_path).items[0].boxes.tolist() == [[15, 15, 10, 10]]


def test_yolo_malformed(tmp_path: Path) -> None:
    _img(tmp_path / "images" / "a.jpg")
    (tmp_path / "labels").mkdir()
    (tmp_path / "labels" / "a.txt").write_text("0 0.5 0.5 0.2 0.2\n0 0.5 zz 0.1 0.1\n")
    with pytest.raises(ValueError, match=r"a\.txt:2: expected 'class cx cy w h'"):
        ds.load(tmp_path)
    (tmp_path / "labels" / "a.txt").write_text("0 0.5 0.5\n")
    with pytest.raises(ValueError, match=r"a\.txt:1"):
        ds.load(tmp_path)


def _voc(path: Path, filename: str, objects: List[str]) -> None:
    body = "".join(
        f"<object><name>{n}</name><bndbox><xmin>{b[0]}</xmin><ymin>{b[1]}</ymin><xmax>{b[2]}</xmax><ymax>{b[3]}</ymax></bndbox></object>"
        for n, b in (o.split(":") for o in objects) for b in [b.split(",")])
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"<annotation><folder>x</folder><filename>{filename}</filename>{body}</annotation>")


def test_voc_generated(tmp_path: Path) -> None:
    _img(tmp_path / "JPEGImages" / "a.jpg")
    _img(tmp_path / "JPEGImages" / "b.jpg")
    _voc(tmp_path / "Annotations" / "a.xml", "a.jpg", ["Ball:11,6,20,25", "robot:1,1,5,5", "sports ball:2,3,4,5"])
    _voc(tmp_path / "Annotations" / "b.xml", "b.jpg", ["robot:1,1,5,5"])
    d = ds.load(tmp_path)
    assert d.kind == "voc"
    assert d.items[0].boxes.tolist() == [[10, 5, 10, 20], [1, 2, 3, 3]]  # 1-based inclusive
    assert d.items[1].label is False and d.items[0].path == tmp_path / "JPEGImages" / "a.jpg"
    assert ds.load(tmp_path, names=["robot"]).items[1].boxes.tolist() == [[0, 0, 5, 5]]
    # a single XML file, image beside it
    _img(tmp_path / "flat" / "c.png")
    _voc(tmp_path / "flat" / "c.xml", "c.png", ["ball:1,1,10,10"])
    one = ds.load(tmp_path / "flat" / "c.xml")
    assert one.kind == "voc" and one.items[0].boxes.tolist() == [[0, 0, 10, 10]]
    assert ds.load(tmp_path / "flat").kind == "voc"


def test_voc_as_published(tmp_path: Path) -> None:
    """Public VOC sets: <filename> without the extension, ball-free frames without an XML file."""
    for name in ("frame0000_imageset_432.jpg", "frame0001_imageset_432.JPG", "empty_7.jpg"):
        _img(tmp_path / name)
    _voc(tmp_path / "frame0000_imageset_432.xml", "frame0000_imageset_432", ["ball:11,6,20,25"])
    _voc(tmp_path / "frame0001_imageset_432.xml", "frame0001_imageset_432", ["ball:2,3,9,9", "goalpost:1,1,2,2"])
    d = ds.load(tmp_path)
    by = {it.path.name: it for it in d.items}
    assert d.kind == "voc" and set(by) == {"frame0000_imageset_432.jpg", "frame0001_imageset_432.JPG", "empty_7.jpg"}
    assert by["frame0000_imageset_432.jpg"].boxes.tolist() == [[10, 5, 10, 20]]
    assert by["frame0001_imageset_432.JPG"].boxes.tolist() == [[1, 2, 8, 7]]
    assert by["empty_7.jpg"].label is False and len(by["empty_7.jpg"].boxes) == 0
    _voc(tmp_path / "lost.xml", "lost_frame", ["ball:1,1,3,3"])
    with pytest.raises(FileNotFoundError, match=r"lost.xml: image .*lost_frame .*tried the extensions"):
        ds.load(tmp_path)


def test_voc_other_layouts(tmp_path: Path) -> None:
    """annotations/ + images/ in lower case with mirrored sub-folders; one folder per recording with no XML
    at the top; a <filename> holding the labeller's path. Ball-free frames of those folders are kept."""
    a = tmp_path / "lower"
    _img(a / "images" / "run1" / "f0.jpg")
    _img(a / "images" / "run1" / "f1.jpg")
    _img(a / "images" / "f2.png")
    _voc(a / "annotations" / "run1" / "f0.xml", "f0", ["ball:11,6,20,25"])
    _voc(a / "annotations" / "f2.xml", "C:\\labels\\f2.png", ["ball:1,1,4,4"])
    d = ds.load(a)
    by = {it.path.relative_to(a).as_posix(): it for it in d.items}
    assert d.kind == "voc" and set(by) == {"images/run1/f0.jpg", "images/f2.png", "images/run1/f1.jpg"}
    assert by["images/run1/f0.jpg"].boxes.tolist() == [[10, 5, 10, 20]]
    assert by["images/f2.png"].boxes.tolist() == [[0, 0, 4, 4]] and by["images/run1/f1.jpg"].label is False
    b = tmp_path / "recordings"
    for run in ("r1", "r2"):
        _img(b / run / "x.jpg")
        _img(b / run / "empty.jpg")
        _voc(b / run / "x.xml", "x", ["ball:2,3,9,9"])
    d = ds.load(b)
    names = sorted(it.path.relative_to(b).as_posix() for it in d.items)
    assert d.kind == "voc" and names == ["r1/empty.jpg", "r1/x.jpg", "r2/empty.jpg", "r2/x.jpg"]
    assert sum(it.label for it in d.items) == 2


def test_voc_errors(tmp_path: Path) -> None:
    (tmp_path / "bad.xml").write_text("<annotation><filename>")
    with pytest.raises(ValueError, match="bad.xml: not a well-formed VOC XML"):
        ds.load(tmp_path / "bad.xml")
    (tmp_path / "other.xml").write_text("<opencv_storage/>")
    with pytest.raises(ValueError, match="expected a VOC <annotation>"):
        ds.load(tmp_path / "other.xml")
    _voc(tmp_path / "missing.xml", "nothere.jpg", ["ball:1,1,3,3"])
    with pytest.raises(FileNotFoundError, match="nothere.jpg"):
        ds.load(tmp_path / "missing.xml")
    _img(tmp_path / "z.jpg")
    _voc(tmp_path / "nums.xml", "z.jpg", ["ball:1,one,3,3"])
    with pytest.raises(ValueError, match=r"object\[0\]/bndbox must hold numeric"):
        ds.load(tmp_path / "nums.xml")


def test_info_and_bg(tmp_path: Path) -> None:
    _img(tmp_path / "pos" / "a.jpg")
    _img(tmp_path / "pos" / "b.jpg")
    _img(tmp_path / "neg" / "n1.jpg")
    _img(tmp_path / "neg" / "n2.jpg")
    info = tmp_path / "pos.info"
    info.write_text("# positives\npos/a.jpg 2 1 2 10 12 20 5 8 8\n\npos/b.jpg  1 0 0 5 5\n")
    d = ds.load(info)
    assert d.kind == "info"
    assert [it.path for it in d.items] == [tmp_path / "pos" / "a.jpg", tmp_path / "pos" / "b.jpg"]
    assert d.items[0].boxes.tolist() == [[1, 2, 10, 12], [20, 5, 8, 8]] and d.items[1].label is True
    assert [it.boxes.tolist() for it in ds.read_info(info)] == [it.boxes.tolist() for it in d.items]
    bg = tmp_path / "bg.txt"
    bg.write_text(f"neg/n1.jpg\n# skipped\n{tmp_path / 'neg' / 'n2.jpg'}\n")
    b = ds.load(bg)
    assert b.kind == "bg" and [it.path.name for it in b.items] == ["n1.jpg", "n2.jpg"]
    assert all(it.label is False and it.boxes.shape == (0, 4) for it in b.items)


@pytest.mark.parametrize("line, match", [
    ("pos/a.jpg 2 1 2 10 12", r"pos\.info:2: expected 'path n' followed by 4\*n"),
    ("pos/a.jpg 1 1 2 x 12", r"pos\.info:2: expected 'path n x y w h \.\.\.' with integers"),
    ("pos/a.jpg", r"pos\.info:2: expected 'path n'"),
    ("pos/a.jpg 1 1 2 0 12", r"pos\.info:2: boxes need"),
])
def test_info_malformed(tmp_path: Path, line: str, match: str) -> None:
    _img(tmp_path / "pos" / "a.jpg")
    info = tmp_path / "pos.info"
    info.write_text(f"pos/a.jpg 1 0 0 4 4\n{line}\n")
    with pytest.raises(ValueError, match=match):
        ds.read_info(info)


def test_info_bg_missing_images(tmp_path: Path) -> None:
    info = tmp_path / "pos.info"
    info.write_text("\nnope.jpg 1 0 0 4 4\n")
    with pytest.raises(FileNotFoundError, match=r"pos\.info:2: image .*nope\.jpg does not exist"):
        ds.read_info(info)
    bg = tmp_path / "bg.txt"
    bg.write_text("# header\n\nmissing.png\n")
    with pytest.raises(FileNotFoundError, match=r"bg\.txt:3: image .*missing\.png"):
        ds.read_bg(bg)
    with pytest.raises(FileNotFoundError, match="does not exist"):
        ds.read_bg(tmp_path / "absent.txt")


def test_posneg_generated(tmp_path: Path) -> None:
    for k in range(6):
        _img(tmp_path / "positive" / f"p{k}.jpg")
    _img(tmp_path / "negative" / "n0.png")
    (tmp_path / "negative" / "notes.txt").write_text("not an image")
    d = ds.load(tmp_path)
    assert d.kind == "posneg" and len(d.items) == 7
    assert [it.label for it in d.items] == [True] * 6 + [False]
    assert [it.path.name for it in d.part("test")] == ["p4.jpg"]


def test_masks_generated(tmp_path: Path) -> None:
    _img(tmp_path / "images" / "a.jpg", 60, 40)
    m = np.zeros((40, 60), np.uint8)
    m[5:15, 10:22] = 255
    m[30:34, 40:44] = 200
    m[0, 59] = 255  # a speck under min_area
    (tmp_path / "masks").mkdir()
    cv2.imwrite(str(tmp_path / "masks" / "a.png"), m)
    d = ds.load(tmp_path)
    assert d.kind == "masks" and d.items[0].boxes.tolist() == [[10, 5, 12, 10], [40, 30, 4, 4]]
    assert ds.load(tmp_path, min_area=20).items[0].boxes.tolist() == [[10, 5, 12, 10]]
    _img(tmp_path / "images" / "b.jpg")
    with pytest.raises(FileNotFoundError, match=r"b\.jpg has no mask \(expected .*masks/b\.png\)"):
        ds.load(tmp_path)


def test_load_errors(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="does not exist"):
        ds.load(tmp_path / "absent")
    (tmp_path / "stuff").mkdir()
    _img(tmp_path / "stuff" / "x.jpg")
    with pytest.raises(ValueError, match=r"cannot tell the layout of .*stuff \(it holds x\.jpg\); expected one of: images/ \+ labels/"):
        ds.load(tmp_path / "stuff")
    (tmp_path / "empty.txt").write_text("# nothing\n")
    with pytest.raises(ValueError, match="it is empty"):
        ds.load(tmp_path / "empty.txt")
    (tmp_path / "e" / "positive").mkdir(parents=True)
    (tmp_path / "e" / "negative").mkdir()
    with pytest.raises(ValueError, match="holds no images"):
        ds.load(tmp_path / "e")
    with pytest.raises(TypeError, match="path must be"):
        ds.load(3)  # type: ignore[arg-type]


def test_read_image_errors(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="nothing.jpg does not exist"):
        ds.read_image(tmp_path / "nothing.jpg")
    bad = tmp_path / "broken.jpg"
    bad.write_bytes(b"\xff\xd8 not really a jpeg")  # cut short: no end-of-image marker
    with pytest.raises(ValueError, match=r"broken\.jpg cannot be read: truncated"):
        ds.read_image(bad)
    garbage = tmp_path / "garbage.jpg"
    garbage.write_bytes(b"\xff\xd8 not really a jpeg \xff\xd9")  # complete but undecodable
    with pytest.raises(ValueError, match=r"garbage\.jpg cannot be read"):
        ds.read_image(garbage)
    g = ds.read_image(_img(tmp_path / "g.png", 7, 5), grey=True)
    assert g.shape == (5, 7)


def test_image_size_formats(tmp_path: Path) -> None:
    for name in ("a.jpg", "a.png", "a.bmp"):
        assert ds.image_size(_img(tmp_path / name, 33, 21)) == (33, 21)
