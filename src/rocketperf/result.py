"""The trajectory (arrays), its events and its summary.  No printing here."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rocketperf._json import json_ready

#: Columns of a state, in order.
STATE = ("mass", "speed", "flight_path_angle", "altitude", "downrange")


@dataclass(frozen=True)
class Event:
    """Something that happened at an instant.  Angles in radians here."""

    kind: str
    stage: int | None
    time: float
    mass: float
    speed: float
    flight_path_angle: float
    altitude: float
    downrange: float

    def as_dict(self) -> dict[str, Any]:
        """JSON form (flight-path angle in degrees)."""
        return {"kind": self.kind, "stage": self.stage, **_state(self)}


def _state(e: Event) -> dict[str, float]:
    return {"time": e.time, "altitude": e.altitude, "speed": e.speed,
            "flight_path_angle": math.degrees(e.flight_path_angle), "downrange": e.downrange,
            "mass": e.mass}


@dataclass(frozen=True)
class Maximum:
    time: float
    value: float


@dataclass(frozen=True)
class Orbit:
    """Two-body elements at final cutoff (altitudes above sea level)."""

    semi_major_axis: float
    eccentricity: float
    perigee_altitude: float
    apogee_altitude: float
    period: float | None
    energy: float
    in_orbit: bool

    def as_dict(self) -> dict[str, Any]:
        """JSON form: the fields, a non-finite float (an unbound orbit's apogee) as None."""
        out: dict[str, Any] = json_ready(dict(self.__dict__))
        return out


@dataclass(frozen=True, eq=False)
class Flight:
    """A flown trajectory.

    Arrays (one entry a recorded point, SI, angle in radians): ``time``,
    ``mass``, ``speed``, ``flight_path_angle``, ``altitude`` (above the site),
    ``downrange``, ``mach``, ``dynamic_pressure``, ``thrust``, ``drag``,
    ``acceleration`` (dv/dt), ``density``, ``stage`` (1 = bottom), ``radius`` (from the
    planet's centre) and ``inertial_speed`` (ground speed plus the ground's rotation).

    Two flights compare equal only when they are the same object (``eq=False``): the
    arrays have no one truth value to compare fields by.
    """

    name: str
    method: str
    time: np.ndarray
    states: np.ndarray
    aux: np.ndarray
    stage: np.ndarray
    radius: np.ndarray
    inertial_speed: np.ndarray
    events: tuple[Event, ...]
    max_speed: Maximum
    max_mach: Maximum
    max_dynamic_pressure: Maximum
    max_acceleration: Maximum
    final: Event
    planet: dict[str, float]
    orbit: Orbit | None
    warnings: tuple[str, ...]
    counts: dict[str, int] = field(default_factory=dict)

    def __getattr__(self, name: str) -> np.ndarray:
        from rocketperf.flight import AUX_NAMES
        if name in STATE:
            return self.states[:, STATE.index(name)]
        if name in AUX_NAMES:
            return self.aux[:, AUX_NAMES.index(name)]
        raise AttributeError(name)

    def find(self, kind: str, stage: int | None = None) -> list[Event]:
        """Events of ``kind`` (and ``stage`` when given), in time order."""
        return [e for e in self.events if e.kind == kind and (stage is None or e.stage == stage)]

    @property
    def apogee(self) -> Event | None:
        """The highest apogee event, or None when the run ended before one."""
        found = self.find("apogee")
        return max(found, key=lambda e: e.altitude) if found else None

    @property
    def impact(self) -> Event | None:
        found = self.find("impact")
        return found[0] if found else None

    def summary(self) -> dict[str, Any]:
        """The JSON summary (stable keys; see docs/cli.md)."""
        ap = self.apogee

        def mx(m: Maximum) -> dict[str, float]:
            return {"time": m.time, "value": m.value}

        return {
            "name": self.name,
            "method": self.method,
            "apogee": None if ap is None else {"time": ap.time, "altitude": ap.altitude,
                                                "downrange": ap.downrange, "speed": ap.speed},
            "max_speed": mx(self.max_speed),
            "max_mach": mx(self.max_mach),
            "max_dynamic_pressure": mx(self.max_dynamic_pressure),
            "max_acceleration": mx(self.max_acceleration),
            "stages": [{"stage": e.stage, **_state(e)} for e in self.find("burnout")],
            "impact": None if self.impact is None else _state(self.impact),
            "events": [e.as_dict() for e in self.events],
            "final": _state(self.final),
            "orbit": None if self.orbit is None else self.orbit.as_dict(),
            "planet": dict(self.planet),
            "warnings": list(self.warnings),
        }
