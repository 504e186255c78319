"""Issue 5: orbital elements of textbook states (``rocketperf.models.orbit.elements``).

Sources
-------
[C] H. D. Curtis, *Orbital Mechanics for Engineering Students*, 2nd ed. (Elsevier, 2009),
    Ch. 2 (mu = 398 600 km^3/s^2, Earth radius 6378 km in its examples):
    circular speed v = sqrt(mu/r) and period 2 pi r^1.5 / sqrt(mu); escape speed sqrt(2 mu/r);
    the orbit equation r = (h^2/mu) / (1 + e cos(theta)) with v_perp = (mu/h)(1 + e cos(theta)),
    v_r = (mu/h) e sin(theta); Example 2.7 (perigee 400 km, apogee 4000 km).
[C4] Curtis, Algorithm 4.2: elements from the state vectors, with the eccentricity vector
    e = ((v^2 - mu/r) r_vec - (r_vec . v_vec) v_vec) / mu - a formula independent of the
    energy and angular-momentum route that ``elements`` takes.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from rocketperf import ConstantCD, ConstantThrust, Launch, Planet, Settings, Site, Stage, Vehicle, simulate
from rocketperf.models.orbit import (
    ANG_MOM,
    ECC,
    ENERGY,
    PERIOD,
    R_APOGEE,
    R_PERIGEE,
    SMA,
    V_INERTIAL,
    elements,
)

KM = 1e3
MU = 398_600.0 * KM ** 3  # [C] [m^3/s^2]
RE = 6378.0 * KM  # [C] [m]


def _state_vectors(r: float, v: float, gamma: float) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity in the flight plane: radial x, transverse y."""
    return np.array([r, 0.0, 0.0]), np.array([v * math.sin(gamma), v * math.cos(gamma), 0.0])


def _curtis_4_2(r: float, v: float, gamma: float) -> dict[str, float]:
    """[C4] eccentricity, angular momentum and semi-major axis from the state vectors."""
    rv, vv = _state_vectors(r, v, gamma)
    e_vec = ((v * v - MU / r) * rv - np.dot(rv, vv) * vv) / MU
    h = float(np.linalg.norm(np.cross(rv, vv)))
    e = float(np.linalg.norm(e_vec))
    p = h * h / MU  # semi-latus rectum
    return {"e": e, "h": h, "r_p": p / (1 + e), "a": p / (1 - e * e) if e != 1 else math.inf}


def _el(r: float, v: float, gamma_deg: float = 0.0) -> np.ndarray:
    return elements(r, v, math.radians(gamma_deg), MU, 0.0, 0.0)


def test_circular_leo():
    # [C] circular orbit: v = sqrt(mu/r), T = 2 pi r^1.5 / sqrt(mu), epsilon = -mu/(2r)
    r = RE + 300 * KM
    el = _el(r, math.sqrt(MU / r))
    assert el[ECC] < 1e-12
    assert el[SMA] == pytest.approx(r, rel=1e-12)
    assert el[R_PERIGEE] == pytest.approx(r, rel=1e-12)
    assert el[R_APOGEE] == pytest.approx(r, rel=1e-12)
    assert el[PERIOD] == pytest.approx(2 * math.pi * r ** 1.5 / math.sqrt(MU), rel=1e-12)
    assert el[ENERGY] == pytest.approx(-MU / (2 * r), rel=1e-12)


def test_geostationary_orbit():
    # [C] Ch. 2, the geostationary orbit: r = 42 164 km, v = 3.0747 km/s, a sidereal day
    # (23 h 56 min 4 s = 86 164 s); the figures are rounded to 5 digits
    el = _el(42_164 * KM, 3.0747 * KM)
    assert el[ECC] < 1e-4
    assert el[SMA] == pytest.approx(42_164 * KM, rel=1e-4)
    assert el[PERIOD] == pytest.approx(86_164.0, rel=2e-4)


