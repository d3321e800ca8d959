"""What reading a model may cost: the size of each file read (the model, every file it
includes, a motion clip) and the CPU time and memory of a xacro expansion. Beyond a
bound the reader stops with one line naming the file and the option that raises it
(``/dev/zero`` as a model, an ``<include file="/dev/zero"/>``, ``${9**9**9}``), instead
of reading until memory runs out.

The bounds are environment variables, so that the workers that read a model again see
the caller's; the command line's ``--max-file-mb``, ``--max-xacro-seconds`` and
``--max-xacro-mb`` set them.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import BinaryIO

from fkref.errors import FkrefError

__all__ = ["FILE_MB_ENV", "XACRO_SECONDS_ENV", "XACRO_MB_ENV", "max_file_bytes", "xacro_seconds", "xacro_bytes", "raise_hint",
           "read_bounded", "read_stream_bounded"]

FILE_MB_ENV = "FKREF_MAX_FILE_MB"
XACRO_SECONDS_ENV = "FKREF_MAX_XACRO_S"
XACRO_MB_ENV = "FKREF_MAX_XACRO_MB"
# The largest robot descriptions are a few MiB (a 1 601-body MJCF is 1.3 MiB); a xacro
# expansion of a full humanoid takes about a second and 100 MiB.
_DEFAULTS = {FILE_MB_ENV: 64.0, XACRO_SECONDS_ENV: 30.0, XACRO_MB_ENV: 2048.0}
_OPTIONS = {FILE_MB_ENV: "--max-file-mb", XACRO_SECONDS_ENV: "--max-xacro-seconds", XACRO_MB_ENV: "--max-xacro-mb"}
_MIB = 1 << 20


def _bound(variable: str) -> float:
    text = os.environ.get(variable, "")
    try:
        value = float(text) if text else _DEFAULTS[variable]
    except ValueError:
        raise FkrefError(f"{variable}={text!r}: not a number (a bound in {'s' if 'S' in variable[-2:] else 'MiB'})"
                         ) from None
    if not value > 0 or value != value or value == float("inf"):
        raise FkrefError(f"{variable}={text!r}: a bound must be a finite number above 0")
    return value


def max_file_bytes() -> int:
    return int(_bound(FILE_MB_ENV) * _MIB)


def xacro_seconds() -> float:
    return _bound(XACRO_SECONDS_ENV)


def xacro_bytes() -> int:
    return int(_bound(XACRO_MB_ENV) * _MIB)


def raise_hint(variable: str) -> str:
    """``"(raise it with --max-file-mb, or FKREF_MAX_FILE_MB)"``."""
    return f"(raise it with {_OPTIONS[variable]}, or {variable})"


def _too_large(name: str, what: str, error: Callable[[str], Exception]) -> Exception:
    return error(f"{name}: larger than {_bound(FILE_MB_ENV):g} MiB, the bound on a {what} {raise_hint(FILE_MB_ENV)}")


def read_stream_bounded(stream: BinaryIO, name: str, what: str = "model file",
                        error: Callable[[str], Exception] = FkrefError) -> bytes:
    """All of ``stream``, or ``error`` naming ``name`` once it exceeds the file bound."""
    limit = max_file_bytes()
    data = stream.read(limit + 1)
    if len(data) > limit:
        raise _too_large(name, what, error)
    return data


def read_bounded(path: str | os.PathLike[str], name: str, what: str = "model file",
                 error: Callable[[str], Exception] = FkrefError) -> bytes:
    """The bytes of the file at ``path`` (`OSError` as ``open`` raises it), or ``error``
    naming ``name`` when it is larger than the file bound (``/dev/zero`` included)."""
    with open(path, "rb") as f:
        return read_stream_bounded(f, name, what, error)
