"""Issue 10 test 3: wind.  Drag, Mach and dynamic pressure use the velocity relative to the air.

- Galilean invariance: over a flat-enough planet with uniform gravity and a uniform wind w, a
  flight started with ground velocity u + w is the still-air flight started with u, moved by
  w t (the air-relative motion is the same; thrust and drag depend on it alone).
- A drag-only body in a uniform wind relaxes to the wind: with k = rho A CD / (2 m), its speed
  relative to the air obeys dv_a/dt = -k v_a^2, so v_a(t) = v_a0 / (1 + k v_a0 t).
- A profile is interpolated in east/north components: halfway between 10 m/s from 350 deg and
  10 m/s from 10 deg the wind is 10 cos(10 deg) m/s from due north.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from support import stage

from rocketperf import (
    ConstantCD,
    ConstantThrust,
    InFlight,
    Launch,
    Planet,
    Settings,
    Site,
    Stage,
    Vehicle,
    simulate,
)
from rocketperf.models.wind import Wind, components

FLAT = 1e12  # [m] planet radius: flat over a few km, to 1e-9
#: a stage whose burn is 3e-9 s long: the flight is a coast from t = 0
COASTER = Vehicle(stages=(stage(thrust=1e-6, propellant=1e-12, structure=10.0, cd=0.5),))


def _enu_to_start(v_enu: np.ndarray, altitude: float) -> InFlight:
    e, n, u = v_enu
    return InFlight(speed=float(np.linalg.norm(v_enu)), flight_path_angle=math.degrees(math.atan2(u, math.hypot(e, n))),
                    altitude=altitude, heading=math.degrees(math.atan2(e, n)) % 360.0)


def _wind_enu(speed: float, direction: float) -> np.ndarray:
    e, n = components(speed, direction)
    return np.array([float(e), float(n), 0.0])


def _position_enu(f) -> np.ndarray:
    """Offsets from the pad: the pad frame's (up, downrange, left) with the azimuth 90 is
    (up, east, north)."""
    p = f.offset
    return np.column_stack([p[:, 1], p[:, 2], p[:, 0]])


def test_galilean_invariance():
    """Burning and coasting through a uniform 9 m/s wind from 300 deg, to 1e-9 of the flight's size.

    The planet's radius (1e12 m) tilts the local vertical by the wind's drift over the radius,
    3e-10 rad at apogee: the apogee (zero radial speed) is then 1e-9 s apart; 1e-8 s is asserted.
    """
    rocket = Vehicle(stages=(Stage(isp=200.0, area=0.02, structure_mass=25.0, propellant_mass=8.0,
                                   propulsion=ConstantThrust(thrust=3000.0), aero=ConstantCD(cd=0.45)),))
    site = Site(atmosphere="exponential", scale_height=8500.0)
    planet = Planet(radius=FLAT, gravity="uniform")
    settings = Settings(rtol=1e-12, atol=1e-12, until="apogee")
    launch = Launch(azimuth=90.0)
    u = np.array([40.0, 10.0, 150.0])  # east, north, up [m/s]
    w = _wind_enu(9.0, 300.0)
    still = simulate(rocket, site, launch, planet, settings, _enu_to_start(u, 500.0))
    windy = simulate(rocket, Site(atmosphere="exponential", scale_height=8500.0, wind=Wind.constant(9.0, 300.0)),
                     launch, planet, settings, _enu_to_start(u + w, 500.0))
    assert windy.apogee.time == pytest.approx(still.apogee.time, abs=1e-8)
    t, i_s, i_w = np.intersect1d(still.time, windy.time, return_indices=True)
    assert len(t) > 100
    a, b = _position_enu(still)[i_s], _position_enu(windy)[i_w]
    size = np.max(np.abs(a))
    assert np.max(np.abs(b - (a + np.outer(t, w)))) < 1e-9 * size
    np.testing.assert_allclose(windy.air_speed[i_w], still.air_speed[i_s], rtol=1e-9)
    np.testing.assert_allclose(windy.dynamic_pressure[i_w], still.dynamic_pressure[i_s], rtol=1e-9)


@pytest.mark.parametrize("direction", [0.0, 135.0])
def test_drag_only_body_relaxes_to_the_wind(direction):
    rho, area, cd, m = 1.225, COASTER.stages[0].area, 0.5, 10.0
    k = rho * area * cd / (2 * m)
    site = Site(atmosphere="exponential", sea_level_density=rho, scale_height=1e15,
                wind=Wind.constant(12.0, direction))
    planet = Planet(radius=FLAT, gravity="none")
    u = np.array([80.0, 0.0, 0.0])  # east: horizontal, so the altitude (and rho) stays put
    f = simulate(COASTER, site, Launch(azimuth=90.0), planet, Settings(rtol=1e-12, atol=1e-12, max_time=120.0),
                 _enu_to_start(u, 1.0))
    v = np.column_stack([f.velocity[:, 1], f.velocity[:, 2], f.velocity[:, 0]])  # east, north, up
    va = np.linalg.norm(v - _wind_enu(12.0, direction), axis=1)
    va0 = float(np.linalg.norm(u - _wind_enu(12.0, direction)))
    expected = va0 / (1 + k * va0 * (f.time - f.time[0]))
    assert expected[-1] < 0.2 * va0  # it has relaxed most of the way
    np.testing.assert_allclose(va, expected, rtol=1e-9)
    np.testing.assert_allclose(f.air_speed, expected, rtol=1e-9)


def test_profile_interpolates_components_through_north():
    w = Wind.profile(np.array([0.0, 1000.0]), np.array([10.0, 10.0]), np.array([350.0, 10.0]))
    e, n = w.at(500.0)
    assert float(e) == pytest.approx(0.0, abs=1e-12)
    assert float(n) == pytest.approx(-10.0 * math.cos(math.radians(10.0)), rel=1e-12)  # from the north
    # ends held
    e0, n0 = w.at(-50.0)
    e1, n1 = w.at(5000.0)
    assert (float(e0), float(n0)) == pytest.approx(tuple(float(x) for x in components(10.0, 350.0)))
    assert (float(e1), float(n1)) == pytest.approx(tuple(float(x) for x in components(10.0, 10.0)))


def test_the_core_reads_the_profile_as_the_model_does():
    """A vertical coast from 100 m to above the table: the wind the core sees at every recorded
    point is the components' linear interpolation in altitude above sea level (the site at
    1400 m, a table above the site), held above the last row."""
    alts = np.array([0.0, 300.0, 800.0, 1500.0])
    speeds = np.array([3.0, 8.0, 12.0, 20.0])
    dirs = np.array([350.0, 10.0, 80.0, 200.0])
    wind = Wind.profile(alts, speeds, dirs, above="site")
    site = Site(altitude=1400.0, atmosphere="us1976", wind=wind)
    f = simulate(COASTER, site, Launch(), Planet(), Settings(until="apogee"),
                 InFlight(speed=250.0, flight_path_angle=90.0, altitude=100.0))
    e, n = components(speeds, dirs)
    h = f.altitude
    assert h.max() > 1520.0  # above the table's last row
    np.testing.assert_allclose(f.wind_east, np.interp(h, alts, e), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(f.wind_north, np.interp(h, alts, n), rtol=1e-12, atol=1e-9)


def test_wind_moves_a_sounding_rocket_downwind_in_a_fixed_attitude_and_upwind_in_a_turn():
    """Physics as RocketPy's docs describe it: a rocket that keeps its rail's attitude drifts with
    the wind; one that turns into the relative wind (the gravity turn in the air) flies upwind."""
    from support import stage as st
    rocket = Vehicle(stages=(st(thrust=4000.0, cd=0.4),))
    wind = Wind.constant(10.0, 270.0)  # from the west: blows east
    lands = {}
    for attitude in ("fixed", "turn"):
        f = simulate(rocket, Site(wind=wind), Launch(elevation=89.0, rail_length=5.0, azimuth=0.0, attitude=attitude),
                     Planet(), Settings(record=False))
        lands[attitude] = f.impact.east
    assert lands["fixed"] > 0.0 > lands["turn"]
