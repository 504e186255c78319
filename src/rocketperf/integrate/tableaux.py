"""Every Runge-Kutta method as a Butcher tableau: data, not code.

Fixed-step methods carry ``A``, ``b``, ``c`` and their ``order``.  Embedded
pairs add the error weights.  The stepping loop lives in
:mod:`rocketperf.integrate.stepper`; a new method is one new entry in
:data:`METHODS`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from math import sqrt

import numpy as np

from rocketperf.integrate import dop853_coefficients as _dop


@dataclass(frozen=True, kw_only=True)
class Tableau:
    """An explicit Runge-Kutta method.

    Attributes
    ----------
    name : str
    title : str
        Human-readable name.
    A, b, c : ndarray
        Butcher coefficients (``A`` strictly lower triangular).
    order : int
        Order of the solution formula (global error O(h^order)).
    adaptive : bool
        True for embedded pairs with an error estimate.
    error_order : int
        Order of the error estimator (adaptive only).
    e : ndarray
        Error weights over the stages plus the FSAL stage ``f(t+h, y_new)``;
        for DOP853 these are E5 and ``e3`` holds E3 (Hairer's two-estimate norm).
    interpolant : str
        The method's own dense output: ``"none"`` (fixed-step methods: their records are
        their steps), ``"rk45"`` (Dormand-Prince's quartic, SciPy's ``P``: ``dense_P``) or
        ``"dop853"`` (Hairer's degree-7 CONTD8: three more stages ``dense_A``/``dense_c`` and
        the weights ``dense_D``).
    """

    name: str
    title: str
    A: np.ndarray
    b: np.ndarray
    c: np.ndarray
    order: int
    adaptive: bool = False
    error_order: int = 0
    e: np.ndarray = field(default_factory=lambda: np.zeros(0))
    e3: np.ndarray = field(default_factory=lambda: np.zeros(0))
    interpolant: str = "none"
    dense_A: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    dense_c: np.ndarray = field(default_factory=lambda: np.zeros(0))
    dense_D: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    dense_P: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))

    @property
    def stages(self) -> int:
        return len(self.b)


def _t(rows: list[list[float]]) -> np.ndarray:
    n = len(rows)
    a = np.zeros((n, n))
    for i, row in enumerate(rows):
        a[i, : len(row)] = row
    return a


S5 = sqrt(5.0)

EULER = Tableau(name="euler", title="Forward Euler", A=_t([[]]), b=np.array([1.0]),
                c=np.array([0.0]), order=1)

MIDPOINT = Tableau(name="midpoint", title="Explicit midpoint", A=_t([[], [0.5]]),
                   b=np.array([0.0, 1.0]), c=np.array([0.0, 0.5]), order=2)

# Kutta's third-order method (thesis Eqs. 2.11-2.14, with the step restored: thesis correction 1.1, docs/thesis-corrections.md).
KUTTA3 = Tableau(name="kutta3", title="Kutta 3-stage (thesis)", A=_t([[], [0.5], [-1.0, 2.0]]),
                 b=np.array([1 / 6, 2 / 3, 1 / 6]), c=np.array([0.0, 0.5, 1.0]), order=3)

RK4 = Tableau(name="rk4", title="Classical Runge-Kutta 4", A=_t([[], [0.5], [0.0, 0.5], [0.0, 0.0, 1.0]]),
              b=np.array([1 / 6, 1 / 3, 1 / 3, 1 / 6]), c=np.array([0.0, 0.5, 0.5, 1.0]), order=4)

# Ralston (1962) minimum-error fourth-order method, exact coefficients; the thesis
# (num_int.m, method 5) lists them rounded to 8 digits (0.4, 0.45573725, ...).
RALSTON4 = Tableau(
    name="ralston4",
    title="Ralston 4th order",
    A=_t([
        [],
        [0.4],
        [(-2889 + 1428 * S5) / 1024, (3785 - 1620 * S5) / 1024],
        [(-3365 + 2094 * S5) / 6040, (-975 - 3046 * S5) / 2552, (467040 + 203968 * S5) / 240845],
    ]),
    b=np.array([(263 + 24 * S5) / 1812, (125 - 1000 * S5) / 3828,
                (3426304 + 1661952 * S5) / 5924787, (30 - 4 * S5) / 123]),
    c=np.array([0.0, 0.4, 7 / 8 - 3 * S5 / 16, 1.0]),
    order=4,
)

# Butcher's fifth-order method (thesis Eqs. 2.15-2.21).
BUTCHER5 = Tableau(
    name="butcher5",
    title="Butcher 5th order",
    A=_t([[], [1 / 4], [1 / 8, 1 / 8], [0.0, -1 / 2, 1.0], [3 / 16, 0.0, 0.0, 9 / 16],
          [-3 / 7, 2 / 7, 12 / 7, -12 / 7, 8 / 7]]),
    b=np.array([7, 0, 32, 12, 32, 7]) / 90,
    c=np.array([0.0, 1 / 4, 1 / 4, 1 / 2, 3 / 4, 1.0]),
    order=5,
)

# Dormand & Prince (1980) 5(4) pair, as in scipy's RK45.
RK45 = Tableau(
    name="rk45",
    title="Dormand-Prince 5(4), adaptive",
    A=_t([[], [1 / 5], [3 / 40, 9 / 40], [44 / 45, -56 / 15, 32 / 9],
          [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
          [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]]),
    b=np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]),
    c=np.array([0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0]),
    order=5,
    adaptive=True,
    error_order=4,
    e=np.array([-71 / 57600, 0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40]),
    interpolant="rk45",
    # SciPy's RK45.P (scipy/integrate/_ivp/rk.py, BSD-3-Clause, as dop853_coefficients.py):
    # y(t + x h) = y + h sum_j (K^T P)[:, j] x^(j+1) over the 6 stages and the FSAL stage.
    dense_P=np.array([
        [1, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
        [0, 0, 0, 0],
        [0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
        [0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
        [0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
        [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
        [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]]),
)

DOP853 = Tableau(
    name="dop853",
    title="Dormand-Prince 8(5,3), adaptive",
    A=_dop.A[:12, :12].copy(),
    b=_dop.B.copy(),
    c=_dop.C[:12].copy(),
    order=8,
    adaptive=True,
    error_order=7,
    e=_dop.E5.copy(),
    e3=_dop.E3.copy(),
    interpolant="dop853",
    dense_A=_dop.A[13:16, :16].copy(),
    dense_c=_dop.C[13:16].copy(),
    dense_D=_dop.D.copy(),
)

#: Every method by name; the first adaptive entry, DOP853, is the default.
METHODS: dict[str, Tableau] = {
    t.name: t for t in (DOP853, RK45, EULER, MIDPOINT, KUTTA3, RK4, RALSTON4, BUTCHER5)
}
DEFAULT_METHOD = "dop853"


def get_method(name: str) -> Tableau:
    """The tableau called ``name`` (case-insensitive); ValueError lists the choices."""
    try:
        return METHODS[name.lower()]
    except KeyError:
        raise ValueError(f"unknown method {name!r}; choose one of {', '.join(METHODS)}") from None
