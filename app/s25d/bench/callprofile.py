"""Where the CPU time of a frame goes: time spent inside GL calls, by kind, and the rest.

Without Mesa's driver thread, llvmpipe runs the vertex, tessellation and geometry stages inside
the draw call, on the calling thread (with it, the default, a draw call only queues the draw and
those stages run on the driver thread), so the wall time of ``Renderer.render`` mixes three things: our Python
(interpolation aside, the contour stage and the code that issues GL calls), uploads, and
the driver's geometry work. To split them without help from the renderer, a few extra
frames are run with every draw and upload function of ``OpenGL.GL`` wrapped by a timer: the
time inside draw calls is driver work, the time inside upload calls is the upload, and what
remains of the frame is Python, state calls (glUseProgram, glStencilFunc, ...) included at
their own cost: they are only counted, by a wrapper some ten times lighter than the timer,
so that timing hundreds of them does not distort the frame. Both wrappers' own costs are
measured and taken off, so the split is of an ordinary frame.
"""
from __future__ import annotations

import time
from collections import defaultdict
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field

from s25d.render.gl import GL, fast

UPLOAD_CALLS = frozenset({
    "glBufferData", "glBufferSubData", "glNamedBufferData", "glNamedBufferSubData", "glBufferStorage",
    "glMapBuffer", "glMapBufferRange", "glUnmapBuffer", "glFlushMappedBufferRange", "glCopyBufferSubData",
    "glTexBuffer", "glTexBufferRange", "glTexImage1D", "glTexImage2D", "glTexImage3D",
    "glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D", "glTexStorage2D",
})
DRAW_PREFIXES = ("glDraw", "glMultiDraw", "glClearBuffer", "glClearTex", "glBlitFramebuffer", "glGenerateMipmap",
                 "glFinish", "glFlush")
DRAW_CALLS = frozenset({"glClear"})  # glClearColor, glClearStencil, glClearDepth only set state


def call_kind(name: str) -> str:
    """'upload', 'draw' (driver work: geometry stages, clears, blits) or 'state'."""
    if name in UPLOAD_CALLS:
        return "upload"
    if name in DRAW_CALLS or name.startswith(DRAW_PREFIXES):
        return "draw"
    return "state"


@dataclass
class CallTally:
    """Seconds spent inside wrapped calls (wall and this thread's CPU time) and how many, per kind."""

    seconds: dict[str, float] = field(default_factory=lambda: defaultdict(float))
    thread_seconds: dict[str, float] = field(default_factory=lambda: defaultdict(float))
    calls: dict[str, int] = field(default_factory=lambda: defaultdict(int))

    def total_calls(self) -> int:
        return sum(self.calls.values())


def _timed(name: str, function: Callable, tally: CallTally) -> Callable:
    kind = call_kind(name)
    clock, thread_clock = time.perf_counter, time.thread_time

    def wrapper(*args, **kwargs):
        start, thread_start = clock(), thread_clock()
        try:
            return function(*args, **kwargs)
        finally:
            tally.thread_seconds[kind] += thread_clock() - thread_start
            tally.seconds[kind] += clock() - start
            tally.calls[kind] += 1

    return wrapper


def _counted(name: str, function: Callable, tally: CallTally) -> Callable:
    kind = call_kind(name)
    calls = tally.calls

    def wrapper(*args, **kwargs):
        calls[kind] += 1
        return function(*args, **kwargs)

    return wrapper


@contextmanager
def gl_calls_timed() -> Iterator[CallTally]:
    """Wrap every ``OpenGL.GL.gl*`` function with a timer for the duration of the block.

    Only calls made through the module attribute (``GL.glDrawArrays``, or ``fast.gl*`` of
    ``s25d.render.gl.fast``, which is wrapped too) are seen, which is how s25d's renderer calls GL.
    """
    tally = CallTally()
    originals = [
        (module, name, value) for module in (GL, fast)
        for name, value in vars(module).items() if name.startswith("gl") and callable(value)
    ]
    for module, name, function in originals:
        wrap = _counted if call_kind(name) == "state" else _timed
        setattr(module, name, wrap(name, function, tally))
    try:
        yield tally
    finally:
        for module, name, function in originals:
            setattr(module, name, function)


def wrapper_overhead_s(rounds: int = 20000, counted: bool = False) -> float:
    """Seconds the timing wrapper (``counted``: the counting one) itself adds to one call
    (measured around a no-op)."""
    def noop() -> None:
        return None

    wrapped = (_counted if counted else _timed)("glDrawNoop", noop, CallTally())
    best = float("inf")
    for _ in range(5):
        start = time.perf_counter()
        for _ in range(rounds):
            wrapped()
        wrapped_s = time.perf_counter() - start
        start = time.perf_counter()
        for _ in range(rounds):
            noop()
        plain_s = time.perf_counter() - start
        best = min(best, (wrapped_s - plain_s) / rounds)
    return max(best, 0.0)
