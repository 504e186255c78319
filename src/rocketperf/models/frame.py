"""The flight's frame and the geometry of a spherical, rotating planet (pure functions on floats).

The compiled core works in one Cartesian frame, the **pad frame** (docs/model.md): its origin
is the planet's centre, it turns with the planet (Earth-fixed), and its axes are the launch
site's

- ``u``: up (the radial direction through the pad),
- ``d``: downrange (horizontal, at the launch azimuth, clockwise from north),
- ``l``: left of the launch direction (``u x d``), so that ``(u, d, l)`` is right-handed.

A flight in the launch plane (no wind, no rotation) has ``l = 0`` exactly, whatever the
azimuth: the thesis's 2-D model is that plane.  The planet's axis (pole) and local east and
north at the pad are fixed vectors of the frame (:func:`pad_axes`); local east and north at
any other point follow from the pole (:func:`east_north`).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from rocketperf._jit import jit_inline

#: Below this |pole x r_hat|, the point is on the planet's axis: east and north are the pad's.
_ON_AXIS = 1e-12


class PadAxes(NamedTuple):
    """Unit vectors of the pad frame's ``(u, d, l)`` components: the pole and the pad's east
    and north."""

    pole: tuple[float, float, float]
    east: tuple[float, float, float]
    north: tuple[float, float, float]


def pad_axes(latitude: float, azimuth: float) -> PadAxes:
    """The pole and the pad's local east and north in the pad frame.

    ``latitude`` and ``azimuth`` [rad].  North at the pad is ``cos(az) d + sin(az) l``, east
    ``sin(az) d - cos(az) l``; the pole is ``sin(lat) u + cos(lat) north``.
    """
    sl, cl, sa, ca = math.sin(latitude), math.cos(latitude), math.sin(azimuth), math.cos(azimuth)
    north = (0.0, ca, sa)
    east = (0.0, sa, -ca)
    pole = (sl, cl * ca, cl * sa)
    return PadAxes(pole, east, north)


@jit_inline
def altitude(px: float, py: float, pz: float, r_site: float) -> float:
    """[m] height above the pad's sphere of a point ``p`` from the pad: ``|r| - r_site`` with
    ``r = (r_site + p_u, p_d, p_l)``, written without the cancellation of the difference (which
    would lose nine digits of an altitude of metres against a radius of 6.4e6 m)."""
    rx = r_site + px
    r = math.sqrt(rx * rx + py * py + pz * pz)
    return (px * (2.0 * r_site + px) + py * py + pz * pz) / (r + r_site)


@jit_inline
def east_north(rx: float, ry: float, rz: float, kx: float, ky: float, kz: float, ex0: float, ey0: float,
               ez0: float) -> tuple[float, float, float, float, float, float]:
    """Local east and north unit vectors at the point ``r`` (pad-frame components).

    ``k`` is the pole; on the axis itself (the poles) east is the pad's ``e0`` made horizontal,
    which keeps the directions defined at a polar launch site.
    """
    r = math.sqrt(rx * rx + ry * ry + rz * rz)
    ux, uy, uz = rx / r, ry / r, rz / r
    ex, ey, ez = ky * uz - kz * uy, kz * ux - kx * uz, kx * uy - ky * ux  # k x u_hat
    s = math.sqrt(ex * ex + ey * ey + ez * ez)
    if s < _ON_AXIS:
        dot = ex0 * ux + ey0 * uy + ez0 * uz
        ex, ey, ez = ex0 - dot * ux, ey0 - dot * uy, ez0 - dot * uz
        s = math.sqrt(ex * ex + ey * ey + ez * ez)
    ex, ey, ez = ex / s, ey / s, ez / s
    nx, ny, nz = uy * ez - uz * ey, uz * ex - ux * ez, ux * ey - uy * ex  # u_hat x e_hat
    return ex, ey, ez, nx, ny, nz


# ------------------------------------------------------------------------ outputs (numpy, Python)

class Frame(NamedTuple):
    """Where the pad frame is (docs/model.md): the site and launch direction, the planet's turn.

    Angles [rad]; ``pole``, ``east0`` and ``omega`` in pad-frame components.
    """

    latitude: float
    longitude: float
    azimuth: float
    r_site: float
    pole: tuple[float, float, float]
    east0: tuple[float, float, float]
    omega: tuple[float, float, float]

    def inertial_velocity(self, r: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Ground velocity plus the ground's own, ``v + omega x r`` (rows of vectors)."""
        out: np.ndarray = np.asarray(v) + np.cross(np.asarray(self.omega), np.asarray(r))
        return out



