"""The one numba decorator of the package.

``cache=True`` keeps the compiled code on disk (the first run compiles for
about 15 s, later runs load it in a fraction of a second); ``error_model="numpy"``
lets a division by zero give inf/nan instead of a Python exception check on
every division.  Nothing in the core divides by zero on purpose: the guards
are explicit.  The small functions of the right-hand side use ``jit_inline``:
inlined at numba-IR level into :func:`rocketperf.dynamics.rates`, which made a
flight 1.75x faster (0.77 -> 0.44 ms for rrc-2018, see docs/performance.md).

numba checks a cached function against its own file only, but the core's functions inline
functions of other files (``rk_step`` in ``integrate/stepper.py`` inlines the right-hand side
of ``dynamics.py``): an edit of one file could leave stale compiled physics in the cache of
another.  So the cache is keyed on the whole core: :func:`_drop_stale_cache` hashes the source
of every compiled module and, when the hash differs from the one stored beside the cache,
removes the package's cached machine code before anything is compiled or loaded.
"""
from __future__ import annotations

import contextlib
import hashlib
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeAlias, TypeVar, cast

import numpy as np
import numpy.typing as npt
from numba import njit

#: What the compiled functions take and return, for the type checker (numba types them itself).
Array: TypeAlias = npt.NDArray[np.float64]
#: The run's constants as the right-hand side receives them (see rocketperf.dynamics).
Args: TypeAlias = tuple[Array, ...]

F = TypeVar("F", bound=Callable[..., Any])

_PACKAGE = Path(__file__).resolve().parent
#: The modules whose functions are compiled (each imports this one), relative to the package.
CORE_SOURCES = ("_jit.py", "_signals.py", "dynamics.py", "flight.py", "integrate/stepper.py",
                "models/aero.py", "models/atmosphere.py", "models/gravity.py", "models/orbit.py",
                "models/propulsion.py", "models/us1976.py")


def core_hash() -> str:
    """SHA-256 of the compiled modules' sources, in :data:`CORE_SOURCES` order."""
    digest = hashlib.sha256()
    for name in CORE_SOURCES:
        digest.update(name.encode())
        digest.update((_PACKAGE / name).read_bytes())
    return digest.hexdigest()


def _drop_stale_cache() -> None:
    """Remove numba's cached code of the package when the core's sources changed since it was made.

    Best effort: a package folder that cannot be written (a system install) has no cache to
    spoil, as numba cannot write one there either.
    """
    stamp = _PACKAGE / "__pycache__" / "rocketperf-core.sha256"
    key = core_hash()
    with contextlib.suppress(OSError):
        if stamp.read_text() == key:
            return
    with contextlib.suppress(OSError):
        for cached in [*_PACKAGE.rglob("__pycache__/*.nbi"), *_PACKAGE.rglob("__pycache__/*.nbc")]:
            cached.unlink(missing_ok=True)
        stamp.parent.mkdir(exist_ok=True)
        stamp.write_text(key)


_drop_stale_cache()

_JIT = njit(cache=True, error_model="numpy")
_JIT_INLINE = njit(cache=True, error_model="numpy", inline="always")


def jit(func: F) -> F:
    """Compile ``func`` (nopython, cached); its signature stays the one the type checker sees."""
    return cast(F, _JIT(func))


def jit_inline(func: F) -> F:
    """:func:`jit`, for the small functions of the right-hand side: inlined into their callers."""
    return cast(F, _JIT_INLINE(func))
