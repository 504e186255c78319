"""U.S. Standard Atmosphere 1976 below 86 km against the standard's own tables.

Reference data (nothing here was printed by the code under test)
-----------------------------------------------------------------
``TABLE_I``: *U.S. Standard Atmosphere, 1976*, NOAA-S/T 76-1562, Part 4,
Table I, "Temperature, pressure, and density for geopotential and geometric
altitudes in metric units", geometric-altitude pages 51-68 (page per row).
Kept as printed: T [K], P [mb] (1 mb = 100 Pa exactly), rho [kg/m^3].
The figures were taken from public transcriptions of Table I, which agree
digit for digit wherever they overlap:

* danielmatz/COESA.jl, ``test/runtests.jl``: -5, 0, 5, 15, 25, 40, 50, 60,
  75, 85 and 86 km (it also gives 340.29, 320.55, 295.07 and 274.10 m/s for
  the speed of sound at 0, 5, 15 and 86 km);
* two further public transcriptions that note the document page of every
  row (a TypeScript test, every 5 km from -5 to 85 km plus 86 km, and a Python
  golden-file generator, which adds 1, 2, 11, 32, 36 and 47.4 km);
* 1 and 2 km also in a README that quotes Table I p. 53 (898.76 mb, 795.01 mb).
  At 11 km one source prints 2.2700e4 Pa where the others print 2.2699e2 mb;
  the latter is used, and both lie within the tolerance.

``TABLE_8``: Table 8 of the standard, M/M0 at 80.0, 80.5, ..., 86.0 km
geometric, as transcribed identically by two public codes (a MATLAB
``MolecularWeightRatios.m`` and a Rust calculator); COESA.jl's test uses the
85 km entry, 0.999694.

Tolerances: the table prints 5 significant figures for pressure and density
(4 for density at 86 km), and its pressures are cut, not rounded, in the last
digit (1.2111e2 mb at 15 km for 121.118 mb), so 1e-4 relative is the right
test for p and rho.  Temperatures are printed to 0.001 K (0.01 K at 86 km) and
must agree within half a unit of that digit (< 1e-5 relative).

Between 80 and 86 km the printed T column holds the molecular-scale temperature
T_M (188.893 K at 85 km), while at 86 km it holds the kinetic one (186.87 K).
``us1976`` returns the kinetic T = T_M M/M0 throughout, so the 85 km row is
compared as T_M = T / (M/M0).
"""
from __future__ import annotations

import math

import numba
import pytest

from rocketperf.models.us1976 import H_BASE, R0, molecular_weight_ratio, speed_of_sound, us1976

# (geometric altitude [m], T [K], P [mb], rho [kg/m^3], page of NOAA-S/T 76-1562)
TABLE_I = [
    (-5_000, "320.676", "1.7776e3", "1.9311e0", 51),
    (0, "288.150", "1.01325e3", "1.2250e0", 53),
    (1_000, "281.651", "8.9876e2", "1.1117e0", 53),
    (2_000, "275.154", "7.9501e2", "1.0066e0", 53),
    (5_000, "255.676", "5.4048e2", "7.3643e-1", 55),
    (10_000, "223.252", "2.6499e2", "4.1351e-1", 57),
    (11_000, "216.774", "2.2699e2", "3.6480e-1", 59),
    (15_000, "216.650", "1.2111e2", "1.9476e-1", 59),
    (20_000, "216.650", "5.5293e1", "8.8910e-2", 61),
    (25_000, "221.552", "2.5492e1", "4.0084e-2", 61),
    (30_000, "226.509", "1.1970e1", "1.8410e-2", 63),
    (32_000, "228.490", "8.8906e0", "1.3555e-2", 63),
    (36_000, "239.282", "4.9852e0", "7.2579e-3", 63),
    (40_000, "250.350", "2.8714e0", "3.9957e-3", 65),
    (45_000, "264.164", "1.4910e0", "1.9663e-3", 65),
    (47_400, "270.650", "1.1022e0", "1.4187e-3", 65),
    (50_000, "270.650", "7.9779e-1", "1.0269e-3", 65),
    (55_000, "260.771", "4.2525e-1", "5.6810e-4", 65),
    (60_000, "247.021", "2.1958e-1", "3.0968e-4", 67),
    (65_000, "233.292", "1.0929e-1", "1.6321e-4", 67),
    (70_000, "219.585", "5.2209e-2", "8.2829e-5", 67),
    (75_000, "208.399", "2.3881e-2", "3.9921e-5", 67),
    (80_000, "198.639", "1.0524e-2", "1.8458e-5", 67),
    (85_000, "188.893", "4.4568e-3", "8.2196e-6", 67),  # T column is T_M here
    (86_000, "186.87", "3.7338e-3", "6.958e-6", 68),
]