def track_point(r: tuple[float, float, float], v: tuple[float, float, float], frame: Frame) -> tuple[float, ...]:
    """(crossrange, east, north, latitude, longitude, heading) of one state: the scalar form of
    :func:`crossrange`, :func:`ground_offsets`, :func:`latitude_longitude` and :func:`heading`."""
    ru, rd, rl = r
    r_site, az = frame.r_site, frame.azimuth
    cross = r_site * math.atan2(-rl, math.hypot(ru, rd))
    sa, ca = math.sin(az), math.cos(az)
    e, n = sa * rd - ca * rl, ca * rd + sa * rl
    horiz = math.hypot(e, n)
    dist = r_site * math.atan2(horiz, ru)
    east, north = (dist * e / horiz, dist * n / horiz) if horiz > 0 else (0.0, 0.0)
    sl, cl = math.sin(frame.latitude), math.cos(frame.latitude)
    so, co = math.sin(frame.longitude), math.cos(frame.longitude)
    # ECEF of the pad axes: up, d = sin(az) east + cos(az) north, l = up x d
    up = (cl * co, cl * so, sl)
    ea = (-so, co, 0.0)
    no = (-sl * co, -sl * so, cl)
    d = tuple(sa * ea[i] + ca * no[i] for i in range(3))
    left = (up[1] * d[2] - up[2] * d[1], up[2] * d[0] - up[0] * d[2], up[0] * d[1] - up[1] * d[0])
    x = [ru * up[i] + rd * d[i] + rl * left[i] for i in range(3)]
    rm = math.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2])
    lat = math.asin(max(-1.0, min(1.0, x[2] / rm)))
    lon = math.atan2(x[1], x[0])
    # heading: local east and north at r
    ux, uy, uz = ru / rm, rd / rm, rl / rm
    kx, ky, kz = frame.pole
    ex, ey, ez = ky * uz - kz * uy, kz * ux - kx * uz, kx * uy - ky * ux
    s_ = math.sqrt(ex * ex + ey * ey + ez * ez)
    if s_ < _ON_AXIS:
        e0 = frame.east0
        dot = e0[0] * ux + e0[1] * uy + e0[2] * uz
        ex, ey, ez = e0[0] - dot * ux, e0[1] - dot * uy, e0[2] - dot * uz
        s_ = math.sqrt(ex * ex + ey * ey + ez * ez)
    ex, ey, ez = ex / s_, ey / s_, ez / s_
    nx, ny, nz = uy * ez - uz * ey, uz * ex - ux * ez, ux * ey - uy * ex
    vx, vy, vz = v
    ve, vn = vx * ex + vy * ey + vz * ez, vx * nx + vy * ny + vz * nz
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    if speed == 0.0 or math.hypot(ve, vn) <= 1e-9 * speed:
        hdg = az % (2.0 * math.pi)
    else:
        hdg = math.atan2(ve, vn) % (2.0 * math.pi)
    return cross, east, north, lat, lon, hdg


def altitudes(p: np.ndarray, r_site: float) -> np.ndarray:
    """:func:`altitude` of rows of pad-relative positions (numpy)."""
    p = np.asarray(p, dtype=float)
    px, py, pz = p[..., 0], p[..., 1], p[..., 2]
    r = np.sqrt((r_site + px) ** 2 + py * py + pz * pz)
    out: np.ndarray = (px * (2.0 * r_site + px) + py * py + pz * pz) / (r + r_site)
    return out


def to_ecef(vectors: np.ndarray, latitude: float, longitude: float, azimuth: float) -> np.ndarray:
    """Pad-frame vectors (rows of ``u, d, l`` components) as Earth-centred Earth-fixed ones.

    ECEF: x towards latitude 0, longitude 0; z along the pole.  Angles [rad].
    """
    sl, cl = math.sin(latitude), math.cos(latitude)
    so, co = math.sin(longitude), math.cos(longitude)
    up = np.array([cl * co, cl * so, sl])
    east = np.array([-so, co, 0.0])
    north = np.array([-sl * co, -sl * so, cl])
    sa, ca = math.sin(azimuth), math.cos(azimuth)
    d = sa * east + ca * north
    left = np.cross(up, d)
    basis = np.stack([up, d, left])  # rows: the pad axes in ECEF
    out: np.ndarray = np.asarray(vectors) @ basis
    return out


def prime_meridian(latitude: float, longitude: float, azimuth: float) -> tuple[float, float, float]:
    """The direction of latitude 0, longitude 0 (ECEF x) in the pad frame (angles [rad])."""
    sl, cl, so, co = math.sin(latitude), math.cos(latitude), math.sin(longitude), math.cos(longitude)
    sa, ca = math.sin(azimuth), math.cos(azimuth)
    # x . up, x . east, x . north at the pad; then d = sin(az) east + cos(az) north, l = up x d
    u, e, n = cl * co, -so, -sl * co
    return u, sa * e + ca * n, sa * n - ca * e


def rotate_tuple(v: tuple[float, float, float], k: tuple[float, float, float],
                 angle: float) -> tuple[float, float, float]:
    """:func:`rotate` of one vector, on floats."""
    c, s = math.cos(angle), math.sin(angle)
    kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2]
    cx, cy, cz = k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]
    return (v[0] * c + cx * s + k[0] * kv * (1 - c), v[1] * c + cy * s + k[1] * kv * (1 - c),
            v[2] * c + cz * s + k[2] * kv * (1 - c))


def from_ecef(vectors: np.ndarray, latitude: float, longitude: float, azimuth: float) -> np.ndarray:
    """Earth-centred Earth-fixed vectors as pad-frame ones (the inverse of :func:`to_ecef`)."""
    basis = to_ecef(np.eye(3), latitude, longitude, azimuth)  # rows: the pad axes in ECEF
    out: np.ndarray = np.asarray(vectors) @ basis.T
    return out


