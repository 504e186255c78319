"""DOP853 against SciPy: the coefficients bit for bit, and a flight against ``solve_ivp``.

The coefficients of :mod:`rocketperf.integrate.dop853_coefficients` are SciPy's
(``scipy/integrate/_ivp/dop853_coefficients.py``, BSD-3-Clause); they are compared with
the public class attributes of ``scipy.integrate.DOP853`` (``A``, ``B``, ``C``, ``E3``,
``E5``, ``C_EXTRA``).  The flight test integrates the same five equations (docs/model.md)
twice: once with the compiled core (``simulate``), once with SciPy's own DOP853 on a
right-hand side written here in plain Python, with gravity and density from the same
model functions.  Nothing below compares with a number printed by the code under test.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import DOP853 as SCIPY_DOP853
from scipy.integrate import RK45 as SCIPY_RK45
from scipy.integrate import solve_ivp

from rocketperf import ConstantCD, ConstantThrust, InFlight, Launch, Planet, Settings, Site, Stage, Vehicle
from rocketperf.integrate import dop853_coefficients as coef
from rocketperf.integrate.tableaux import DOP853, RK45
from rocketperf.models.atmosphere import ATMOSPHERES, air
from rocketperf.models.gravity import GRAVITY_MODELS, gravity
from rocketperf.simulation import simulate

# ----------------------------------------------------------------------------- coefficients


def test_coefficient_module_equals_scipy():
    """The copied numbers are SciPy's, exactly (no rounding, no transcription slip)."""
    n = SCIPY_DOP853.n_stages
    assert coef.N_STAGES == n == 12
    np.testing.assert_array_equal(coef.A[:n, :n], SCIPY_DOP853.A)
    np.testing.assert_array_equal(coef.A[n, :n], SCIPY_DOP853.B)  # the FSAL row holds the weights
    assert not coef.A[n, n:].any() and not coef.A[:n, n:].any()
    np.testing.assert_array_equal(coef.B, SCIPY_DOP853.B)
    np.testing.assert_array_equal(coef.C[:n], SCIPY_DOP853.C)
    assert coef.C[n] == 1.0  # FSAL node
    np.testing.assert_array_equal(coef.C[n + 1:], SCIPY_DOP853.C_EXTRA)
    np.testing.assert_array_equal(coef.E3, SCIPY_DOP853.E3)
    np.testing.assert_array_equal(coef.E5, SCIPY_DOP853.E5)


def test_dop853_tableau_equals_scipy():
    """What the stepper uses: the 12-stage tableau, the E5 and E3 estimators, the orders."""
    np.testing.assert_array_equal(DOP853.A, SCIPY_DOP853.A)
    np.testing.assert_array_equal(DOP853.b, SCIPY_DOP853.B)
    np.testing.assert_array_equal(DOP853.c, SCIPY_DOP853.C)
    np.testing.assert_array_equal(DOP853.e, SCIPY_DOP853.E5)
    np.testing.assert_array_equal(DOP853.e3, SCIPY_DOP853.E3)
    assert (DOP853.order, DOP853.error_order) == (SCIPY_DOP853.order, SCIPY_DOP853.error_estimator_order)


def test_rk45_tableau_equals_scipy():
    """tableaux.py says its Dormand-Prince 5(4) pair is SciPy's RK45: so it is, exactly."""
    np.testing.assert_array_equal(RK45.A[:, :-1], SCIPY_RK45.A)  # SciPy leaves off A's zero last column
    assert not RK45.A[:, -1].any()
    np.testing.assert_array_equal(RK45.b, SCIPY_RK45.B)
    np.testing.assert_array_equal(RK45.c, SCIPY_RK45.C)
    np.testing.assert_array_equal(RK45.e, SCIPY_RK45.E)
    assert (RK45.order, RK45.error_order) == (SCIPY_RK45.order, SCIPY_RK45.error_estimator_order)


# ----------------------------------------------------------------------------- a flight

