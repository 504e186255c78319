"""Validation helpers shared by the model dataclasses (errors name the field)."""
from __future__ import annotations

import math
import numbers

from rocketperf.errors import InputError


def real(value: object) -> float | None:
    """``value`` as a float when it is a real number, else None: the one rule of what a number is.

    Python ``int`` and ``float`` and numpy's integer and floating scalars (``np.float32``,
    ``np.int64``, ...) are numbers; ``bool`` and ``np.bool_`` are not, nor are strings.  The
    float may be inf or nan (an int too large for a float gives +-inf): check it with
    :func:`math.isfinite`, or use :func:`finite`.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return None
    try:
        return float(value)
    except OverflowError:  # an int beyond the float range
        return -math.inf if value < 0 else math.inf


def finite(where: str, value: object, *, not_number: str = "expected a number, got {value!r}",
           not_finite: str = "must be a finite number, got {value!r}") -> float:
    """``value`` as a float; InputError unless it is a finite real number (see :func:`real`).

    The message is ``where: `` and ``not_number`` or ``not_finite``, in which ``{value!r}``
    stands for the value (a caller that reads numbers its own way words them its own way).
    """
    x = real(value)
    if x is None:
        raise InputError(f"{where}: " + not_number.format(value=value))
    if not math.isfinite(x):
        raise InputError(f"{where}: " + not_finite.format(value=value))
    return x


def positive(where: str, value: float) -> float:
    x = finite(where, value)
    if x <= 0:
        raise InputError(f"{where}: must be > 0, got {value!r}")
    return x


def non_negative(where: str, value: float) -> float:
    x = finite(where, value)
    if x < 0:
        raise InputError(f"{where}: must be >= 0, got {value!r}")
    return x


def in_range(where: str, value: float, low: float, high: float, *, low_open: bool = False) -> float:
    x = finite(where, value)
    if (x <= low if low_open else x < low) or x > high:
        bracket = "(" if low_open else "["
        raise InputError(f"{where}: must be in {bracket}{low:g}, {high:g}], got {value!r}")
    return x
