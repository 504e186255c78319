"""One rule of what a number is: numpy integer and floating scalars are numbers, bools are not,
in every path that reads one (models, vehicle-file keys, quantities, Monte Carlo dispersions)."""
from __future__ import annotations

import numpy as np
import pytest

from rocketperf import InputError, Site
from rocketperf.io.schema import NUMBER, convert
from rocketperf.io.units import parse_quantity
from rocketperf.models._checks import finite, real
from rocketperf.studies.montecarlo import parse_dispersions


def _paths(value: object) -> list[float]:
    """``value`` read by each path that takes a number."""
    table = parse_dispersions({"site.density": {"sigma": value}}, 1, "d.toml")
    return [finite("x", value), Site(altitude=value).altitude, float(convert(value, NUMBER, "k")),
            parse_quantity(value, "length", "k"), table[0].a]


@pytest.mark.parametrize("value", [np.float32(1.5), np.float64(1.5), np.int64(3), np.int8(3),
                                   np.uint16(3), 3, 1.5])
def test_numpy_scalars_are_numbers_everywhere(value):
    assert real(value) == float(value)
    assert _paths(value) == [float(value)] * 5


@pytest.mark.parametrize("value", [True, np.bool_(False), "1.5", None, np.array([1.0])])
def test_bools_and_non_numbers_are_rejected_everywhere(value):
    assert real(value) is None
    with pytest.raises(InputError):
        finite("x", value)
    with pytest.raises(InputError):
        Site(altitude=value)
    with pytest.raises(InputError):
        parse_dispersions({"site.density": {"sigma": value}}, 1, "d.toml")
    if not isinstance(value, str):  # a string is text to parse in a vehicle file
        with pytest.raises(InputError):
            convert(value, NUMBER, "k")
        with pytest.raises(InputError):
            parse_quantity(value, "length", "k")


@pytest.mark.parametrize("value", [np.float32("inf"), np.float64("nan"), 10 ** 400, -(10 ** 400)])
def test_non_finite_numbers_are_rejected_everywhere(value):
    for read in (lambda v: finite("x", v), lambda v: Site(altitude=v),
                 lambda v: convert(v, NUMBER, "k"), lambda v: parse_quantity(v, "length", "k"),
                 lambda v: parse_dispersions({"site.density": {"sigma": v}}, 1, "d.toml")):
        with pytest.raises(InputError, match="finite"):
            read(value)
