"""The conformance suite's tests of one case run one after another (pytest orders by
test function first), so that its cache of loaded engine models stays small."""

from __future__ import annotations

import pytest


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    def case_id(item: pytest.Item) -> str:
        callspec = getattr(item, "callspec", None)
        case = callspec.params.get("case") if callspec is not None else None
        return "" if case is None else case.id

    conformance = [i for i, item in enumerate(items) if isinstance(item, pytest.Function) and item.module is not None
                   and item.module.__name__.endswith("test_conformance")]
    if conformance:
        ordered = sorted((items[i] for i in conformance), key=case_id)  # stable: test order within a case kept
        for i, item in zip(conformance, ordered):
            items[i] = item
