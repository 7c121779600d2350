"""The two GL calls of a frame that take arrays, without PyOpenGL's array conversion.

PyOpenGL's ``glBufferSubData`` and ``glMultiDrawArrays`` run about 80 lines of Python each
(handler lookups, contiguity checks, converters) before the driver sees the call: a tenth
of all the Python a frame runs. Here they are typed ctypes prototypes of the driver's own
entry points, given numpy arrays' addresses (or, for the few ranges of a multi-draw, C int
arrays from ``int_array``). Call them through this module's attributes
(``fast.glBufferSubData(...)``): the benchmark's call profile times them there, as it
times ``OpenGL.GL``'s, by the same names.

The entry points are looked up on first use, from the context current then (GL 1.5 and
1.4 functions: every GL 4.2 core driver has them).
"""
from __future__ import annotations

import ctypes
from collections.abc import Sequence

import numpy as np
import OpenGL.platform as _gl_platform

_BUFFER_SUB_DATA = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_ssize_t, ctypes.c_ssize_t, ctypes.c_void_p)
_MULTI_DRAW_ARRAYS = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int)
_entries: dict[str, object] = {}


def _entry(name: str, prototype: type) -> object:
    function = _entries.get(name)
    if function is None:
        address = _gl_platform.PLATFORM.getExtensionProcedure(name.encode("ascii"))
        if not address:
            raise RuntimeError(f"the GL driver has no {name}")
        function = _entries[name] = prototype(address)
    return function


def glBufferSubData(target: int, offset: int, size: int, data: np.ndarray) -> None:  # noqa: N802 - GL's name
    """``glBufferSubData`` of a C-contiguous array's first ``size`` bytes."""
    if not data.flags.c_contiguous:
        raise ValueError("glBufferSubData needs a C-contiguous array")
    _entry("glBufferSubData", _BUFFER_SUB_DATA)(target, offset, size, data.ctypes.data)  # type: ignore[operator]


def int_array(values: Sequence[int]) -> ctypes.Array:
    """``values`` as a C int array, for ``glMultiDrawArrays`` (made by the caller, outside the
    GL call, so that the benchmark's call profile times only the driver inside it)."""
    return (ctypes.c_int * len(values))(*values)


def glMultiDrawArrays(mode: int, first: np.ndarray | ctypes.Array, count: np.ndarray | ctypes.Array, drawcount: int) -> None:  # noqa: N802 - GL's name
    """``glMultiDrawArrays`` of ``first`` and ``count`` (``drawcount`` of each): int32 arrays, or
    C int arrays from ``int_array`` (a frame's few ranges: no numpy call)."""
    if len(first) < drawcount or len(count) < drawcount:
        raise ValueError("glMultiDrawArrays: fewer firsts or counts than drawcount")
    function = _entry("glMultiDrawArrays", _MULTI_DRAW_ARRAYS)
    if isinstance(first, ctypes.Array) and isinstance(count, ctypes.Array):
        function(mode, first, count, drawcount)  # type: ignore[operator]
        return
    first = np.ascontiguousarray(first, dtype=np.int32)
    count = np.ascontiguousarray(count, dtype=np.int32)
    function(mode, first.ctypes.data, count.ctypes.data, drawcount)  # type: ignore[operator]
