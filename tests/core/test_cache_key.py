"""Issue 10: numba's disk cache is keyed on a hash of the compiled core's source files, so that
an edit of a model that another module's compiled function inlined never runs stale physics."""
from __future__ import annotations

import hashlib

from numba.core import caching

from rocketperf import _jit
from rocketperf.dynamics import rates
from rocketperf.models.atmosphere import air


def test_the_key_is_a_hash_of_every_core_source():
    names = {p.name for p in _jit.CORE_SOURCES}
    assert {"dynamics.py", "flight.py", "stepper.py", "tableaux.py", "atmosphere.py", "gravity.py",
            "wind.py", "_jit.py"} <= names
    digest = hashlib.sha256()
    for p in _jit.CORE_SOURCES:
        digest.update(p.name.encode())
        digest.update(p.read_bytes())
    assert _jit.CORE_HASH == digest.hexdigest()


def test_core_functions_are_cached_under_that_key(tmp_path):
    for func in (rates.py_func, air.py_func):
        impl = caching.CompileResultCacheImpl(func)
        assert impl.locator.get_source_stamp() == ("rocketperf-core", _jit.CORE_HASH)


def test_a_changed_source_changes_the_key(tmp_path):
    a, b = tmp_path / "a.py", tmp_path / "b.py"
    a.write_text("x = 1\n")
    b.write_text("y = 2\n")
    before = _jit.source_hash((a, b))
    b.write_text("y = 3\n")
    assert _jit.source_hash((a, b)) != before
