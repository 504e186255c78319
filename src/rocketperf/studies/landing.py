"""Landing dispersion: the ellipse that holds a given share of the landing points.

The landing points (east, north from the pad [m]) of a Monte Carlo study are taken as a sample
of a bivariate normal distribution.  With the sample mean ``mu`` and covariance ``C``, the
region ``(x - mu)^T C^-1 (x - mu) <= k^2`` holds the probability ``p = 1 - exp(-k^2 / 2)``
(the chi-square distribution with two degrees of freedom has that closed form): so
``k = sqrt(-2 ln(1 - p))``, and the ellipse's semi-axes are ``k sqrt(lambda)`` along the
eigenvectors of ``C`` (e.g. Wilks, *Statistical Methods in the Atmospheric Sciences*, 3rd ed.,
2011, Sec. 11.1; 1-sigma, k = 1, holds 39.3 %).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["ELLIPSE_PROBABILITIES", "RADIUS_SHARES", "Ellipse", "landing_ellipse", "landing_radii"]

#: The shares of the landing points the study's ellipses hold.
ELLIPSE_PROBABILITIES = (0.5, 0.9, 0.95, 0.99)
#: The shares of the empirical radii about the mean landing point (R50, R90, R95).
RADIUS_SHARES = (50, 90, 95)


@dataclass(frozen=True)
class Ellipse:
    """A dispersion ellipse on the ground.

    Attributes
    ----------
    probability : float  the share of a normal distribution's points inside
    east, north : float  [m] its centre, from the pad
    semi_major, semi_minor : float  [m]
    azimuth : float  [deg] of the major axis, clockwise from north, in [0, 180)
    count : int  landing points it was fitted to
    """

    probability: float
    east: float
    north: float
    semi_major: float
    semi_minor: float
    azimuth: float
    count: int

    def as_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)

    def outline(self, n: int = 72) -> np.ndarray:
        """``n + 1`` points (east, north) [m] around it, closed."""
        a = np.linspace(0.0, 2.0 * math.pi, n + 1)
        th = math.radians(self.azimuth)
        major = np.array([math.sin(th), math.cos(th)])  # east, north of the major axis
        minor = np.array([math.cos(th), -math.sin(th)])
        pts = (self.semi_major * np.cos(a))[:, None] * major + (self.semi_minor * np.sin(a))[:, None] * minor
        out: np.ndarray = np.array([self.east, self.north]) + pts
        return out


def landing_ellipse(east: np.ndarray, north: np.ndarray, probability: float) -> Ellipse | None:
    """The ellipse holding ``probability`` of the landing points (None with fewer than 3)."""
    ok = np.isfinite(east) & np.isfinite(north)
    x, y = np.asarray(east)[ok], np.asarray(north)[ok]
    if len(x) < 3:
        return None
    cov = np.cov(np.vstack([x, y]))
    lam, vec = np.linalg.eigh(cov)  # ascending
    k = math.sqrt(-2.0 * math.log1p(-probability))
    major = vec[:, 1]
    azimuth = math.degrees(math.atan2(major[0], major[1])) % 180.0
    return Ellipse(probability=probability, east=float(x.mean()), north=float(y.mean()),
                   semi_major=k * math.sqrt(max(lam[1], 0.0)), semi_minor=k * math.sqrt(max(lam[0], 0.0)),
                   azimuth=azimuth, count=len(x))


def landing_radii(east: np.ndarray, north: np.ndarray) -> dict[str, float] | None:
    """``{"R50", "R90", "R95"}`` [m]: the radii of the circles about the mean landing point that
    hold 50, 90 and 95 % of the points (empirical: the percentiles of their distances from the
    mean, numpy's linear interpolation); None without points."""
    ok = np.isfinite(east) & np.isfinite(north)
    x, y = np.asarray(east)[ok], np.asarray(north)[ok]
    if not len(x):
        return None
    d = np.hypot(x - x.mean(), y - y.mean())
    return {f"R{p}": float(v) for p, v in zip(RADIUS_SHARES, np.percentile(d, RADIUS_SHARES), strict=True)}
