"""Aerodynamics of one stage: a Mach -> CD profile (linear, ends held) or a constant CD."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocketperf._jit import jit_inline
from rocketperf.errors import InputError
from rocketperf.models._checks import non_negative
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


@dataclass(frozen=True, kw_only=True)
class ConstantCD:
    """A drag coefficient that does not change with Mach."""

    cd: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "cd", plausible("cd", non_negative("cd", self.cd), "drag coefficient"))


Aero = DragProfile | ConstantCD


@jit_inline
def table_cd(mach: float, machs: np.ndarray, cds: np.ndarray, start: int, n: int,
             step: float) -> float:
    """CD at ``mach`` from rows ``start:start+n``: linear between rows, ends held (ERRATA drag.m).

    ``step`` > 0 says the rows are evenly spaced by ``step`` in Mach (found by
    :func:`uniform_step`): the row is then found by division, not by search.
    """
    if mach <= machs[start]:
        return float(cds[start])
    last = start + n - 1
    if mach >= machs[last]:
        return float(cds[last])
    if step > 0.0:
        lo = min(start + int((mach - machs[start]) / step), last - 1)
        w = (mach - machs[lo]) / (machs[lo + 1] - machs[lo])
        return float(cds[lo] + w * (cds[lo + 1] - cds[lo]))
    lo, hi = start, last
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if machs[mid] <= mach:
            lo = mid
        else:
            hi = mid
    w = (mach - machs[lo]) / (machs[hi] - machs[lo])
    return float(cds[lo] + w * (cds[hi] - cds[lo]))


def uniform_step(mach: np.ndarray) -> float:
    """The Mach spacing when the rows are evenly spaced (to 1e-9 relative), else 0."""
    if len(mach) < 3:
        return 0.0
    d = np.diff(mach)
    return float(d[0]) if np.all(np.abs(d - d[0]) <= 1e-9 * d[0]) else 0.0
