"""One explicit Runge-Kutta step for any tableau, its error norm, and the methods' dense output.

The stages evaluate :func:`rocketperf.dynamics.rates` (called directly rather than passed in,
so that numba can cache the compiled code on disk); the stage loop and the error norm are
inlined into the flight driver, and ``rates`` takes the state as floats: the only array that
crosses a call in the inner loop is the run's table array.

The core sees a tableau as :class:`Tab`, in an *extended* form: row ``S`` of ``A`` holds the
weights ``b`` (``c[S] = 1``), so that stage ``S`` is the evaluation ``f(t + h, y_new)`` at the
step's end - the next step's first stage (first-same-as-last, for every method) - and the rows
after it are DOP853's three extra stages of its dense output.  ``K`` has a row for each.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from rocketperf._jit import Array, Record, jit, jit_inline
from rocketperf.dynamics import rates_into, rates_row
from rocketperf.integrate.tableaux import Tableau

#: Interpolant codes of :class:`Tab`.
NO_INTERPOLANT, RK45_INTERPOLANT, DOP853_INTERPOLANT = 0, 1, 2
_INTERPOLANTS = {"none": NO_INTERPOLANT, "rk45": RK45_INTERPOLANT, "dop853": DOP853_INTERPOLANT}
#: Rows of the dense-output coefficients (DOP853's polynomial has 7).
N_DENSE = 7


class Tab(NamedTuple):
    """A tableau as the compiled core reads it (see the module docstring)."""

    A: Array  # (S + 1 + X, S + 1 + X)
    c: Array  # S + 1 + X nodes
    e: Array  # error weights over stages 0 .. S (empty: a fixed-step method)
    e3: Array  # DOP853's second estimator (else empty)
    D: Array  # DOP853's dense-output weights (4, 16)
    P: Array  # RK45's dense-output weights (7, 4)
    stages: int  # S
    extra: int  # X: stages of the dense output beyond S
    adaptive: bool
    error_order: int
    interpolant: int


def core_tableau(tab: Tableau) -> Tab:
    """The extended form of ``tab`` (built once per method and kept: see :func:`get_tab`)."""
    s = tab.stages
    extra = tab.dense_A.shape[0] if tab.interpolant == "dop853" else 0
    size = s + 1 + extra
    A = np.zeros((size, size))
    A[:s, :s] = tab.A
    A[s, :s] = tab.b
    c = np.zeros(size)
    c[:s] = tab.c
    c[s] = 1.0
    if extra:
        A[s + 1:, : tab.dense_A.shape[1]] = tab.dense_A
        c[s + 1:] = tab.dense_c
    D = tab.dense_D if tab.interpolant == "dop853" else np.zeros((0, 0))
    P = tab.dense_P if tab.interpolant == "rk45" else np.zeros((0, 0))
    return Tab(A, c, tab.e.copy(), tab.e3.copy(), np.ascontiguousarray(D), np.ascontiguousarray(P), s, extra,
               tab.adaptive, tab.error_order, _INTERPOLANTS[tab.interpolant])


_TABS: dict[str, Tab] = {}


def get_tab(tab: Tableau) -> Tab:
    """:func:`core_tableau` of ``tab``, built on first use."""
    out = _TABS.get(tab.name)
    if out is None:
        out = _TABS[tab.name] = core_tableau(tab)
    return out


@jit_inline
def stage_rates(t: float, y: Array, h: float, A: Array, c: Array, K: Array, tmp: Array, i0: int, i1: int,
                env: Record, stages: np.ndarray, md: Record, data: Array, aux: Array) -> None:
    """Stages ``i0 .. i1 - 1`` of a step of size ``h`` from (t, y): ``K[i] = f(t + c_i h, y + h sum A_ij K_j)``.

    After stage ``S`` (``i1 = S + 1``) ``tmp`` holds ``y_new`` and ``aux`` the outputs there
    (only the last stage writes ``aux``).
    """
    n = y.shape[0]
    for i in range(i0, i1):
        for j in range(n):
            acc = 0.0
            for m in range(i):
                acc += A[i, m] * K[m, j]
            tmp[j] = y[j] + h * acc
        if i == i1 - 1:
            rates_into(t + c[i] * h, tmp, K, i, env, stages, md, data, aux)
        else:
            rates_row(t + c[i] * h, tmp, K, i, env, stages, md, data)


@jit
def stages_call(t: float, y: Array, h: float, A: Array, c: Array, K: Array, tmp: Array, i0: int, i1: int,
                env: Record, stages: np.ndarray, md: Record, data: Array, aux: Array) -> None:
    """:func:`stage_rates` as a function call: one compiled copy for the places outside the inner
    loop (re-stepping to an event, the dense output's extra stages)."""
    stage_rates(t, y, h, A, c, K, tmp, i0, i1, env, stages, md, data, aux)


@jit_inline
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
    has3 = e3.shape[0] > 0
    for j in range(n):
        sc = atol + rtol * max(abs(y[j]), abs(y_new[j]))
        a5 = 0.0
        a3 = 0.0
        for i in range(s):
            a5 += e[i] * K[i, j]
        if has3:
            for i in range(s):
                a3 += e3[i] * K[i, j]
        n5 += (a5 / sc) ** 2
        n3 += (a3 / sc) ** 2
    if not has3:
        return abs(h) * math.sqrt(n5 / n)
    if n5 == 0.0 and n3 == 0.0:
        return 0.0
    return abs(h) * n5 / math.sqrt((n5 + 0.01 * n3) * n)


@jit_inline
def step_factor(err: float, error_order: int, rejected: bool) -> float:
    """Step-size multiplier after a step with error norm ``err`` (safety 0.9, in [0.333, 6])."""
    if err == 0.0:
        f = 10.0
    else:
        f = min(6.0, max(0.333, 0.9 * err ** (-1.0 / (error_order + 1))))
    if rejected:
        f = min(1.0, f)
    return f


@jit
def dense_coefficients(tab: Tab, t: float, y: Array, y_new: Array, h: float, K: Array, tmp: Array, F: Array,
                       env: Record, stages: np.ndarray, md: Record, data: Array, aux: Array) -> None:
    """The coefficients ``F`` of the interpolant over the step (t, y) -> (t + h, y_new).

    DOP853 (SciPy's ``_dense_output_impl``): three more stages, then ``F[0] = dy``,
    ``F[1] = h f0 - dy``, ``F[2] = 2 dy - h (f0 + f1)``, ``F[3:] = h D K``.  RK45: ``F[j] = K^T P[:, j]``.
    ``aux`` is overwritten (by the extra stages).
    """
    n = y.shape[0]
    s = tab.stages
    if tab.interpolant == DOP853_INTERPOLANT:
        stages_call(t, y, h, tab.A, tab.c, K, tmp, s + 1, s + 1 + tab.extra, env, stages, md, data, aux)
        nk = tab.D.shape[1]
        for j in range(n):
            dy = y_new[j] - y[j]
            F[0, j] = dy
            F[1, j] = h * K[0, j] - dy
            F[2, j] = 2.0 * dy - h * (K[s, j] + K[0, j])
            for p in range(tab.D.shape[0]):
                acc = 0.0
                for i in range(nk):
                    acc += tab.D[p, i] * K[i, j]
                F[3 + p, j] = h * acc
    else:
        for p in range(4):
            for j in range(n):
                acc = 0.0
                for i in range(s + 1):
                    acc += K[i, j] * tab.P[i, p]
                F[p, j] = acc


@jit_inline
def dense_value(tab: Tab, x: float, y: Array, h: float, F: Array, out: Array) -> None:
    """The interpolant at ``t + x h`` (x in [0, 1]) into ``out``."""
    n = y.shape[0]
    if tab.interpolant == DOP853_INTERPOLANT:
        # SciPy's Dop853DenseOutput: Horner in x and (1 - x) over F reversed
        for j in range(n):
            acc = 0.0
            for i in range(N_DENSE):
                acc += F[N_DENSE - 1 - i, j]
                if i % 2 == 0:
                    acc *= x
                else:
                    acc *= 1.0 - x
            out[j] = y[j] + acc
    else:
        for j in range(n):
            acc = 0.0
            xp = 1.0
            for p in range(4):
                xp *= x
                acc += F[p, j] * xp
            out[j] = y[j] + h * acc
