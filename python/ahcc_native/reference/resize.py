"""Bit-exact grey conversion and ``INTER_LINEAR_EXACT`` resizing of 8-bit images.

Both functions reproduce OpenCV 4.x to the bit (checked against ``cv2`` in
``tests/test_reference.py``); the docstrings state the integer rules so that another
implementation can follow them without reading OpenCV.
"""

from __future__ import annotations

from typing import Tuple

import numpy as np

from .._internal.validate import check_dsize, check_image

__all__ = ["bgr_to_gray", "resize_linear_exact", "linear_exact_coefficients"]

#: BGR -> grey weights, 15 fractional bits; they sum to 32768 (= 1.0).
GRAY_WEIGHTS_BGR = (3735, 19235, 9798)
GRAY_SHIFT = 15

#: fractional bits of the INTER_LINEAR_EXACT coefficients and of the horizontal pass
FRAC_BITS = 8
ONE = 1 << FRAC_BITS  # 256


def bgr_to_gray(bgr: np.ndarray) -> np.ndarray:
    """``cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY)`` for uint8 (H, W, 3) BGR input.

    Rule, per pixel, in integers::

        Y = (3735 * B + 19235 * G + 9798 * R + (1 << 14)) >> 15

    i.e. 15-bit fixed-point weights 0.114, 0.587, 0.299 (summing to exactly 32768), rounded half
    up; the result never exceeds 255, so no saturation is needed. (OpenCV's older 14-bit set
    1868/9617/4899 is *not* what 4.x uses for 8-bit input: it differs on some pixels.)

    A 2-D input is returned unchanged (as a copy), as the detector treats it as grey already.
    """
    check_image("bgr", bgr, allow_color=True)
    if bgr.ndim == 2:
        return bgr.copy()
    b = bgr[..., 0].astype(np.int32)
    g = bgr[..., 1].astype(np.int32)
    r = bgr[..., 2].astype(np.int32)
    wb, wg, wr = GRAY_WEIGHTS_BGR
    y = (wb * b + wg * g + wr * r + (1 << (GRAY_SHIFT - 1))) >> GRAY_SHIFT
    return np.asarray(y.astype(np.uint8))


def linear_exact_coefficients(src_len: int, dst_len: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The 1-D INTER_LINEAR_EXACT sampling table of one axis.

    For every destination index ``d`` in ``[0, dst_len)`` (all arithmetic IEEE double,
    round-to-nearest, each operation rounded separately, no fused multiply-add)::

        inv   = dst_len / src_len           # as cv::resize computes inv_scale from dsize
        scale = 1.0 / inv                   # NOT src_len / dst_len: the double reciprocal of
                                            # the double ratio differs in the last bit for some
                                            # sizes (e.g. 49 -> 256) and that changes pixels
        f     = scale * (d + 0.5) - 0.5     # source coordinate
        i     = floor(f)
        c1    = round_half_even((f - i) * 256)   # 0..256, an 8-bit fraction
        c0    = 256 - c1

    and the class of ``d``:

    * *left border* when ``i < 0`` or ``src_len == 1``: the sample is ``src[0]``;
    * *right border* when ``i >= src_len - 1`` (and not left): the sample is ``src[src_len - 1]``;
    * otherwise *interior*: the sample is ``c0 * src[i] + c1 * src[i + 1]``.

    Because ``f`` increases with ``d``, left-border indices form a prefix and right-border
    indices a suffix of ``[0, dst_len)``.

    Returns:
        ``(i, c1, left, right)``: int64 ``i`` (only meaningful for interior indices), int64
        ``c1``, and bool masks of the two border classes.
    """
    inv = float(dst_len) / float(src_len)
    scale = 1.0 / inv
    f = scale * (np.arange(dst_len, dtype=np.float64) + 0.5) - 0.5
    i = np.floor(f)
    c1 = np.rint((f - i) * ONE).astype(np.int64)  # np.rint rounds half to even
    i = i.astype(np.int64)
    left = (i < 0) | (src_len == 1)
    right = ~left & (i >= src_len - 1)
    return i, c1, left, right


def resize_linear_exact(src: np.ndarray, dsize: Tuple[int, int]) -> np.ndarray:
    """``cv2.resize(src, dsize, interpolation=cv2.INTER_LINEAR_EXACT)`` for uint8 grey images.

    Args:
        src: uint8 (H, W), any strides.
        dsize: ``(width, height)`` of the result, both >= 1.

    Algorithm (OpenCV's bit-exact bilinear; exact integer arithmetic throughout):

    1. If ``dsize == (W, H)`` the result is a copy of ``src``.
    2. Build the column table ``linear_exact_coefficients(W, dw)`` and the row table
       ``linear_exact_coefficients(H, dh)`` (see there: 8-bit coefficients ``c0 + c1 = 256``,
       rounded half to even, border classes).
    3. Horizontal pass, for every source row ``y`` that is needed, into a 16-bit value with
       8 fractional bits (max 255 * 256 = 65280, no saturation)::

           h[y, d] = 256 * src[y, 0]                        if d is left-border
                   = 256 * src[y, W - 1]                    if d is right-border
                   = c0[d] * src[y, i[d]] + c1[d] * src[y, i[d] + 1]   otherwise

    4. Vertical pass, per destination row ``e`` with row table ``(j, r0, r1)``; the result is
       rounded half up:

       * interior rows (16 fractional bits, then round)::

             dst[e, d] = (r0[e] * h[j[e], d] + r1[e] * h[j[e] + 1, d] + (1 << 15)) >> 16

       * top-border rows copy source row 0, bottom-border rows source row H - 1, each rounded
         from the 8-bit horizontal value::

             dst[e, d] = (h[0, d] + (1 << 7)) >> 8        (resp. h[H - 1, d])

         which equals the interior formula with coefficients (256, 0).

    No result exceeds 255 (the coefficients are a convex combination), so no saturation step
    is needed. An exact 2x downscale (OpenCV routes it through INTER_AREA) gives the same bits
    as this formula: ``(a + b + c + d + 2) >> 2``.
    """
    check_image("src", src, allow_color=False)
    dw, dh = check_dsize("dsize", dsize)
    H, W = src.shape
    if (dw, dh) == (W, H):
        return src.copy()
    s = src.astype(np.int64)

    ix, cx, left_x, right_x = linear_exact_coefficients(W, dw)
    x0 = np.clip(ix, 0, W - 1)
    x1 = np.clip(ix + 1, 0, W - 1)
    h = (ONE - cx) * s[:, x0] + cx * s[:, x1]
    h[:, left_x] = ONE * s[:, :1]
    h[:, right_x] = ONE * s[:, W - 1 : W]

    iy, cy, top, bottom = linear_exact_coefficients(H, dh)
    y0 = np.clip(iy, 0, H - 1)
    y1 = np.clip(iy + 1, 0, H - 1)
    out = ((ONE - cy)[:, None] * h[y0] + cy[:, None] * h[y1] + (1 << 15)) >> 16
    out[top] = (h[0] + (1 << 7)) >> 8
    out[bottom] = (h[H - 1] + (1 << 7)) >> 8
    result: np.ndarray = out.astype(np.uint8)
    return result
