"""``simulate(vehicle, ...) -> Flight``: the one door into the compiled core.

Everything that reads the core's records is here: the result, the plots, the studies and Monte
Carlo see only :class:`~rocketperf.result.Flight` and its named parts.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from rocketperf.dynamics import AUX_NAMES, V_HOLD
from rocketperf.errors import InputError
from rocketperf.flight import EVENT_NAMES, X_DOWNRANGE, Status, fly
from rocketperf.models import frame as fr
from rocketperf.models.orbit import elements_3d, orientation
from rocketperf.models.site import InFlight, Launch, Planet, Site
from rocketperf.models.vehicle import Vehicle
from rocketperf.pack import Packed, pack
from rocketperf.result import Event, Flight, Frame, Maximum, Orbit
from rocketperf.settings import Settings


class FlightError(RuntimeError):
    """The run could not be completed (e.g. the vehicle never lifts off)."""


def run_packed(pk: Packed) -> tuple[np.ndarray, ...]:
    """Call the compiled core on packed data; returns its raw records (for this module only)."""
    out: tuple[np.ndarray, ...] = fly(pk.env, pk.tab, pk.stages, pk.data)
    return out


def frame_of(site: Site, launch: Launch, planet: Planet, env: Any) -> Frame:
    """The :class:`Frame` of a run."""
    om = planet.rotation_rate
    return Frame(latitude=math.radians(site.latitude), longitude=math.radians(site.longitude),
                 azimuth=math.radians(launch.azimuth), r_site=env.r_site, pole=(env.kx, env.ky, env.kz),
                 east0=(env.ex0, env.ey0, env.ez0), omega=(om * env.kx, om * env.ky, om * env.kz))


def _event(rec: tuple[Any, ...], env: Any, frame: Frame, name: str | None = None) -> Event:
    kind, stage, t, m, px, py, pz, vx, vy, vz, downrange = rec
    rx = env.r_site + px
    r = math.sqrt(rx * rx + py * py + pz * pz)
    h = (px * (2.0 * env.r_site + px) + py * py + pz * pz) / (r + env.r_site)  # frame.altitude
    v = math.sqrt(vx * vx + vy * vy + vz * vz)
    # a speed below V_HOLD has no direction (the apogee of a vertical flight, a stall): the
    # launch elevation is given, as the body still points there
    gamma = math.asin(max(-1.0, min(1.0, (vx * rx + vy * py + vz * pz) / (r * v)))) if v > V_HOLD else env.elev
    return Event(EVENT_NAMES[kind] if name is None else name, stage if stage > 0 else None, t, m, v, gamma,
                 h, downrange, (rx, py, pz), (vx, vy, vz), frame, (px, py, pz))


def cutoff_orbit(env: Any, frame: Frame, event: Event, t_liftoff: float = 0.0) -> Orbit:
    """The orbit of a state (at final cutoff) of a run packed into ``env``; altitudes above sea level.

    The same elements, radius and in-orbit test as the compiled core's check at final cutoff
    (:func:`rocketperf.flight._final_cutoff`): in orbit when bound with the perigee above
    ``env.min_perigee`` (``Settings.min_perigee``).  The inertial velocity adds the ground's
    own; the node is measured from the prime meridian's direction at ``t_liftoff``.
    """
    rx, ry, rz = event.position
    vx, vy, vz = event.velocity
    wx, wy, wz = frame.omega
    vx, vy, vz = vx + wy * rz - wz * ry, vy + wz * rx - wx * rz, vz + wx * ry - wy * rx
    el = elements_3d(rx, ry, rz, vx, vy, vz, env.mu)
    perigee = float(el.r_perigee - env.radius)
    bound = el.eccentricity < 1.0
    # the node is measured from the prime meridian's direction at liftoff: the planet has turned
    # by omega (t - t_liftoff) since, so that direction is the meridian's now turned back
    pole = np.asarray(frame.pole)
    prime = fr.from_ecef(np.array([1.0, 0.0, 0.0]), frame.latitude, frame.longitude, frame.azimuth)
    omega = math.sqrt(wx * wx + wy * wy + wz * wz)
    ref = fr.rotate(prime, pole, -omega * (event.time - t_liftoff))
    inc, raan, argp = orientation(el, pole, ref)
    return Orbit(semi_major_axis=float(el.semi_major_axis), eccentricity=float(el.eccentricity),
                 perigee_altitude=perigee, apogee_altitude=float(el.r_apogee - env.radius),
                 energy=float(el.energy), period=float(el.period) if bound else None,
                 in_orbit=bool(bound and perigee > env.min_perigee), inclination=inc, raan=raan,
                 argument_of_perigee=argp)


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


def _failure(vehicle: Vehicle, status: int, t_end: float, settings: Settings, lifted: bool,
             speed: float, v_limit: float) -> FlightError | None:
    """The error of a run that cannot give a flight, each cause with its own message."""
    name = vehicle.name
    if status == Status.NO_LIFTOFF:
        return FlightError(f"{name}: the thrust of stage 1 never exceeds the weight along the rail; the "
                           f"vehicle does not lift off")
    if status == Status.INTERRUPTED:
        return None  # KeyboardInterrupt, raised by the caller
    if status == Status.DIVERGED:
        return FlightError(f"{name}: the integration diverged at t = {t_end:.6g} s (speed {speed:.4g} m/s, "
                           f"beyond the {v_limit:.4g} m/s this vehicle could reach, or not a number); "
                           f"use a smaller --step or tighter --rtol/--atol")
    if lifted:
        return None
    if status == Status.STEP_UNDERFLOW:
        return FlightError(f"{name}: the adaptive step size fell below 1e-12 s at t = {t_end:.6g} s, before "
                           f"liftoff; the tolerances (rtol {settings.rtol:g}, atol {settings.atol:g}) cannot "
                           f"be met")
    if status == Status.STEP_LIMIT:
        return FlightError(f"{name}: stopped after {settings.max_steps} steps at t = {t_end:.6g} s, before "
                           f"liftoff")
    return FlightError(f"{name}: the run ended at max_time = {t_end:.6g} s before the vehicle lifted off "
                       f"(its thrust does not yet exceed the weight along the rail)")


def simulate(vehicle: Vehicle, site: Site | None = None, launch: Launch | None = None,
             planet: Planet | None = None, settings: Settings | None = None,
             start: InFlight | None = None) -> Flight:
    """Fly ``vehicle`` from ``site`` and return the :class:`Flight`.

    ``start`` releases the vehicle in flight instead of on the pad; stage 1
    ignites at t = 0 either way.

    Raises
    ------
    InputError  for an inconsistent input; FlightError when the run cannot finish;
    KeyboardInterrupt when a signal handler raised during the flight (Ctrl-C).
    """
    site, launch, planet = site or Site(), launch or Launch(), planet or Planet()
    settings = settings or Settings()
    if start is None and launch.elevation < 90.0 and launch.rail_length == 0 and launch.turn_altitude == 0:
        raise InputError(f"launch: with elevation {launch.elevation:g} deg the gravity turn would start "
                         f"at zero speed and tip the vehicle over at once; give a rail_length or a "
                         f"turn_altitude > 0 (or elevation = 90)")
    pk = pack(vehicle, site, launch, planet, settings, start)
    return flight_of(pk, vehicle, site, launch, planet, settings, start)


def flight_of(pk: Packed, vehicle: Vehicle, site: Site, launch: Launch, planet: Planet, settings: Settings,
              start: InFlight | None = None) -> Flight:
    """Fly packed data and build the :class:`Flight` (the second half of :func:`simulate`)."""
    env = pk.values
    T, Y, X, KS, E, FIN, ST = run_packed(pk)
    st = ST[0]
    status = int(st["status"])
    frame = frame_of(site, launch, planet, env)
    events = tuple(_event(rec, env, frame) for rec in E.tolist())
    final = _event(FIN[0].tolist(), env, frame, "final")
    lifted = start is not None or any(e.kind == "liftoff" for e in events)
    err = _failure(vehicle, status, final.time, settings, lifted, final.speed, env.v_limit)
    if status == Status.INTERRUPTED:
        raise KeyboardInterrupt
    if err is not None:
        raise err
    warnings = list(pk.warnings) + _drag_warnings(vehicle, float(st["max_mach"]))
    if status == Status.STEP_LIMIT:
        warnings.append(f"stopped after {settings.max_steps} steps at t = {final.time:.6g} s")
    elif status == Status.STEP_UNDERFLOW:
        warnings.append(f"the adaptive step size fell below 1e-12 s at t = {final.time:.6g} s; "
                        f"the run stopped there")
    if int(st["events"]) > len(E):
        warnings.append(f"{int(st['events'])} events; the first {len(E)} are listed")
    warnings += _descending_ignitions(events, launch, vehicle)
    cut = [e for e in events if e.kind == "burnout" and e.stage == len(vehicle.stages)]
    t_lift = next((e.time for e in events if e.kind == "liftoff"), 0.0)
    orbit = cutoff_orbit(env, frame, cut[0], t_lift) if cut else None
    n = len(T)
    r = Y[:, 1:4].copy()
    r[:, 0] += env.r_site
    v = Y[:, 4:7]
    radius = np.sqrt(np.einsum("ij,ij->i", r, r)) if n else np.zeros(0)
    speed = np.sqrt(np.einsum("ij,ij->i", v, v)) if n else np.zeros(0)
    with np.errstate(invalid="ignore", divide="ignore"):
        sin_g = np.einsum("ij,ij->i", r, v) / (radius * speed) if n else np.zeros(0)
    gamma = np.where(speed > V_HOLD, np.arcsin(np.clip(np.nan_to_num(sin_g), -1.0, 1.0)), env.elev)
    states = np.column_stack([Y[:, 0], speed, gamma, fr.altitudes(Y[:, 1:4], env.r_site), X[:, X_DOWNRANGE]]) if n \
        else np.zeros((0, 5))
    inertial = frame.inertial_velocity(r, v) if n else np.zeros((0, 3))
    return Flight(
        name=vehicle.name, method=settings.method, time=T, states=states, aux=X[:, :len(AUX_NAMES)],
        stage=KS + 1, radius=radius, inertial_speed=np.sqrt(np.einsum("ij,ij->i", inertial, inertial)),
        events=events, max_speed=Maximum(float(st["max_speed_time"]), float(st["max_speed"])),
        max_mach=Maximum(float(st["max_mach_time"]), float(st["max_mach"])),
        max_dynamic_pressure=Maximum(float(st["max_q_time"]), float(st["max_q"])),
        max_acceleration=Maximum(float(st["max_acc_time"]), float(st["max_acc"])),
        final=final, planet={"radius": planet.radius, "g0": planet.g0, "mu": planet.mu},
        orbit=orbit, warnings=tuple(warnings),
        counts={"rhs_evaluations": int(st["rhs"]), "steps": int(st["steps"]), "rejected": int(st["rejected"])},
        position=r, velocity=np.array(v), offset=np.array(Y[:, 1:4]), frame=frame, output_step=float(st["output_step"]),
        status=Status(status).name.lower())


def _descending_ignitions(events: tuple[Event, ...], launch: Launch, vehicle: Vehicle) -> list[str]:
    """A warning for each upper stage that ignites while falling in a (non-vertical) gravity turn:
    its thrust then points along the velocity, towards the ground (issue 16).  A vertical flight
    thrusts straight up, ascending or descending (docs/model.md)."""
    out: list[str] = []
    if launch.attitude != "turn":
        return out
    for e in events:
        if e.kind != "ignition" or e.stage is None or e.stage == 1:
            continue
        if vehicle.stages[e.stage - 1].attitude_program is not None:
            continue
        if e.flight_path_angle < 0.0 and e.speed > 0.0 and abs(e.flight_path_angle) < 0.5 * math.pi * (1 - 1e-9):
            out.append(f"stage {e.stage} ignites at t = {e.time:.4g} s while descending (flight-path angle "
                       f"{math.degrees(e.flight_path_angle):.3g} deg): in the gravity turn its thrust points "
                       f"along the velocity, towards the ground")
    return out


__all__ = ["FlightError", "cutoff_orbit", "flight_of", "frame_of", "run_packed", "simulate"]
