"""Recovery devices (parachutes, streamers) and their triggers.

A device belongs to a stage (``[[stage.recovery]]``): the last stage's devices bring the main
body down; a lower stage's devices bring that stage down once it has separated (the spent stage
is flown to the ground on its own).  A device is armed when its stage has burnt out for good
(the last stage: at final burnout; a spent stage: at separation).  Then its *trigger* fires:

- ``apogee``: at the first apogee after arming (at once when armed while descending);
- ``altitude``: descending through ``altitude`` [m] above the launch site after that apogee (at
  the apogee when it is already below it);
- ``time``: ``time`` [s] after liftoff (at arming when that is past);
- ``burnout``: ``delay`` [s] after its stage's final burnout (a motor's ejection delay);
- ``separation``: when its stage separates (a lower stage only: the last stage never does).

``lag`` [s] after the trigger the device deploys (line stretch); its drag area ``cd_s`` (or ``cd * area``)
then grows linearly in time from 0 to full over ``inflation_time`` [s] and stays; the drag
areas of the body and of every deployed device add (a drogue stays on when the main opens).

The opening load is estimated the textbook way (Knacke, *Parachute Recovery Systems Design
Manual*, NWC TP 6575, 1991, Sec. 5, Eq. 5-1 with the force-reduction factor X1 = 1, the
infinite-mass case, an upper bound): ``F = C_x q (C_D S)`` with ``q`` the dynamic pressure at
deployment and ``C_x`` the opening-force coefficient, 1.7 by default (Knacke's Table 5-1, solid
flat circular canopy, infinite mass).
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

from rocketperf.errors import InputError
from rocketperf.models._checks import non_negative, positive
from rocketperf.models.limits import plausible

__all__ = ["DEFAULT_OPENING_FACTOR", "TRIGGERS", "RecoveryDevice", "Trigger", "drag_area", "opening_load"]

#: C_x of a solid flat circular canopy, infinite mass (Knacke 1991, Table 5-1).
DEFAULT_OPENING_FACTOR = 1.7


class Trigger(IntEnum):
    """What deploys a device (the compiled core sees the code)."""

    APOGEE = 0
    ALTITUDE = 1
    TIME = 2
    BURNOUT = 3
    SEPARATION = 4


#: Trigger names as written in files.
TRIGGERS: dict[str, int] = {t.name.lower(): int(t) for t in Trigger}


@dataclass(frozen=True, kw_only=True)
class RecoveryDevice:
    """One recovery device.

    Attributes
    ----------
    name : str
    cd_s : float or None  [m^2] the drag area; or
    cd : float or None  drag coefficient on ``area``, and
    area : float or None  [m^2] reference area (of the nominal diameter)
    trigger : str  ``apogee``, ``altitude``, ``time``, ``burnout`` or ``separation``
    altitude : float  [m] above the launch site (trigger ``altitude``)
    time : float  [s] after liftoff (trigger ``time``)
    delay : float  [s] after the stage's final burnout (trigger ``burnout``)
    lag : float  [s] from the trigger to deployment
    inflation_time : float  [s] from deployment to full drag area (0: at once)
    opening_factor : float  C_x of the opening-load estimate
    """

    name: str = ""
    cd_s: float | None = None
    cd: float | None = None
    area: float | None = None
    trigger: str = "apogee"
    altitude: float = 0.0
    time: float = 0.0
    delay: float = 0.0
    lag: float = 0.0
    inflation_time: float = 0.0
    opening_factor: float = DEFAULT_OPENING_FACTOR

    def __post_init__(self) -> None:
        w = f"recovery {self.name}" if self.name else "recovery"
        if self.trigger not in TRIGGERS:
            raise InputError(f"{w}: trigger: got {self.trigger!r}; choose one of {', '.join(TRIGGERS)}")
        if (self.cd_s is None) == (self.cd is None or self.area is None) or (
                self.cd_s is not None and (self.cd is not None or self.area is not None)):
            raise InputError(f"{w}: give the drag area cd_s, or cd with a diameter or area "
                             f"(got cd_s={self.cd_s!r}, cd={self.cd!r}, area={self.area!r})")
        if self.cd_s is not None:
            object.__setattr__(self, "cd_s", plausible(f"{w}: cd_s", positive(f"{w}: cd_s", self.cd_s), "area"))
        elif self.cd is not None and self.area is not None:
            object.__setattr__(self, "cd", plausible(f"{w}: cd", positive(f"{w}: cd", self.cd), "drag coefficient"))
            object.__setattr__(self, "area", plausible(f"{w}: area", positive(f"{w}: area", self.area), "area"))
        for key, quantity in (("altitude", "altitude"), ("time", "duration"), ("delay", "duration"),
                              ("lag", "duration"), ("inflation_time", "duration")):
            value = plausible(f"{w}: {key}", non_negative(f"{w}: {key}", getattr(self, key)), quantity)
            object.__setattr__(self, key, value)
        object.__setattr__(self, "opening_factor", plausible(
            f"{w}: opening_factor", positive(f"{w}: opening_factor", self.opening_factor), "scale factor"))
        if self.trigger == "altitude" and self.altitude == 0.0:
            raise InputError(f"{w}: altitude: a device triggered by altitude needs altitude > 0 (above the site)")

    @property
    def drag_area(self) -> float:
        """[m^2] ``cd_s``, or ``cd * area``, when fully open."""
        if self.cd_s is not None:
            return self.cd_s
        return drag_area(float(self.cd or 0.0), float(self.area or 0.0))

    @property
    def code(self) -> int:
        """The trigger's code (:class:`Trigger`)."""
        return TRIGGERS[self.trigger]

    @property
    def trigger_value(self) -> float:
        """The trigger's number: the altitude [m], the time or the delay [s] (0 for the others)."""
        return {"altitude": self.altitude, "time": self.time, "burnout": self.delay}.get(self.trigger, 0.0)


def drag_area(cd: float, area: float) -> float:
    """[m^2] the drag area ``C_D S``."""
    return cd * area


def opening_load(opening_factor: float, dynamic_pressure: float, drag_area_full: float) -> float:
    """[N] Knacke's opening load with X1 = 1: ``C_x q C_D S`` (an upper bound)."""
    return opening_factor * dynamic_pressure * drag_area_full
