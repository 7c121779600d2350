"""The viewport's camera: the renderer's ``Camera`` made mutable for zooming and panning.

Every screen<->model mapping goes through ``s25d.render.cpu.camera.Camera`` (the renderer's
own), so the overlays the editor paints and the image the renderer draws line up exactly.
The renderer counts pixels from the bottom (OpenGL), Qt widgets from the top: the flip is
done here and nowhere else.

"Model" points here are in the drawing coordinates of the key view being edited. At a pole
(top, bottom) the renderer shows that drawing turned in its plane by the yaw
(``s25d.model.anchors.pole_roll``); ``roll`` gives that 2x2 turn, and every mapping applies it,
so the control points, the hit tests and the pen agree with the rendered picture.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from s25d.render.cpu.camera import Camera, fit_camera

FIT_MARGIN = 0.12
MIN_SCALE = 1e-3
MAX_SCALE = 1e5


@dataclass
class ViewCamera:
    center: tuple[float, float] = (0.0, 0.0)
    scale: float = 2.0
    width: int = 800
    height: int = 600
    roll: Callable[[], np.ndarray] = field(default=lambda: np.eye(2))

    def render_camera(self) -> Camera:
        """The renderer's camera for the current framing."""
        return Camera(self.center, self.scale, self.width, self.height)

    def to_screen(self, points: np.ndarray) -> np.ndarray:
        """Model (N, 2) -> widget pixels (N, 2), y down."""
        drawn = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        pixels = self.render_camera().to_pixels(drawn @ self.roll().T)
        pixels[:, 1] = self.height - pixels[:, 1]
        return pixels

    def to_model(self, x: float, y: float) -> tuple[float, float]:
        """Widget pixel (y down) -> point in the drawing coordinates of the key view here."""
        point = self.roll().T @ self._to_view(x, y)
        return float(point[0]), float(point[1])

    def _to_view(self, x: float, y: float) -> np.ndarray:
        return self.render_camera().to_view(np.array([[x, self.height - y]]))[0]

    def fit(self, bounds: tuple[float, float, float, float]) -> None:
        """Show ``bounds`` (xmin, ymin, xmax, ymax, on screen's axes) whole, with a margin; a
        window not laid out yet (no size) keeps a usable scale within the zoom limits."""
        fitted = fit_camera(bounds, self.width, self.height, FIT_MARGIN)
        self.center, self.scale = fitted.center, float(np.clip(fitted.scale, MIN_SCALE, MAX_SCALE))

    def zoom_at(self, factor: float, x: float, y: float) -> None:
        """Zoom by ``factor`` keeping the model point under pixel (x, y) in place."""
        before = self._to_view(x, y)
        self.scale = float(np.clip(self.scale * factor, MIN_SCALE, MAX_SCALE))
        after = self._to_view(x, y)
        self.center = (self.center[0] + before[0] - after[0], self.center[1] + before[1] - after[1])

    def pan_pixels(self, dx: float, dy: float) -> None:
        """Move the picture by (dx, dy) widget pixels."""
        self.center = (self.center[0] - dx / self.scale, self.center[1] + dy / self.scale)
