"""Phases and events of a flight, compiled: pad, rail, turn, burnout, staging,
apogee, impact, orbit, max time.

:func:`fly` integrates the equations of :mod:`rocketperf.dynamics` with any
tableau.  Known discontinuities (thrust-curve breakpoints, burnout,
separation, ignition, max time) are stepped onto exactly; state events
(liftoff, rail exit, turn, apogee, impact) are located by re-stepping from the
start of the step with the same method (Illinois root finding on the step
size), so an event's state carries the method's own accuracy.
"""
from __future__ import annotations

import math

import numpy as np

from rocketperf._jit import Args, Array, jit
from rocketperf._signals import CHECK_EVERY, call_int, call_void
from rocketperf.dynamics import (
    FREE,
    M_BURNING,
    M_PHASE,
    M_SEG,
    M_SIZE,
    M_STAGE,
    M_TAIL,
    M_TIGN,
    P_ELEV,
    P_G0,
    P_GAM0,
    P_GRAV,
    P_H0,
    P_KICK,
    P_MINPERI,
    P_MU,
    P_RADIUS,
    P_RAIL_H,
    P_SITE_ALT,
    P_START,
    P_TMAX,
    P_TURN,
    P_UNTIL,
    P_V0,
    P_VROT_CROSS,
    P_VROT_IN,
    P_X0,
    PAD,
    RAIL,
    S_CV0,
    S_CVN,
    S_DELAY,
    S_M0,
    S_TBURN,
    VERTICAL,
    forces,
    rates,
    thrust,
)
from rocketperf.integrate.stepper import error_norm, rk_step, step_factor
from rocketperf.models.gravity import gravity
from rocketperf.models.orbit import ECC, R_PERIGEE, elements
from rocketperf.settings import Until

# Event kinds (row column 0 of the event table); names in EVENT_NAMES.
LIFTOFF, RAIL_EXIT, TURN, BURNOUT, SEPARATION, IGNITION, APOGEE, IMPACT, MAX_TIME, ORBIT = range(10)
EVENT_NAMES = ("liftoff", "rail_exit", "turn", "burnout", "separation", "ignition", "apogee",
               "impact", "max_time", "orbit")
# --until codes (rocketperf.settings.Until).
UNTIL_APOGEE, UNTIL_BURNOUT, UNTIL_ORBIT = int(Until.APOGEE), int(Until.BURNOUT), int(Until.ORBIT)
# Status codes.
OK, NO_LIFTOFF, STEP_LIMIT, STEP_UNDERFLOW, INTERRUPTED, DIVERGED = 0, 1, 2, 3, 4, 5
# Columns of the auxiliary record.
AUX_NAMES = ("mach", "dynamic_pressure", "thrust", "drag", "acceleration", "density")
#: Event times are located to this many seconds.
T_TOL = 1e-10
# Scheduled (known-in-advance) discontinuities.
_NONE, _BREAK, _BURNOUT, _IGNITE, _TMAX = 0, 1, 2, 3, 4


@jit
def _event_value(ev: int, t: float, y: Array, args: Args) -> float:
    """Event function, signed so the event happens where it goes from <= 0 to > 0."""
    md, P, S, CT, CF = args[0], args[1], args[2], args[3], args[4]
    if ev == LIFTOFF:
        T = thrust(t, md, S, CT, CF)
        g = gravity(P[P_SITE_ALT], int(P[P_GRAV]), P[P_RADIUS], P[P_G0])
        return float(T - y[0] * g * math.sin(P[P_ELEV]))
    if ev == RAIL_EXIT:
        return float(y[3] - P[P_RAIL_H])
    if ev == TURN:
        return float(y[3] - P[P_TURN])
    if ev == APOGEE:
        return float(-y[1] * math.sin(y[2]))
    return float(-y[3])  # IMPACT


@jit
def _active(ev: int, phase: int, rail_done: bool, turn_done: bool, apogee_done: bool,
            in_orbit: bool) -> bool:
    if phase == PAD:
        return ev == LIFTOFF
    if ev == RAIL_EXIT:
        return phase == RAIL and not rail_done
    if ev == TURN:
        return phase == RAIL and rail_done and not turn_done
    if ev == APOGEE:
        return not apogee_done and not in_orbit
    return ev == IMPACT


