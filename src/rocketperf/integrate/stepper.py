"""One explicit Runge-Kutta step for any tableau, and the error norm of embedded pairs.

The step evaluates :func:`rocketperf.dynamics.rates` (called directly rather
than passed in, so that numba can cache the compiled code on disk).  ``K`` has one row more than
the tableau has stages: ``K[0]`` holds f(t, y) on entry, ``K[s]`` holds
f(t + h, y_new) on exit (first-same-as-last: it is the next step's ``K[0]``).
"""
from __future__ import annotations

import math

import numpy as np

from rocketperf._jit import Args, Array, jit
from rocketperf.dynamics import rates


@jit
def rk_step(args: Args, t: float, y: Array, h: float, A: Array, b: Array, c: Array, K: Array, tmp: Array,
            y_new: Array) -> None:
    """Advance ``y`` by ``h``: ``y_new = y + h sum_i b_i K_i``; fills ``K``."""
    s = b.shape[0]
    n = y.shape[0]
    for i in range(1, s):
        for j in range(n):
            acc = 0.0
            for m in range(i):
                acc += A[i, m] * K[m, j]
            tmp[j] = y[j] + h * acc
        rates(t + c[i] * h, tmp, K[i], args)
    for j in range(n):
        acc = 0.0
        for i in range(s):
            acc += b[i] * K[i, j]
        y_new[j] = y[j] + h * acc
    rates(t + h, y_new, K[s], args)


@jit
def error_norm(K: Array, h: float, e: Array, e3: Array, y: Array, y_new: Array, rtol: float,
               atol: float) -> float:
    """RMS norm of the local error estimate scaled by ``atol + rtol |y|``.

    With ``e3`` non-empty this is Hairer's DOP853 estimate combining the
    fifth- and third-order error formulas; otherwise ``h sum_i e_i K_i``.
    """
    n = y.shape[0]
    s = e.shape[0]
    n5 = 0.0
    n3 = 0.0
    for j in range(n):
        sc = atol + rtol * max(abs(y[j]), abs(y_new[j]))
        a5 = 0.0
        a3 = 0.0
        for i in range(s):
            a5 += e[i] * K[i, j]
        if e3.shape[0] > 0:
            for i in range(s):
                a3 += e3[i] * K[i, j]
        n5 += (a5 / sc) ** 2
        n3 += (a3 / sc) ** 2
    if e3.shape[0] == 0:
        return abs(h) * math.sqrt(n5 / n)
    if n5 == 0.0 and n3 == 0.0:
        return 0.0
    return abs(h) * n5 / math.sqrt((n5 + 0.01 * n3) * n)


@jit
def step_factor(err: float, error_order: int, rejected: bool) -> float:
    """Step-size multiplier after a step with error norm ``err`` (safety 0.9, in [0.2, 10])."""
    if err == 0.0:
        f = 10.0
    else:
        f = min(6.0, max(0.333, 0.9 * err ** (-1.0 / (error_order + 1))))
    if rejected:
        f = min(1.0, f)
    return f


def empty() -> np.ndarray:
    """An empty float array (no second error estimator)."""
    return np.zeros(0)
