"""The one numba decorator of the package.

``cache=True`` keeps the compiled code on disk (the first run compiles for
about 15 s, later runs load it in a fraction of a second); ``error_model="numpy"``
lets a division by zero give inf/nan instead of a Python exception check on
every division.  Nothing in the core divides by zero on purpose: the guards
are explicit.  The small functions of the right-hand side use ``jit_inline``:
inlined at numba-IR level into :func:`rocketperf.dynamics.rates`, which made a
flight 1.75x faster (0.77 -> 0.44 ms for rrc-2018, see docs/performance.md).
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeAlias, TypeVar, cast

import numpy as np
import numpy.typing as npt
from numba import njit

#: What the compiled functions take and return, for the type checker (numba types them itself).
Array: TypeAlias = npt.NDArray[np.float64]
#: The run's constants as the right-hand side receives them (see rocketperf.dynamics).
Args: TypeAlias = tuple[Array, ...]

F = TypeVar("F", bound=Callable[..., Any])

_JIT = njit(cache=True, error_model="numpy")
_JIT_INLINE = njit(cache=True, error_model="numpy", inline="always")


def jit(func: F) -> F:
    """Compile ``func`` (nopython, cached); its signature stays the one the type checker sees."""
    return cast(F, _JIT(func))


def jit_inline(func: F) -> F:
    """:func:`jit`, for the small functions of the right-hand side: inlined into their callers."""
    return cast(F, _JIT_INLINE(func))
