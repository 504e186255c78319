"""A Flight is a frozen dataclass compared by identity: its arrays have no one truth value."""
from __future__ import annotations

import dataclasses

import pytest
from support import fly_vertical

from rocketperf import Planet, Settings


def test_flights_compare_by_identity_and_are_frozen():
    a = fly_vertical(Settings(until="apogee"), Planet(gravity="uniform"))
    b = dataclasses.replace(a)  # the same fields, the same arrays
    assert a == a and a != b and not (a == b)  # compared without raising on the arrays
    assert len({a, b, a}) == 2  # hashable, by identity
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.name = "other"
