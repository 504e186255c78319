"""``simulate(vehicle, ...) -> Flight``: the one entry point of a run."""
from __future__ import annotations

import numpy as np

from rocketperf import dynamics as d
from rocketperf._jit import Array
from rocketperf._signals import CHECK_SIGNALS, CLEAR_ERROR
from rocketperf.errors import InputError
from rocketperf.flight import (
    DIVERGED,
    EVENT_NAMES,
    INTERRUPTED,
    NO_LIFTOFF,
    OK,
    STEP_LIMIT,
    STEP_UNDERFLOW,
    fly,
)
from rocketperf.integrate.tableaux import get_method
from rocketperf.models.orbit import ECC, ENERGY, PERIOD, R_APOGEE, R_PERIGEE, SMA, elements
from rocketperf.models.site import InFlight, Launch, Planet, Site
from rocketperf.models.vehicle import Vehicle
from rocketperf.pack import Packed, pack
from rocketperf.result import Event, Flight, Maximum, Orbit
from rocketperf.settings import Settings

#: Kinds of the runs that cannot be flown or finished (:attr:`FlightError.kind`,
#: :attr:`PreflightError.kind`): a few words each, by which a study groups its failed flights.
TIPS_OVER = "tips over at launch"
DOES_NOT_LIFT_OFF = "does not lift off"
DIVERGED_KIND = "integration diverged"
STEP_UNDERFLOW_KIND = "step size underflow"


class FlightError(RuntimeError):
    """The run could not be completed (e.g. the vehicle never lifts off).

    ``kind`` says why in a few words (:data:`DOES_NOT_LIFT_OFF`, ...), the message in full.
    """

    def __init__(self, message: str, kind: str = "run failed") -> None:
        super().__init__(message)
        self.kind = kind


class PreflightError(InputError):
    """A run that must not be flown (:func:`preflight`); ``kind`` as for :class:`FlightError`."""

    def __init__(self, message: str, kind: str) -> None:
        super().__init__(message)
        self.kind = kind


#: The most points a flight's time series keeps (about 21 MB): a longer run keeps every other
#: point, then every fourth, ... (the events and maxima see every step).
MAX_RECORD = 200_000


def run_packed(pk: Packed, settings: Settings,
               signals: bool = True) -> tuple[Array, Array, Array, Array, Array, Array, Array, int]:
    """Call the compiled core on packed arrays; returns its raw tuple.

    ``signals``: the core checks for Ctrl-C now and then (:mod:`rocketperf._signals`); False
    where the flight runs in a thread that does not hold the interpreter.
    """
    tab = get_method(settings.method)
    return fly(tab.A, tab.b, tab.c, tab.e, tab.e3, tab.adaptive, tab.error_order,
               settings.step if not tab.adaptive else min(settings.step, 1e-3), settings.max_step,
               settings.rtol, settings.atol, settings.orbit_rtol, settings.orbit_atol,
               settings.max_steps, MAX_RECORD if settings.record else 0,
               pk.P, pk.S, pk.CT, pk.CF, pk.DM, pk.DOFF, pk.DON, pk.LAY, pk.v_max,
               CHECK_SIGNALS if signals else 0, CLEAR_ERROR if signals else 0)


def _event(row: np.ndarray) -> Event:
    stage = int(row[1])
    return Event(EVENT_NAMES[int(row[0])], stage if stage > 0 else None, *map(float, row[2:8]))


def cutoff_orbit(P: np.ndarray, altitude: float, speed: float, flight_path_angle: float) -> Orbit:
    """The orbit of a state (at final cutoff) of a run packed into ``P``; altitudes above sea level.

    ``altitude`` [m] above the site, ``speed`` [m/s] over the ground, ``flight_path_angle``
    [rad].  The same elements, radius and in-orbit test as the compiled core's check at
    final cutoff (:func:`rocketperf.flight._final_cutoff`): in orbit when bound with the
    perigee above ``P[P_MINPERI]`` (``Settings.min_perigee``).
    """
    r = P[d.P_RADIUS] + P[d.P_SITE_ALT] + altitude
    el = elements(r, speed, flight_path_angle, P[d.P_MU], P[d.P_VROT_IN] * r, P[d.P_VROT_CROSS] * r)
    perigee = float(el[R_PERIGEE] - P[d.P_RADIUS])
    bound = el[ECC] < 1.0
    return Orbit(semi_major_axis=float(el[SMA]), eccentricity=float(el[ECC]), perigee_altitude=perigee,
                 apogee_altitude=float(el[R_APOGEE] - P[d.P_RADIUS]), energy=float(el[ENERGY]),
                 period=float(el[PERIOD]) if bound else None,
                 in_orbit=bool(bound and perigee > P[d.P_MINPERI]))


def inertial_speed(Y: Array, radius: Array, pk: Packed) -> Array:
    """[m/s] speed relative to the planet's centre: ground speed plus the ground's rotation."""
    u_in, u_cross = pk.P[d.P_VROT_IN] * radius, pk.P[d.P_VROT_CROSS] * radius
    speed: Array = np.sqrt((Y[:, 1] * np.cos(Y[:, 2]) + u_in) ** 2 + u_cross ** 2 + (Y[:, 1] * np.sin(Y[:, 2])) ** 2)
    return speed


