"""Memory layout for the compiled kernels: rows may be strided, pixels inside a row may not."""

from __future__ import annotations

import numpy as np


def rows_contiguous(arr: np.ndarray) -> np.ndarray:
    """``arr`` itself when each row's pixels are contiguous and rows go forward, else a C copy.

    Row strides larger than the row (crops, ``img[::2]``) and read-only arrays are passed through
    untouched; column-strided or negatively strided views are copied.
    """
    item = arr.itemsize
    ch = arr.shape[2] if arr.ndim == 3 else 1
    # a length-1 dimension's stride is never used
    ok = (arr.shape[0] == 1 or arr.strides[0] >= arr.shape[1] * ch * item) and (arr.shape[1] == 1 or arr.strides[1] == ch * item)
    if arr.ndim == 3:
        ok = ok and arr.strides[2] == item
    return arr if ok else np.array(arr, order="C", copy=True)
