"""Timing frames: wall clock around interpolate + render + resolve + glFinish, and the split.

Each frame is timed with ``time.perf_counter`` from the start of interpolation to the
return of ``glFinish`` (llvmpipe's GL_TIME_ELAPSED queries miss its single-threaded
geometry stages and read near zero, so only a real GPU gets them, as ``gpu_ms``).
"""
from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from s25d.bench.callprofile import CallTally, gl_calls_timed
from s25d.render.gl import GL


def median(values: list[float]) -> float:
    return float(statistics.median(values)) if values else 0.0


def percentile(values: list[float], fraction: float) -> float:
    """The value below which ``fraction`` of ``values`` lie (nearest rank)."""
    if not values:
        return 0.0
    ordered = sorted(values)
    rank = min(len(ordered) - 1, max(0, round(fraction * (len(ordered) - 1))))
    return float(ordered[rank])


class GpuTimer:
    """GL_TIME_ELAPSED around one frame; only meaningful on a real GPU."""

    def __init__(self) -> None:
        self.query = int(np.atleast_1d(GL.glGenQueries(1))[0])

    def begin(self) -> None:
        GL.glBeginQuery(GL.GL_TIME_ELAPSED, self.query)

    def end(self) -> None:
        GL.glEndQuery(GL.GL_TIME_ELAPSED)

    def read_ms(self) -> float:
        """The elapsed time of the last query (blocks until the GPU has it)."""
        return float(GL.glGetQueryObjectui64v(self.query, GL.GL_QUERY_RESULT)) / 1e6

    def release(self) -> None:
        GL.glDeleteQueries(1, [self.query])


@dataclass
class FrameTimes:
    """Per-frame milliseconds of the timed (not warm-up) frames of one scenario."""

    total: list[float] = field(default_factory=list)
    interpolate: list[float] = field(default_factory=list)
    render_call: list[float] = field(default_factory=list)
    finish: list[float] = field(default_factory=list)
    gpu: list[float] = field(default_factory=list)
    process_cpu: list[float] = field(default_factory=list)
    main_thread_cpu: list[float] = field(default_factory=list)

    def summary(self) -> dict:
        frame_ms = median(self.total)
        return {
            "fps": round(1000.0 / frame_ms, 2) if frame_ms > 0 else 0.0,
            "frame_ms": round(frame_ms, 3),
            "frame_ms_p10": round(percentile(self.total, 0.1), 3),
            "frame_ms_p90": round(percentile(self.total, 0.9), 3),
            "frames": len(self.total),
            "interpolate_ms": round(median(self.interpolate), 3),
            "render_call_ms": round(median(self.render_call), 3),
            "finish_ms": round(median(self.finish), 3),
            "gpu_ms": round(median(self.gpu), 3) if self.gpu else None,
            "process_cpu_ms": round(median(self.process_cpu), 3),
            "main_thread_cpu_ms": round(median(self.main_thread_cpu), 3),
        }


# One frame: (frame index, whether timed) -> (interpolate s, render-call s, finish s, gpu ms or None)
FrameFunction = Callable[[int], tuple[float, float, float, float | None]]


def run_frames(frame: FrameFunction, warmup: int, frames: int, start: int = 0) -> FrameTimes:
    """Run ``warmup`` untimed frames then ``frames`` timed ones, frame indices from ``start``.

    Besides wall time, each timed frame records the CPU time of the whole process (this
    thread and llvmpipe's workers) and of this thread alone: on a shared machine those
    barely move with the load, while wall time does.
    """
    times = FrameTimes()
    for index in range(start, start + warmup + frames):
        process_start, thread_start = time.process_time(), time.thread_time()
        interpolate_s, render_s, finish_s, gpu_ms = frame(index)
        process_s, thread_s = time.process_time() - process_start, time.thread_time() - thread_start
        if index < start + warmup:
            continue
        times.interpolate.append(interpolate_s * 1e3)
        times.render_call.append(render_s * 1e3)
        times.finish.append(finish_s * 1e3)
        times.total.append((interpolate_s + render_s + finish_s) * 1e3)
        times.process_cpu.append(process_s * 1e3)
        times.main_thread_cpu.append(thread_s * 1e3)
        if gpu_ms is not None:
            times.gpu.append(gpu_ms)
    return times


