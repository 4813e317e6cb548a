"""The cv2-composed AHCC baseline: the paper's Algorithm 2 written with OpenCV 4.x calls only.

What a robot team would write without this package, and what ``ahcc bench`` compares against:

1. ``hsv = cv2.cvtColor(frame, COLOR_BGR2HSV)``; ``grey = cv2.cvtColor(frame, COLOR_BGR2GRAY)``.
2. Field: ``cv2.inRange(hsv, field)`` -> ``cv2.findContours`` (external) -> the largest contour ->
   ``cv2.convexHull`` -> ``cv2.fillConvexPoly`` on a zero mask -> ``cv2.dilate`` by ``margin`` pixels
   (a square kernel of side ``2 * margin + 1``). No field contour: the whole frame.
3. Ball colour: ``cv2.inRange(hsv, profile)`` AND the hull mask -> ``cv2.findContours`` (external);
   contours with ``cv2.contourArea`` >= ``min_blob_area`` are the candidates.
4. Each candidate's bounding box, grown by half its size on each side and clipped, is a region; the
   window sizes a candidate allows are ``[max(2 * min_radius, 0.75 * min side), min(2 * max_radius,
   2 * max side)]`` (as the pipeline's). Then, by ``scan``:

   * ``"masked"`` (the default, the issue's "masked detectMultiScale"): the grey frame with every pixel
     outside the regions set to 0 (``cv2.bitwise_and`` with the regions' mask) goes through one
     ``classifier.detectMultiScale(masked, scale_factor, min_neighbors, minSize, maxSize)`` with the
     smallest and largest size any candidate allows. cv2's detectMultiScale has no mask argument, so
     this is how a cv2 program runs the cascade "only on the candidate regions".
   * ``"crops"`` (a stronger baseline than the paper's): one ``detectMultiScale`` per region on its
     crop, at that candidate's sizes; windows are shifted back to frame coordinates. Overlapping
     regions can report the same ball twice; that is part of the naive composition.
5. Each window's patch, grown by a quarter of the window, goes through ``cv2.HoughCircles(patch,
   HOUGH_GRADIENT, 1, patch side, param1, param2, w // 4, 3 * w // 4)``; the first circle whose centre
   lies inside the window confirms it.

Returns ``[(x, y, w, h, cx, cy, r), ...]`` in the order found. Needs ``cv2.CascadeClassifier``: on
OpenCV 5 (which removed it) this raises RuntimeError saying so.
"""

from __future__ import annotations

from typing import Any, List, Tuple, Union

import numpy as np

from ..pipeline.color import HsvProfile, PROFILES

__all__ = ["cv2_ahcc", "cv2_classifier", "require_cv2_cascade"]

Ball = Tuple[int, int, int, int, float, float, float]


def require_cv2_cascade() -> Any:
    """The ``cv2`` module when it is a 4.x build with ``CascadeClassifier``, else RuntimeError."""
    import cv2

    major = int(str(cv2.__version__).split(".")[0])
    if major >= 5 or not hasattr(cv2, "CascadeClassifier"):
        raise RuntimeError(f"the cv2-composed baseline needs OpenCV 4.x with cv2.CascadeClassifier; this cv2 is "
                           f"{cv2.__version__} (OpenCV 5 removed the cascade classifier): install opencv-python-headless<5")
    return cv2


def cv2_classifier(path: str) -> Any:
    """``cv2.CascadeClassifier(path)``, refusing an unloadable file clearly."""
    cv2 = require_cv2_cascade()
    clf = cv2.CascadeClassifier(str(path))
    if clf.empty():
        raise ValueError(f"classifier: cv2.CascadeClassifier cannot load {path}")
    return clf


SCANS = ("masked", "crops")