def rotate(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """``v`` turned by ``angle`` [rad] about the unit vector ``axis`` (right-handed; Rodrigues)."""
    v, k = np.asarray(v, dtype=float), np.asarray(axis, dtype=float)
    c, s = math.cos(angle), math.sin(angle)
    out: np.ndarray = v * c + np.cross(k, v) * s + k * (k @ v) * (1.0 - c)
    return out


def latitude_longitude(r: np.ndarray, latitude: float, longitude: float,
                       azimuth: float) -> tuple[np.ndarray, np.ndarray]:
    """[rad] geocentric latitude and longitude (in (-pi, pi]) of pad-frame positions ``r``."""
    x = to_ecef(r, latitude, longitude, azimuth)
    norm = np.linalg.norm(x, axis=-1)
    return np.arcsin(np.clip(x[..., 2] / norm, -1.0, 1.0)), np.arctan2(x[..., 1], x[..., 0])


def ground_offsets(r: np.ndarray, r_site: float, azimuth: float) -> tuple[np.ndarray, np.ndarray]:
    """East and north [m] of the pad: the azimuthal equidistant projection about the pad.

    The great-circle distance from the pad over the ground at the site's radius ``r_site``,
    split along the bearing from the pad (clockwise from north).
    """
    r = np.asarray(r, dtype=float)
    u, d, left = r[..., 0], r[..., 1], r[..., 2]
    sa, ca = math.sin(azimuth), math.cos(azimuth)
    e, n = sa * d - ca * left, ca * d + sa * left
    horiz = np.hypot(e, n)
    dist = r_site * np.arctan2(horiz, u)
    with np.errstate(invalid="ignore", divide="ignore"):
        east = np.where(horiz > 0, dist * e / np.where(horiz > 0, horiz, 1.0), 0.0)
        north = np.where(horiz > 0, dist * n / np.where(horiz > 0, horiz, 1.0), 0.0)
    return east, north


def crossrange(r: np.ndarray, r_site: float) -> np.ndarray:
    """[m] distance from the launch plane over the ground, positive to the right of the azimuth."""
    r = np.asarray(r, dtype=float)
    out: np.ndarray = r_site * np.arctan2(-r[..., 2], np.hypot(r[..., 0], r[..., 1]))
    return out


def heading(r: np.ndarray, v: np.ndarray, pole: tuple[float, float, float], east0: tuple[float, float, float],
            azimuth: float) -> np.ndarray:
    """[rad] direction of the horizontal velocity, clockwise from local north, in [0, 2 pi).

    Where the velocity is vertical (horizontal speed below 1e-9 of the speed) the launch
    azimuth is given.
    """
    r, v = np.atleast_2d(np.asarray(r, dtype=float)), np.atleast_2d(np.asarray(v, dtype=float))
    u = r / np.linalg.norm(r, axis=1)[:, None]
    e = np.cross(np.asarray(pole), u)
    s = np.linalg.norm(e, axis=1)
    on_axis = s < _ON_AXIS
    if np.any(on_axis):
        e0 = np.asarray(east0)
        e[on_axis] = e0 - (u[on_axis] @ e0)[:, None] * u[on_axis]
        s = np.linalg.norm(e, axis=1)
    e = e / s[:, None]
    n = np.cross(u, e)
    ve, vn = np.einsum("ij,ij->i", v, e), np.einsum("ij,ij->i", v, n)
    speed = np.linalg.norm(v, axis=1)
    out: np.ndarray = np.mod(np.arctan2(ve, vn), 2.0 * math.pi)
    vertical = np.hypot(ve, vn) <= 1e-9 * speed
    out[vertical | (speed == 0.0)] = azimuth % (2.0 * math.pi)
    return out


def ground_point(latitude: float, longitude: float, east: np.ndarray, north: np.ndarray,
                 r_site: float) -> tuple[np.ndarray, np.ndarray]:
    """[rad] latitude and longitude of the points ``east``, ``north`` [m] of a pad at
    ``latitude``, ``longitude`` [rad]: the inverse of :func:`ground_offsets` (the destination at
    great-circle distance ``hypot(east, north)`` over the sphere of radius ``r_site`` along the
    bearing ``atan2(east, north)``; Snyder, *Map Projections - A Working Manual*, 1987, Eqs. 5-5, 5-6)."""
    e, n = np.asarray(east, dtype=float), np.asarray(north, dtype=float)
    c = np.hypot(e, n) / r_site
    bearing = np.arctan2(e, n)
    s0, c0 = math.sin(latitude), math.cos(latitude)
    lat = np.arcsin(np.clip(s0 * np.cos(c) + c0 * np.sin(c) * np.cos(bearing), -1.0, 1.0))
    lon = longitude + np.arctan2(np.sin(bearing) * np.sin(c) * c0, np.cos(c) - s0 * np.sin(lat))
    return lat, (lon + math.pi) % (2.0 * math.pi) - math.pi
