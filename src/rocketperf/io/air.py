"""The launch site's air: the standard pressure at its altitude and a check of its consistency.

A site given by altitude and temperature gets its density from the ideal gas law with the
U.S. Standard Atmosphere 1976 pressure at that altitude (:func:`standard_pressure`); a site given
with a density *and* a temperature keeps its density, but :func:`site_air_warnings` warns when the
pressure they imply is far from the standard's there (thesis correction 3.2,
docs/thesis-corrections.md: the thesis's 37 degC and 1.1084 kg/m^3 at 1,400 m imply 98.7 kPa,
where the standard pressure is 85.6 kPa).
"""
from __future__ import annotations

from rocketperf.constants import R_AIR
from rocketperf.models.site import Site
from rocketperf.models.us1976 import us1976

#: Relative difference between a site's implied pressure (rho R T) and the standard's above which
#: its density and temperature are reported as inconsistent (weather moves the pressure at a
#: site by about 3 % at most).
PRESSURE_TOLERANCE = 0.05

#: Geometric altitudes [m] where the 1976 standard is defined (below 86 km).
_STANDARD_RANGE = (-5_000.0, 86_000.0)


def standard_pressure(altitude: float) -> float:
    """The U.S. Standard Atmosphere 1976 pressure [Pa] at a geometric ``altitude`` [m] above sea
    level (held at the ends of its range, -5 km to 86 km)."""
    z = min(max(float(altitude), _STANDARD_RANGE[0]), _STANDARD_RANGE[1])
    return float(us1976(z)[1])


def site_pressure(site: Site) -> float:
    """The pressure [Pa] of the site's air by the ideal gas law, ``rho R T``."""
    return site.density * R_AIR * site.temperature


def site_air_warnings(site: Site) -> list[str]:
    """A warning when the site's density and temperature imply a pressure more than
    :data:`PRESSURE_TOLERANCE` off the standard pressure at its altitude (thesis atmosphere only:
    the others do not use the site's density)."""
    if site.atmosphere != "thesis":
        return []
    p, p_std = site_pressure(site), standard_pressure(site.altitude)
    if abs(p / p_std - 1.0) <= PRESSURE_TOLERANCE:
        return []
    fix = standard_pressure(site.altitude) / (R_AIR * site.temperature)
    return [f"site air: density {site.density:.5g} kg/m^3 at {site.temperature:.2f} K "
            f"({site.temperature - 273.15:.1f} degC) implies {p / 1e3:.1f} kPa, but the standard "
            f"pressure at {site.altitude:g} m is {p_std / 1e3:.1f} kPa ({100 * (p / p_std - 1):+.0f} %); "
            f"the density is kept; if it is not measured, leave it out (density then "
            f"{fix:.4g} kg/m^3 from the temperature) or give the site's pressure"]
