"""Issue 2 test 5: every tableau is consistent and shows its nominal order."""
from __future__ import annotations

import math

import numpy as np
import pytest
from support import G0, stage, vertical_closed_form

from rocketperf import Launch, Planet, Settings, Site, Vehicle, simulate
from rocketperf.integrate.tableaux import METHODS, RALSTON4

REF = vertical_closed_form(4690.0, 197.0, 34.6, 24.0, G0)
COAST = 20.0  # [s] after burnout: the problem crosses the burnout discontinuity


@pytest.mark.parametrize("tab", METHODS.values(), ids=list(METHODS))
def test_consistency(tab):
    """Weights sum to 1, rows of A sum to c (as scipy's tests/test_rk.py checks), A explicit."""
    assert tab.b.sum() == pytest.approx(1.0, abs=1e-14)
    assert np.allclose(tab.A.sum(axis=1), tab.c, atol=1e-14)
    assert np.all(np.triu(tab.A) == 0.0)
    if tab.adaptive:  # the error weights estimate a difference of two solutions: they sum to 0
        assert tab.e.sum() == pytest.approx(0.0, abs=1e-14)


def test_ralston_matches_the_thesis_coefficients():
    """Exact Ralston (1962) coefficients round to the 8 digits of the thesis (num_int.m, method 5)."""
    thesis = [(RALSTON4.c[2], 0.45573725), (RALSTON4.A[2, 0], 0.29697761), (RALSTON4.A[2, 1], 0.15875964),
              (RALSTON4.A[3, 0], 0.21810040), (RALSTON4.A[3, 1], -3.05096516),
              (RALSTON4.A[3, 2], 3.83286476), (RALSTON4.b[0], 0.17476028), (RALSTON4.b[1], -0.55148066),
              (RALSTON4.b[2], 1.20553560), (RALSTON4.b[3], 0.17118478)]
    for exact, printed in thesis:
        # 2e-8, not 5e-9: the printed a41 = 0.21810040 (as in the usual tables) is 1.2e-8 above
        # the exact (-3365 + 2094 sqrt 5) / 6040 = 0.2181003882; all others round correctly.
        assert exact == pytest.approx(printed, abs=2e-8)


def _final(name: str, h: float) -> np.ndarray:
    """Final state of a smooth, nonlinear problem: vertical, CD 0.3 in an exponential atmosphere
    (no layers, no table kinks), inverse-square gravity, a burnout inside the interval."""
    f = simulate(Vehicle(stages=(stage(cd=0.3),)), Site(atmosphere="exponential"),
                 Launch(elevation=90.0), Planet(), Settings(method=name, step=h, max_time=REF["tb"] + COAST))
    return np.array([f.final.speed / REF["vbo"], f.final.altitude / REF["apex"]])


STEPS = {"euler": 0.02, "midpoint": 0.1, "kutta3": 0.2, "rk4": 0.2, "ralston4": 0.2, "butcher5": 0.4}


@pytest.mark.parametrize("name", list(STEPS))
def test_observed_order(name):
    """Observed order log2(|y(h) - y(h/2)| / |y(h/2) - y(h/4)|) within 0.2 of the nominal order
    (1, 2, 3, 4, 4, 5; thesis correction 1.2).  A drag-free vertical burn would not do: there v' depends
    on t alone, and Kutta's method becomes Simpson's rule, of order 4."""
    h = STEPS[name]
    y = [_final(name, h / 2 ** i) for i in range(4)]
    d = [np.linalg.norm(y[i] - y[i + 1]) for i in range(3)]
    orders = [math.log2(d[i] / d[i + 1]) for i in range(2)]
    assert all(abs(p - METHODS[name].order) < 0.2 for p in orders), orders