# Table 8: M/M0 at geometric altitudes 80.0, 80.5, ..., 86.0 km.
TABLE_8 = [1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
           0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579]

REL_P_RHO = 1e-4


def _half_unit(printed: str) -> float:
    """Half a unit in the last printed digit of a fixed-point figure such as '216.650'."""
    return 0.5 * 10.0 ** -len(printed.split(".")[1])


@pytest.mark.parametrize("z, t_s, p_mb_s, rho_s, page", TABLE_I, ids=[f"{r[0]}m" for r in TABLE_I])
def test_matches_table_i(z, t_s, p_mb_s, rho_s, page):
    T, p, rho = us1976(float(z))
    T_printed = T / molecular_weight_ratio(float(z)) if z == 85_000 else T
    assert abs(T_printed - float(t_s)) <= _half_unit(t_s), f"T at {z} m (p. {page})"
    assert p == pytest.approx(float(p_mb_s) * 100.0, rel=REL_P_RHO), f"P at {z} m (p. {page})"
    assert rho == pytest.approx(float(rho_s), rel=REL_P_RHO), f"rho at {z} m (p. {page})"


def test_table_spans_0_to_86_km_and_all_layers():
    zs = [row[0] for row in TABLE_I]
    assert len(zs) >= 12 and min(zs) <= 0 and max(zs) == 86_000
    layers = {max(0, int(sum(R0 * z / (R0 + z) >= hb for hb in H_BASE)) - 1) for z in zs}
    assert layers == set(range(7))


def test_sea_level():
    T, p, rho = us1976(0.0)
    assert T == 288.15
    assert p == 101_325.0
    assert abs(rho - 1.2250) < 0.5e-4


def test_kinetic_temperature_uses_table_8():
    for k, ratio in enumerate(TABLE_8):
        z = 80_000.0 + 500.0 * k
        assert molecular_weight_ratio(z) == pytest.approx(ratio, abs=1e-12)
    # 85 km: Table I's T_M, 188.893 K, times Table 8's 0.999694.
    assert us1976(85_000.0)[0] == pytest.approx(188.893 * 0.999694, rel=1e-5)
    assert molecular_weight_ratio(79_999.0) == 1.0
    assert molecular_weight_ratio(1e6) == TABLE_8[-1]


def _boundaries() -> list[float]:
    """Geometric altitudes [m] of the layer bases, of the Table 8 nodes and of 86 km."""
    zs = [R0 * hb / (R0 - hb) for hb in H_BASE[1:]]
    return zs + [80_000.0 + 500.0 * k for k in range(13)]


@pytest.mark.parametrize("zb", _boundaries(), ids=lambda z: f"{z:.3f}m")
def test_continuous_at_boundaries(zb):
    dz = 1e-6  # [m]; the profile itself moves by < 3e-10 relative over 2 dz
    below, above = us1976(zb - dz), us1976(zb + dz)
    if zb == 86_000.0:  # above the top only the (held) temperature remains
        assert above[0] == pytest.approx(below[0], rel=1e-9)
        return
    for left, right in zip(below, above, strict=False):
        assert right == pytest.approx(left, rel=1e-9)


def test_zero_pressure_and_density_above_86_km():
    T86 = us1976(86_000.0)[0]
    for z in (86_000.001, 86_500.0, 100_000.0, 1e6, 1e9, math.inf):
        T, p, rho = us1976(z)
        assert (T, p, rho) == (T86, 0.0, 0.0)
    assert us1976(86_000.0)[2] > 0.0
    assert speed_of_sound(T86) > 0.0


def test_clamped_below_minus_5_km():
    assert us1976(-6_000.0) == us1976(-5_000.0)
    assert us1976(-1e7) == us1976(-5_000.0)


def test_nan_propagates():
    assert all(math.isnan(v) for v in us1976(math.nan))


@pytest.mark.parametrize("z, a_table", [(0.0, 340.29), (5_000.0, 320.55), (15_000.0, 295.07),
                                        (86_000.0, 274.10)])
def test_speed_of_sound(z, a_table):
    # COESA.jl's transcription of the standard's speed of sound (Eq. 50, with T_M).
    T = us1976(z)[0] / molecular_weight_ratio(z)
    assert abs(speed_of_sound(T) - a_table) <= 0.005


@numba.njit
def _from_njit(z: float) -> tuple[float, float, float, float]:
    T, p, rho = us1976(z)
    return T, p, rho, speed_of_sound(T)


def test_callable_from_njit():
    T, p, rho, a = _from_njit(11_000.0)
    assert (T, p, rho) == us1976(11_000.0)
    assert a == speed_of_sound(T)
    assert us1976(1000) == us1976(1000.0)  # an integer altitude compiles too