@jit
def _locate(ev: int, g_lo: float, g_hi: float, h: float, t: float, y: Array, args: Args, A: Array, b: Array,
            c: Array, K: Array, K0: Array, tmp: Array, y_out: Array) -> float:
    """Step size in (0, h] just past the root of event ``ev`` (Illinois method)."""
    lo, hi = 0.0, h
    side = 0
    for _ in range(200):
        if hi - lo <= T_TOL:
            break
        tau = (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
        if not (lo < tau < hi):
            tau = 0.5 * (lo + hi)
        K[0, :] = K0
        rk_step(args, t, y, tau, A, b, c, K, tmp, y_out)
        g = _event_value(ev, t + tau, y_out, args)
        if g > 0.0:
            hi, g_hi = tau, g
            if side == 1:
                g_lo *= 0.5
            side = 1
        else:
            lo, g_lo = tau, g
            if side == -1:
                g_hi *= 0.5
            side = -1
    return hi


# Flight status vector fs (owned by :func:`fly`, changed by the handlers below).
F_RAIL, F_TURN, F_APOGEE, F_ORBIT, F_BP, F_TBO, F_TIGN_NEXT, F_STOP, F_STATUS, F_NEV = range(10)
F_STRIDE, F_SKIP = 10, 11  # the record keeps every F_STRIDE-th point (doubled when it is full)
F_SIZE = 12


@jit
def _record_event(E: Array, fs: Array, kind: int, stage: int, t: float, y: Array) -> None:
    n = int(fs[F_NEV])
    if n < E.shape[0]:
        E[n, 0] = kind
        E[n, 1] = stage
        E[n, 2] = t
        E[n, 3:8] = y
    fs[F_NEV] = n + 1


@jit
def _begin_turn(t: float, y: Array, fs: Array, E: Array, md: Array, P: Array) -> None:
    fs[F_TURN] = 1.0
    md[M_PHASE] = FREE
    y[2] -= P[P_KICK]
    _record_event(E, fs, TURN, 0, t, y)


@jit
def _zero_length_phases(t: float, y: Array, fs: Array, E: Array, args: Args) -> None:
    """Liftoff, rail exit and turn that are due at once (e.g. no rail, turn altitude 0)."""
    md, P = args[0], args[1]
    if md[M_PHASE] == PAD and _event_value(LIFTOFF, t, y, args) > 0.0:
        md[M_PHASE] = RAIL
        _record_event(E, fs, LIFTOFF, 0, t, y)
    if md[M_PHASE] == RAIL and fs[F_RAIL] == 0.0 and y[3] >= P[P_RAIL_H]:
        fs[F_RAIL] = 1.0
        _record_event(E, fs, RAIL_EXIT, 0, t, y)
    if md[M_PHASE] == RAIL and fs[F_RAIL] == 1.0 and fs[F_TURN] == 0.0 and y[3] >= P[P_TURN]:
        _begin_turn(t, y, fs, E, md, P)


@jit
def _diverged(y: Array, v_max: float) -> bool:
    """A state no flight can reach: speed beyond ``v_max``, no mass, or a number that is not
    finite (NaN fails every comparison)."""
    return not (abs(y[1]) <= v_max and y[0] > 0.0 and math.isfinite(y[2] + y[3] + y[4]))


@jit
def _upright(y: Array, md: Array) -> bool:
    """A vertical flight whose speed went through zero from below (a stage that fired while it
    fell back braked it and climbs again) is written with a positive speed again: the angle
    flips (-90 -> +90 deg) and so does which way the body points.  True when it flipped."""
    if y[1] >= 0.0 or md[M_PHASE] != FREE or abs(math.cos(y[2])) >= VERTICAL:
        return False
    y[1] = -y[1]
    y[2] = -y[2]
    md[M_TAIL] = 1.0 - md[M_TAIL]
    return True


@jit
def _release_at_rest(t: float, y: Array, fs: Array, E: Array, md: Array, args: Args) -> None:
    """An apogee off the rail while the angle is still held (the turn altitude is above it): the
    vehicle is at rest, so it moves off along its acceleration (thrust along the held direction,
    gravity down; straight down without thrust), and the free flight begins there."""
    T, _, _, _, _, g = forces(t, y, args)
    a_up = T / y[0] * math.sin(y[2]) - g
    a_along = T / y[0] * math.cos(y[2])
    y[1] = 0.0
    y[2] = math.atan2(a_up, a_along)
    fs[F_TURN] = 1.0
    md[M_PHASE] = FREE
    _record_event(E, fs, TURN, 0, t, y)


@jit
def _on_state_event(ev: int, t: float, y: Array, fs: Array, E: Array, md: Array, args: Args) -> None:
    """Apply state event ``ev`` found at (t, y)."""
    P = args[1]
    if ev == LIFTOFF:
        md[M_PHASE] = RAIL
        _record_event(E, fs, LIFTOFF, 0, t, y)
    elif ev == RAIL_EXIT:
        fs[F_RAIL] = 1.0
        _record_event(E, fs, RAIL_EXIT, 0, t, y)
    elif ev == TURN:
        _begin_turn(t, y, fs, E, md, P)
    elif ev == APOGEE:
        fs[F_APOGEE] = 1.0
        _record_event(E, fs, APOGEE, 0, t, y)
        if md[M_PHASE] == RAIL and fs[F_RAIL] > 0.5 and abs(math.cos(y[2])) >= VERTICAL:
            _release_at_rest(t, y, fs, E, md, args)
        elif math.sin(y[2]) > 0.5:  # a vertical flight: the speed went through zero
            y[1] = abs(y[1])
            y[2] = -y[2]
            md[M_PHASE] = FREE
            md[M_TAIL] = 1.0 - md[M_TAIL]  # it falls back tail first
        if int(P[P_UNTIL]) == UNTIL_APOGEE:
            fs[F_STOP] = 1.0
    else:
        _record_event(E, fs, IMPACT, 0, t, y)
        fs[F_STOP] = 1.0


@jit
def _ignite(t: float, y: Array, fs: Array, E: Array, md: Array, S: Array) -> None:
    k = int(md[M_STAGE])
    md[M_BURNING], md[M_TIGN], md[M_SEG] = 1.0, t, S[k, S_CV0]
    fs[F_TBO] = t + S[k, S_TBURN]
    fs[F_TIGN_NEXT] = math.inf
    fs[F_BP] = 1.0
    fs[F_APOGEE] = 0.0  # thrust again: a later apogee is a new one
    _record_event(E, fs, IGNITION, k + 1, t, y)


@jit
def _final_cutoff(t: float, y: Array, fs: Array, E: Array, k: int, P: Array) -> None:
    """Orbit check at the last stage's burnout; stop for --until burnout/orbit."""
    r = P[P_RADIUS] + P[P_SITE_ALT] + y[3]
    el = elements(r, y[1], y[2], P[P_MU], P[P_VROT_IN] * r, P[P_VROT_CROSS] * r)
    until = int(P[P_UNTIL])
    if el[ECC] < 1.0 and el[R_PERIGEE] - P[P_RADIUS] > P[P_MINPERI]:
        fs[F_ORBIT] = 1.0
        _record_event(E, fs, ORBIT, k + 1, t, y)
        if until == UNTIL_ORBIT:
            fs[F_STOP] = 1.0
    if until == UNTIL_BURNOUT:
        fs[F_STOP] = 1.0


@jit
def _on_scheduled(kind: int, t: float, y: Array, fs: Array, E: Array, md: Array, P: Array,
                  S: Array) -> bool:
    """Apply the known discontinuity ``kind`` due at t; True when the mode changed."""
    k = int(md[M_STAGE])
    if kind == _BREAK:
        fs[F_BP] += 1.0
        md[M_SEG] += 1.0
        return False
    if kind == _BURNOUT:
        md[M_BURNING] = 0.0
        fs[F_APOGEE] = 0.0  # an apogee while burning is not the last one
        _record_event(E, fs, BURNOUT, k + 1, t, y)
        if md[M_PHASE] == PAD:
            fs[F_STATUS], fs[F_STOP] = NO_LIFTOFF, 1.0
        elif k + 1 < S.shape[0]:
            y[0] = S[k + 1, S_M0]  # drop stage k: structure and unburnt propellant
            md[M_STAGE] = k + 1
            _record_event(E, fs, SEPARATION, k + 1, t, y)
            fs[F_TIGN_NEXT] = t + S[k + 1, S_DELAY]
            if S[k + 1, S_DELAY] <= 0.0:
                _ignite(t, y, fs, E, md, S)
        else:
            _final_cutoff(t, y, fs, E, k, P)
    elif kind == _IGNITE:
        _ignite(t, y, fs, E, md, S)
    else:
        _record_event(E, fs, MAX_TIME, 0, t, y)
        fs[F_STOP] = 1.0
    return True


@jit
def _next_scheduled(md: Array, fs: Array, S: Array, CT: Array, t_max: float) -> tuple[float, int]:
    """(time, kind) of the next known discontinuity."""
    best, kind = t_max, _TMAX
    bp, t_bo, t_ign_next = int(fs[F_BP]), fs[F_TBO], fs[F_TIGN_NEXT]
    if md[M_BURNING] > 0.5:
        k = int(md[M_STAGE])
        n = int(S[k, S_CVN])
        if n > 0 and bp < n:
            tb = md[M_TIGN] + CT[int(S[k, S_CV0]) + bp]
            if tb < t_bo and tb < best:
                best, kind = tb, _BREAK
        if t_bo <= best:
            best, kind = t_bo, _BURNOUT
    elif t_ign_next <= best:
        best, kind = t_ign_next, _IGNITE
    return best, kind


@jit
def _aux(t: float, y: Array, f: Array, args: Args, out: Array) -> None:
    T, D, mach, q, rho, _ = forces(t, y, args)
    out[0] = mach
    out[1] = q
    out[2] = T
    out[3] = D
    out[4] = f[1]
    out[5] = rho


@jit
def _track(t: float, y: Array, f: Array, args: Args, aux: Array, stats: Array, record: int, RT: Array,
           RY: Array, RX: Array, RK: Array, nrec: int, fs: Array) -> tuple[Array, Array, Array, Array, int]:
    """Update the maxima with the point (t, y) and append it to the record.

    The record holds at most ``record`` points (0: none): when it is full, every other point is
    dropped and from then on only every other point is kept, so its memory stays flat however
    long the run; the maxima and the events see every point.
    """
    _aux(t, y, f, args, aux)
    if y[1] > stats[1]:
        stats[0], stats[1] = t, y[1]
    if aux[0] > stats[3] and aux[5] > 0.0:  # Mach only where there is air
        stats[2], stats[3] = t, aux[0]
    if aux[1] > stats[5]:
        stats[4], stats[5] = t, aux[1]
    if abs(aux[4]) > abs(stats[7]):
        stats[6], stats[7] = t, aux[4]
    if record == 0:
        return RT, RY, RX, RK, nrec
    fs[F_SKIP] += 1.0
    if fs[F_SKIP] < fs[F_STRIDE]:
        return RT, RY, RX, RK, nrec
    fs[F_SKIP] = 0.0
    if nrec >= record:
        half = (nrec + 1) // 2
        for i in range(half):
            RT[i], RY[i], RX[i], RK[i] = RT[2 * i], RY[2 * i], RX[2 * i], RK[2 * i]
        nrec = half
        fs[F_STRIDE] *= 2.0
    RT = _grow(RT, nrec)
    RY = _grow(RY, nrec)
    RX = _grow(RX, nrec)
    RK = _grow(RK, nrec)
    RT[nrec] = t
    RY[nrec] = y
    RX[nrec] = aux
    RK[nrec] = args[0][M_STAGE]
    return RT, RY, RX, RK, nrec + 1


@jit
def _grow(a: Array, n: int) -> Array:
    if n < a.shape[0]:
        return a
    b = np.empty((2 * a.shape[0], *a.shape[1:]))
    b[: a.shape[0]] = a
    return b


@jit
def _first_event(t: float, y: Array, hs: float, y_new: Array, fs: Array, args: Args, A: Array, b: Array,
                 c: Array, K: Array, K0: Array, tmp: Array, y_ev: Array) -> tuple[int, float]:
    """(event, step to it) of the earliest state event inside the step, or (-1, inf)."""
    phase = int(args[0][M_PHASE])
    first_ev, first_tau = -1, math.inf
    for ev in (LIFTOFF, RAIL_EXIT, TURN, APOGEE, IMPACT):
        if not _active(ev, phase, fs[F_RAIL] > 0.5, fs[F_TURN] > 0.5, fs[F_APOGEE] > 0.5, fs[F_ORBIT] > 0.5):
            continue
        g_lo = _event_value(ev, t, y, args)
        g_hi = _event_value(ev, t + hs, y_new, args)
        if g_lo <= 0.0 < g_hi:
            tau = _locate(ev, g_lo, g_hi, hs, t, y, args, A, b, c, K, K0, tmp, y_ev)
            if tau < first_tau:
                first_ev, first_tau = ev, tau
    if first_ev == APOGEE and phase == RAIL:
        # A climb that crossed the rail's end or the turn altitude and came back below it within
        # one step shows no change of sign at the step's ends: look at the apogee itself.
        K[0, :] = K0
        rk_step(args, t, y, first_tau, A, b, c, K, tmp, y_ev)
        for ev in (RAIL_EXIT, TURN):
            if not _active(ev, phase, fs[F_RAIL] > 0.5, fs[F_TURN] > 0.5, False, False):
                continue
            g_lo = _event_value(ev, t, y, args)
            g_hi = _event_value(ev, t + first_tau, y_ev, args)
            if g_lo <= 0.0 < g_hi:
                return ev, _locate(ev, g_lo, g_hi, first_tau, t, y, args, A, b, c, K, K0, tmp, y_ev)
    return first_ev, first_tau


@jit
def _accepted_step(t: float, y: Array, h: float, t_s: float, args: Args, A: Array, b: Array, c: Array,
                   e: Array, e3: Array, adaptive: bool, error_order: int, rtol: float, atol: float,
                   K: Array, K0: Array, tmp: Array, y_new: Array,
                   counts: Array) -> tuple[float, bool, float, bool]:
    """Take one step towards ``t_s`` (adaptive: retried until its error is small).

    Returns ``(hs, hit, h_next, ok)``: the step taken, whether it reached ``t_s``,
    the next trial step, and False when the step size underflowed.
    """
    s = b.shape[0]
    rejected = False
    while True:
        hs = min(h, t_s - t)
        hit = hs >= t_s - t
        K[0, :] = K0
        rk_step(args, t, y, hs, A, b, c, K, tmp, y_new)
        counts[0] += s
        if not adaptive:
            return hs, hit, h, True
        err = error_norm(K, hs, e, e3, y, y_new, rtol, atol)
        if err <= 1.0:
            grown = hs * step_factor(err, error_order, rejected)
            return hs, hit, max(h, grown) if hit else grown, True
        h = hs * step_factor(err, error_order, True)
        rejected = True
        counts[2] += 1
        if h < 1e-12 * max(1.0, t):
            return hs, hit, h, False


@jit
def fly(A: Array, b: Array, c: Array, e: Array, e3: Array, adaptive: bool, error_order: int, h0: float,
        h_max: float, rtol: float, atol: float, orbit_rtol: float, orbit_atol: float, max_steps: int,
        record: int, P: Array, S: Array, CT: Array, CF: Array, DM: Array, DOFF: Array, DON: Array,
        LAY: Array, v_max: float, check_signals: int,
        clear_error: int) -> tuple[Array, Array, Array, Array, Array, Array, Array, int]:
    """Fly one trajectory.

    Returns ``(T, Y, X, K, E, stats, counts, status)``: record times, states,
    auxiliaries (:data:`AUX_NAMES`), stage index of each record (0 = bottom),
    the event table (kind, stage (1-based, 0 = none), t, m, v, gamma, h, x),
    maxima ``[t, value] x (speed, mach, q, acceleration)``, the final state and time,
    counts ``(rhs evaluations, steps, rejected)`` and a status code.

    ``record`` is the most points the record keeps (0: none, events and maxima only);
    ``v_max`` [m/s] a speed no flight of this vehicle can reach (beyond it the integration has
    diverged: status DIVERGED); ``check_signals`` and ``clear_error`` the addresses of CPython's
    ``PyErr_CheckSignals`` and ``PyErr_Clear`` (0: no check; :mod:`rocketperf._signals`).
    """
    s = b.shape[0]
    md = np.zeros(M_SIZE)
    fs = np.zeros(F_SIZE)
    args = (md, P, S, CT, CF, DM, DOFF, DON, LAY)
    K = np.zeros((s + 1, 5))
    K0, tmp, y_new, y_ev, aux = np.zeros(5), np.zeros(5), np.zeros(5), np.zeros(5), np.zeros(6)
    E = np.zeros((64, 8))
    cap = min(1024, record) if record else 1
    fs[F_STRIDE] = 1.0
    RT, RY, RX, RK = np.zeros(cap), np.zeros((cap, 5)), np.zeros((cap, 6)), np.zeros(cap)
    nrec = 0
    stats, counts = np.zeros(14), np.zeros(3)

    t, h = 0.0, h0
    y = np.array([S[0, S_M0], 0.0, P[P_ELEV], 0.0, 0.0])
    md[M_PHASE], md[M_STAGE] = PAD, 0
    if P[P_START] > 0.5:  # released in flight (air launch, or a coast test): no pad, no rail
        y[1], y[2], y[3], y[4] = P[P_V0], P[P_GAM0], P[P_H0], P[P_X0]
        md[M_PHASE] = FREE
        fs[F_RAIL] = fs[F_TURN] = 1.0
    _ignite(t, y, fs, E, md, S)
    changed = True  # the mode changed: re-evaluate f(t, y) and the zero-length phases
    while True:
        if changed:
            _zero_length_phases(t, y, fs, E, args)
            rates(t, y, K0, args)
            counts[0] += 1
            changed = False
            RT, RY, RX, RK, nrec = _track(t, y, K0, args, aux, stats, record, RT, RY, RX, RK, nrec, fs)
        if fs[F_STOP] > 0.5:
            break
        if counts[1] >= max_steps:
            fs[F_STATUS] = STEP_LIMIT
            break
        t_s, kind_s = _next_scheduled(md, fs, S, CT, P[P_TMAX])
        h = min(h, h_max)
        orbit = fs[F_ORBIT] > 0.5
        hs, hit, h, ok = _accepted_step(t, y, h, t_s, args, A, b, c, e, e3, adaptive, error_order,
                                        orbit_rtol if orbit else rtol, orbit_atol if orbit else atol,
                                        K, K0, tmp, y_new, counts)
        if not ok:
            fs[F_STATUS] = STEP_UNDERFLOW
            break
        counts[1] += 1
        if check_signals != 0 and counts[1] % CHECK_EVERY == 0 and call_int(check_signals) != 0:
            call_void(clear_error)  # simulate() raises KeyboardInterrupt in Python
            fs[F_STATUS] = INTERRUPTED
            break
        ev, tau = _first_event(t, y, hs, y_new, fs, args, A, b, c, K, K0, tmp, y_ev)
        if ev >= 0:  # restart from the event, just past its root
            K[0, :] = K0
            rk_step(args, t, y, tau, A, b, c, K, tmp, y_ev)
            t = t + tau
            y[:] = y_ev
            if _diverged(y, v_max):
                fs[F_STATUS] = DIVERGED
                break
            _on_state_event(ev, t, y, fs, E, md, args)
            changed = True
            continue
        if _diverged(y_new, v_max):  # (a step's end past an event is not the flight: checked after it)
            fs[F_STATUS] = DIVERGED
            break
        t = t_s if hit else t + hs
        y[:] = y_new
        K0[:] = K[s]
        flipped = _upright(y, md)
        if flipped:
            rates(t, y, K0, args)  # the same motion, written the other way round
            counts[0] += 1
        RT, RY, RX, RK, nrec = _track(t, y, K0, args, aux, stats, record, RT, RY, RX, RK, nrec, fs)
        if hit:
            changed = _on_scheduled(kind_s, t, y, fs, E, md, P, S)
    stats[8:13] = y
    stats[13] = t
    nev = min(int(fs[F_NEV]), E.shape[0])
    return RT[:nrec], RY[:nrec], RX[:nrec], RK[:nrec], E[:nev], stats, counts, int(fs[F_STATUS])