def test_elliptic_from_perigee_curtis_example_2_7():
    # [C] Example 2.7: z_p = 400 km, z_a = 4000 km.  Answers: e = 0.2098,
    # h = 57 172 km^2/s, v_p = 8.435 km/s, v_a = 5.509 km/s, a = 8578 km, T = 2.1963 h.
    r_p, r_a = RE + 400 * KM, RE + 4000 * KM
    e = (r_a - r_p) / (r_a + r_p)
    v_p = math.sqrt(MU * (1 + e) / r_p)  # perigee speed of that orbit
    el = _el(r_p, v_p)
    assert el[ECC] == pytest.approx(0.2098, abs=5e-5)
    assert el[ANG_MOM] == pytest.approx(57_172 * KM ** 2, rel=2e-5)
    assert el[V_INERTIAL] == pytest.approx(8.435 * KM, rel=1e-4)
    assert el[ANG_MOM] / el[R_APOGEE] == pytest.approx(5.509 * KM, rel=1e-4)  # v_a = h / r_a
    assert el[SMA] == pytest.approx(8578 * KM, rel=1e-12)
    assert el[PERIOD] / 3600 == pytest.approx(2.1963, rel=5e-5)
    assert el[R_PERIGEE] - RE == pytest.approx(400 * KM, rel=1e-10)
    assert el[R_APOGEE] - RE == pytest.approx(4000 * KM, rel=1e-10)


@pytest.mark.parametrize("theta_deg", [0.0, 30.0, 90.0, 150.0, 180.0, 230.0, 300.0])
def test_same_orbit_from_any_point(theta_deg):
    # [C] orbit equation: every point of Example 2.7's orbit gives its elements
    r_p, r_a = RE + 400 * KM, RE + 4000 * KM
    e = (r_a - r_p) / (r_a + r_p)
    h = math.sqrt(MU * r_p * (1 + e))
    th = math.radians(theta_deg)
    r = h * h / MU / (1 + e * math.cos(th))
    v_perp, v_r = MU / h * (1 + e * math.cos(th)), MU / h * e * math.sin(th)
    el = _el(r, math.hypot(v_perp, v_r), math.degrees(math.atan2(v_r, v_perp)))
    assert el[ECC] == pytest.approx(e, rel=1e-11)
    assert el[SMA] == pytest.approx((r_p + r_a) / 2, rel=1e-11)
    assert el[R_PERIGEE] == pytest.approx(r_p, rel=1e-11)
    assert el[R_APOGEE] == pytest.approx(r_a, rel=1e-11)


@pytest.mark.parametrize("gamma_deg", [0.0, 20.0, 60.0, -45.0])
def test_escape_speed_is_parabolic(gamma_deg):
    # [C] v_esc = sqrt(2 mu / r): zero energy, e = 1, no apogee (any flight-path angle)
    r = RE + 500 * KM
    el = _el(r, math.sqrt(2 * MU / r), gamma_deg)
    assert el[ECC] == pytest.approx(1.0, abs=1e-12)
    assert abs(el[ENERGY]) <= 1e-12 * MU / r
    assert el[R_APOGEE] > 1e6 * r  # infinite, or astronomically far when rounding leaves it bound
    assert el[R_PERIGEE] == pytest.approx(_curtis_4_2(r, math.sqrt(2 * MU / r), math.radians(gamma_deg))["r_p"],
                                          rel=1e-11)


def test_hyperbolic_state():
    # r = 14 600 km, v = 8.6 km/s, gamma = 50 deg: faster than escape there (7.39 km/s)
    r, v, gamma = 14_600 * KM, 8.6 * KM, 50.0
    assert v > math.sqrt(2 * MU / r)
    el = _el(r, v, gamma)
    ref = _curtis_4_2(r, v, math.radians(gamma))
    assert el[ECC] == pytest.approx(ref["e"], rel=1e-12)
    assert el[ECC] > 1
    assert el[ANG_MOM] == pytest.approx(ref["h"], rel=1e-12)
    assert el[R_PERIGEE] == pytest.approx(ref["r_p"], rel=1e-12)
    assert el[SMA] == pytest.approx(ref["a"], rel=1e-12)  # negative for a hyperbola
    assert el[ENERGY] == pytest.approx(v * v / 2 - MU / r, rel=1e-12)  # C3 / 2
    assert math.isinf(el[R_APOGEE]) and math.isnan(el[PERIOD])


@pytest.mark.parametrize("r_km, v_kms, gamma_deg", [(7000, 7.2, 3.0), (6700, 7.9, -1.5), (9000, 6.0, 25.0)])
def test_agrees_with_the_eccentricity_vector(r_km, v_kms, gamma_deg):
    # [C4]: a second, independent route to e, h and a
    el = _el(r_km * KM, v_kms * KM, gamma_deg)
    ref = _curtis_4_2(r_km * KM, v_kms * KM, math.radians(gamma_deg))
    assert el[ECC] == pytest.approx(ref["e"], rel=1e-10)
    assert el[SMA] == pytest.approx(ref["a"], rel=1e-12)
    assert el[R_PERIGEE] == pytest.approx(ref["r_p"], rel=1e-11)


