"""Fixtures of the task-engine tests."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from taskc.testing import reset_mockup_ids


@pytest.fixture(autouse=True)
def _fresh_mockup_ids() -> Iterator[None]:
    reset_mockup_ids()
    yield