def _drag_warnings(vehicle: Vehicle, max_mach: float) -> list[str]:
    """One warning a stage whose drag table the flight left (ERRATA drag.m: the end CD is held).

    The fastest flight's Mach is compared with every table (a stage that burnt out slower is
    named too: a conservative warning); a table whose first row is above Mach 0 is left at
    liftoff.
    """
    out = []
    for i, st in enumerate(vehicle.stages):
        machs = getattr(st.aero, "mach", None)
        if machs is None:
            continue
        if max_mach > machs[-1]:
            out.append(f"stage {i + 1}: Mach {max_mach:.3g} is beyond its drag table "
                       f"(last row Mach {machs[-1]:g}); the last CD was held")
        if machs[0] > 0.0:
            out.append(f"stage {i + 1}: its drag table starts at Mach {machs[0]:g}; below it the "
                       f"first CD was held")
    return out


def preflight(vehicle: Vehicle, site: Site, launch: Launch, planet: Planet, settings: Settings,
              start: InFlight | None = None) -> Packed:
    """The checks every run passes before it is flown, then its packed arrays.

    :func:`simulate` and every flight of a study (Monte Carlo) go through this one function,
    so that no study flies what ``fly`` refuses.

    Raises
    ------
    PreflightError  (an InputError) for a launch that would tip the vehicle over at once;
    InputError  for an inconsistent input found while packing
    """
    if start is None and launch.elevation < 90.0 and launch.rail_length == 0 and launch.turn_altitude == 0:
        raise PreflightError(f"launch: with elevation {launch.elevation:g} deg the gravity turn would start "
                             f"at zero speed and tip the vehicle over at once; give a rail_length or a "
                             f"turn_altitude > 0 (or elevation = 90)", TIPS_OVER)
    return pack(vehicle, site, launch, planet, settings, start)


def check_liftoff(name: str, status: int, E: Array, stats: Array, start: InFlight | None = None) -> None:
    """FlightError (:data:`DOES_NOT_LIFT_OFF`) unless the raw result of :func:`run_packed` lifted off.

    The check after every run, of :func:`simulate` and of every flight of a study; ``E`` and
    ``stats`` are the events and statistics of the compiled core, ``start`` the start in flight
    (which needs no liftoff).
    """
    if status == INTERRUPTED:
        raise KeyboardInterrupt
    if status == DIVERGED:
        raise FlightError(f"{name}: the integration diverged at t = {stats[13]:.6g} s (a speed beyond what "
                          f"the propulsion can give, or a number that is not finite); use a smaller "
                          f"step or tighter tolerances", DIVERGED_KIND)
    if status == STEP_UNDERFLOW and start is None and not np.any(E[:, 0] == EVENT_NAMES.index("liftoff")):
        raise FlightError(f"{name}: the adaptive step size fell below 1e-12 s at t = {stats[13]:.6g} s, "
                          f"before liftoff; loosen rtol/atol", STEP_UNDERFLOW_KIND)
    if status == NO_LIFTOFF:
        raise FlightError(f"{name}: the thrust of stage 1 never exceeds the weight along the "
                          f"rail; the vehicle does not lift off", DOES_NOT_LIFT_OFF)
    if start is None and not np.any(E[:, 0] == EVENT_NAMES.index("liftoff")):
        raise FlightError(f"{name}: the thrust of stage 1 does not exceed the weight along the "
                          f"rail before t = {stats[13]:g} s; the vehicle does not lift off", DOES_NOT_LIFT_OFF)


def simulate(vehicle: Vehicle, site: Site | None = None, launch: Launch | None = None,
             planet: Planet | None = None, settings: Settings | None = None,
             start: InFlight | None = None) -> Flight:
    """Fly ``vehicle`` from ``site`` and return the :class:`Flight`.

    ``start`` releases the vehicle in flight instead of on the pad; stage 1
    ignites at t = 0 either way.

    Raises
    ------
    InputError  for an inconsistent input; FlightError when the run cannot finish.
    """
    site, launch, planet = site or Site(), launch or Launch(), planet or Planet()
    settings = settings or Settings()
    pk = preflight(vehicle, site, launch, planet, settings, start)
    T, Y, X, K, E, stats, counts, status = run_packed(pk, settings)
    check_liftoff(vehicle.name, status, E, stats, start)
    events = tuple(_event(row) for row in E)
    warnings = list(pk.warnings) + _drag_warnings(vehicle, float(stats[3]))
    if status == STEP_LIMIT:
        warnings.append(f"stopped after {settings.max_steps} steps at t = {stats[13]:.6g} s")
    elif status != OK:
        warnings.append(f"the adaptive step size fell below 1e-12 s at t = {stats[13]:.6g} s; "
                        f"the run stopped there")
    if planet.rotation_rate != 0.0:
        warnings.append("planet.rotation_rate only enters the inertial velocity of the orbit elements; "
                        "the trajectory itself is flown over a non-rotating planet (docs/orbit.md)")
    cut = [e for e in events if e.kind == "burnout" and e.stage == len(vehicle.stages)]
    orbit = cutoff_orbit(pk.P, cut[0].altitude, cut[0].speed, cut[0].flight_path_angle) if cut else None
    final = Event("final", None, float(stats[13]), *map(float, stats[8:13]))
    radius = planet.radius + site.altitude + Y[:, 3]
    return Flight(
        name=vehicle.name, method=settings.method, time=T, states=Y, aux=X, stage=K + 1,
        radius=radius, inertial_speed=inertial_speed(Y, radius, pk),
        events=events, max_speed=Maximum(stats[0], stats[1]), max_mach=Maximum(stats[2], stats[3]),
        max_dynamic_pressure=Maximum(stats[4], stats[5]), max_acceleration=Maximum(stats[6], stats[7]),
        final=final, planet={"radius": planet.radius, "g0": planet.g0, "mu": planet.mu},
        orbit=orbit, warnings=tuple(warnings),
        counts={"rhs_evaluations": int(counts[0]), "steps": int(counts[1]), "rejected": int(counts[2])})
