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


class CutoffOrbit(NamedTuple):
    """The elements at final cutoff that a run reports (:func:`cutoff_elements`)."""

    semi_major_axis: float
    eccentricity: float
    energy: float
    r_perigee: float
    r_apogee: float
    period: float
    inclination: float
    raan: float
    argument_of_perigee: float


@jit
def orientation(el: Elements, kx: float, ky: float, kz: float, xx: float, xy: float,
                xz: float) -> tuple[float, float, float]:
    """[rad] inclination, right ascension of the ascending node and argument of perigee.

    ``k`` is the planet's axis and ``x`` a unit vector of its equatorial plane from which the node
    is measured (eastwards), both in the frame of ``el``.  The node is nan for an equatorial orbit
    (no node) and the argument of perigee nan for a circular one.
    """
    yx, yy, yz = ky * xz - kz * xy, kz * xx - kx * xz, kx * xy - ky * xx  # k x x: east of it
    hx, hy, hz = el.hx, el.hy, el.hz
    hm = math.sqrt(hx * hx + hy * hy + hz * hz)
    if hm == 0.0:
        return math.nan, math.nan, math.nan
    inc = math.acos(max(-1.0, min(1.0, (hx * kx + hy * ky + hz * kz) / hm)))
    nx, ny, nz = ky * hz - kz * hy, kz * hx - kx * hz, kx * hy - ky * hx  # the node line: k x h
    nm = math.sqrt(nx * nx + ny * ny + nz * nz)
    if nm <= 1e-12 * hm:
        return inc, math.nan, math.nan
    raan = math.atan2(nx * yx + ny * yy + nz * yz, nx * xx + ny * xy + nz * xz) % (2.0 * math.pi)
    ex, ey, ez = el.ex, el.ey, el.ez
    em = math.sqrt(ex * ex + ey * ey + ez * ez)
    if not em > 1e-12:
        return inc, raan, math.nan
    argp = math.acos(max(-1.0, min(1.0, (nx * ex + ny * ey + nz * ez) / (nm * em))))
    if ex * kx + ey * ky + ez * kz < 0.0:
        argp = 2.0 * math.pi - argp
    return inc, raan, argp


@jit
def cutoff_elements(rx: float, ry: float, rz: float, vx: float, vy: float, vz: float, mu: float, wx: float,
                    wy: float, wz: float, kx: float, ky: float, kz: float, px: float, py: float, pz: float,
                    dt: float) -> CutoffOrbit:
    """The orbit of a ground-relative state in the planet's turning frame, as a run reports it.

    The inertial velocity is ``v + w x r`` (``w`` the rotation vector); ``k`` is the planet's
    axis, ``p`` the prime meridian's direction (latitude 0, longitude 0) in the frame now, and
    the node is measured from where that meridian was ``dt`` seconds earlier (at liftoff: the
    planet has turned by |w| dt since).  Both the core's in-orbit check at final cutoff and
    :func:`rocketperf.simulation.cutoff_orbit` read these.
    """
    ivx, ivy, ivz = vx + wy * rz - wz * ry, vy + wz * rx - wx * rz, vz + wx * ry - wy * rx
    el = elements_3d(rx, ry, rz, ivx, ivy, ivz, mu)
    ang = -math.sqrt(wx * wx + wy * wy + wz * wz) * dt
    c, s = math.cos(ang), math.sin(ang)
    kp = kx * px + ky * py + kz * pz
    cx, cy, cz = ky * pz - kz * py, kz * px - kx * pz, kx * py - ky * px
    qx = px * c + cx * s + kx * kp * (1.0 - c)
    qy = py * c + cy * s + ky * kp * (1.0 - c)
    qz = pz * c + cz * s + kz * kp * (1.0 - c)
    inc, raan, argp = orientation(el, kx, ky, kz, qx, qy, qz)
    return CutoffOrbit(el.semi_major_axis, el.eccentricity, el.energy, el.r_perigee, el.r_apogee, el.period,
                       inc, raan, argp)
