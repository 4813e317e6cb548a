"""Procedurally rendered ball scenes with YOLO labels (``ahcc synth``).

Each scene is drawn from its own generator ``numpy.random.default_rng([seed, index])``, so scene ``i``
is the same whatever ``n`` is, and the same seed gives the same files (OpenCV's encoders are
deterministic for the same build).

What a scene holds:

* a background: ``"field"`` (green turf: a hue-jittered base, mowing stripes, low-frequency and
  per-pixel noise, white lines and arcs, a wall/crowd band above a random horizon) or ``"clutter"``
  (an indoor scene: a carpet-grey or random base with random rectangles, ellipses and gradients);
* round non-ball distractors: flat discs (ball colours included), rings, and shaded spheres in hues
  far from the ball's;
* 0..``max_balls`` balls: spheres with Lambert + specular shading under a random light, anti-aliased
  (rendered at 4x and reduced), ``"orange"`` (hue 5..30, saturated) or ``"white"`` (black patches
  around the 12 vertices of a randomly rotated icosahedron, a football's pentagons); with a soft
  shadow on fields, a random Gaussian or motion blur, partial occlusion (a dark robot-leg-like
  polygon over up to ~40 % of the ball) in some scenes; radius log-uniform in ``[min_r, max_r]``,
  shrunk towards the horizon on fields;
* whole-frame brightness / contrast jitter and Gaussian noise.

Labels: ``labels/<stem>.txt`` lines ``0 cx cy w h`` (normalised), the ball's full square extent
(occluded parts included) clipped to the frame; balls more than half outside the frame are not drawn.
A scene without a ball has an empty label file (a hard negative: distractors only). ``classes.txt``
names class 0 ``ball``, so ``datasets.load(out)`` reads the folder as ``"yolo"``.
"""

from __future__ import annotations

import math
from pathlib import Path
from dataclasses import dataclass
from typing import Any, List, Optional, Sequence, Tuple, Union

import cv2
import numpy as np

__all__ = ["BALLS", "BACKGROUNDS", "MAX_BALLS", "PATTERNS", "Backdrop", "backdrops", "render_scene", "generate", "sheet"]

BALLS = ("orange", "white")
#: The most rendered balls ``generate`` puts in one scene.
MAX_BALLS = 20
BACKGROUNDS = ("field", "clutter")
#: what a white ball wears: a 32-panel ball's black pentagons, a modern design's few large patches
#: and curved bands, coloured pentagons, or nothing
PATTERNS = ("pentagons", "modern", "coloured", "plain")
Box = Tuple[int, int, int, int]


def _hsv_to_bgr(h: float, s: float, v: float) -> Tuple[float, float, float]:
    px = np.array([[[int(h) % 180, int(np.clip(s, 0, 255)), int(np.clip(v, 0, 255))]]], np.uint8)
    b, g, r = cv2.cvtColor(px, cv2.COLOR_HSV2BGR)[0, 0]
    return float(b), float(g), float(r)


