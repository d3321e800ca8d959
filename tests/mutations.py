"""Mutated model text for the readers' fuzz tests (URDF, MJCF, SDFormat): a seed text
truncated, cut, or given tokens of its format, one to four times."""

from __future__ import annotations

from hypothesis import strategies as st


@st.composite
def mutated(draw: st.DrawFn, seeds: st.SearchStrategy[str], tokens: list[str]) -> str:
    """One of ``seeds``, edited 1 to 4 times: truncated, a span deleted, a token (or a few
    random characters) inserted, or a span replaced by a token."""
    text = draw(seeds)
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["truncate", "delete", "insert", "replace"]))
        i = draw(st.integers(0, len(text)))
        j = draw(st.integers(i, min(len(text), i + 40)))
        if kind == "truncate":
            text = text[:i]
        elif kind == "delete":
            text = text[:i] + text[j:]
        elif kind == "insert":
            text = text[:i] + draw(st.sampled_from(tokens) | st.text(max_size=5)) + text[i:]
        else:
            text = text[:i] + draw(st.sampled_from(tokens)) + text[j:]
    return text