@dataclass
class CpuSplit:
    """Per-frame medians (ms) of where the CPU time of a frame goes, from profiled frames."""

    interpolate: list[float] = field(default_factory=list)
    upload: list[float] = field(default_factory=list)
    gl_upload: list[float] = field(default_factory=list)
    in_draw_calls: list[float] = field(default_factory=list)
    draw_python: list[float] = field(default_factory=list)
    renderer_stages: dict[str, list[float]] = field(default_factory=dict)
    cpu_part_thread: list[float] = field(default_factory=list)
    in_draw_calls_thread: list[float] = field(default_factory=list)
    gl_calls: list[int] = field(default_factory=list)
    draw_calls: list[int] = field(default_factory=list)

    def add(self, interpolate_s: float, render_s: float, tally: CallTally, overhead_s: float,
            stages: dict[str, float] | None, frame_thread_s: float, counted_overhead_s: float = 0.0) -> None:
        """One profiled frame: ``render_s`` is the wall time of Renderer.render under the wrappers.

        The renderer's own stage timers give the contour stage and the upload; without them
        the upload is the time inside upload calls. Python is what remains once the
        driver's time inside draw calls is taken off. ``frame_thread_s`` is this thread's
        CPU time over interpolation and render: less the CPU time inside draw calls, it is
        the CPU part measured in CPU time, which a loaded machine barely inflates.
        """
        calls = tally.total_calls()
        wrappers_s = (calls - tally.calls["state"]) * overhead_s + tally.calls["state"] * counted_overhead_s
        render_s = max(render_s - wrappers_s, 0.0)
        gl_upload_s = max(tally.seconds["upload"] - tally.calls["upload"] * overhead_s, 0.0)
        driver_s = max(tally.seconds["draw"] - tally.calls["draw"] * overhead_s, 0.0)
        stage_s = dict(stages or {})
        contour_s = stage_s.get("contours", 0.0)
        upload_s = max(stage_s["upload"] - tally.calls["upload"] * overhead_s, 0.0) if "upload" in stage_s else gl_upload_s
        self.interpolate.append(interpolate_s * 1e3)
        self.upload.append(upload_s * 1e3)
        self.gl_upload.append(gl_upload_s * 1e3)
        self.in_draw_calls.append(driver_s * 1e3)
        self.draw_python.append(max(render_s - upload_s - driver_s - contour_s, 0.0) * 1e3)
        for name, seconds in stage_s.items():
            self.renderer_stages.setdefault(name, []).append(seconds * 1e3)
        draw_thread_s = max(tally.thread_seconds["draw"] - tally.calls["draw"] * overhead_s, 0.0)
        self.in_draw_calls_thread.append(draw_thread_s * 1e3)
        self.cpu_part_thread.append(max(frame_thread_s - wrappers_s - draw_thread_s, 0.0) * 1e3)
        self.gl_calls.append(calls)
        self.draw_calls.append(tally.calls["draw"])

    def summary(self) -> dict:
        contours = median(self.renderer_stages.get("contours", []))
        interpolate = median(self.interpolate)
        upload = median(self.upload)
        draw_python = median(self.draw_python)
        return {
            "interpolate_ms": round(interpolate, 3),
            "contours_ms": round(contours, 3) if "contours" in self.renderer_stages else None,
            "upload_ms": round(upload, 3),
            "gl_upload_calls_ms": round(median(self.gl_upload), 3),
            "draw_python_ms": round(draw_python, 3),
            "cpu_part_ms": round(interpolate + contours + upload + draw_python, 3),
            "in_draw_calls_ms": round(median(self.in_draw_calls), 3),
            "cpu_part_thread_ms": round(median(self.cpu_part_thread), 3),
            "in_draw_calls_thread_ms": round(median(self.in_draw_calls_thread), 3),
            "renderer_stages_ms": {name: round(median(v), 3) for name, v in self.renderer_stages.items()},
            "gl_calls": int(median([float(c) for c in self.gl_calls])) if self.gl_calls else 0,
            "draw_calls": int(median([float(c) for c in self.draw_calls])) if self.draw_calls else 0,
        }


ProfiledFrame = Callable[[int], tuple[float, float, dict[str, float] | None]]
"""One profiled frame: index -> (interpolate s, render s, the renderer's stage seconds)."""


def profile_frames(frame: ProfiledFrame, start: int, count: int, overhead_s: float,
                   counted_overhead_s: float = 0.0) -> CpuSplit:
    """Run ``count`` frames with every draw and upload call timed, the state calls counted
    (``overhead_s`` and ``counted_overhead_s``: what each wrapper adds to a call)."""
    split = CpuSplit()
    for index in range(start, start + count):
        with gl_calls_timed() as tally:
            thread_start = time.thread_time()
            interpolate_s, render_s, stages = frame(index)
            frame_thread_s = time.thread_time() - thread_start
        split.add(interpolate_s, render_s, tally, overhead_s, stages, frame_thread_s, counted_overhead_s)
        GL.glFinish()
    return split