def cv2_ahcc(frame: np.ndarray, classifier: Union[str, Any], profile: HsvProfile, field: HsvProfile = PROFILES["field"],
             scale_factor: float = 1.1, min_neighbors: int = 3, min_radius: int = 6, max_radius: int = 160,
             margin: int = 16, min_blob_area: int = 12, hough_param1: float = 100.0,
             hough_param2: float = 15.0, scan: str = "masked") -> List[Ball]:
    """Balls in a BGR uint8 frame by the cv2-only Algorithm 2 (see the module docstring; ``scan`` is
    ``"masked"`` or ``"crops"``).

    ``classifier``: a ``cv2.CascadeClassifier`` or a path to its XML file (loaded on every call if a
    path: pass the object when timing). ``profile``: the ball colour (``color.HsvProfile``; a wrapping
    hue is not supported by ``cv2.inRange`` and is refused).
    """
    cv2 = require_cv2_cascade()
    if isinstance(classifier, str):
        classifier = cv2_classifier(classifier)
    if not isinstance(profile, HsvProfile):
        raise TypeError(f"profile must be an HsvProfile, got {type(profile).__name__}")
    if profile.lower[0] > profile.upper[0]:
        raise ValueError(f"profile {profile.name}: a wrapping hue range is not expressible with one cv2.inRange")
    if not (isinstance(frame, np.ndarray) and frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3):
        raise ValueError("frame must be a uint8 BGR (H, W, 3) array")
    if scan not in SCANS:
        raise ValueError(f"scan must be one of {SCANS}, got {scan!r}")
    H, W = frame.shape[:2]
    hsv = cv2.cvtColor(frame, cv2.COLOR_BGR2HSV)
    grey = cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
    green = cv2.inRange(hsv, np.array(field.lower, np.uint8), np.array(field.upper, np.uint8))
    contours, _ = cv2.findContours(green, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    if contours:
        roi = np.zeros((H, W), np.uint8)
        cv2.fillConvexPoly(roi, cv2.convexHull(max(contours, key=cv2.contourArea)), 255)
        if margin:
            roi = cv2.dilate(roi, np.ones((2 * margin + 1, 2 * margin + 1), np.uint8))
    else:
        roi = np.full((H, W), 255, np.uint8)
    ball = cv2.bitwise_and(cv2.inRange(hsv, np.array(profile.lower, np.uint8), np.array(profile.upper, np.uint8)), roi)
    blobs, _ = cv2.findContours(ball, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    regions = []  # (x0, y0, x1, y1, lo, hi) per candidate
    for c in blobs:
        if cv2.contourArea(c) < min_blob_area:
            continue
        x, y, w, h = cv2.boundingRect(c)
        lo = max(2 * min_radius, int(0.75 * min(w, h)))
        hi = min(2 * max_radius, 2 * max(w, h))
        if lo > hi:
            continue
        gx, gy = (w + 1) // 2, (h + 1) // 2
        x0, y0, x1, y1 = max(x - gx, 0), max(y - gy, 0), min(x + w + gx, W), min(y + h + gy, H)
        if x1 - x0 >= lo and y1 - y0 >= lo:
            regions.append((x0, y0, x1, y1, lo, hi))
    found = []  # windows in frame coordinates
    if scan == "masked" and regions:
        keep = np.zeros((H, W), np.uint8)
        for x0, y0, x1, y1, _, _ in regions:
            keep[y0:y1, x0:x1] = 255
        lo, hi = min(r[4] for r in regions), max(r[5] for r in regions)
        wins = classifier.detectMultiScale(cv2.bitwise_and(grey, keep), scaleFactor=scale_factor,
                                           minNeighbors=min_neighbors, minSize=(lo, lo), maxSize=(hi, hi))
        found = np.asarray(wins).reshape(-1, 4).tolist()
    elif scan == "crops":
        for x0, y0, x1, y1, lo, hi in regions:
            wins = classifier.detectMultiScale(grey[y0:y1, x0:x1], scaleFactor=scale_factor,
                                               minNeighbors=min_neighbors, minSize=(lo, lo), maxSize=(hi, hi))
            found += [[wx + x0, wy + y0, ww, wh] for wx, wy, ww, wh in np.asarray(wins).reshape(-1, 4).tolist()]
    out: List[Ball] = []
    for wx, wy, ww, wh in found:
        m = max(ww // 4, 1)
        px, py = max(wx - m, 0), max(wy - m, 0)
        patch = grey[py:min(wy + wh + m, H), px:min(wx + ww + m, W)]
        circles = cv2.HoughCircles(patch, cv2.HOUGH_GRADIENT, 1, max(patch.shape), param1=hough_param1,
                                   param2=hough_param2, minRadius=max(ww // 4, 1), maxRadius=max(3 * ww // 4, 2))
        if circles is None:
            continue
        for cx, cy, r in np.asarray(circles).reshape(-1, 3).tolist():
            fx, fy = px + cx, py + cy
            if wx <= fx < wx + ww and wy <= fy < wy + wh:
                out.append((wx, wy, ww, wh, float(fx), float(fy), float(r)))
                break
    return out
