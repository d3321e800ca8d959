"""The corpus's cases: every registered robot x every engine that reads its format."""

from __future__ import annotations

from fkref.corpus.registry import Case, select
from fkref.engines import registry

__all__ = ["cases"]


def cases(engines: list[str] | tuple[str, ...], pattern: str | None = None, floating_base: bool = True) -> list[Case]:
    """Every case of the valid registered robots (those whose name contains ``pattern``)
    x the ``engines`` that read its format, with the floating-base variants unless
    ``floating_base`` is False."""
    formats = {engine: registry.get_engine(engine).formats for engine in engines}
    return [
        Case(m, engine, fb)
        for m in select(pattern, valid_only=True)
        for fb in ((False, True) if m.floating_base_variant and floating_base else (False,))
        for engine in engines
        if m.format in formats[engine]
    ]
