"""Issue 2 test 4: an unpowered, drag-free coast in inverse-square gravity conserves energy and
angular momentum (two-body problem, Curtis, Orbital Mechanics, Sec. 2.4-2.5)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from support import stage

from rocketperf import InFlight, Launch, Planet, Settings, Site, Vehicle, simulate

PLANET = Planet()
MU, R = PLANET.mu, PLANET.radius
# a stage whose burn is 3e-9 s long: the flight is a coast from t = 0
COASTER = Vehicle(stages=(stage(thrust=1e-6, propellant=1e-12, structure=100.0),))


def _coast(v: float, gamma_deg: float, alt: float, t_end: float, method: str):
    return simulate(COASTER, Site(), Launch(), PLANET, Settings(method=method, max_time=t_end),
                    InFlight(speed=v, flight_path_angle=gamma_deg, altitude=alt))


def _invariants(f):
    r = R + f.altitude
    energy = 0.5 * f.speed ** 2 - MU / r
    momentum = r * f.speed * np.cos(f.flight_path_angle)
    return energy, momentum


@pytest.mark.parametrize("method", ["dop853", "rk45"])
def test_circular_orbit_stays_circular(method):
    alt = 300e3  # above the thesis atmosphere's 105 km top: no drag
    r0 = R + alt
    v = math.sqrt(MU / r0)  # circular speed
    period = 2 * math.pi * math.sqrt(r0 ** 3 / MU)
    f = _coast(v, 0.0, alt, period, method)
    assert f.orbit.in_orbit and f.orbit.eccentricity < 1e-9
    assert np.max(np.abs((R + f.altitude) / r0 - 1)) < 1e-9
    # one period later it is back where it started: downrange = 2 pi r_ground
    assert f.final.downrange == pytest.approx(2 * math.pi * R, rel=1e-8)
    e, hm = _invariants(f)
    assert np.max(np.abs(e / e[0] - 1)) < 1e-9
    assert np.max(np.abs(hm / hm[0] - 1)) < 1e-9


@pytest.mark.parametrize("method", ["dop853", "rk45"])
def test_long_elliptic_coast_conserves_energy_and_momentum(method):
    """Three orbits of an elliptic orbit (perigee 250 km, apogee ~ 2,000 km)."""
    alt = 250e3
    r0 = R + alt
    v = 1.06 * math.sqrt(MU / r0)
    a = 1.0 / (2.0 / r0 - v * v / MU)  # vis-viva
    period = 2 * math.pi * math.sqrt(a ** 3 / MU)
    f = _coast(v, 0.0, alt, 3 * period, method)
    e, hm = _invariants(f)
    assert np.max(np.abs(e / e[0] - 1)) < 1e-9
    assert np.max(np.abs(hm / hm[0] - 1)) < 1e-9
    assert f.orbit.apogee_altitude + R == pytest.approx(2 * a - r0, rel=1e-9)  # r_a = 2a - r_p
    assert np.max(R + f.altitude) <= (2 * a - r0) * (1 + 1e-9)  # the records never pass it
