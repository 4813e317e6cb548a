"""Writes the seed corpora in fuzz/corpus/<target>/ and fuzz/assets/ (run once; the files are committed).

Every seed is a real file or made from one:

* ``cascade_xml``: OpenCV's own cascades (Debian's opencv-data) cut to their first one or two stages
  with only the features those stages use, renumbered (new layout: HAAR, HAAR with tilted features,
  LBP; the old haartraining layout keeps its inline rectangles), plus three cascades our trainer wrote
  (HAAR BASIC depth 1, HAAR ALL depth 2, LBP) on 12x12 crops of the bundled sample frames.
* ``plan``: plans of the short cascades above and of a colour-only pipeline (``plan_seeds``).
* ``vec``: ``samples.write_vec`` files of 12x12, 24x24 and 24x12 crops of the sample frames.
* ``datasets``: the bundled robocup_msl YOLO label file, a VOC annotation, an info file and a bg file
  naming the assets, each behind the target's layout and cut bytes (see fuzz_datasets.py).
* ``image_api``: a parameter prefix per function, then the pixels of a 24x24 crop of a sample frame.
* ``assets``: ``a.jpg`` (64x48 crop of orange_ball/68.jpg, JPEG) and ``b.png`` (48x40 crop, PNG).
"""

from __future__ import annotations

import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import cv2
import numpy as np

FUZZ = Path(__file__).resolve().parent
sys.path.insert(0, str(FUZZ))
CORPUS = FUZZ / "corpus"
ASSETS = FUZZ / "assets"


def _frames() -> list:
    from ahcc_native.data import sample_frames

    return [cv2.imread(str(f), cv2.IMREAD_COLOR) for f in sample_frames()]


def cut_new_layout(src: str, stages: int) -> bytes:
    """The first ``stages`` stages of a new-layout cascade, with the features they use renumbered."""
    tree = ET.parse(src)
    casc = tree.getroot().find("cascade")
    assert casc is not None
    lbp = (casc.findtext("featureType") or "").strip().upper() == "LBP"
    st = casc.find("stages")
    assert st is not None
    for extra in list(st)[stages:]:
        st.remove(extra)
    casc.find("stageNum").text = str(stages)  # type: ignore[union-attr]
    per = 3 + 8 if lbp else 4
    used: list = []
    for node in st.iter("internalNodes"):
        nums = (node.text or "").split()
        for q in range(0, len(nums), per):
            f = int(nums[q + 2])
            if f not in used:
                used.append(f)
    used.sort()
    remap = {f: i for i, f in enumerate(used)}
    for node in st.iter("internalNodes"):
        nums = (node.text or "").split()
        for q in range(0, len(nums), per):
            nums[q + 2] = str(remap[int(nums[q + 2])])
        node.text = " ".join(nums)
    feats = casc.find("features")
    assert feats is not None
    keep = [f for i, f in enumerate(list(feats)) if i in remap]
    for f in list(feats):
        feats.remove(f)
    for f in keep:
        feats.append(f)
    return b'<?xml version="1.0"?>\n' + ET.tostring(tree.getroot())


def cut_old_layout(src: str, stages: int) -> bytes:
    tree = ET.parse(src)
    top = list(tree.getroot())[0]
    st = top.find("stages")
    assert st is not None
    for extra in list(st)[stages:]:
        st.remove(extra)
    return b'<?xml version="1.0"?>\n' + ET.tostring(tree.getroot())


def trained_cascades(out: Path) -> None:
    from ahcc_native.train.cascade import train_cascade

    from fuzzlib import tiny_positives

    greys = [cv2.cvtColor(f, cv2.COLOR_BGR2GRAY) for f in _frames()]
    pos = tiny_positives(greys, 60, crop=40)
    negs = [cv2.resize(g, None, fx=0.25, fy=0.25, interpolation=cv2.INTER_AREA) for g in greys]
    tmp = out / "_train"
    for feat, mode, depth in (("HAAR", "BASIC", 1), ("HAAR", "ALL", 2), ("LBP", "BASIC", 1)):
        r = train_cascade(pos, negs, tmp / f"{feat}{mode}{depth}", stages=3, feature=feat, mode=mode,
                          width=12, height=12, max_depth=depth, num_pos=50, num_neg=60, max_weak=4, progress=None,
                          threads=1)
        shutil.copy(r.cascade, out / f"trained_{feat.lower()}_{mode.lower()}_d{depth}.xml")
    shutil.rmtree(tmp)


def plan_seeds(cascades: Path, out: Path) -> None:
    """Plans (pipeline.plan) of the short cascades in ``cascades`` and of a colour-only pipeline."""
    import ahcc_native as an
    from ahcc_native.pipeline.plan import plan_text

    out.mkdir(parents=True, exist_ok=True)
    for name in ("lbp_frontalface_improved_1st", "frontalface_default_2st", "russian_plate_tilted_1st", "old_licence_plate_1st"):
        det = an.Detector(cascade=str(cascades / f"{name}.xml"), stages=("hsv", "cascade"), profile="indoor", min_radius=6,
                          max_radius=24)
        (out / f"{name}.plan").write_text(plan_text(det))
    (out / "colour_only.plan").write_text(plan_text(an.Detector(model="orange", stages=("hull", "hsv"), profile="indoor",
                                                               border=8)))


