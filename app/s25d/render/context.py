"""OpenGL 4.2 core contexts: EGL surfaceless (headless CLI and tests) or Qt (the editor).

Renderer code never cares which one it runs in: it renders into framebuffer objects it
owns, or into the framebuffer id the driver hands it (Qt's ``defaultFramebufferObject``).
A context that cannot be created raises GLContextError; tests never skip on it.
"""
from __future__ import annotations

import ctypes
from typing import Protocol

from s25d.errors import GLContextError
from s25d.render.gl import platform as _platform  # noqa: F401

EGL_PLATFORM_SURFACELESS_MESA = 0x31DD
EGL_PLATFORM_DEVICE_EXT = 0x313F


class GLContext(Protocol):
    """What the renderer needs of a context: make it current, and know its framebuffer."""

    def make_current(self) -> None: ...

    def default_framebuffer(self) -> int: ...

    def release(self) -> None: ...


class EGLHeadlessContext:
    """A surfaceless EGL context with OpenGL 4.2 core; its default framebuffer is 0 (none).

    Tries Mesa's surfaceless platform first (no X server, no GPU needed), then the EGL
    device platform (a real GPU without a display), then the default display.
    """

    def __init__(self, major: int = 4, minor: int = 2) -> None:
        from OpenGL import EGL

        self._egl = EGL
        self.display = self._open_display()
        if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
            raise GLContextError("EGL: eglBindAPI(EGL_OPENGL_API) failed")
        config = EGL.EGLConfig()
        count = EGL.EGLint()
        attrs = (EGL.EGLint * 5)(
            EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_NONE
        )
        EGL.eglChooseConfig(self.display, attrs, ctypes.pointer(config), 1, ctypes.pointer(count))
        ctx_attrs = (EGL.EGLint * 7)(
            EGL.EGL_CONTEXT_MAJOR_VERSION, major,
            EGL.EGL_CONTEXT_MINOR_VERSION, minor,
            EGL.EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL.EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
            EGL.EGL_NONE,
        )
        self.context = EGL.eglCreateContext(
            self.display, config if count.value else EGL.EGLConfig(), EGL.EGL_NO_CONTEXT, ctx_attrs
        )
        if not self.context:
            raise GLContextError(f"EGL: cannot create an OpenGL {major}.{minor} core context")
        self.make_current()

    def _open_display(self):
        EGL = self._egl  # noqa: N806 - the EGL module
        from OpenGL.EGL.EXT.platform_base import eglGetPlatformDisplayEXT

        major, minor = EGL.EGLint(), EGL.EGLint()
        candidates = []
        try:
            candidates.append(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, None, None))
        except Exception:  # noqa: BLE001 - extension missing: try the next platform
            pass
        candidates.extend(self._device_displays())
        candidates.append(EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY))
        for display in candidates:
            if not display:
                continue
            try:
                if EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
                    return display
            except Exception:  # noqa: BLE001 - this platform failed: try the next
                continue
        raise GLContextError(
            "EGL: no display could be initialised (install Mesa's libegl-mesa0 and libgl1-mesa-dri)"
        )

    def _device_displays(self) -> list:
        """EGL displays of the devices the driver lists (a GPU with no display attached)."""
        try:
            from OpenGL.EGL.EXT.device_base import eglQueryDevicesEXT
            from OpenGL.EGL.EXT.platform_base import eglGetPlatformDisplayEXT

            EGL = self._egl  # noqa: N806 - the EGL module
            devices = (EGL.EGLDeviceEXT * 8)()
            count = EGL.EGLint()
            eglQueryDevicesEXT(8, devices, ctypes.pointer(count))
            return [eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], None) for i in range(count.value)]
        except Exception:  # noqa: BLE001 - no device enumeration on this driver
            return []

    def make_current(self) -> None:
        EGL = self._egl  # noqa: N806 - the EGL module
        if not EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, self.context):
            raise GLContextError("EGL: eglMakeCurrent failed")

    def default_framebuffer(self) -> int:
        return 0

    def release(self) -> None:
        EGL = self._egl  # noqa: N806 - the EGL module
        if self.context:
            EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
            EGL.eglDestroyContext(self.display, self.context)
            self.context = None


_shared: EGLHeadlessContext | None = None


def headless_context() -> EGLHeadlessContext:
    """The process's shared headless context, created on first use and made current."""
    global _shared
    if _shared is None:
        _shared = EGLHeadlessContext()
    else:
        _shared.make_current()
    return _shared


def renderer_string() -> str:
    """GL_RENDERER and GL_VERSION of the current context, e.g. for ``s25d bench``."""
    from OpenGL import GL

    renderer = GL.glGetString(GL.GL_RENDERER).decode()
    version = GL.glGetString(GL.GL_VERSION).decode()
    return f"{renderer} / OpenGL {version}"
