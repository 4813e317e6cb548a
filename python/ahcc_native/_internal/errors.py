"""Exceptions raised by ahcc_native."""

from __future__ import annotations

__all__ = ["CascadeError"]


class CascadeError(ValueError):
    """A cascade model file is malformed, truncated or describes something impossible.

    The message names the file and the element (an XPath-like location such as
    ``cascade/stages/_[3]/weakClassifiers/_[0]/internalNodes``).
    """
