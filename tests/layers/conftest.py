"""Fixtures of the layer tests (the bench itself is in :mod:`tests.layers.bench`)."""

from __future__ import annotations

import pytest

from tests.layers.bench import Bench


@pytest.fixture
def bench() -> Bench:
    """A bench on a fresh built-in home."""
    return Bench()
