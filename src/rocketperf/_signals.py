"""Ctrl-C inside compiled code: the core asks Python, now and then, whether a signal came.

A compiled flight holds the interpreter, so Python's own SIGINT handler cannot run until the
flight returns (a long run could not be interrupted).  The core therefore calls CPython's
``PyErr_CheckSignals`` itself every :data:`CHECK_EVERY` steps, through the address of the C
function (a run-time argument, so numba's disk cache keeps working).  When it reports a
signal (the default handler set ``KeyboardInterrupt``), the core clears that exception with
``PyErr_Clear``, ends the flight with an "interrupted" status, and :mod:`rocketperf.simulation`
raises ``KeyboardInterrupt`` in Python.  An address of 0 switches the check off (for flights in
threads that do not hold the interpreter).
"""
from __future__ import annotations

import ctypes
from collections.abc import Callable
from typing import cast

from llvmlite import ir
from numba import types
from numba.extending import intrinsic

__all__ = ["CHECK_EVERY", "CHECK_SIGNALS", "CLEAR_ERROR", "call_int", "call_void"]

#: Steps between two checks (a check costs about a microsecond; a step about one).
CHECK_EVERY = 1000
#: Addresses of ``int PyErr_CheckSignals(void)`` and ``void PyErr_Clear(void)``.
CHECK_SIGNALS: int = ctypes.cast(ctypes.pythonapi.PyErr_CheckSignals, ctypes.c_void_p).value or 0
CLEAR_ERROR: int = ctypes.cast(ctypes.pythonapi.PyErr_Clear, ctypes.c_void_p).value or 0


@intrinsic
def _call_int(typingctx, address):  # type: ignore[no-untyped-def]  # numba's intrinsic protocol
    """``((int (*)(void)) address)()`` in compiled code."""
    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        fn = ir.FunctionType(ir.IntType(32), [])
        return builder.call(builder.inttoptr(args[0], fn.as_pointer()), [])
    return types.int32(types.intp), codegen


@intrinsic
def _call_void(typingctx, address):  # type: ignore[no-untyped-def]  # numba's intrinsic protocol
    """``((void (*)(void)) address)()`` in compiled code."""
    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        fn = ir.FunctionType(ir.VoidType(), [])
        builder.call(builder.inttoptr(args[0], fn.as_pointer()), [])
        return context.get_dummy_value()
    return types.none(types.intp), codegen


#: What compiled code calls (numba sees the intrinsics; the type checker these signatures).
call_int = cast(Callable[[int], int], _call_int)
call_void = cast(Callable[[int], None], _call_void)
