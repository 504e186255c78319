"""Validation helpers shared by the model dataclasses (errors name the field)."""
from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np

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


#: Longest repr of a value that a message shows (longer ones are cut, see :func:`shown`).
SHOWN_WIDTH = 60
#: Digits of an integer that a message still writes out.
_SHOWN_DIGITS = 20


def shown(value: object) -> str:
    """``repr(value)`` for a message, kept short.

    An integer of more than 20 digits is described (``an integer of 400 digits``: Python
    cannot even write out one of more than 4300), any other repr longer than
    :data:`SHOWN_WIDTH` characters is cut with ``...``.
    """
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        big = int(value)
        if abs(big) >= 10 ** _SHOWN_DIGITS:
            sign = "a negative" if big < 0 else "an"
            digits = str(len(str(abs(big)))) if big.bit_length() < 14_000 else "more than 4000"
            return f"{sign} integer of {digits} digits"
    try:
        text = repr(value)
    except ValueError:  # pragma: no cover - an object whose repr fails
        text = f"<{type(value).__name__}>"
    return text if len(text) <= SHOWN_WIDTH else text[:SHOWN_WIDTH - 3] + "..."


class _Shown:
    """Stands for a value in a message template: its ``{value!r}`` is :func:`shown`."""

    def __init__(self, value: object) -> None:
        self.value = value

    def __repr__(self) -> str:
        return shown(self.value)

    __str__ = __repr__


def finite(where: str, value: object, *, not_number: str = "expected a number, got {value!r}",
           not_finite: str = "must be a finite number, got {value!r}") -> float:
    """``value`` as a float; InputError unless it is a finite real number (see :func:`real`).

    The message is ``where: `` and ``not_number`` or ``not_finite``, in which ``{value!r}``
    stands for the value, shortened by :func:`shown` (a caller that reads numbers its own way
    words them its own way).  An integer beyond the float range is "too large" whatever the
    template.
    """
    x = real(value)
    if x is None:
        raise InputError(f"{where}: " + not_number.format(value=_Shown(value)))
    if not math.isfinite(x):
        if isinstance(value, numbers.Integral):
            raise InputError(f"{where}: {shown(value)} is too large; expected a finite number "
                             f"(at most about 1.8e308)")
        raise InputError(f"{where}: " + not_finite.format(value=_Shown(value)))
    return x


def positive(where: str, value: float) -> float:
    x = finite(where, value)
    if x <= 0:
        raise InputError(f"{where}: must be > 0, got {shown(value)}")
    return x


def non_negative(where: str, value: float) -> float:
    x = finite(where, value)
    if x < 0:
        raise InputError(f"{where}: must be >= 0, got {shown(value)}")
    return x


def in_range(where: str, value: float, low: float, high: float, *, low_open: bool = False) -> float:
    x = finite(where, value)
    if (x <= low if low_open else x < low) or x > high:
        bracket = "(" if low_open else "["
        raise InputError(f"{where}: must be in {bracket}{low:g}, {high:g}], got {shown(value)}")
    return x


def table_columns(owner: Any, fields: tuple[str, ...], where: str, row: str, numbers_are: str,
                  unit: str) -> tuple[np.ndarray, ...]:
    """The columns ``fields`` of the frozen dataclass ``owner`` as checked 1-D float arrays, set
    back on it: at least one row, equal lengths, finite, the first column increasing.

    ``row`` names a row's columns in the message ("time, elevation, azimuth"), ``numbers_are``
    what must be finite ("times and angles"), ``unit`` the first column's unit.
    """
    cols = tuple(np.atleast_1d(np.asarray(getattr(owner, f), dtype=np.float64)) for f in fields)
    key = cols[0]
    if key.ndim != 1 or len(key) < 1 or any(c.shape != key.shape for c in cols):
        raise InputError(f"{where}: needs at least one ({row}) row, all columns of equal length")
    if not all(np.all(np.isfinite(c)) for c in cols):
        raise InputError(f"{where}: {numbers_are} must be finite numbers")
    bad = np.nonzero(np.diff(key) <= 0)[0]
    if len(bad):
        i = int(bad[0]) + 1
        raise InputError(f"{where}: {fields[0]} must increase, row {i + 1} ({key[i]:g} {unit}) follows "
                         f"{key[i - 1]:g} {unit}")
    for f, c in zip(fields, cols, strict=True):
        object.__setattr__(owner, f, c)
    return cols
