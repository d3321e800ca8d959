"""What users import into their own tests: `assert_engines_agree` (`engines`), the pytest
plugin (`plugin`, registered on install) and Hypothesis strategies of models and poses
(`strategies`).

    from fkref.testing import assert_engines_agree

`assert_engines_agree` is imported on first use: the runner imports `strategies` (to
shrink a disagreement), and pytest imports `plugin` in every session, neither of which
needs the check pipeline.
"""

from __future__ import annotations

from typing import Any

__all__ = ["assert_engines_agree"]


def __getattr__(name: str) -> Any:
    if name == "assert_engines_agree":
        from fkref.testing.engines import assert_engines_agree

        return assert_engines_agree
    raise AttributeError(f"module 'fkref.testing' has no attribute {name!r}")
