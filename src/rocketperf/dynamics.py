"""The right-hand side of the thesis's equations of motion, no side effects.

State ``y = [m, v, gamma, h, x]``: mass [kg], speed [m/s], flight-path angle
[rad], altitude above the launch site [m], downrange along the ground [m].
Equations 3.1-3.4 and 3.7 with the ERRATA corrections; gravity and density at
(site altitude + h).

The run's constants travel in one tuple ``args = (md, P, S, CT, CF, DM, DOFF, DON, LAY)``
of flat arrays built by :mod:`rocketperf.pack`: the mode ``md`` (indices ``M_*``),
``P`` (environment, indices ``P_*``), ``S`` (one row a stage, ``S_*``), the
concatenated thrust curves ``CT``/``CF`` and drag tables ``DM``/``DOFF``/``DON``,
and the thesis atmosphere's layer table ``LAY``.
"""
from __future__ import annotations

import math

import numpy as np

from rocketperf._jit import Args, Array, jit_inline
from rocketperf.models.aero import table_cd
from rocketperf.models.atmosphere import air, speed_of_sound
from rocketperf.models.gravity import gravity
from rocketperf.models.propulsion import segment_thrust

# Environment vector P.
P_RADIUS, P_G0, P_GRAV, P_SITE_ALT, P_ELEV, P_RAIL_H, P_TURN, P_KICK = 0, 1, 2, 3, 4, 5, 6, 7
P_ATM, P_RHO0, P_HSCALE, P_TCONST, P_TMAX, P_UNTIL, P_MINPERI, P_MU = 8, 9, 10, 11, 12, 13, 14, 15
P_VROT_IN, P_VROT_CROSS = 16, 17
P_START, P_V0, P_GAM0, P_H0, P_X0 = 18, 19, 20, 21, 22  # optional start in flight
P_SIZE = 23
# Mode vector md: what the vehicle is doing (owned by the flight driver).
M_PHASE, M_STAGE, M_BURNING, M_TIGN, M_SEG = 0, 1, 2, 3, 4
M_TAIL = 5  # 1 when the body points against the motion (a vertical flight falling back after apogee)
M_SIZE = 6
# Stage table S (curve and drag scales are already applied to CT/CF/DOFF/DON/S_CD).
S_ISP, S_AREA, S_M0, S_MDRY, S_THRUST, S_CV0, S_CVN, S_DR0, S_DRN, S_CD, S_DELAY, S_TBURN = range(12)
S_DRSTEP = 12  # Mach spacing of a uniform drag table (0: not uniform)
S_SIZE = 13
# Phases of flight.
PAD, RAIL, FREE = 0, 1, 2
#: Below this speed [m/s] the flight-path angle is held (its rate is 0/0 at v = 0).
V_HOLD = 1e-9
#: A flight within this of vertical (|cos gamma|) stays vertical: 90 deg is an unstable
#: equilibrium of Eq. 3.2, and round-off would otherwise tip the vehicle over as v -> 0.
VERTICAL = 1e-12


@jit_inline
def thrust(t: float, md: np.ndarray, S: np.ndarray, CT: np.ndarray, CF: np.ndarray) -> float:
    """Thrust [N] at time ``t`` [s] (0 unless burning).

    A step never crosses a thrust-curve breakpoint, so the driver knows the
    curve segment (``md[M_SEG]``) and the lookup is O(1).
    """
    if md[M_BURNING] < 0.5:
        return 0.0
    k = int(md[M_STAGE])
    if S[k, S_CVN] == 0:
        return float(S[k, S_THRUST])
    return segment_thrust(t - md[M_TIGN], CT, CF, int(md[M_SEG]))


@jit_inline
def forces(t: float, y: Array, args: Args) -> tuple[float, float, float, float, float, float]:
    """(thrust [N], drag [N], mach, dynamic pressure [Pa], density [kg/m^3], g [m/s^2])."""
    md, P, S, CT, CF, DM, DOFF, DON, LAY = args
    phase, k, burning = int(md[M_PHASE]), int(md[M_STAGE]), md[M_BURNING] > 0.5
    z = P[P_SITE_ALT] + y[3]
    g = gravity(z, int(P[P_GRAV]), P[P_RADIUS], P[P_G0])
    T = thrust(t, md, S, CT, CF)
    temp, rho = air(z, int(P[P_ATM]), LAY, P[P_RADIUS], P[P_G0], P[P_RHO0], P[P_HSCALE], P[P_TCONST])
    if phase == PAD:
        return T, 0.0, 0.0, 0.0, rho, g
    v = y[1]
    mach = abs(v) / speed_of_sound(temp)
    n = int(S[k, S_DRN])
    if n == 0:
        cd = S[k, S_CD]
    elif burning:
        cd = table_cd(mach, DM, DON, int(S[k, S_DR0]), n, S[k, S_DRSTEP])
    else:
        cd = table_cd(mach, DM, DOFF, int(S[k, S_DR0]), n, S[k, S_DRSTEP])
    q = 0.5 * rho * v * v
    drag = q * S[k, S_AREA] * cd
    if v < 0.0:
        drag = -drag  # drag opposes the motion (ERRATA rates.m)
    return T, drag, mach, q, rho, g


@jit_inline
def rates(t: float, y: Array, dy: Array, args: Args) -> None:
    """Write dy/dt at (t, y) into ``dy``; nothing else is changed."""
    md, P, S = args[0], args[1], args[2]
    phase, k = int(md[M_PHASE]), int(md[M_STAGE])
    T, D, _, _, _, g = forces(t, y, args)
    dy[0] = -T / (S[k, S_ISP] * P[P_G0])  # Eq. 3.7 with Isp's standard g0
    if phase == PAD:
        dy[1] = 0.0
        dy[2] = 0.0
        dy[3] = 0.0
        dy[4] = 0.0
        return
    m, v, gam, h = y[0], y[1], y[2], y[3]
    r_site = P[P_RADIUS] + P[P_SITE_ALT]
    r = r_site + h
    sg, cg = math.sin(gam), math.cos(gam)
    if md[M_TAIL] > 0.5:
        T = -T  # the body points up while it falls back: thrust brakes the fall
    dy[1] = (T - D) / m - g * sg  # Eq. 3.1
    if phase == RAIL or abs(v) < V_HOLD or abs(cg) < VERTICAL:
        dy[2] = 0.0
    else:
        dy[2] = -(g - v * v / r) * cg / v  # Eq. 3.2
    dy[3] = v * sg  # Eq. 3.3
    dy[4] = r_site / r * v * cg  # Eq. 3.4 (ERRATA): along the ground at the site's radius