THRUST, ISP, STRUCTURE, PROPELLANT, PAYLOAD, CD = 20_000.0, 230.0, 100.0, 200.0, 50.0, 0.4
AREA = math.pi * 0.3 ** 2 / 4  # [m^2] 0.3 m diameter
PLANET = Planet()  # inverse-square gravity, R = 6378.1 km, g0 = 9.80665 m/s^2
#: Released at 5 km above a site at 1400 m, climbing at 60 deg: the burn (22.6 s) takes it to
#: about 20.7 km, through the US 1976 tropopause at 11 km (a kink in T and rho'); no apogee.
START = InFlight(speed=250.0, flight_path_angle=60.0, altitude=5_000.0, downrange=1_000.0)
TOL = 1e-12  # rtol = atol of both integrators
#: Both solutions carry a global error of order 1e-11 relative at TOL = 1e-12 (measured: at most
#: 1.9e-11 with US 1976, whose kinks at 11 km cost both solvers rejected steps; 2e-15 with the
#: smooth exponential atmosphere); 1e-9 leaves a factor 50 for other platforms and libms.
AGREE = 1e-9


def _vehicle() -> Vehicle:
    return Vehicle(name="crosscheck", stages=(Stage(
        isp=ISP, area=AREA, structure_mass=STRUCTURE, propellant_mass=PROPELLANT, payload_mass=PAYLOAD,
        propulsion=ConstantThrust(thrust=THRUST), aero=ConstantCD(cd=CD)),))


def _scipy_flight(site: Site, t_end: float):
    """docs/model.md's equations (3.1)-(3.4), (3.7) for a burning stage in free flight."""
    R, g0 = PLANET.radius, PLANET.g0
    grav, atm, layers = GRAVITY_MODELS[PLANET.gravity], ATMOSPHERES[site.atmosphere], np.zeros((1, 4))
    r_site = R + site.altitude
    mdot = THRUST / (ISP * g0)

    def rhs(t, y):
        m, v, gam, h, _x = y
        z = site.altitude + h
        g = gravity(z, grav, R, g0)
        _T, rho = air(z, atm, layers, R, g0, site.sea_level_density, site.scale_height, site.temperature)
        drag = 0.5 * rho * v * v * AREA * CD
        r = r_site + h
        return [-mdot,
                (THRUST - drag) / m - g * math.sin(gam),
                -(g - v * v / r) * math.cos(gam) / v,
                v * math.sin(gam),
                r_site / r * v * math.cos(gam)]

    y0 = [STRUCTURE + PROPELLANT + PAYLOAD, START.speed, math.radians(START.flight_path_angle),
          START.altitude, START.downrange]
    sol = solve_ivp(rhs, (0.0, t_end), y0, method="DOP853", rtol=TOL, atol=TOL, dense_output=True)
    assert sol.status == 0, sol.message
    return sol


@pytest.mark.parametrize("atmosphere", ["us1976", "exponential"])
def test_flight_matches_scipy_solve_ivp(atmosphere):
    site = Site(altitude=1_400.0, atmosphere=atmosphere)
    f = simulate(_vehicle(), site, Launch(), PLANET,
                 Settings(method="dop853", rtol=TOL, atol=TOL, until="burnout"), START)
    t_burn = PROPELLANT / (THRUST / (ISP * PLANET.g0))  # Eq. 3.7 with constant thrust
    assert [e.kind for e in f.events] == ["ignition", "burnout"]  # nothing else in the window
    bo = f.find("burnout")[0]
    assert bo.time == pytest.approx(t_burn, rel=1e-14)

    sol = _scipy_flight(site, t_burn)
    ours = np.array([bo.mass, bo.speed, bo.flight_path_angle, bo.altitude, bo.downrange])
    np.testing.assert_allclose(ours, sol.y[:, -1], rtol=AGREE, atol=0.0)

    # every recorded point of the run, against SciPy's dense output there (each state
    # relative to its largest size in the window: the downrange starts near zero)
    ref = sol.sol(f.time)
    scale = np.abs(ref).max(axis=1)
    err = np.abs(f.states.T - ref).max(axis=1) / scale
    assert len(f.time) > 10 and np.all(err < AGREE), err
