"""The 2D camera of a view: which view-plane point is at the image centre, at what scale.

Interpolation hands the renderer view-plane coordinates in model units (x right, y up);
the camera maps them to window pixels (origin bottom-left, y up, as OpenGL's window space).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Camera:
    """``center`` (model units) appears at the image centre; ``scale`` is pixels per model unit."""

    center: tuple[float, float] = (0.0, 0.0)
    scale: float = 1.0
    width: int = 1024
    height: int = 768

    def to_pixels(self, points: np.ndarray) -> np.ndarray:
        """View-plane model units (N, 2) to window pixels (N, 2), float64."""
        pts = np.asarray(points, dtype=np.float64)
        if pts.ndim == 2 and pts.shape[1] == 2 and pts.flags.c_contiguous:
            # As complex x + iy: numpy's (N, 2) * scalar + (2,) runs an inner loop of two, ~5x slower.
            cx, cy = self.center
            offset = complex(self.width * 0.5 - cx * self.scale, self.height * 0.5 - cy * self.scale)
            return (pts.view(np.complex128)[:, 0] * self.scale + offset).view(np.float64).reshape(-1, 2)
        offset = np.array([self.width * 0.5, self.height * 0.5]) - np.asarray(self.center) * self.scale
        return pts * self.scale + offset

    def to_view(self, pixels: np.ndarray) -> np.ndarray:
        """Window pixels (N, 2) back to view-plane model units."""
        offset = np.array([self.width * 0.5, self.height * 0.5]) - np.asarray(self.center) * self.scale
        return (np.asarray(pixels, dtype=np.float64) - offset) / self.scale


def fit_camera(view_or_bounds: Any, width: int, height: int, margin: float = 0.06) -> Camera:
    """A camera that shows the whole view (or (xmin, ymin, xmax, ymax)) with a margin on each side."""
    bounds = view_or_bounds.bounds() if hasattr(view_or_bounds, "bounds") else view_or_bounds
    xmin, ymin, xmax, ymax = (float(v) for v in bounds)
    span_x = max(xmax - xmin, 1e-9)
    span_y = max(ymax - ymin, 1e-9)
    usable = 1.0 - 2.0 * margin
    scale = min(width * usable / span_x, height * usable / span_y)
    return Camera(((xmin + xmax) * 0.5, (ymin + ymax) * 0.5), float(scale), int(width), int(height))
