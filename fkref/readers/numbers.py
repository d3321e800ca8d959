"""What a number is in a model file, for every reader (URDF, MJCF, SDFormat).

An ASCII decimal literal (``1``, ``-0.5``, ``.5``, ``1e-3``): no ``nan``, ``inf`` (unless
the format allows infinite bounds), hex, ``1_0``, or digits of other scripts, which
Python's ``float`` would accept; a value that overflows to inf is not finite. Numbers
are separated by XML white space only (``str.split`` would also split at U+00A0).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping

__all__ = ["NumberError", "parse_numbers", "INFINITE"]

NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?", re.ASCII)
XML_SPACE = re.compile(r"[ \t\r\n]+")
INFINITE = {"inf": math.inf, "+inf": math.inf, "-inf": -math.inf}  # for formats whose bounds may be infinite


class NumberError(ValueError):
    """The problem, in words for a reader's one-line error (which adds file and element)."""


def parse_numbers(text: str, count: int, infinite: Mapping[str, float] | None = None,
                  not_a_number: str = "is not a number") -> tuple[float, ...]:
    """Exactly ``count`` numbers from ``text``; ``infinite`` maps the words allowed to stand
    for an infinite value (lower case). Raises `NumberError` saying what is wrong."""
    parts = XML_SPACE.split(text.strip(" \t\r\n"))
    parts = [] if parts == [""] else parts
    if len(parts) != count:
        raise NumberError(f"expected {count} number{'s' if count != 1 else ''}, got {len(parts)}")
    values = []
    for part in parts:
        if infinite is not None and part.lower() in infinite:
            values.append(infinite[part.lower()])
            continue
        if not NUMBER.fullmatch(part):
            raise NumberError(f"{part!r} {not_a_number}")
        value = float(part)
        if not math.isfinite(value):
            raise NumberError(f"{part!r} is not finite")
        values.append(value)
    return tuple(values)
