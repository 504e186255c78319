"""rocketperf: flight performance of single- and multi-stage rockets.

A point-mass model in three dimensions over a spherical, rotating planet, with wind, whose
planar case is the 2-D gravity-turn model of Chang (2020, with ERRATA), integrated with a
choice of Runge-Kutta methods, up to and including orbit.

>>> from rocketperf import simulate                    # doctest: +SKIP
>>> from rocketperf.io.config import load_vehicle      # doctest: +SKIP
"""
from importlib.metadata import version as _version

from rocketperf.errors import InputError
from rocketperf.models.aero import ConstantCD, DragProfile
from rocketperf.models.propulsion import ConstantThrust, ThrustCurve, ThrustToWeight
from rocketperf.models.recovery import RecoveryDevice
from rocketperf.models.site import InFlight, Launch, Planet, Site
from rocketperf.models.vehicle import Stage, Vehicle
from rocketperf.result import Event, Flight, Orbit
from rocketperf.settings import Settings
from rocketperf.simulation import FlightError, simulate

#: The installed distribution's version: pyproject.toml is the one place it is written.
__version__ = _version("rocketperf")

__all__ = [
    "ConstantCD",
    "ConstantThrust",
    "DragProfile",
    "Event",
    "Flight",
    "FlightError",
    "InFlight",
    "InputError",
    "Launch",
    "Orbit",
    "Planet",
    "RecoveryDevice",
    "Settings",
    "Site",
    "Stage",
    "ThrustCurve",
    "ThrustToWeight",
    "Vehicle",
    "__version__",
    "simulate",
]
