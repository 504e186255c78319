"""The U.S. Standard Atmosphere 1976 (models/us1976.py) against the ``ambiance`` package.

``ambiance`` (A. Dettmann, Apache-2.0) implements the ICAO Standard Atmosphere 1993
(Doc 7488/3), whose 0-80 km geopotential is the 1976 standard's: the same seven layers
and lapse rates, r0 = 6 356 766 m, g0 = 9.80665 m/s^2, p0 = 101 325 Pa, T0 = 288.15 K.
It is valid from -5004 m to 81 020 m geometric; the comparison runs from -5 km to 81 km
every 100 m and at each layer base (the last, 80 km', is at 81 020 m).  The two differ in three documented ways, each
corrected for below with constants typed from the two standards (none printed by the
code under test), so what is left to compare is agreement of the implementations:

1. The gas constant: ICAO defines R = 287.05287 J/(kg K); the 1976 standard uses
   R*/M0 = 8.31432 / 0.0289644 = 287.05307 J/(kg K), 7.04e-7 relatively more.  Through
   the hydrostatic exponent g0/(R L) this gives ICAO a pressure lower by the factor
   (1 + dR ln(p0/p)) (up to 8.2e-6 at 81 km), a density by a further (1 + dR), and a
   speed of sound sqrt(1.4 R T) by sqrt(1 + dR).
2. ``ambiance`` starts each layer from ICAO's tabulated base pressure, 6 significant
   figures (2.26320e4 Pa at 11 km ... 3.95639 Pa at 71 km), not from the closed form:
   at most half a unit of the 6th figure, 5e-6 relative (2.0e-6 is the largest seen).
   That is the tolerance for pressure and density.
3. ICAO has no molecular-weight change; the 1976 standard's kinetic temperature is
   T_M M/M0 with Table 8's M/M0 = 1.000000, 0.999996, 0.999989, 0.999971 at 80.0, 80.5,
   81.0, 81.5 km (linear between), which ``us1976`` returns: the temperature is compared
   as ambiance's T times that ratio.  Temperature and speed of sound are the same closed
   forms in both, so they must agree to round-off (1e-12).

Uncorrected, the largest differences seen are 9.1e-6 (pressure, 71.8 km), 8.4e-6
(density), 1.2e-5 (temperature, 81.02 km, point 3) and 3.5e-7 (speed of sound, point 1);
corrected, 2.1e-6 (pressure and density, 32 km base: point 2) and 3e-16 (T and sound).
"""
from __future__ import annotations

import numpy as np
import pytest
from ambiance import Atmosphere

from rocketperf.models.us1976 import molecular_weight_ratio, speed_of_sound, us1976

R_ICAO = 287.05287  # [J/(kg K)] ICAO Doc 7488/3, Table A
R_US1976 = 8.31432 / 0.0289644  # [J/(kg K)] R* / M0, US 1976 Table 2
DR = R_ICAO / R_US1976 - 1.0  # -7.04e-7
P0 = 101_325.0  # [Pa] both standards
R0 = 6_356_766.0  # [m] both standards: H = r0 z / (r0 + z)
#: Layer bases [m'] geopotential (US 1976 Table 4; ICAO adds 80 km, the same layer re-based).
BASES_H = np.array([0.0, 11e3, 20e3, 32e3, 47e3, 51e3, 71e3, 80e3])
#: Table 8 of the 1976 standard, M/M0 at 80.0, 80.5, 81.0 and 81.5 km geometric.
TABLE_8_Z, TABLE_8_M = [80_000.0, 80_500.0, 81_000.0, 81_500.0], [1.000000, 0.999996, 0.999989, 0.999971]

ALTITUDES = np.unique(np.concatenate([np.linspace(-5_000.0, 81_000.0, 861),
                                      R0 * BASES_H / (R0 - BASES_H)]))


@pytest.fixture(scope="module")
def both():
    amb = Atmosphere(ALTITUDES)
    ours = np.array([us1976(float(z)) for z in ALTITUDES])
    return amb, ours


def test_temperature(both):
    amb, ours = both
    kinetic = amb.temperature * np.interp(ALTITUDES, TABLE_8_Z, TABLE_8_M, left=1.0)
    np.testing.assert_allclose(ours[:, 0], kinetic, rtol=1e-12, atol=0.0)


def test_pressure(both):
    amb, ours = both
    expected = amb.pressure / (1.0 + DR * np.log(P0 / amb.pressure))
    np.testing.assert_allclose(ours[:, 1], expected, rtol=5e-6, atol=0.0)


def test_density(both):
    amb, ours = both
    expected = amb.density * (1.0 + DR) / (1.0 + DR * np.log(P0 / amb.pressure))
    np.testing.assert_allclose(ours[:, 2], expected, rtol=5e-6, atol=0.0)


def test_speed_of_sound(both):
    """The standard's speed of sound uses T_M (Eq. 50), as us1976.speed_of_sound documents."""
    amb, ours = both
    t_molecular = ours[:, 0] / np.array([molecular_weight_ratio(float(z)) for z in ALTITUDES])
    a = np.array([speed_of_sound(float(t)) for t in t_molecular])
    np.testing.assert_allclose(a, amb.speed_of_sound / np.sqrt(1.0 + DR), rtol=1e-12, atol=0.0)
