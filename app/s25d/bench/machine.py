"""What the benchmark ran on: CPU, cores, load, llvmpipe's thread count, the GL renderer.

Mesa's llvmpipe reads ``LP_NUM_THREADS`` once, when its screen is created, so the
benchmark pins it before any GL context exists in the process and records what it set.
The figures of a shared machine depend on its load, so the load average is recorded at
the start and the end of a run.
"""
from __future__ import annotations

import os
import platform
import sys
from dataclasses import asdict, dataclass

from s25d.errors import S25DError

SOFTWARE_RENDERERS = ("llvmpipe", "softpipe", "swrast", "software rasterizer", "lavapipe")


class BenchError(S25DError):
    """The benchmark cannot run as asked (bad option, context created too early)."""


def core_count() -> int:
    """The cores this process may run on (its affinity set), not the host's total."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def pin_llvmpipe_threads(threads: int | None) -> int:
    """Set LP_NUM_THREADS (default: the core count) before a GL context exists; return it.

    Raises BenchError if the process already holds a GL context: llvmpipe would keep the
    thread count it started with and the printed figure would be a lie.
    """
    from s25d.render import context

    count = core_count() if threads is None else threads
    if count < 0:
        raise BenchError(f"--threads: must be 0 or more, got {count}")
    if context._shared is not None:
        raise BenchError("LP_NUM_THREADS must be pinned before the GL context exists; run the benchmark in a fresh process")
    os.environ["LP_NUM_THREADS"] = str(count)
    return count


def pin_driver_thread(on: bool | None) -> bool:
    """Ask for Mesa's driver thread or not (None: as the environment says, default on) before a
    GL context exists; return whether it is asked. BenchError once a context exists."""
    from s25d.render import context
    from s25d.render.gl.platform import driver_thread_asked, set_driver_thread

    if context._shared is not None:
        if on is None or on == driver_thread_asked():
            return driver_thread_asked()
        raise BenchError("the driver thread must be chosen before the GL context exists; run the benchmark in a fresh process")
    return set_driver_thread(on)


def is_software_renderer(renderer: str) -> bool:
    """Whether GL_RENDERER names a CPU rasteriser, whose GL_TIME_ELAPSED queries mean nothing."""
    name = renderer.lower()
    return any(word in name for word in SOFTWARE_RENDERERS)


def load_average() -> tuple[float, float, float]:
    """The 1, 5 and 15 minute load averages (zeros where the OS has none)."""
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:
        return (0.0, 0.0, 0.0)
    return (round(one, 2), round(five, 2), round(fifteen, 2))


def cpu_model() -> str:
    """The CPU's model name from /proc/cpuinfo, else what the platform module says."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def memory_gib() -> float:
    """Physical memory in GiB (0 where unknown)."""
    try:
        return round(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30, 1)
    except (ValueError, OSError, AttributeError):
        return 0.0


@dataclass
class Machine:
    """The host and GL driver a benchmark ran on."""

    cpu: str
    cores: int
    memory_gib: float
    os: str
    python: str
    renderer: str
    gl_vendor: str
    gl_version: str
    software_renderer: bool
    lp_num_threads: int
    gl_debug: bool
    gl_thread: bool = False  # Mesa's driver thread running (or, where threads cannot be listed, asked for)

    def as_dict(self) -> dict:
        return asdict(self)


def describe_machine(lp_threads: int) -> Machine:
    """Describe the host and the current GL context (which must be current)."""
    from OpenGL import GL

    from s25d.render.gl.platform import driver_thread_asked, driver_thread_running, gl_debug_enabled

    renderer = GL.glGetString(GL.GL_RENDERER).decode()
    return Machine(
        cpu=cpu_model(),
        cores=core_count(),
        memory_gib=memory_gib(),
        os=f"{platform.system()} {platform.release()}",
        python=sys.version.split()[0],
        renderer=renderer,
        gl_vendor=GL.glGetString(GL.GL_VENDOR).decode(),
        gl_version=GL.glGetString(GL.GL_VERSION).decode(),
        software_renderer=is_software_renderer(renderer),
        lp_num_threads=lp_threads,
        gl_debug=gl_debug_enabled(),
        gl_thread=running if (running := driver_thread_running()) is not None else driver_thread_asked(),
    )
