"""Two-body orbital elements of a state.

:func:`elements_3d` takes a position and an inertial velocity as vectors (any Cartesian frame
centred on the planet); :func:`elements` is its planar form of the thesis's era: a state given
by its distance from the centre, speed and flight-path angle relative to the ground, plus the
ground's own velocity ``u_in`` along the flight direction's horizontal and ``u_cross`` across
the flight plane.  See docs/orbit.md.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from rocketperf._jit import Array, jit

#: Indices of the array returned by :func:`elements`.
SMA, ECC, ENERGY, R_PERIGEE, R_APOGEE, PERIOD, ANG_MOM, V_INERTIAL = range(8)


class Elements(NamedTuple):
    """Two-body elements of a state (SI; angles of the orbit plane from :func:`orientation`).

    ``semi_major_axis`` is inf for a parabola and negative when unbound, ``r_apogee`` inf and
    ``period`` nan when unbound; with ``mu = 0`` all but the speed and angular momentum are nan.
    ``h`` and ``e`` are the angular-momentum and eccentricity vectors in the frame of the state.
    """

    semi_major_axis: float
    eccentricity: float
    energy: float
    r_perigee: float
    r_apogee: float
    period: float
    angular_momentum: float
    inertial_speed: float
    hx: float
    hy: float
    hz: float
    ex: float
    ey: float
    ez: float


@jit
def elements_3d(rx: float, ry: float, rz: float, vx: float, vy: float, vz: float, mu: float) -> Elements:
    """Elements of the position ``r`` [m] from the planet's centre and inertial velocity ``v`` [m/s].

    Curtis, *Orbital Mechanics for Engineering Students*, Ch. 2 and Algorithm 4.2.  The
    eccentricity is taken from its radial and transverse components, ``e = hypot(h v_t / mu - 1,
    h v_r / mu)`` with ``v_t = h / r``, so that it has no cancellation near ``e = 0``.
    """
    r = math.sqrt(rx * rx + ry * ry + rz * rz)
    hx, hy, hz = ry * vz - rz * vy, rz * vx - rx * vz, rx * vy - ry * vx
    hm = math.sqrt(hx * hx + hy * hy + hz * hz)
    v2 = vx * vx + vy * vy + vz * vz
    speed = math.sqrt(v2)
    nan = math.nan
    if mu <= 0.0:
        return Elements(nan, nan, nan, nan, nan, nan, hm, speed, hx, hy, hz, nan, nan, nan)
    vr = (rx * vx + ry * vy + rz * vz) / r
    vt = hm / r
    eps = 0.5 * v2 - mu / r
    e = math.hypot(hm * vt / mu - 1.0, hm * vr / mu)
    # eccentricity vector: (v x h) / mu - r_hat
    cx, cy, cz = vy * hz - vz * hy, vz * hx - vx * hz, vx * hy - vy * hx
    ex, ey, ez = cx / mu - rx / r, cy / mu - ry / r, cz / mu - rz / r
    rp = hm * hm / (mu * (1.0 + e))
    if eps < 0.0:
        a = -mu / (2.0 * eps)
        return Elements(a, e, eps, rp, a * (1.0 + e), 2.0 * math.pi * math.sqrt(a * a * a / mu), hm, speed,
                        hx, hy, hz, ex, ey, ez)
    a = -mu / (2.0 * eps) if eps > 0.0 else math.inf
    return Elements(a, e, eps, rp, math.inf, nan, hm, speed, hx, hy, hz, ex, ey, ez)


@jit
def elements(r: float, v: float, gamma: float, mu: float, u_in: float, u_cross: float) -> Array:
    """Orbital elements of a planar state (:func:`elements_3d` of the same state).

    Parameters
    ----------
    r : float  [m] distance from the planet's centre
    v : float  [m/s] speed relative to the ground
    gamma : float  [rad] flight-path angle relative to the local horizontal
    mu : float  [m^3/s^2] gravitational parameter
    u_in, u_cross : float  [m/s] ground velocity along and across the flight plane

    Returns
    -------
    ndarray of 8 floats: semi-major axis [m] (inf for a parabola, negative when
    unbound), eccentricity, specific energy [J/kg], perigee and apogee radii [m]
    (apogee inf when unbound), period [s] (nan when unbound), specific angular
    momentum [m^2/s], inertial speed [m/s].
    """
    el = elements_3d(r, 0.0, 0.0, v * math.sin(gamma), v * math.cos(gamma) + u_in, u_cross, mu)
    out = np.empty(8)
    out[SMA], out[ECC], out[ENERGY] = el.semi_major_axis, el.eccentricity, el.energy
    out[R_PERIGEE], out[R_APOGEE], out[PERIOD] = el.r_perigee, el.r_apogee, el.period
    out[ANG_MOM], out[V_INERTIAL] = el.angular_momentum, el.inertial_speed
    return out


def orientation(el: Elements, pole: np.ndarray, reference: np.ndarray) -> tuple[float, float, float]:
    """[rad] inclination, right ascension of the ascending node and argument of perigee.

    ``pole`` is the planet's axis and ``reference`` a unit vector of its equatorial plane from
    which the node is measured (eastwards), both in the frame of ``el``.  The node is nan for an
    equatorial orbit (no node) and the argument of perigee nan for a circular one.
    """
    k = np.asarray(pole, dtype=float)
    x = np.asarray(reference, dtype=float)
    y = np.cross(k, x)
    h = np.array([el.hx, el.hy, el.hz])
    e = np.array([el.ex, el.ey, el.ez])
    hm = float(np.linalg.norm(h))
    if hm == 0.0:
        return math.nan, math.nan, math.nan
    inc = math.acos(max(-1.0, min(1.0, float(h @ k) / hm)))
    n = np.cross(k, h)
    nm = float(np.linalg.norm(n))
    if nm <= 1e-12 * hm:
        return inc, math.nan, math.nan
    raan = math.atan2(float(n @ y), float(n @ x)) % (2.0 * math.pi)
    em = float(np.linalg.norm(e))
    if not em > 1e-12:
        return inc, raan, math.nan
    argp = math.acos(max(-1.0, min(1.0, float(n @ e) / (nm * em))))
    if float(e @ k) < 0.0:
        argp = 2.0 * math.pi - argp
    return inc, raan, argp
