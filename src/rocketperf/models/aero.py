"""Aerodynamics of one stage: a Mach -> CD profile (linear, ends held) or a constant CD."""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from rocketperf._jit import jit_inline
from rocketperf.errors import InputError
from rocketperf.models._checks import non_negative
from rocketperf.models._tables import table_value, uniform_step
from rocketperf.models.limits import implausible_at, plausible


@dataclass(frozen=True, kw_only=True, eq=False)
class DragProfile:
    """CD against Mach.  ``cd_power_on`` (motor burning) defaults to ``cd``."""

    mach: np.ndarray
    cd: np.ndarray
    cd_power_on: np.ndarray | None = None
    name: str = "drag profile"

    def __post_init__(self) -> None:
        m = np.asarray(self.mach, dtype=np.float64)
        off = np.asarray(self.cd, dtype=np.float64)
        on = off if self.cd_power_on is None else np.asarray(self.cd_power_on, dtype=np.float64)
        where = self.name
        if m.ndim != 1 or len(m) < 1 or m.shape != off.shape or on.shape != off.shape:
            raise InputError(f"{where}: needs at least one (Mach, CD) row, all columns of equal length")
        if not all(np.all(np.isfinite(a)) for a in (m, off, on)):
            raise InputError(f"{where}: Mach and CD must be finite numbers")
        bad = np.nonzero(np.diff(m) <= 0)[0]
        if len(bad):
            i = int(bad[0]) + 1
            raise InputError(f"{where}: Mach must increase, row {i + 1} (Mach {m[i]:g}) follows Mach {m[i - 1]:g}")
        if m[0] < 0 or np.any(off < 0) or np.any(on < 0):
            raise InputError(f"{where}: Mach and CD must be >= 0")
        implausible_at(where, m, "Mach number", "Mach of row")
        implausible_at(where, off, "drag coefficient", "CD of row")
        implausible_at(where, on, "drag coefficient", "power-on CD of row")
        object.__setattr__(self, "mach", m)
        object.__setattr__(self, "cd", off)
        object.__setattr__(self, "cd_power_on", on)

    @cached_property
    def mach_step(self) -> float:
        """The Mach spacing of evenly spaced rows, else 0 (:func:`uniform_step`; computed once)."""
        return uniform_step(self.mach)


@dataclass(frozen=True, kw_only=True)
class ConstantCD:
    """A drag coefficient that does not change with Mach."""

    cd: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "cd", plausible("cd", non_negative("cd", self.cd), "drag coefficient"))


Aero = DragProfile | ConstantCD


@jit_inline
def table_cd(mach: float, data: np.ndarray, x0: int, y0: int, n: int, step: float) -> float:
    """CD at ``mach`` from a table of ``n`` rows in ``data`` (Mach at ``x0``, CD at ``y0``):
    linear between rows, ends held (thesis corrections 2.6-2.7).

    ``step`` > 0 says the rows are evenly spaced by ``step`` in Mach (found by
    :func:`uniform_step`): the row is then found by division, not by search.
    """
    return table_value(mach, data, x0, y0, n, step)


__all__ = ["Aero", "ConstantCD", "DragProfile", "table_cd", "uniform_step"]
