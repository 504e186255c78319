"""Fixtures of the core tests; the helpers (stage, closed forms) are in ``support``."""
from __future__ import annotations

import pytest

from rocketperf import Planet


@pytest.fixture(scope="session")
def uniform() -> Planet:
    """The default planet with uniform gravity g0 (the closed forms' constant g)."""
    return Planet(gravity="uniform")
