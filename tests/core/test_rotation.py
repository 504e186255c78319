"""Issue 10 test 2: the rotating Earth (Coriolis, centrifugal, the inertial velocity) and J2.

Sources: L. D. Landau and E. M. Lifshitz, *Mechanics*, 3rd ed., Sec. 39, problem 1 (a body
thrown straight up returns west of its start, by (4/3) omega cos(lat) sqrt(8 h^3 / g) to first
order in omega); the Jacobi integral of the rotating frame, v^2/2 + U - |omega x r|^2/2 (the
same section); spherical trigonometry of an orbit's ground track, sin(lat) = sin(i) sin(u),
tan(lon - node) = cos(i) tan(u) (H. D. Curtis, *Orbital Mechanics for Engineering Students*,
2nd ed., Sec. 4.7 and Eq. 4.x); the J2 potential mu J2 R^2 (3 sin^2(lat) - 1) / (2 r^3)
(D. A. Vallado, *Fundamentals of Astrodynamics and Applications*, Sec. 8.6).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from support import stage

from rocketperf import InFlight, Launch, Planet, Settings, Site, Vehicle, simulate

OMEGA = 7.292115e-5  # [rad/s] IERS Conventions 2010
#: a stage whose burn lasts 3e-9 s: the flight is a coast from t = 0
COASTER = Vehicle(stages=(stage(thrust=1e-6, propellant=1e-12, structure=100.0, cd=0.0),))


def _pole(lat_deg: float, az_deg: float) -> np.ndarray:
    """The planet's axis in the pad frame (up, downrange, left), from the site's latitude and the
    launch azimuth: sin(lat) up + cos(lat) north, north = cos(az) downrange + sin(az) left."""
    lat, az = math.radians(lat_deg), math.radians(az_deg)
    return np.array([math.sin(lat), math.cos(lat) * math.cos(az), math.cos(lat) * math.sin(az)])


@pytest.mark.parametrize("latitude", [0.0, 45.0, -30.0])
def test_thrown_straight_up_lands_west(latitude):
    """Landau-Lifshitz: x_west = (4/3) omega cos(lat) sqrt(8 h^3 / g), first order in omega.

    Vacuum (CD 0), uniform gravity g0 towards the centre, straight up relative to the ground
    (radially) at v0 = sqrt(2 g0 h), h = 2 km.  The launch azimuth is 90 deg, so the pad frame's
    downrange axis is east at the pad.  At second order two centrifugal effects add to the
    deflection, whatever the latitude: the vertical gravity is lower by omega^2 R cos^2(lat)
    (the body rises higher and longer: a factor (g0 / g_eff)^2), and the horizontal centrifugal
    part omega^2 R sin(lat) cos(lat) drives a north-south drift whose own Coriolis force pushes
    west too (a factor 1 + 2 omega^2 R sin^2(lat) / g0): together 1 + 2 omega^2 R / g0 = 1.0069.
    With that factor the first-order formula holds to 1e-3: what is left is the curvature and
    the radial direction of gravity (h / R = 3e-4) and third order in omega.
    """
    g, h = 9.80665, 2000.0
    site = Site(atmosphere="exponential", sea_level_density=1e-30, latitude=latitude)  # no air
    planet = Planet(gravity="uniform", rotation_rate=OMEGA)
    f = simulate(COASTER, site, Launch(azimuth=90.0), planet, Settings(rtol=1e-12, atol=1e-12, record=False),
                 InFlight(speed=math.sqrt(2 * g * h), flight_path_angle=90.0, altitude=1e-6))
    imp = f.impact
    assert imp is not None
    east = imp.position[1]  # the downrange axis: east at the pad (the chord, not the arc: 3e-13 apart)
    first_order = -4.0 / 3.0 * OMEGA * math.cos(math.radians(latitude)) * math.sqrt(8 * h ** 3 / g)
    assert east == pytest.approx(first_order, rel=0.01)  # the 1 %
    second = 1 + 2 * OMEGA ** 2 * Planet().radius / g
    assert east == pytest.approx(first_order * second, rel=1e-3)
    # the rise and fall, 2 v0 / g_eff: the centrifugal term lowers the vertical gravity by
    # omega^2 R cos^2(lat) (0.35 % at the equator); its change over the 2 km and the
    # Coriolis term's vertical part (2 omega cos(lat) v_east) are below 1e-4 of it
    g_eff = g - OMEGA ** 2 * Planet().radius * math.cos(math.radians(latitude)) ** 2
    assert imp.time == pytest.approx(2 * math.sqrt(2 * g * h) / g_eff, rel=1e-4)


@pytest.mark.parametrize("latitude,altitude", [(0.0, 0.0), (32.99, 1400.556), (-70.0, 300.0)])
def test_at_rest_on_the_pad_the_inertial_speed_is_the_grounds(latitude, altitude):
    from support import stage as st
    f = simulate(Vehicle(stages=(st(),)), Site(altitude=altitude, latitude=latitude),
                 Launch(elevation=85.0, rail_length=5.0), Planet(rotation_rate=OMEGA), Settings(until="apogee"))
    ground = OMEGA * (Planet().radius + altitude) * math.cos(math.radians(latitude))
    assert f.time[0] == 0.0 and f.speed[0] == 0.0
    assert f.inertial_speed[0] == pytest.approx(ground, rel=1e-12)


@pytest.mark.parametrize("latitude,heading", [(28.5, 90.0), (45.0, 30.0), (-39.26, 135.0), (5.2, 350.0)])
def test_vacuum_injection_inclination_and_node(latitude, heading):
    """cos(i) = cos(lat) sin(A) with A the inertial azimuth; the ascending node from the
    ground-track relations tan(u) = tan(lat) / cos(A), tan(lon - node) = cos(i) tan(u), measured
    from the prime meridian at liftoff (t = 0 here, when the turning and the inertial frames
    coincide)."""
    longitude = 20.0
    r0 = Planet().radius + 300e3  # above the thesis atmosphere's 105 km top: no drag
    v = 7600.0  # ground-relative, horizontal, at ``heading`` from north
    f = simulate(COASTER, Site(latitude=latitude, longitude=longitude), Launch(azimuth=heading),
                 Planet(rotation_rate=OMEGA), Settings(until="burnout", record=False),
                 InFlight(speed=v, flight_path_angle=0.0, altitude=300e3))
    lat, psi = math.radians(latitude), math.radians(heading)
    v_east = v * math.sin(psi) + OMEGA * r0 * math.cos(lat)  # the ground's own velocity is eastward
    v_north = v * math.cos(psi)
    az_in = math.atan2(v_east, v_north)
    inc = math.acos(math.cos(lat) * math.sin(az_in))
    o = f.orbit
    assert o is not None
    # the cutoff is 3e-9 s after the start: the state is the start's to 1e-5 m
    assert o.inclination == pytest.approx(inc, abs=1e-9)
    u = math.atan2(math.sin(lat), math.cos(lat) * math.cos(az_in))  # argument of latitude: tan u = tan lat / cos A
    node = math.radians(longitude) - math.atan2(math.cos(inc) * math.sin(u), math.cos(u))
    assert (o.raan - node + math.pi) % (2 * math.pi) - math.pi == pytest.approx(0.0, abs=1e-9)


def _coast(gravity: str, latitude: float, azimuth: float):
    planet = Planet(rotation_rate=OMEGA, gravity=gravity)
    r0 = planet.radius + 400e3
    v = 1.02 * math.sqrt(planet.mu / r0) - OMEGA * r0 * math.cos(math.radians(latitude))  # slightly elliptic
    period = 2 * math.pi * math.sqrt(r0 ** 3 / planet.mu)
    f = simulate(COASTER, Site(latitude=latitude), Launch(azimuth=azimuth), planet, Settings(max_time=period),
                 InFlight(speed=v, flight_path_angle=0.0, altitude=400e3))
    return f, planet


@pytest.mark.parametrize("gravity", ["inverse-square", "j2"])
def test_jacobi_constant_over_an_orbit(gravity):
    """In the turning frame v^2/2 + U(r) - |omega x r|^2/2 is conserved (no drag above 105 km);
    with J2 too, its field being fixed in that frame.  Over one orbit, at every recorded point
    (the interpolant: its error is that of a step), to 1e-9."""
    latitude, azimuth = 28.5, 60.0
    f, planet = _coast(gravity, latitude, azimuth)
    assert f.orbit is not None and f.orbit.in_orbit
    k = _pole(latitude, azimuth)
    w = OMEGA * k
    r, v = f.position, f.velocity
    rn = np.linalg.norm(r, axis=1)
    U = -planet.mu / rn
    if gravity == "j2":
        s = (r @ k) / rn
        U += planet.mu * planet.j2 * planet.radius ** 2 * (3 * s * s - 1) / (2 * rn ** 3)
    wr = np.cross(w, r)
    jacobi = 0.5 * np.einsum("ij,ij->i", v, v) + U - 0.5 * np.einsum("ij,ij->i", wr, wr)
    assert len(jacobi) > 1000 and f.time[-1] > 5000.0
    assert np.max(np.abs(jacobi / jacobi[0] - 1)) < 1e-9


def test_j2_turns_the_node_westward():
    """J2's secular node rate -3/2 n J2 (R/p)^2 cos(i) (Vallado Eq. 9-41): after 10 orbits of a
    prograde orbit the node is west of where two-body motion would keep it, by about that rate
    times the time (measured 3e-4 apart; 1 % allows for the osculating node's oscillation within
    each orbit and for J2's change of the mean motion, both of order J2 against this secular rate
    times ten orbits)."""
    latitude, azimuth = 40.0, 45.0
    planet = Planet(gravity="j2")
    r0 = planet.radius + 500e3
    n = math.sqrt(planet.mu / r0 ** 3)
    v = math.sqrt(planet.mu / r0)
    settings = Settings(max_time=10 * 2 * math.pi / n, until="impact", record=True)
    start = InFlight(speed=v, flight_path_angle=0.0, altitude=500e3)
    f = simulate(COASTER, Site(latitude=latitude), Launch(azimuth=azimuth), planet, settings, start)
    k = _pole(latitude, azimuth)
    h = np.cross(f.position, f.velocity)  # no rotation: the pad frame is inertial
    node = np.cross(k, h)
    ref = node[0] / np.linalg.norm(node[0])
    east_of_ref = np.cross(k, ref)
    angle = np.unwrap(np.arctan2(node @ east_of_ref, node @ ref))
    inc = math.acos(h[0] @ k / np.linalg.norm(h[0]))
    rate = -1.5 * n * planet.j2 * (planet.radius / r0) ** 2 * math.cos(inc)
    assert angle[-1] == pytest.approx(rate * f.time[-1], rel=0.01)
    assert angle[-1] < 0
