"""Two-body orbital elements in the flight plane from a flight state.

The inertial velocity is the velocity relative to the ground plus the
ground's own rotational velocity: ``u_in`` along the flight direction's
horizontal and ``u_cross`` across the flight plane (both zero for the thesis's
non-rotating Earth).  See docs/orbit.md.
"""
from __future__ import annotations

import math

import numpy as np

from rocketperf._jit import Array, jit

#: Indices of the array returned by :func:`elements`.
SMA, ECC, ENERGY, R_PERIGEE, R_APOGEE, PERIOD, ANG_MOM, V_INERTIAL = range(8)


@jit
def elements(r: float, v: float, gamma: float, mu: float, u_in: float, u_cross: float) -> Array:
    """Orbital elements of a state.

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
    out = np.empty(8)
    vh = math.hypot(v * math.cos(gamma) + u_in, u_cross)
    vr = v * math.sin(gamma)
    v2 = vh * vh + vr * vr
    hm = r * vh
    out[V_INERTIAL] = math.sqrt(v2)
    out[ANG_MOM] = hm
    if mu <= 0.0:
        out[:6] = math.nan
        return out
    eps = 0.5 * v2 - mu / r
    # eccentricity vector in (radial, transverse) components: no cancellation near e = 0
    e = math.hypot(hm * vh / mu - 1.0, hm * vr / mu)
    out[ENERGY] = eps
    out[ECC] = e
    out[R_PERIGEE] = hm * hm / (mu * (1.0 + e))
    if eps < 0.0:
        a = -mu / (2.0 * eps)
        out[SMA] = a
        out[R_APOGEE] = a * (1.0 + e)
        out[PERIOD] = 2.0 * math.pi * math.sqrt(a * a * a / mu)
    else:
        out[SMA] = -mu / (2.0 * eps) if eps > 0.0 else math.inf
        out[R_APOGEE] = math.inf
        out[PERIOD] = math.nan
    return out