def test_ground_rotation_adds_to_the_velocity():
    # inertial velocity = ground-relative + the ground's own: along the flight (u_in) and across
    # the plane (u_cross).  A relative speed v_c - u eastward is a circular inertial orbit.
    r = RE + 300 * KM
    v_c = math.sqrt(MU / r)
    u = 7.292115e-5 * r  # IERS rate at the equator
    east = elements(r, v_c - u, 0.0, MU, u, 0.0)
    assert east[ECC] < 1e-12 and east[V_INERTIAL] == pytest.approx(v_c, rel=1e-14)
    north = elements(r, 7.0 * KM, math.radians(10.0), MU, 0.0, u)
    assert north[V_INERTIAL] == pytest.approx(math.hypot(7.0 * KM, u), rel=1e-14)
    assert north[ANG_MOM] == pytest.approx(r * math.hypot(7.0 * KM * math.cos(math.radians(10.0)), u),
                                           rel=1e-14)


def _to_orbit_vehicle() -> Vehicle:
    st = dict(area=1.0, aero=ConstantCD(cd=0.0))
    return Vehicle(name="to orbit", stages=(
        Stage(isp=300.0, structure_mass=1000.0, propellant_mass=9000.0,
              propulsion=ConstantThrust(thrust=250e3), **st),
        Stage(isp=350.0, structure_mass=250.0, propellant_mass=2300.0, payload_mass=250.0,
              propulsion=ConstantThrust(thrust=30e3), **st)))


@pytest.mark.parametrize("latitude, azimuth", [(0.0, 90.0), (-39.26, 45.0), (28.5, 0.0)])
def test_run_orbit_uses_the_launch_latitude_and_azimuth(latitude, azimuth):
    """The Orbit of a run is ``elements`` of its final-cutoff state with the ground's own velocity
    omega x r added, at the cutoff point.

    Since the 3-D core (issue 10) the rotation enters the flight itself, and the cutoff is
    hundreds of km from the pad, at another latitude and heading: the ground velocity is taken
    there, from the state's position vector (pad frame: up, downrange, left) and the rotation
    vector omega (sin(lat), cos(lat) cos(az), cos(lat) sin(az)) written here.  Due east from the
    equator the flight stays in the equator's plane, and the 2-D form with the site's
    omega (R + z) cos(latitude) along the flight is exact: it is checked too."""
    planet = Planet(rotation_rate=7.292115e-5)
    site = Site(atmosphere="us1976", latitude=latitude)
    f = simulate(_to_orbit_vehicle(), site, Launch(turn_altitude=500.0, pitchover=5.0, azimuth=azimuth),
                 planet, Settings(until="burnout"))
    cut = f.find("burnout", 2)[0]
    lat, az = math.radians(latitude), math.radians(azimuth)
    omega = planet.rotation_rate * np.array([math.sin(lat), math.cos(lat) * math.cos(az), math.cos(lat) * math.sin(az)])
    r_vec, v_in = np.array(cut.position), np.array(cut.velocity) + np.cross(omega, cut.position)
    r = float(np.linalg.norm(r_vec))
    speed = float(np.linalg.norm(v_in))
    el = elements(r, speed, math.asin(float(r_vec @ v_in) / (r * speed)), planet.mu, 0.0, 0.0)
    assert r == pytest.approx(planet.radius + site.altitude + cut.altitude, rel=1e-15)
    assert f.orbit is not None
    assert f.orbit.eccentricity == pytest.approx(el[ECC], rel=1e-12)
    assert f.orbit.semi_major_axis == pytest.approx(el[SMA], rel=1e-12)
    assert f.orbit.perigee_altitude == pytest.approx(el[R_PERIGEE] - planet.radius, rel=1e-12)
    assert f.orbit.energy == pytest.approx(el[ENERGY], rel=1e-12)
    assert f.planet == {"radius": planet.radius, "g0": planet.g0, "mu": planet.mu}
    if latitude == 0.0 and azimuth == 90.0:
        w = planet.rotation_rate * r * math.cos(lat)
        el2 = elements(r, cut.speed, cut.flight_path_angle, planet.mu, w * math.sin(az), w * math.cos(az))
        assert f.orbit.eccentricity == pytest.approx(el2[ECC], rel=1e-12)
        assert f.orbit.energy == pytest.approx(el2[ENERGY], rel=1e-12)
