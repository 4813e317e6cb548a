"""The one progress bar of every long-running tool (tqdm, drawn only on a terminal)."""

from __future__ import annotations

import sys
from typing import Any, Iterable, Optional, TextIO

__all__ = ["progress"]


def progress(items: Iterable[Any], desc: str = "", stream: Optional[TextIO] = None,
             total: Optional[int] = None) -> Iterable[Any]:
    """``items`` through a ``tqdm`` bar on ``stream`` (stderr by default), drawn only when ``stream``
    is a terminal (logs and CI stay quiet); ``total`` is the item count when ``items`` has no ``len``."""
    from tqdm import tqdm

    out = sys.stderr if stream is None else stream
    tty = bool(hasattr(out, "isatty") and out.isatty())
    bar: Iterable[Any] = tqdm(items, desc=desc, total=total, file=out, disable=not tty, dynamic_ncols=True, leave=True)
    return bar
