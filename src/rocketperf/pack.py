"""Pack the models into the flat arrays of the compiled core (see :mod:`rocketperf.dynamics`)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketperf import dynamics as d
from rocketperf.models.aero import uniform_step
from rocketperf.models.atmosphere import ATMOSPHERES, thesis_layers
from rocketperf.models.gravity import GRAVITY_MODELS
from rocketperf.models.site import InFlight, Launch, Planet, Site
from rocketperf.models.vehicle import Stage, Vehicle, stage_drag, stage_thrust
from rocketperf.settings import Settings, Until


@dataclass(frozen=True)
class Packed:
    """The arrays of one run, and the warnings found while building them."""

    P: np.ndarray
    S: np.ndarray
    CT: np.ndarray
    CF: np.ndarray
    DM: np.ndarray
    DOFF: np.ndarray
    DON: np.ndarray
    LAY: np.ndarray
    warnings: tuple[str, ...]
    #: [m/s] a speed no flight of this vehicle can reach: twice the sum of the stages' ideal
    #: delta-v (Tsiolkovsky with all the propellant), the escape speed from the site, the start
    #: speed and the ground's rotation.  A faster state means the integration diverged.
    v_max: float = math.inf


def _label(i: int, stage: Stage) -> str:
    return f"stage {i + 1}" + (f" ({stage.name})" if stage.name else "")


def _propulsion(i: int, st: Stage, m_ign: float, g0: float, row: np.ndarray,
                curves: list[tuple[np.ndarray, np.ndarray]], warn: list[str]) -> None:
    th = stage_thrust(st, m_ign, g0)
    row[d.S_TBURN] = th.burn_time
    if th.times is not None and th.forces is not None:  # a thrust curve
        row[d.S_CV0] = sum(len(c[0]) for c in curves)
        row[d.S_CVN] = len(th.times)
        curves.append((th.times, th.forces))
        burnt = th.curve_propellant
        if abs(burnt - st.propellant_mass) > 0.01 * st.propellant_mass:
            ends = "the propellant runs out first" if burnt > st.propellant_mass else "the curve ends first"
            warn.append(f"{_label(i, st)}: the thrust curve burns {burnt:.4g} kg at Isp {st.isp:g} s "
                        f"but propellant_mass is {st.propellant_mass:.4g} kg; {ends} "
                        f"(burnout at {row[d.S_TBURN]:.4g} s)")
        return
    row[d.S_THRUST] = th.thrust


def _aero(st: Stage, row: np.ndarray, tables: list[tuple[np.ndarray, np.ndarray, np.ndarray]]) -> None:
    dr = stage_drag(st)
    if dr.mach is None:  # a constant CD
        row[d.S_CD] = dr.cd_off
        return
    row[d.S_DR0] = sum(len(t[0]) for t in tables)
    row[d.S_DRN] = len(dr.mach)
    row[d.S_DRSTEP] = uniform_step(dr.mach)
    tables.append((dr.mach, np.asarray(dr.cd_off), np.asarray(dr.cd_on)))


def _cat(parts: list[np.ndarray]) -> np.ndarray:
    return np.concatenate(parts) if parts else np.zeros(1)


def pack(vehicle: Vehicle, site: Site, launch: Launch, planet: Planet, settings: Settings,
         start: InFlight | None = None) -> Packed:
    """Build the core's arrays for one run."""
    warn: list[str] = []
    g0 = planet.g0
    masses = vehicle.ignition_masses()
    S = np.zeros((len(vehicle.stages), d.S_SIZE))
    curves: list[tuple[np.ndarray, np.ndarray]] = []
    tables: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    for i, (st, m_ign) in enumerate(zip(vehicle.stages, masses, strict=True)):
        row = S[i]
        row[d.S_ISP], row[d.S_AREA], row[d.S_M0] = st.isp, st.area, m_ign
        row[d.S_DELAY] = st.ignition_delay
        _propulsion(i, st, m_ign, g0, row, curves, warn)
        _aero(st, row, tables)
    P = np.zeros(d.P_SIZE)
    P[d.P_RADIUS], P[d.P_G0], P[d.P_GRAV] = planet.radius, g0, GRAVITY_MODELS[planet.gravity]
    P[d.P_SITE_ALT] = site.altitude
    elev = math.radians(launch.elevation)
    P[d.P_ELEV], P[d.P_RAIL_H] = elev, launch.rail_length * math.sin(elev)
    P[d.P_TURN], P[d.P_KICK] = launch.turn_altitude, math.radians(launch.pitchover)
    P[d.P_ATM] = ATMOSPHERES[site.atmosphere]
    P[d.P_RHO0], P[d.P_HSCALE], P[d.P_TCONST] = site.sea_level_density, site.scale_height, site.temperature
    P[d.P_TMAX], P[d.P_UNTIL], P[d.P_MINPERI] = settings.max_time, Until[settings.until.upper()], settings.min_perigee
    P[d.P_MU] = planet.mu
    lat, az = math.radians(site.latitude), math.radians(launch.azimuth)
    P[d.P_VROT_IN] = planet.rotation_rate * math.cos(lat) * math.sin(az)
    P[d.P_VROT_CROSS] = planet.rotation_rate * math.cos(lat) * math.cos(az)
    if start is not None:
        P[d.P_START], P[d.P_V0], P[d.P_GAM0] = 1.0, start.speed, math.radians(start.flight_path_angle)
        P[d.P_H0], P[d.P_X0] = start.altitude, start.downrange
    if site.atmosphere == "thesis":
        LAY = thesis_layers(site.altitude, site.temperature, site.density, planet.radius, g0)
    else:
        LAY = np.zeros((1, 4))
    return Packed(P=P, S=S, CT=_cat([c[0] for c in curves]), CF=_cat([c[1] for c in curves]),
                  DM=_cat([t[0] for t in tables]), DOFF=_cat([t[1] for t in tables]),
                  DON=_cat([t[2] for t in tables]), LAY=LAY, warnings=tuple(warn),
                  v_max=_speed_bound(vehicle, masses, site, planet, start))


def _speed_bound(vehicle: Vehicle, masses: list[float], site: Site, planet: Planet,
                 start: InFlight | None) -> float:
    """[m/s] :attr:`Packed.v_max`; ``masses`` are the stages' ignition masses."""
    ideal = sum(st.isp * planet.g0 * math.log(m / (m - st.propellant_mass))
                for st, m in zip(vehicle.stages, masses, strict=True))
    r = planet.radius + site.altitude
    escape = math.sqrt(2.0 * planet.mu / r)
    return 2.0 * (ideal + escape + abs(planet.rotation_rate) * r + (start.speed if start else 0.0))