def main() -> None:
    from ahcc_native.data import opencv_cascade
    from ahcc_native.train.samples import write_vec

    if CORPUS.exists():
        shutil.rmtree(CORPUS)
    if ASSETS.exists():
        shutil.rmtree(ASSETS)
    for t in ("cascade_xml", "vec", "datasets", "image_api", "plan"):
        (CORPUS / t).mkdir(parents=True)
    ASSETS.mkdir()
    frames = _frames()

    c = CORPUS / "cascade_xml"
    (c / "frontalface_default_2st.xml").write_bytes(cut_new_layout(opencv_cascade("haarcascade_frontalface_default.xml"), 2))
    (c / "russian_plate_tilted_1st.xml").write_bytes(cut_new_layout(opencv_cascade("haarcascade_russian_plate_number.xml"), 1))
    (c / "lefteye_2splits_1st.xml").write_bytes(cut_new_layout(opencv_cascade("haarcascade_lefteye_2splits.xml"), 1))
    (c / "lbp_frontalface_improved_1st.xml").write_bytes(cut_new_layout(opencv_cascade("lbpcascade_frontalface_improved.xml"), 1))
    (c / "old_licence_plate_1st.xml").write_bytes(cut_old_layout(opencv_cascade("haarcascade_licence_plate_rus_16stages.xml"), 1))
    trained_cascades(c)

    plan_seeds(c, CORPUS / "plan")

    greys = [cv2.cvtColor(f, cv2.COLOR_BGR2GRAY) for f in frames]
    v = CORPUS / "vec"
    for (w, h), n in (((12, 12), 3), ((24, 24), 2), ((24, 12), 2)):
        s = np.stack([cv2.resize(greys[k][100:196, 100:196], (w, h), interpolation=cv2.INTER_AREA) for k in range(n)])
        write_vec(v / f"crops_{w}x{h}.vec", s)
        (v / f"crops_{w}x{h}.vec").write_bytes(bytes([0 if w * h != 288 else 2]) + (v / f"crops_{w}x{h}.vec").read_bytes())

    ball = frames[2]  # orange_ball/68.jpg (sample_frames order: astronaut, 144, 68, ...); the ball is near (372, 204)
    ok, jpg = cv2.imencode(".jpg", ball[180:228, 340:404], [cv2.IMWRITE_JPEG_QUALITY, 80])
    assert ok
    (ASSETS / "a.jpg").write_bytes(jpg.tobytes())
    ok, png = cv2.imencode(".png", ball[300:340, 200:248])
    (ASSETS / "b.png").write_bytes(png.tobytes())

    from ahcc_native.data import SAMPLES

    d = CORPUS / "datasets"
    yolo = (SAMPLES / "robocup_msl" / "20190606_r2_cam0_20190606_204236.txt").read_bytes()
    classes = (SAMPLES / "robocup_msl" / "classes.txt").read_bytes()
    (d / "yolo_msl").write_bytes(b"\x00\xff" + yolo + b"\0" + b"0 0.5 0.5 0.2 0.3\n" + b"\0" + classes)
    (d / "yolo_cut").write_bytes(b"\x00\x80" + yolo + b"\0" + b"0 0.5 0.5 0.2 0.3\n")
    voc = (b"<annotation><folder>JPEGImages</folder><filename>a.jpg</filename><size><width>64</width>"
           b"<height>48</height><depth>3</depth></size><object><name>ball</name><bndbox><xmin>9</xmin><ymin>5</ymin>"
           b"<xmax>40</xmax><ymax>37</ymax></bndbox></object><object><name>robot</name><bndbox><xmin>1</xmin>"
           b"<ymin>1</ymin><xmax>3</xmax><ymax>3</ymax></bndbox></object></annotation>\n")
    (d / "voc").write_bytes(b"\x01\xff" + voc)
    (d / "info").write_bytes(b"\x02\xff" + b"# positives\na.jpg 1 8 4 32 32\nb.png 2 0 0 10 10 20 20 8 8\nt.jpg 0\n")
    (d / "info_cut").write_bytes(b"\x02\x40" + b"t.jpg 1 1 1 5 5\n")
    (d / "bg").write_bytes(b"\x03\xff" + b"a.jpg\nb.png\n\n# comment\nt.jpg\n")
    (d / "bg_cut").write_bytes(b"\x03\x10" + b"t.jpg\na.jpg\n")

    im = CORPUS / "image_api"
    crops = {"ball": ball[180:204, 360:384], "turf": frames[5][400:424, 300:324], "white": frames[6][200:224, 200:224]}
    for fn in range(10):
        for name, crop in crops.items():
            # function index, then bytes that the provider reads as dtype/shape/layout choices and parameters
            head = bytes([fn, 0, 7, 24, 24, 0, 1, 1, 2, 2, 3, 3, 8, 8, 8, 8])
            (im / f"f{fn}_{name}").write_bytes(head + np.ascontiguousarray(crop).tobytes())


if __name__ == "__main__":
    sys.exit(main())
