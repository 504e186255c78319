"""Linear interpolation in a table stored inside a flat array, its ends held (compiled, inlined).

The compiled core keeps every table of a run (thrust curves, drag tables, the wind profile,
attitude programs) in one flat float array; a table is a column of ``n`` abscissae at
``x0`` and a column of ordinates at ``y0``.
"""
from __future__ import annotations

import numpy as np

from rocketperf._jit import jit_inline


@jit_inline
def table_row(x: float, data: np.ndarray, x0: int, n: int, step: float) -> int:
    """Index ``lo`` in ``0 .. n - 2`` with ``xs[lo] <= x < xs[lo + 1]`` (clamped at the ends).

    ``step`` > 0 says the abscissae are evenly spaced by ``step``: the row is then found by a
    division, not by a search.
    """
    if step > 0.0:
        lo = int((x - data[x0]) / step)
        return min(max(lo, 0), n - 2)
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if data[x0 + mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo


@jit_inline
def table_value(x: float, data: np.ndarray, x0: int, y0: int, n: int, step: float) -> float:
    """The ordinate at ``x``: linear between rows, the first/last value held outside."""
    if n == 1 or x <= data[x0]:
        return float(data[y0])
    if x >= data[x0 + n - 1]:
        return float(data[y0 + n - 1])
    lo = table_row(x, data, x0, n, step)
    xa, xb = data[x0 + lo], data[x0 + lo + 1]
    w = (x - xa) / (xb - xa)
    return float(data[y0 + lo] + w * (data[y0 + lo + 1] - data[y0 + lo]))


def uniform_step(x: np.ndarray) -> float:
    """The spacing of ``x`` when its values are evenly spaced (to 1e-9 relative), else 0."""
    if len(x) < 3:
        return 0.0
    d = np.diff(x)
    return float(d[0]) if np.all(np.abs(d - d[0]) <= 1e-9 * d[0]) else 0.0
