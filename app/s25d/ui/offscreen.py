"""The window's headless renderer service, for file thumbnails, material thumbnails and PNG exports.

One per window, made at its first use with the window's effect registry (no second loading of
the plugins) in the headless EGL context. It keeps what it compiled, so a thumbnail costs a
draw, not a compile of every program it needs; released with the window (pyglet's rule: a GL
object is released in its own context).
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from s25d.model.document import Document
from s25d.render.context import headless_context
from s25d.render.cpu.camera import Camera
from s25d.render.renderer import Effects, Mode, Renderer, render_image

SAMPLES = 4
"""Supersampling of thumbnails and exports, as ``s25d render``'s default."""


class OffscreenRenderer:
    """A lazily made headless ``Renderer`` with the window's effect registry."""

    def __init__(self, effects: Effects) -> None:
        self.effects = effects
        self._renderer: Renderer | None = None

    def get(self) -> Renderer:
        """The renderer, its context made current (a repaint of the viewport makes Qt's current)."""
        headless_context()
        if self._renderer is None:
            self._renderer = Renderer(self.effects, samples=SAMPLES)
        return self._renderer

    def image(
        self,
        doc: Document,
        pitch: float,
        yaw: float,
        width: int,
        height: int,
        mode: Mode = "color",
        camera: Camera | None = None,
        progress: Callable[[int, int], bool] | None = None,
    ) -> np.ndarray:
        """``doc`` at (pitch, yaw), framed to fit unless ``camera`` is given: (H, W, 4) uint8,
        straight alpha (``render_image``, drawn by this renderer; ``progress``: ``Renderer.draw``)."""
        return render_image(doc, pitch, yaw, width, height, mode=mode, camera=camera, progress=progress,
                            renderer=self.get())

    def release(self) -> None:
        if self._renderer is not None:
            headless_context()
            self._renderer.release()
            self._renderer = None
