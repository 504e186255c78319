"""Stages stacked into a vehicle, bottom to top, and the masses at each stage."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from math import pi
from typing import NamedTuple

import numpy as np

from rocketperf.errors import InputError
from rocketperf.models._checks import non_negative, positive
from rocketperf.models.aero import Aero, ConstantCD, DragProfile
from rocketperf.models.attitude import AttitudeProgram
from rocketperf.models.limits import plausible
from rocketperf.models.propulsion import (
    ConstantThrust,
    Propulsion,
    ThrustCurve,
    ThrustToWeight,
    curve_burn_time,
)
from rocketperf.models.recovery import RecoveryDevice

#: The quantity of :data:`rocketperf.models.limits.LIMITS` of each number of a :class:`Stage`.
_STAGE_LIMITS = {"isp": "isp", "area": "area", "structure_mass": "structure mass",
                 "propellant_mass": "mass", "payload_mass": "mass", "ignition_delay": "duration",
                 "thrust_scale": "scale factor", "burn_time_scale": "scale factor",
                 "cd_scale": "cd scale"}


@dataclass(frozen=True, kw_only=True)
class Stage:
    """One stage (thesis Sec. 6.2 items 2-11).

    Attributes
    ----------
    isp : float  [s] specific impulse
    area : float  [m^2] drag reference area
    structure_mass, propellant_mass : float  [kg]
    payload_mass : float  [kg] carried by this stage alone (not the stages above)
    ignition_delay : float  [s] after the stage below separates (0: instant staging)
    thrust_scale, burn_time_scale, cd_scale : float
        Multipliers (1 = as given), used by dispersion studies.  ``burn_time_scale``
        stretches a thrust curve in time at constant total impulse.
    attitude_program : AttitudeProgram or None  the body axis against time since ignition,
        instead of the vehicle's attitude mode while this stage flies (models/attitude.py)
    recovery : tuple of RecoveryDevice  what brings this stage down (the last stage's: the main
        body; a lower stage's: the spent stage after separation; models/recovery.py)
    descent_cd : float or None  the spent stage's constant CD on ``area`` after separation
        (None: its drag table or ``cd``, power off)
    fly_to_ground : bool  a lower stage is flown from its separation to the ground (False: not)
    """

    name: str = ""
    isp: float
    area: float
    structure_mass: float
    propellant_mass: float
    payload_mass: float = 0.0
    propulsion: Propulsion
    aero: Aero
    ignition_delay: float = 0.0
    thrust_scale: float = 1.0
    burn_time_scale: float = 1.0
    cd_scale: float = 1.0
    attitude_program: AttitudeProgram | None = None
    recovery: tuple[RecoveryDevice, ...] = ()
    descent_cd: float | None = None
    fly_to_ground: bool = True

    def __post_init__(self) -> None:
        w = f"stage {self.name}" if self.name else "stage"
        for key in ("isp", "area", "structure_mass", "propellant_mass", "thrust_scale",
                    "burn_time_scale"):
            object.__setattr__(self, key, positive(f"{w}: {key}", getattr(self, key)))
        for key in ("payload_mass", "ignition_delay", "cd_scale"):
            object.__setattr__(self, key, non_negative(f"{w}: {key}", getattr(self, key)))
        for key, quantity in _STAGE_LIMITS.items():
            plausible(f"{w}: {key}", getattr(self, key), quantity)
        if self.attitude_program is not None and not isinstance(self.attitude_program, AttitudeProgram):
            raise InputError(f"{w}: attitude_program must be an AttitudeProgram, got {self.attitude_program!r}")
        object.__setattr__(self, "recovery", tuple(self.recovery))
        if not all(isinstance(d, RecoveryDevice) for d in self.recovery):
            raise InputError(f"{w}: recovery must be RecoveryDevice objects, got {self.recovery!r}")
        if self.descent_cd is not None:
            cd = plausible(f"{w}: descent_cd", non_negative(f"{w}: descent_cd", self.descent_cd), "drag coefficient")
            object.__setattr__(self, "descent_cd", cd)
        if not isinstance(self.fly_to_ground, bool):
            raise InputError(f"{w}: fly_to_ground must be true or false, got {self.fly_to_ground!r}")

    @staticmethod
    def area_from_diameter(diameter: float) -> float:
        """[m^2] frontal area of a body of ``diameter`` [m]."""
        d = plausible("diameter", positive("diameter", diameter), "diameter")
        return pi * d * d / 4.0


@dataclass(frozen=True, kw_only=True)
class Vehicle:
    """A tandem stack; ``stages[0]`` is the bottom stage, which burns first."""

    name: str = "rocket"
    stages: tuple[Stage, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        object.__setattr__(self, "stages", tuple(self.stages))
        if not self.stages:
            raise InputError(f"vehicle {self.name}: needs at least one stage")
        for s in self.stages:
            if not isinstance(s, Stage):
                raise InputError(f"vehicle {self.name}: stages must be Stage objects, got {s!r}")
        for j, dev in enumerate(self.stages[-1].recovery, start=1):
            if dev.trigger == "separation":
                raise InputError(f"stage {len(self.stages)}, recovery {j}, key trigger: 'separation' on the last "
                                 f"stage, which never separates; use 'burnout' (with a delay) or 'apogee'")

    def ignition_masses(self) -> list[float]:
        """[kg] total mass when each stage ignites: its own plus everything above it
        (thesis "mass ratios", Fig. 5.1)."""
        out: list[float] = []
        above = 0.0
        for s in reversed(self.stages):
            above += s.structure_mass + s.propellant_mass + s.payload_mass
            out.append(above)
        return out[::-1]

    def burnout_masses(self) -> list[float]:
        """[kg] mass of the stack when each stage has burnt all its propellant."""
        return [m - s.propellant_mass for m, s in zip(self.ignition_masses(), self.stages, strict=True)]


class StageThrust(NamedTuple):
    """A stage's propulsion as flown: after ``thrust_scale`` and ``burn_time_scale`` (SI).

    Attributes
    ----------
    thrust : float  [N] the constant thrust; for a thrust curve, the constant thrust that
        burns ``burnt`` in ``burn_time`` (the curve's average over the burn)
    burn_time : float  [s] from ignition to burnout (the propellant is gone, or the curve ends)
    burnt : float  [kg] propellant burnt by burnout
    curve_propellant : float  [kg] propellant the whole curve burns at the stage's Isp
        (``propellant_mass`` for a constant thrust)
    times, forces : ndarray or None  [s], [N] the thrust curve stretched in time by
        ``burn_time_scale`` at constant total impulse and scaled by ``thrust_scale``
        (None for a constant thrust)
    """

    thrust: float
    burn_time: float
    burnt: float
    curve_propellant: float
    times: np.ndarray | None = None
    forces: np.ndarray | None = None


def stage_thrust(stage: Stage, m_ignition: float, g0: float) -> StageThrust:
    """The thrust and burn of ``stage`` igniting at mass ``m_ignition`` [kg] (``g0`` [m/s^2]).

    A thrust-to-weight ratio is taken at the ignition mass (thesis Eq. 3.6).  A thrust
    curve burns until the propellant is gone or the curve ends, whichever is first.
    """
    p, scale, stretch = stage.propulsion, stage.thrust_scale, stage.burn_time_scale
    c = stage.isp * g0
    if isinstance(p, ThrustCurve):
        times = p.times if stretch == 1.0 else p.times * stretch
        forces = p.thrusts if scale == stretch else p.thrusts * (scale / stretch)
        tb = curve_burn_time(times, forces, stage.propellant_mass, stage.isp, g0)
        whole = p.total_impulse * scale / c
        burnt = min(stage.propellant_mass, whole)
        return StageThrust(burnt * c / tb if tb > 0.0 else math.inf, tb, burnt, whole, times, forces)
    if isinstance(p, ConstantThrust):
        force = p.thrust
    elif isinstance(p, ThrustToWeight):
        force = p.ratio * m_ignition * g0  # thesis Eq. 3.6, mass at ignition
    else:
        raise TypeError(f"unknown propulsion {p!r}")
    thrust = force * scale / stretch
    return StageThrust(thrust, stage.propellant_mass * stage.isp * g0 / thrust, stage.propellant_mass,
                       stage.propellant_mass)


class StageDrag(NamedTuple):
    """A stage's drag coefficient as flown: after ``cd_scale``.

    Attributes
    ----------
    mach : ndarray or None  the rows of a drag table (None for a constant CD)
    cd_off, cd_on : ndarray or float  CD with the motor off / burning: one per row of
        ``mach``, or the constant CD
    """

    mach: np.ndarray | None
    cd_off: np.ndarray | float
    cd_on: np.ndarray | float
    mach_step: float = 0.0  # the rows' Mach spacing when even (the core's O(1) lookup), else 0

    def at(self, mach: float, burning: bool) -> float:
        """CD at ``mach``: a table is read linearly between rows, its ends held (thesis correction 2.6-2.7)."""
        cd = self.cd_on if burning else self.cd_off
        if self.mach is None:
            return float(cd)
        return float(np.interp(mach, self.mach, cd))

    @property
    def zero(self) -> bool:
        """Whether the stage has no drag at all (every CD is 0)."""
        return bool(np.all(np.asarray(self.cd_off) == 0.0) and np.all(np.asarray(self.cd_on) == 0.0))


def stage_drag(stage: Stage) -> StageDrag:
    """The drag coefficient of ``stage`` scaled by its ``cd_scale``."""
    a = stage.aero
    if isinstance(a, DragProfile):
        on = a.cd if a.cd_power_on is None else a.cd_power_on  # set by DragProfile itself
        k = stage.cd_scale
        if k == 1.0:
            return StageDrag(a.mach, a.cd, on, a.mach_step)
        return StageDrag(a.mach, a.cd * k, on * k, a.mach_step)
    if isinstance(a, ConstantCD):
        cd = a.cd * stage.cd_scale
        return StageDrag(None, cd, cd)
    raise TypeError(f"unknown aerodynamics {a!r}")
