"""Import PyOpenGL the one way s25d supports, before anything else imports it.

* ``PYOPENGL_PLATFORM`` defaults to ``egl`` on Linux: the headless renderer uses EGL
  surfaceless, and the editor asks Qt for EGL too (``QT_XCB_GL_INTEGRATION=xcb_egl``),
  so one process never mixes GLX and EGL function pointers.
* PyOpenGL's per-call error checking is on when ``S25D_GL_DEBUG=1`` (tests set it) and
  off otherwise, for speed; the renderer then checks ``glGetError`` after each pass
  itself when debug checking is on.
* Mesa's driver runs on a thread of its own (``mesa_glthread=true``, Mesa's "glthread"):
  GL calls are queued and return at once, and the driver (on llvmpipe that includes the
  vertex, tessellation and geometry stages) works on the other core while Python goes on.
  It is set before the first context exists, unless the environment already sets
  ``mesa_glthread`` (``mesa_glthread=false`` runs the driver on the calling thread); other
  drivers ignore it. Mesa would announce the override on stderr: ``MESA_DEBUG=silent``,
  unless MESA_DEBUG is set, keeps it quiet. Pictures are the same either way (a test).
* PyOpenGL 3.1.10 crashes importing ``OpenGL.EGL`` with ``ERROR_CHECKING = False``
  unless ``OpenGL.raw.EGL._errors._error_checker`` exists first: we define it.
"""
from __future__ import annotations

import os
import sys


def gl_debug_enabled() -> bool:
    """Whether GL error checking after each call and pass is on (S25D_GL_DEBUG=1)."""
    return os.environ.get("S25D_GL_DEBUG", "") not in ("", "0", "false", "no")


def set_driver_thread(on: bool | None = None) -> bool:
    """Ask Mesa for its driver thread (``on``; None: on unless the environment says), before
    any GL context exists (Mesa reads it when a context is created); return whether it is asked."""
    if on is None:
        if "mesa_glthread" not in os.environ:
            os.environ["mesa_glthread"] = "true"
            os.environ.setdefault("MESA_DEBUG", "silent")
    else:
        os.environ["mesa_glthread"] = "true" if on else "false"
        os.environ.setdefault("MESA_DEBUG", "silent")
    return driver_thread_asked()


def driver_thread_asked() -> bool:
    """Whether the environment asks Mesa for its driver thread (what a new context gets)."""
    return os.environ.get("mesa_glthread", "").strip() == "true"  # Mesa takes "true" or "false"


def driver_thread_running() -> bool | None:
    """Whether a Mesa driver thread runs in this process now (Linux: a thread named ``gl<N>``,
    as Mesa names its glthread workers); None where threads cannot be listed."""
    try:
        tasks = os.listdir("/proc/self/task")
    except OSError:
        return None
    for task in tasks:
        try:
            with open(f"/proc/self/task/{task}/comm", encoding="utf-8", errors="replace") as comm:
                name = comm.read().strip().rsplit(":", 1)[-1]
        except OSError:
            continue
        if name.startswith("gl") and name[2:].isdigit():
            return True
    return False


def configure() -> None:
    """Set the PyOpenGL platform, error checking and Mesa's driver thread; idempotent, call
    before importing OpenGL.GL."""
    if "OpenGL.GL" not in sys.modules:
        set_driver_thread()
        if sys.platform.startswith("linux"):
            os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    import OpenGL

    if "OpenGL.GL" not in sys.modules:
        OpenGL.ERROR_CHECKING = gl_debug_enabled()
    if not OpenGL.ERROR_CHECKING:
        import OpenGL.raw.EGL._errors as egl_errors

        if not hasattr(egl_errors, "_error_checker"):
            egl_errors._error_checker = None


configure()
