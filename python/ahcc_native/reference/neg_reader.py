"""Reference of the trainer's negative reader and of ``CascadeTrainer.mine`` (item 22 of the notes).

The reader walks the background images as traincascade's ``NegReader`` does; its state is the tuple
``CascadeTrainer.neg_state()`` returns: ``(image, round, offset_x, offset_y, point_x, point_y,
level_w, level_h, scale)``, with ``scale`` a float32. The rules, written out:

* Next image (from image -1 at the start): the images after the current one in list order,
  wrapping; each step adds ``last // count`` to ``round`` (``last`` = the index after the image
  looked at) and takes ``round %= width * height``. An image qualifies when the rotating offset
  ``ox = min(round % width, cols - width)``, ``oy = min(round // width, rows - height)`` is not
  negative; then ``scale = max((width + ox) / cols, (height + oy) / rows)`` and the level is
  ``int(scale * cols + 0.5)`` x ``int(scale * rows + 0.5)`` (float32 arithmetic).
* Next level: ``scale *= float32(sqrt 2)``; while ``scale <= 1`` the level is ``int(scale * cols)`` x
  ``int(scale * rows)``, else the next image. The level image is ``INTER_LINEAR_EXACT`` resizing of the
  background (``reference.resize.resize_linear_exact``; the image itself at its own size).
* Windows of a level, from ``(point_x, point_y)``: x steps by ``int(0.5 * width)`` while
  ``int(x + 1.5 * width) < level_w``, then x returns to ``offset_x`` and y steps by ``int(0.5 * height)``
  while ``int(y + 1.5 * height) < level_h``.
* Mining ``count`` windows: before each window, stop there if ``consumed > 0`` and
  ``(got + 1) / consumed <= min_acceptance``; else count it consumed and keep it when the cascade
  accepts it; stop after the window that makes ``got == count`` (the state then names the window after
  it, on the next level when it was the level's last).
"""

from __future__ import annotations

from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np

from .resize import resize_linear_exact

__all__ = ["NegReader", "mine"]

SQRT2 = np.float32(1.4142135623730950488016887242097)
State = Tuple[int, int, int, int, int, int, int, int, float]


class NegReader:
    """The reader over ``images`` (uint8 grey) for a ``width`` x ``height`` window."""

    def __init__(self, images: Sequence[np.ndarray], width: int, height: int, state: Optional[State] = None) -> None:
        self.images, self.w, self.h = list(images), width, height
        self.image, self.round, self.ox, self.oy, self.px, self.py, self.lw, self.lh = -1, 0, 0, 0, 0, 0, 0, 0
        self.scale = np.float32(0)
        if state is not None:
            (self.image, self.round, self.ox, self.oy, self.px, self.py, self.lw, self.lh), self.scale = state[:8], np.float32(state[8])

    def state(self) -> State:
        return (self.image, self.round, self.ox, self.oy, self.px, self.py, self.lw, self.lh, float(self.scale))

    def next_image(self) -> bool:
        count = len(self.images)
        last = self.image + 1
        for _ in range(count):
            cur = last
            last += 1
            self.round = (self.round + last // count) % (self.w * self.h)
            last %= count
            rows, cols = self.images[cur % count].shape
            ox, oy = min(self.round % self.w, cols - self.w), min(self.round // self.w, rows - self.h)
            if ox >= 0 and oy >= 0:
                self.image, self.ox, self.px, self.oy, self.py = cur % count, ox, ox, oy, oy
                self.scale = max(np.float32(self.w + ox) / np.float32(cols), np.float32(self.h + oy) / np.float32(rows))
                self.lw = int(self.scale * np.float32(cols) + np.float32(0.5))
                self.lh = int(self.scale * np.float32(rows) + np.float32(0.5))
                return True
        return False

    def next_level(self) -> bool:
        self.px, self.py = self.ox, self.oy
        self.scale = np.float32(self.scale * SQRT2)
        if self.scale <= 1:
            rows, cols = self.images[self.image].shape
            self.lw, self.lh = int(self.scale * np.float32(cols)), int(self.scale * np.float32(rows))
            return True
        return self.next_image()

    def level(self) -> np.ndarray:
        src = self.images[self.image]
        if (self.lh, self.lw) == src.shape:
            return src
        return resize_linear_exact(src, (self.lw, self.lh))

    def windows(self) -> List[Tuple[int, int]]:
        """The current level's windows from the current point, in reader order."""
        out, x, y = [], self.px, self.py
        while True:
            out.append((x, y))
            if int(x + 1.5 * self.w) < self.lw:
                x += int(0.5 * self.w)
            else:
                x = self.ox
                if int(y + 1.5 * self.h) < self.lh:
                    y += int(0.5 * self.h)
                else:
                    return out


def mine(reader: NegReader, count: int, min_acceptance: float,
         accepts: Callable[[np.ndarray], bool]) -> Tuple[np.ndarray, int]:
    """(windows uint8 (got, height, width), consumed), advancing ``reader`` as the trainer does."""
    got: List[np.ndarray] = []
    consumed = 0
    if count <= 0:
        return np.zeros((0, reader.h, reader.w), np.uint8), 0
    if reader.image < 0 and not reader.next_image():
        raise ValueError("no background image is at least as large as the window")
    while True:
        level, pts = reader.level(), reader.windows()
        for k, (x, y) in enumerate(pts):
            if consumed and (len(got) + 1) / consumed <= min_acceptance:
                reader.px, reader.py = x, y
                return np.array(got, np.uint8).reshape(-1, reader.h, reader.w), consumed
            consumed += 1
            win = level[y:y + reader.h, x:x + reader.w]
            if accepts(win):
                got.append(win.copy())
            if len(got) == count and k + 1 < len(pts):
                reader.px, reader.py = pts[k + 1]
                return np.array(got, np.uint8).reshape(-1, reader.h, reader.w), consumed
        if not reader.next_level() or len(got) == count:
            return np.array(got, np.uint8).reshape(-1, reader.h, reader.w), consumed
