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
from typing import List, Optional, Tuple, Union

import cv2
import numpy as np

__all__ = ["BALLS", "BACKGROUNDS", "render_scene", "generate"]

BALLS = ("orange", "white")
BACKGROUNDS = ("field", "clutter")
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


def _sphere(rng: np.random.Generator, r: float, colour: Tuple[float, float, float], white: bool,
            light: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """A shaded sphere patch (float32 BGR, side ``2 * ceil(r) + 2``) and its alpha (float32 0..1)."""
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
        rot = _rotation(rng)
        centres = _icosahedron() @ rot.T
        near = (normal.reshape(-1, 3) @ centres.T).max(axis=1).reshape(n, n)
        patch = near > math.cos(rng.uniform(0.28, 0.36))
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


def render_scene(rng: np.random.Generator, ball: str = "orange", size: Tuple[int, int] = (640, 480),
                 background: Optional[str] = None, max_balls: int = 2, min_r: float = 6.0, max_r: float = 70.0,
                 negative: bool = False) -> Tuple[np.ndarray, List[Box]]:
    """One scene: a BGR uint8 (H, W, 3) image and its ball boxes ``(x, y, w, h)`` (see the module docstring).

    ``background`` None picks field (70 %) or clutter; ``negative=True`` draws no ball.
    """
    if ball not in BALLS:
        raise ValueError(f"ball must be one of {', '.join(BALLS)}, got {ball!r}")
    if background is not None and background not in BACKGROUNDS:
        raise ValueError(f"background must be None or one of {', '.join(BACKGROUNDS)}, got {background!r}")
    W, H = int(size[0]), int(size[1])
    if W < 32 or H < 32:
        raise ValueError(f"size must be at least (32, 32), got {size!r}")
    if not 1.0 <= min_r <= max_r:
        raise ValueError(f"need 1 <= min_r <= max_r, got min_r={min_r!r}, max_r={max_r!r}")
    bg = background or ("field" if rng.random() < 0.7 else "clutter")
    if bg == "field":
        img, horizon = _field(rng, W, H)
    else:
        img, horizon = _clutter(rng, W, H), 0
    la = rng.uniform(0, 2 * np.pi)
    light = np.array([math.cos(la) * 0.6, -abs(math.sin(la)) * 0.6 - 0.2, 0.75])
    light /= np.linalg.norm(light)
    for _ in range(int(rng.integers(1, 5))):
        _distractor(rng, img, ball, light)
    boxes: List[Box] = []
    n_balls = 0 if negative else int(rng.integers(1, max_balls + 1)) if max_balls > 1 else 1
    for _ in range(n_balls):
        r = float(np.exp(rng.uniform(np.log(min_r), np.log(max_r))))
        cy = rng.uniform(horizon, H)
        if bg == "field" and horizon < H:  # farther up the field, smaller
            r = max(min_r, r * (0.4 + 0.6 * (cy - horizon) / (H - horizon)))
        cx = rng.uniform(0, W)
        x0, y0, x1, y1 = cx - r, cy - r, cx + r, cy + r
        vis = (min(x1, W) - max(x0, 0)) * (min(y1, H) - max(y0, 0)) / (4 * r * r)
        if vis < 0.5:
            continue
        if bg == "field":  # a soft contact shadow
            ell = np.zeros((H, W), np.float32)
            cv2.ellipse(ell, (int(cx + r * 0.2), int(cy + r * 0.85)), (int(r * 1.0), max(int(r * 0.3), 1)), 0, 0, 360, 1.0, -1)
            sh = cv2.GaussianBlur(ell, (0, 0), max(r * 0.2, 1.0))
            img *= (1.0 - 0.45 * sh)[..., None]
        patch, alpha = _sphere(rng, r, _ball_colour(rng, ball), ball == "white", light)
        patch, alpha = _blur(rng, patch, alpha)
        _composite(img, patch, alpha, int(round(cx)) - patch.shape[1] // 2, int(round(cy)) - patch.shape[0] // 2)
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
    return np.clip(img + 0.5, 0, 255).astype(np.uint8), boxes


def generate(out: Union[str, Path], n: int, ball: str = "orange", seed: int = 0, size: Tuple[int, int] = (640, 480),
             negatives: float = 0.15, quality: int = 92) -> Path:
    """Write ``n`` scenes as ``out/images/synth_<ball>_<seed>_<i>.jpg`` + ``out/labels/*.txt`` + ``classes.txt``.

    A fraction ``negatives`` of the scenes (every scene whose own generator draws below it) has no
    ball. Returns ``out``.
    """
    from ._validate import check_int

    n = check_int("n", n, minimum=1)
    seed = check_int("seed", seed, minimum=0)
    if ball not in BALLS:
        raise ValueError(f"ball must be one of {', '.join(BALLS)}, got {ball!r}")
    if not 0.0 <= float(negatives) <= 1.0:
        raise ValueError(f"negatives must be in [0, 1], got {negatives!r}")
    root = Path(out)
    (root / "images").mkdir(parents=True, exist_ok=True)
    (root / "labels").mkdir(parents=True, exist_ok=True)
    (root / "classes.txt").write_text("ball\n")
    W, H = int(size[0]), int(size[1])
    for i in range(n):
        rng = np.random.default_rng([seed, i])
        neg = bool(rng.random() < negatives)
        img, boxes = render_scene(rng, ball, (W, H), negative=neg)
        stem = f"synth_{ball}_{seed}_{i:05d}"
        if not cv2.imwrite(str(root / "images" / (stem + ".jpg")), img, [cv2.IMWRITE_JPEG_QUALITY, int(quality)]):
            raise ValueError(f"out: cannot write {root / 'images' / (stem + '.jpg')}")
        lines = [f"0 {(x + w / 2) / W:.6f} {(y + h / 2) / H:.6f} {w / W:.6f} {h / H:.6f}" for x, y, w, h in boxes]
        (root / "labels" / (stem + ".txt")).write_text("".join(ln + "\n" for ln in lines))
    return root