def _smooth_noise(rng: np.random.Generator, h: int, w: int, cell: int) -> np.ndarray:
    """Noise in [-1, 1] that varies over about ``cell`` pixels (bilinear-upsampled random grid)."""
    g = rng.uniform(-1, 1, (h // cell + 2, w // cell + 2)).astype(np.float32)
    return np.asarray(cv2.resize(g, (w, h), interpolation=cv2.INTER_CUBIC))


def _field(rng: np.random.Generator, w: int, h: int) -> Tuple[np.ndarray, int]:
    """A turf frame (float32 BGR) and the horizon row (0 when the field fills the frame)."""
    hue, sat, val = rng.uniform(38, 70), rng.uniform(90, 200), rng.uniform(90, 170)
    base = np.array(_hsv_to_bgr(hue, sat, val), np.float32)
    img = np.empty((h, w, 3), np.float32)
    img[:] = base
    # mowing stripes, along a random direction
    ang = rng.uniform(0, np.pi)
    period = rng.uniform(40, 140)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    stripe = np.sign(np.sin((xx * np.cos(ang) + yy * np.sin(ang)) * (2 * np.pi / period)))
    shade = 1.0 + rng.uniform(0.03, 0.12) * stripe + 0.08 * _smooth_noise(rng, h, w, 60) + 0.05 * rng.standard_normal((h, w)).astype(np.float32)
    img *= shade[..., None]
    # white lines and arcs
    thick = int(rng.integers(2, 7))
    white = (float(rng.uniform(200, 250)),) * 3
    for _ in range(int(rng.integers(1, 4))):
        p0 = (int(rng.integers(-w // 2, w + w // 2)), int(rng.integers(0, h)))
        p1 = (int(rng.integers(-w // 2, w + w // 2)), int(rng.integers(0, h)))
        cv2.line(img, p0, p1, white, thick, cv2.LINE_AA)
    if rng.random() < 0.5:
        c = (int(rng.integers(0, w)), int(rng.integers(0, h)))
        ax = (int(rng.integers(60, 400)), int(rng.integers(30, 200)))
        cv2.ellipse(img, c, ax, float(rng.uniform(0, 180)), 0, 360, white, thick, cv2.LINE_AA)
    horizon = int(rng.integers(0, h // 3)) if rng.random() < 0.6 else 0
    if horizon:
        band = _clutter(rng, w, horizon)
        img[:horizon] = band
    return img, horizon


def _clutter(rng: np.random.Generator, w: int, h: int) -> np.ndarray:
    """An indoor / off-field frame (float32 BGR): a base with rectangles, ellipses and a gradient."""
    if rng.random() < 0.5:
        g = rng.uniform(90, 170)
        base = np.array([g + rng.uniform(-8, 8) for _ in range(3)], np.float32)  # carpet grey
    else:
        base = np.array(_hsv_to_bgr(rng.uniform(0, 180), rng.uniform(0, 120), rng.uniform(60, 200)), np.float32)
    img = np.empty((h, w, 3), np.float32)
    img[:] = base
    for _ in range(int(rng.integers(4, 14))):
        col = _hsv_to_bgr(rng.uniform(0, 180), rng.uniform(0, 200), rng.uniform(30, 240))
        x0, y0 = int(rng.integers(-40, w)), int(rng.integers(-40, h))
        if rng.random() < 0.6:
            cv2.rectangle(img, (x0, y0), (x0 + int(rng.integers(10, w // 2)), y0 + int(rng.integers(10, max(h // 2, 11)))), col, -1)
        else:
            cv2.ellipse(img, (x0, y0), (int(rng.integers(10, 160)), int(rng.integers(5, 80))), float(rng.uniform(0, 180)),
                        0, 360, col, -1, cv2.LINE_AA)
    gx = np.linspace(rng.uniform(0.7, 1.0), rng.uniform(1.0, 1.3), w, dtype=np.float32)
    img *= gx[None, :, None]
    img *= (1.0 + 0.06 * _smooth_noise(rng, h, w, 40))[..., None]
    return img


def _icosahedron() -> np.ndarray:
    t = (1 + 5 ** 0.5) / 2
    v = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
                  [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]], np.float64)
    out: np.ndarray = v / np.linalg.norm(v, axis=1, keepdims=True)
    return out


def _rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.standard_normal((3, 3)))
    out: np.ndarray = q * np.sign(np.diag(r))
    return out


def _panels(rng: np.random.Generator, normal: np.ndarray, pattern: str) -> np.ndarray:
    """Where a white ball of ``pattern`` is dark: a bool map over the sphere's ``normal`` grid (H, W, 3)."""
    flat = normal.reshape(-1, 3)
    rot = _rotation(rng)
    if pattern in ("pentagons", "coloured"):  # the 12 pentagons of a 32-panel ball
        centres = _icosahedron() @ rot.T
        near = (flat @ centres.T).max(axis=1)
        dots: np.ndarray = (near > math.cos(rng.uniform(0.28, 0.36))).reshape(normal.shape[:2])
        return dots
    if pattern == "modern":  # a few large curved patches and bands, as on 6- to 20-panel designs
        dark = np.zeros(len(flat), bool)
        for _ in range(int(rng.integers(3, 7))):
            centre = rot @ rng.standard_normal(3)
            centre /= np.linalg.norm(centre)
            dark |= flat @ centre > math.cos(rng.uniform(0.2, 0.5))
        for _ in range(int(rng.integers(0, 3))):  # a curved band along part of a great circle
            axis = rng.standard_normal(3)
            axis /= np.linalg.norm(axis)
            along = rng.standard_normal(3)
            along -= axis * (along @ axis)
            along /= np.linalg.norm(along)
            dark |= (np.abs(flat @ axis) < rng.uniform(0.05, 0.15)) & (flat @ along > rng.uniform(-0.2, 0.5))
        return dark.reshape(normal.shape[:2])
    return np.zeros(normal.shape[:2], bool)  # plain


def _sphere(rng: np.random.Generator, r: float, colour: Tuple[float, float, float], white: bool,
            light: np.ndarray, pattern: str = "pentagons") -> Tuple[np.ndarray, np.ndarray]:
    """A shaded sphere patch (float32 BGR, side ``2 * ceil(r) + 2``) and its alpha (float32 0..1).

    A ``white`` sphere carries ``pattern`` (one of PATTERNS): black pentagons, modern patches,
    coloured pentagons or none.
    """
    ss = 4
    side = 2 * int(math.ceil(r)) + 2
    n = side * ss
    c = n / 2.0
    yy, xx = np.mgrid[0:n, 0:n].astype(np.float64)
    dx, dy = (xx + 0.5 - c) / (r * ss), (yy + 0.5 - c) / (r * ss)
    d2 = dx * dx + dy * dy
    inside = d2 <= 1.0
    dz = np.sqrt(np.clip(1.0 - d2, 0.0, 1.0))
    normal = np.stack([dx, dy, dz], axis=-1)
    diffuse = np.clip(normal @ light, 0.0, 1.0)
    refl = 2 * diffuse[..., None] * normal - light
    spec = np.clip(refl[..., 2], 0, 1) ** rng.uniform(8, 30) * rng.uniform(0.1, 0.5)
    ambient = rng.uniform(0.25, 0.45)
    albedo = np.empty((n, n, 3))
    albedo[:] = colour
    if white:
        patch = _panels(rng, normal, pattern)
        if pattern == "coloured":
            albedo[patch] = _hsv_to_bgr(rng.uniform(0, 180), rng.uniform(150, 255), rng.uniform(60, 200))
        else:
            albedo[patch] = rng.uniform(15, 45)
    shade = ambient + (1 - ambient) * diffuse
    img = albedo * shade[..., None] + 255.0 * spec[..., None] * inside[..., None]
    img[~inside] = 0
    small = cv2.resize(img.astype(np.float32), (side, side), interpolation=cv2.INTER_AREA)
    alpha = cv2.resize(inside.astype(np.float32), (side, side), interpolation=cv2.INTER_AREA)
    # un-premultiply so that compositing with alpha gives the anti-aliased edge
    small = small / np.maximum(alpha, 1e-6)[..., None]
    return small, alpha


def _composite(img: np.ndarray, patch: np.ndarray, alpha: np.ndarray, x0: int, y0: int) -> None:
    H, W = img.shape[:2]
    ph, pw = alpha.shape
    ax0, ay0, ax1, ay1 = max(x0, 0), max(y0, 0), min(x0 + pw, W), min(y0 + ph, H)
    if ax1 <= ax0 or ay1 <= ay0:
        return
    a = alpha[ay0 - y0:ay1 - y0, ax0 - x0:ax1 - x0, None]
    p = patch[ay0 - y0:ay1 - y0, ax0 - x0:ax1 - x0]
    img[ay0:ay1, ax0:ax1] = img[ay0:ay1, ax0:ax1] * (1 - a) + p * a


def _blur(rng: np.random.Generator, patch: np.ndarray, alpha: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    u = rng.random()
    if u < 0.4:
        return patch, alpha
    pad = 6
    p = cv2.copyMakeBorder(patch * alpha[..., None], pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    a = cv2.copyMakeBorder(alpha, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    if u < 0.75:
        s = rng.uniform(0.6, 2.0)
        p, a = cv2.GaussianBlur(p, (0, 0), s), cv2.GaussianBlur(a, (0, 0), s)
    else:
        k = int(rng.integers(3, 10))
        line = np.zeros((k, k), np.float32)
        line[k // 2, :] = 1.0 / k
        m = cv2.getRotationMatrix2D(((k - 1) / 2.0, (k - 1) / 2.0), float(rng.uniform(0, 180)), 1.0)
        kern = np.asarray(cv2.warpAffine(line, m, (k, k)), np.float32)
        kern /= max(float(kern.sum()), 1e-6)
        p, a = cv2.filter2D(p, -1, kern), cv2.filter2D(a, -1, kern)
    return p / np.maximum(a, 1e-6)[..., None], a


def _ball_colour(rng: np.random.Generator, ball: str) -> Tuple[float, float, float]:
    if ball == "orange":
        return _hsv_to_bgr(rng.uniform(5, 30), rng.uniform(170, 255), rng.uniform(200, 255))
    g = rng.uniform(225, 250)
    return (g, g - rng.uniform(0, 8), g - rng.uniform(0, 8))


def _distractor(rng: np.random.Generator, img: np.ndarray, ball: str, light: np.ndarray) -> None:
    H, W = img.shape[:2]
    r = float(np.exp(rng.uniform(np.log(5), np.log(60))))
    cx, cy = int(rng.integers(0, W)), int(rng.integers(0, H))
    kind = rng.random()
    if kind < 0.4:  # a flat disc, sometimes in the ball's colour
        col = _ball_colour(rng, ball) if rng.random() < 0.5 else _hsv_to_bgr(rng.uniform(0, 180), rng.uniform(0, 255), rng.uniform(40, 255))
        cv2.circle(img, (cx, cy), int(r), col, -1, cv2.LINE_AA)
    elif kind < 0.7:  # a ring
        col = _hsv_to_bgr(rng.uniform(0, 180), rng.uniform(0, 255), rng.uniform(80, 255))
        cv2.circle(img, (cx, cy), int(r), col, int(rng.integers(2, 6)), cv2.LINE_AA)
    else:  # a shaded sphere of another colour (blue..purple, or red-magenta; never orange or white)
        hue = rng.uniform(95, 165)
        patch, alpha = _sphere(rng, r, _hsv_to_bgr(hue, rng.uniform(120, 255), rng.uniform(120, 240)), False, light)
        _composite(img, patch, alpha, cx - patch.shape[1] // 2, cy - patch.shape[0] // 2)


def _occlude(rng: np.random.Generator, img: np.ndarray, cx: float, cy: float, r: float) -> None:
    """A dark, robot-leg-like quadrilateral entering the ball from one side, covering up to ~40 %."""
    ang = rng.uniform(0, 2 * np.pi)
    depth = rng.uniform(0.2, 0.7) * r  # how far past the ball's edge it reaches
    ux, uy = math.cos(ang), math.sin(ang)
    px, py = -uy, ux
    edge = (cx + ux * (r - depth), cy + uy * (r - depth))
    far = 4 * r + 40
    half = r * rng.uniform(1.0, 2.5)
    pts = np.array([[edge[0] + px * half, edge[1] + py * half], [edge[0] - px * half, edge[1] - py * half],
                    [edge[0] - px * half + ux * far, edge[1] - py * half + uy * far],
                    [edge[0] + px * half + ux * far, edge[1] + py * half + uy * far]], np.int32)
    g = rng.uniform(20, 70)
    cv2.fillConvexPoly(img, pts, (g, g, g + rng.uniform(0, 20)), cv2.LINE_AA)


@dataclass(frozen=True)
class Backdrop:
    """A real frame to render balls into: BGR uint8 ``image`` at the scene's size and the ball
    ``boxes`` it already shows (``x, y, w, h``), which stay labels and which new balls keep clear of."""

    image: np.ndarray
    boxes: Tuple[Box, ...] = ()


def _field_points(img: np.ndarray) -> np.ndarray:
    """(N, 2) ``x, y`` of the pixels of ``img`` (BGR uint8) inside the ``field`` profile, eroded a little."""
    from ..pipeline.color import PROFILES

    field = PROFILES["field"]
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    green = cv2.inRange(hsv, np.array(field.lower, np.uint8), np.array(field.upper, np.uint8))
    green = cv2.erode(green, np.ones((9, 9), np.uint8))
    ys, xs = np.nonzero(green[::4, ::4])
    return np.stack([xs * 4, ys * 4], axis=1)


def _overlaps(box: Tuple[float, float, float, float], others: Sequence[Box]) -> bool:
    x0, y0, x1, y1 = box
    return any(x0 < ox + ow and ox < x1 and y0 < oy + oh and oy < y1 for ox, oy, ow, oh in others)


def render_scene(rng: np.random.Generator, ball: str = "orange", size: Tuple[int, int] = (640, 480),
                 background: Optional[str] = None, max_balls: int = 2, min_r: float = 6.0, max_r: float = 70.0,
                 negative: bool = False, pattern: str = "pentagons", backdrop: Optional[Backdrop] = None,
                 with_masks: bool = False) -> Any:
    """One scene: a BGR uint8 (H, W, 3) image and its ball boxes ``(x, y, w, h)`` (see the module docstring).

    ``background`` None picks field (70 %) or clutter; ``negative=True`` draws no ball. ``pattern``
    (one of PATTERNS) dresses white balls. With a ``backdrop`` the scene is that real frame (its size
    must be ``size``): new balls go on its field-coloured pixels where it has some, clear of the balls
    it already shows, and those balls come first among the boxes. ``with_masks=True`` returns a third
    element: per rendered ball, the bool (H, W) mask of its disc before any occlusion (kept balls have
    none), the ground truth that the labels are checked against.
    """
    if ball not in BALLS:
        raise ValueError(f"ball must be one of {', '.join(BALLS)}, got {ball!r}")
    if background is not None and background not in BACKGROUNDS:
        raise ValueError(f"background must be None or one of {', '.join(BACKGROUNDS)}, got {background!r}")
    if pattern not in PATTERNS:
        raise ValueError(f"pattern must be one of {', '.join(PATTERNS)}, got {pattern!r}")
    W, H = int(size[0]), int(size[1])
    if W < 32 or H < 32:
        raise ValueError(f"size must be at least (32, 32), got {size!r}")
    if not 1.0 <= min_r <= max_r:
        raise ValueError(f"need 1 <= min_r <= max_r, got min_r={min_r!r}, max_r={max_r!r}")
    if backdrop is not None:
        if backdrop.image.dtype != np.uint8 or backdrop.image.shape != (H, W, 3):
            raise ValueError(f"backdrop.image must be uint8 ({H}, {W}, 3), got {backdrop.image.dtype} {backdrop.image.shape}")
        bg, horizon = "real", 0
        img: np.ndarray = backdrop.image.astype(np.float32)
        spots = _field_points(backdrop.image)
    else:
        bg = background or ("field" if rng.random() < 0.7 else "clutter")
        if bg == "field":
            img, horizon = _field(rng, W, H)
        else:
            img, horizon = _clutter(rng, W, H), 0
    la = rng.uniform(0, 2 * np.pi)
    light = np.array([math.cos(la) * 0.6, -abs(math.sin(la)) * 0.6 - 0.2, 0.75])
    light /= np.linalg.norm(light)
    for _ in range(int(rng.integers(1, 5)) if bg != "real" else int(rng.integers(0, 3))):
        _distractor(rng, img, ball, light)
    kept: List[Box] = list(backdrop.boxes) if backdrop is not None else []
    boxes: List[Box] = list(kept)
    masks: List[np.ndarray] = []
    n_balls = 0 if negative else int(rng.integers(1, max_balls + 1)) if max_balls > 1 else 1
    for _ in range(n_balls):
        r = float(np.exp(rng.uniform(np.log(min_r), np.log(max_r))))
        if bg == "real":
            if len(spots):
                cx, cy = (float(v) + rng.uniform(0, 4) for v in spots[int(rng.integers(0, len(spots)))])
            else:
                cx, cy = rng.uniform(0, W), rng.uniform(0, H)
            r = max(min_r, r * (0.4 + 0.6 * cy / H))  # higher in the frame, farther away
        else:
            cy = rng.uniform(horizon, H)
            if bg == "field" and horizon < H:  # farther up the field, smaller
                r = max(min_r, r * (0.4 + 0.6 * (cy - horizon) / (H - horizon)))
            cx = rng.uniform(0, W)
        x0, y0, x1, y1 = cx - r, cy - r, cx + r, cy + r
        vis = (min(x1, W) - max(x0, 0)) * (min(y1, H) - max(y0, 0)) / (4 * r * r)
        if vis < 0.5 or _overlaps((x0, y0, x1, y1), kept):
            continue
        if bg != "clutter":  # a soft contact shadow
            ell = np.zeros((H, W), np.float32)
            cv2.ellipse(ell, (int(cx + r * 0.2), int(cy + r * 0.85)), (int(r * 1.0), max(int(r * 0.3), 1)), 0, 0, 360, 1.0, -1)
            sh = cv2.GaussianBlur(ell, (0, 0), max(r * 0.2, 1.0))
            img *= (1.0 - 0.45 * sh)[..., None]
        patch, alpha = _sphere(rng, r, _ball_colour(rng, ball), ball == "white", light, pattern)
        patch, alpha = _blur(rng, patch, alpha)
        px0, py0 = int(round(cx)) - patch.shape[1] // 2, int(round(cy)) - patch.shape[0] // 2
        _composite(img, patch, alpha, px0, py0)
        if with_masks:
            m = np.zeros((H, W), np.float32)
            _composite(m[..., None], np.ones(alpha.shape + (1,), np.float32), alpha, px0, py0)
            masks.append(m >= 0.5)
        if rng.random() < 0.25:
            _occlude(rng, img, cx, cy, r)
        bx0, by0 = max(int(round(x0)), 0), max(int(round(y0)), 0)
        bx1, by1 = min(int(round(x1)), W), min(int(round(y1)), H)
        boxes.append((bx0, by0, bx1 - bx0, by1 - by0))
    # whole frame: contrast / brightness, noise, sometimes a global blur
    img = img * rng.uniform(0.85, 1.15) + rng.uniform(-20, 20)
    img += rng.standard_normal(img.shape).astype(np.float32) * rng.uniform(1.0, 6.0)
    if rng.random() < 0.2:
        img = cv2.GaussianBlur(img, (0, 0), rng.uniform(0.5, 1.2))
    out = np.clip(img + 0.5, 0, 255).astype(np.uint8)
    return (out, boxes, masks) if with_masks else (out, boxes)


def backdrops(datasets: Sequence[Union[str, Path]], part: str = "train") -> List[Tuple[Path, np.ndarray]]:
    """The real frames that ``generate(backgrounds=...)`` may render into: ``(path, boxes)`` of the
    ``part`` split of every labelled set in ``datasets`` (see ``ahcc_native.data.datasets.load``).

    A frame's labelled balls stay labels of the scenes made from it. Frames that show a ball without
    boxes (image-level positives) are left out: their balls would become unlabelled "background".
    """
    from .datasets import load

    out: List[Tuple[Path, np.ndarray]] = []
    for d in datasets:
        for it in load(d).part(part):
            if len(it.boxes) == 0 and it.label is not False:
                continue
            out.append((it.path, it.boxes))
    if not out:
        raise ValueError(f"backgrounds: no usable frame in the {part} split of {', '.join(map(str, datasets))}")
    return out


def _crop_backdrop(rng: np.random.Generator, img: np.ndarray, boxes: np.ndarray, size: Tuple[int, int],
                   keep_balls: bool = True) -> Optional[Backdrop]:
    """A random crop of ``img`` at the scene's aspect (60-100 % of the largest), resized to ``size``,
    mirrored half the time; the balls more than half inside it stay, clipped. With ``keep_balls``
    False the crop must hold no part of a ball (ten tries; None when none does)."""
    W, H = size
    ih, iw = img.shape[:2]
    full = min(iw, ih * W / H)
    balls: List[Box] = [(int(x), int(y), int(w), int(h)) for x, y, w, h in np.asarray(boxes).reshape(-1, 4).tolist()]
    for _ in range(1 if keep_balls else 10):
        cw = full * rng.uniform(0.6, 1.0)
        ch = cw * H / W
        x0, y0 = rng.uniform(0, iw - cw), rng.uniform(0, ih - ch)
        if keep_balls or not _overlaps((x0, y0, x0 + cw, y0 + ch), balls):
            break
    else:
        return None
    fx = W / cw
    m = np.array([[fx, 0, -x0 * fx], [0, fx, -y0 * fx]], np.float64)
    flip = bool(rng.random() < 0.5)
    if flip:
        m = np.array([[-1, 0, W], [0, 1, 0]], np.float64) @ np.vstack([m, [0, 0, 1]])
    frame = cv2.warpAffine(img, m, (W, H), flags=cv2.INTER_AREA if fx < 1 else cv2.INTER_LINEAR,
                           borderMode=cv2.BORDER_REFLECT)
    kept: List[Box] = []
    for bx, by, bw, bh in balls:
        xs = sorted(((bx - x0) * fx, (bx + bw - x0) * fx))
        if flip:
            xs = sorted((W - xs[1], W - xs[0]))
        ys = ((by - y0) * fx, (by + bh - y0) * fx)
        cx0, cy0, cx1, cy1 = max(xs[0], 0), max(ys[0], 0), min(xs[1], W), min(ys[1], H)
        area = (xs[1] - xs[0]) * (ys[1] - ys[0])
        if cx1 > cx0 and cy1 > cy0 and (cx1 - cx0) * (cy1 - cy0) >= 0.5 * area:
            kept.append((int(round(cx0)), int(round(cy0)), int(round(cx1 - cx0)), int(round(cy1 - cy0))))
    return Backdrop(np.ascontiguousarray(frame), tuple(kept))


def generate(out: Union[str, Path], n: int, ball: str = "orange", seed: int = 0, size: Tuple[int, int] = (640, 480),
             negatives: float = 0.15, quality: int = 92, patterns: Sequence[str] = ("pentagons",),
             backgrounds: Sequence[Tuple[Union[str, Path], np.ndarray]] = (), real_share: float = 0.7,
             keep_balls: bool = True, show_progress: bool = False, max_balls: int = 2, on_field: bool = False) -> Path:
    """Write ``n`` scenes as ``out/images/synth_<ball>_<seed>_<i>.jpg`` + ``out/labels/*.txt`` + ``classes.txt``.

    A fraction ``negatives`` of the scenes (every scene whose own generator draws below it) has no
    rendered ball. White balls wear one of ``patterns`` (see PATTERNS), drawn per scene. With
    ``backgrounds`` (``(path, boxes)`` pairs, see ``backdrops``) a share ``real_share`` of the scenes
    renders into a random crop of one of those real frames, keeping the balls it shows as labels
    (``keep_balls=False``: a crop clear of them, so that only rendered balls are labels; a scene
    whose frame has no such crop is rendered on a synthetic background).
    A scene holds 1..``max_balls`` (at most ``MAX_BALLS``) rendered balls. With ``on_field`` they stand on the turf, as a robot's
    camera sees them: a real frame's crop that shows no field-coloured pixel is drawn again (up to ten
    times, then the scene is a rendered field), and a scene without a real frame is a rendered field,
    never clutter. These choices come from a second generator ``default_rng([seed, i, 1])``, so the
    defaults give the same scenes as before they existed. Returns ``out``.
    """
    from .._internal.validate import check_int
    from .datasets import read_image
    from .._internal.progress import progress

    n = check_int("n", n, minimum=1)
    seed = check_int("seed", seed, minimum=0)
    max_balls = check_int("max_balls", max_balls, minimum=1)
    if max_balls > MAX_BALLS:
        raise ValueError(f"max_balls must be at most {MAX_BALLS}, got {max_balls}")
    if not isinstance(on_field, bool):
        raise TypeError(f"on_field must be a bool, got {type(on_field).__name__}")
    if ball not in BALLS:
        raise ValueError(f"ball must be one of {', '.join(BALLS)}, got {ball!r}")
    if not 0.0 <= float(negatives) <= 1.0:
        raise ValueError(f"negatives must be in [0, 1], got {negatives!r}")
    if not 0.0 <= float(real_share) <= 1.0:
        raise ValueError(f"real_share must be in [0, 1], got {real_share!r}")
    patterns = tuple(patterns)
    bad = [q for q in patterns if q not in PATTERNS]
    if not patterns or bad:
        raise ValueError(f"patterns must be a non-empty subset of {', '.join(PATTERNS)}, got {list(patterns)!r}")
    root = Path(out)
    (root / "images").mkdir(parents=True, exist_ok=True)
    (root / "labels").mkdir(parents=True, exist_ok=True)
    (root / "classes.txt").write_text("ball\n")
    W, H = int(size[0]), int(size[1])
    steps: Any = range(n)
    if show_progress:
        steps = progress(steps, desc="synth", total=n)
    for i in steps:
        rng = np.random.default_rng([seed, i])
        pick = np.random.default_rng([seed, i, 1])
        neg = bool(rng.random() < negatives)
        pattern = patterns[int(pick.integers(0, len(patterns)))] if len(patterns) > 1 else patterns[0]
        backdrop = None
        if backgrounds and pick.random() < real_share:
            path, bxs = backgrounds[int(pick.integers(0, len(backgrounds)))]
            backdrop = _crop_backdrop(pick, read_image(path), bxs, (W, H), keep_balls)
            for _ in range(10 if on_field else 0):  # a crop that shows the field for the balls to stand on
                if backdrop is not None and len(_field_points(backdrop.image)):
                    break
                path, bxs = backgrounds[int(pick.integers(0, len(backgrounds)))]
                backdrop = _crop_backdrop(pick, read_image(path), bxs, (W, H), keep_balls)
            if on_field and (backdrop is None or not len(_field_points(backdrop.image))):
                backdrop = None
        img, boxes = render_scene(rng, ball, (W, H), background="field" if on_field and backdrop is None else None,
                                  max_balls=max_balls, negative=neg, pattern=pattern, backdrop=backdrop)
        stem = f"synth_{ball}_{seed}_{i:05d}"
        if not cv2.imwrite(str(root / "images" / (stem + ".jpg")), img, [cv2.IMWRITE_JPEG_QUALITY, int(quality)]):
            raise ValueError(f"out: cannot write {root / 'images' / (stem + '.jpg')}")
        lines = [f"0 {(x + w / 2) / W:.6f} {(y + h / 2) / H:.6f} {w / W:.6f} {h / H:.6f}" for x, y, w, h in boxes]
        (root / "labels" / (stem + ".txt")).write_text("".join(ln + "\n" for ln in lines))
    return root


def sheet(root: Union[str, Path], out: Union[str, Path], scenes: int = 8, balls: int = 48, tile: int = 72) -> Path:
    """A picture sheet of a labelled set (``root``, any layout ``datasets.load`` reads) for a person
    to look at: ``scenes`` whole frames with their boxes drawn, then ``balls`` crops around labelled
    balls (the box with a quarter of margin), all at ``tile`` px. Written to ``out`` (PNG or JPEG)."""
    from .datasets import load, read_image

    items = load(root).items
    if not items:
        raise ValueError(f"root: no images in {root}")
    cols = 8
    thumbs: List[np.ndarray] = []
    for it in items[:: max(1, len(items) // max(scenes, 1))][:scenes]:
        img = read_image(it.path).copy()
        for x, y, w, h in it.boxes.tolist():
            cv2.rectangle(img, (x, y), (x + w - 1, y + h - 1), (0, 0, 255), 2)
        th = tile * 2
        thumbs.append(cv2.resize(img, (th * img.shape[1] // img.shape[0], th), interpolation=cv2.INTER_AREA))
    crops: List[np.ndarray] = []
    with_balls = [it for it in items if len(it.boxes)]
    for it in with_balls[:: max(1, len(with_balls) // max(balls, 1))]:
        img = read_image(it.path)
        for x, y, w, h in it.boxes.tolist()[:1]:
            m = max(w, h) // 4 + 2
            c = img[max(y - m, 0):y + h + m, max(x - m, 0):x + w + m]
            crops.append(cv2.resize(c, (tile, tile), interpolation=cv2.INTER_AREA if c.shape[0] > tile else cv2.INTER_LINEAR))
        if len(crops) >= balls:
            break
    width = cols * tile
    rows: List[np.ndarray] = []
    line: List[np.ndarray] = []
    for t in thumbs:
        if sum(x.shape[1] for x in line) + t.shape[1] > width and line:
            rows.append(_pad_row(line, width))
            line = []
        line.append(t[:, :width])
    if line:
        rows.append(_pad_row(line, width))
    for k in range(0, len(crops), cols):
        rows.append(_pad_row(crops[k:k + cols], width))
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), np.vstack(rows)):
        raise ValueError(f"out: cannot write {path} (use .png or .jpg)")
    return path


def _pad_row(tiles: Sequence[np.ndarray], width: int) -> np.ndarray:
    row = np.hstack(list(tiles))
    return cv2.copyMakeBorder(row, 0, 0, 0, width - row.shape[1], cv2.BORDER_CONSTANT, value=(40, 40, 40))
