"""The one JSON cleaning (rocketperf._json.json_ready): non-finite -> None, numpy -> Python."""
from __future__ import annotations

import json
import math

import numpy as np

from rocketperf import Orbit
from rocketperf._json import json_ready


def test_non_finite_and_numpy_values_recursively():
    raw = {"a": [1.0, math.inf, (np.float32(0.5), np.nan)], "b": {"c": -math.inf, "d": np.int64(3)},
           "e": np.array([[1.0, np.nan]]), "f": np.bool_(True), "g": None, "h": "text"}
    out = json_ready(raw)
    assert out == {"a": [1.0, None, [0.5, None]], "b": {"c": None, "d": 3}, "e": [[1.0, None]], "f": True,
                   "g": None, "h": "text"}
    assert type(out["b"]["d"]) is int and type(out["f"]) is bool and type(out["a"][2][0]) is float
    json.dumps(out, allow_nan=False)


def test_orbit_as_dict_of_an_unbound_orbit():
    o = Orbit(semi_major_axis=-7e6, eccentricity=1.2, perigee_altitude=2e5, apogee_altitude=math.inf,
              period=None, energy=1e6, in_orbit=False)
    assert o.as_dict() == {"semi_major_axis": -7e6, "eccentricity": 1.2, "perigee_altitude": 2e5,
                           "apogee_altitude": None, "period": None, "energy": 1e6, "in_orbit": False}
