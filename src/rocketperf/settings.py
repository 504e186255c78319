"""How a run is integrated and when it stops."""
from __future__ import annotations

import math
from dataclasses import dataclass
from enum import IntEnum

from rocketperf.errors import InputError
from rocketperf.integrate.tableaux import DEFAULT_METHOD, METHODS
from rocketperf.models._checks import non_negative, positive, real


class Until(IntEnum):
    """The event that ends a run (``simulation.until``, ``--until``); the compiled core sees the code."""

    IMPACT = 0
    APOGEE = 1
    BURNOUT = 2  # of the final stage
    ORBIT = 3


#: The names of :class:`Until`, as written in files and on the command line.
UNTIL_CHOICES = tuple(u.name.lower() for u in Until)


@dataclass(frozen=True, kw_only=True)
class Settings:
    """Integration settings.

    Attributes
    ----------
    method : str  a name in :data:`rocketperf.integrate.tableaux.METHODS`
    step : float  [s] step of the fixed-step methods (first trial step of adaptive ones)
    rtol, atol : float  tolerances of the adaptive methods
    orbit_rtol, orbit_atol : float  tolerances once in orbit (a coast of many orbits must not
        drift: energy and angular momentum hold to 1e-9 relative over several orbits)
    max_time : float  [s] the run stops here at the latest (thesis: 8000 s)
    until : str  one of impact, apogee, burnout (final stage), orbit
    min_perigee : float  [m] above sea level for a run to count as in orbit
    max_step : float  [s] largest step of the adaptive methods (inf: no limit)
    record : bool  keep the time series (False: events and maxima only)
    max_steps : int  safety limit on the number of steps
    output_step : float  [s] interval of the time series of the adaptive methods, read from
        their own interpolant (it does not change the steps, so not the answer); the fixed-step
        methods record their steps
    max_points : int  most points of the time series kept: when full, every other point is
        dropped and the interval doubled (memory stays flat however long the run)
    """

    method: str = DEFAULT_METHOD
    step: float = 0.01
    rtol: float = 1e-6
    atol: float = 1e-6
    orbit_rtol: float = 1e-11
    orbit_atol: float = 1e-11
    max_time: float = 8000.0
    until: str = "impact"
    min_perigee: float = 100_000.0
    max_step: float = math.inf
    record: bool = True
    max_steps: int = 20_000_000
    output_step: float = 0.05
    max_points: int = 100_000

    def __post_init__(self) -> None:
        name = str(self.method).lower()
        if name not in METHODS:
            raise InputError(f"simulation.method: unknown method {self.method!r}; "
                             f"choose one of {', '.join(METHODS)}")
        object.__setattr__(self, "method", name)
        for key in ("step", "rtol", "atol", "orbit_rtol", "orbit_atol", "max_time", "output_step"):
            object.__setattr__(self, key, positive(f"simulation.{key}", getattr(self, key)))
        object.__setattr__(self, "min_perigee", non_negative("simulation.min_perigee", self.min_perigee))
        max_step = real(self.max_step)
        if max_step is None or not max_step > 0:  # inf allowed: no limit
            raise InputError(f"simulation.max_step: must be > 0, got {self.max_step!r}")
        object.__setattr__(self, "max_step", max_step)
        for key in ("max_steps", "max_points"):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int) or value < (16 if key == "max_points" else 1):
                least = 16 if key == "max_points" else 1
                raise InputError(f"simulation.{key}: must be a whole number >= {least}, got {value!r}")
        if self.until not in UNTIL_CHOICES:
            raise InputError(f"simulation.until: got {self.until!r}; choose one of {', '.join(UNTIL_CHOICES)}")
