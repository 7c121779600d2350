"""Where exported frames come from: one fixed camera over every direction of an export.

A ``FrameSource`` renders (pitch, yaw, time, mode) at the export's cell size with the same
camera each time, and knows the pivot (where the model's origin lands in the cell). The
GL one fits its camera to the union of the model's bounds over all requested directions,
so nothing is cut off and a sprite keeps its size and place as it turns.

Modes: ``"color"``, ``"albedo"`` and ``"normals"`` give (H, W, 4) uint8 straight-alpha images
as ``s25d.render.renderer.render_image`` does; ``"depth"`` gives (H, W) float32, the view
depth in model units (larger is nearer: each part's depth z' plus its relief), NaN where
nothing is drawn.

The camera is moved by less than a pixel so that the model's origin falls on a pixel corner
(``snap_to_pixel``): the pivot is then whole pixels and the cells need no resampling.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any, Protocol

import numpy as np

from s25d.export.depth import relief_depth
from s25d.export.manifest import Direction
from s25d.export.normal_maps import convert_normal_map, decode_normals
from s25d.model.document import Stroke


class FrameSource(Protocol):
    """Renders the frames of one export with one camera."""

    pivot: tuple[float, float]

    def render(self, pitch: float, yaw: float, time: float, mode: str) -> np.ndarray: ...

    def camera_info(self) -> dict[str, Any]: ...


def union_bounds(boxes: Sequence[tuple[float, float, float, float]]) -> tuple[float, float, float, float]:
    """The smallest (xmin, ymin, xmax, ymax) holding every box."""
    array = np.asarray(boxes, dtype=np.float64).reshape(-1, 4)
    return float(array[:, 0].min()), float(array[:, 1].min()), float(array[:, 2].max()), float(array[:, 3].max())


def snap_to_pixel(camera: Any) -> Any:
    """``camera`` moved by less than a pixel so that the view-plane origin lands on a pixel corner."""
    x, y = camera.to_pixels(np.zeros((1, 2)))[0]
    dx, dy = round(x) - x, round(y) - y
    cx, cy = camera.center
    return replace(camera, center=(cx - dx / camera.scale, cy - dy / camera.scale))


def pivot_of(camera: Any) -> tuple[float, float]:
    """Where the view-plane origin falls in the image, pixels from the top-left, y down."""
    x, y = camera.to_pixels(np.zeros((1, 2)))[0]
    return float(x), float(camera.height - y)


class GLFrameSource:
    """Frames from the GL renderer, one fitted camera, renderers kept for the whole export.

    With ``use_current_context`` the caller has made its own GL 4.2 core context current in
    this thread (an editor worker thread); otherwise the process's headless EGL context is
    used. ``view_at(pitch, yaw)`` gives the interpolated view (``interpolate_view`` by default).
    """

    def __init__(
        self,
        doc: Any,
        camera: Any,
        samples: int = 4,
        *,
        effects: Any = None,
        view_at: Callable[[float, float], Any] | None = None,
        use_current_context: bool = False,
    ) -> None:
        self.doc = doc
        self.camera = camera
        self.samples = samples
        self.effects = effects
        self.view_at = view_at or (lambda pitch, yaw: _interpolate(doc, pitch, yaw))
        self.use_current_context = use_current_context
        self.pivot = pivot_of(camera)
        self._renderers: dict[int, Any] = {}
        self._readback: Any = None

    def _renderer(self, samples: int) -> Any:
        from s25d.render.renderer import EffectTable, Renderer

        if not self._renderers and not self.use_current_context:
            from s25d.render.context import headless_context

            headless_context()
        if not isinstance(self.effects, EffectTable):
            self.effects = EffectTable(self.effects)
        if samples not in self._renderers:
            self._renderers[samples] = Renderer(self.effects, samples=samples)
        return self._renderers[samples]

    def render(self, pitch: float, yaw: float, time: float, mode: str) -> np.ndarray:
        view = self.view_at(pitch, (yaw + 180.0) % 360.0 - 180.0)
        if mode == "depth":
            return self._render_depth(view, time)
        return self._draw(self._renderer(self.samples), self.doc, view, time, mode)

    def _draw(self, renderer: Any, doc: Any, view: Any, time: float, mode: str) -> np.ndarray:
        from s25d.render.gl.readback import Readback

        if self._readback is None:
            self._readback = Readback(self.camera.width, self.camera.height, "export readback")
        renderer.render(doc, view, self.camera, framebuffer=self._readback.framebuffer, time=time, mode=mode)
        return self._readback.read()

    def _render_depth(self, view: Any, time: float) -> np.ndarray:
        """Per-pixel depth: the front-most part's depth z' plus its relief (``export.depth``),
        from the part labels and the normal field of this view."""
        labels, depths = self._part_labels(view)
        normals = decode_normals(convert_normal_map(self._draw(self._renderer(self.samples), self.doc, view, time, "normals"), 0.0, 0.0))
        return relief_depth(labels, depths, normals, float(self.camera.scale))

    def _part_labels(self, view: Any) -> tuple[np.ndarray, np.ndarray]:
        """The front-most part at each pixel (fills and strokes; parts faded below half opacity are
        left out) as labels 1.. (0: none), and each label's depth z' (index 0 unused): each part
        drawn solid in a colour that is its index (24 bits), without anti-aliasing so no two
        indices blend, then looked up."""
        keep = [shape for shape in view.shapes if shape.opacity >= 0.5]
        coded = [_index_coded(shape, i + 1) for i, shape in enumerate(keep)]
        doc = replace(self.doc, background=(0.0, 0.0, 0.0, 0.0)) if self.doc is not None else self.doc
        image = self._draw(self._renderer(0), doc, replace(view, shapes=coded), 0.0, "color")
        index = (image[..., 0].astype(np.int64) << 16) | (image[..., 1].astype(np.int64) << 8) | image[..., 2]
        depths = np.array([np.nan] + [float(shape.depth) for shape in keep], dtype=np.float64)
        index[(image[..., 3] < 255) | (index > len(keep))] = 0
        return index, depths

    def camera_info(self) -> dict[str, Any]:
        return {"center": [float(c) for c in self.camera.center], "pixels_per_unit": float(self.camera.scale)}

    def release(self) -> None:
        """Free the renderers and the readback target (their context must be current)."""
        for renderer in self._renderers.values():
            renderer.release()
        self._renderers.clear()
        if self._readback is not None:
            self._readback.release()
            self._readback = None


def _index_color(index: int) -> tuple[float, float, float, float]:
    """A part index as an exact RGBA8 colour (24 bits of index, opaque)."""
    return ((index >> 16 & 255) / 255.0, (index >> 8 & 255) / 255.0, (index & 255) / 255.0, 1.0)


def _index_coded(shape: Any, index: int) -> Any:
    """``shape`` drawn solid, fill and stroke alike, in the colour of its index."""
    color = _index_color(index)
    stroke = shape.stroke
    if stroke is not None or shape.kind == "stroke" or not all(shape.closed):
        stroke = replace(stroke or Stroke(), color=color)
    return replace(shape, fill=color, opacity=1.0, material=None, stroke=stroke)


def _interpolate(doc: Any, pitch: float, yaw: float) -> Any:
    from s25d.model.interpolate import interpolate_view

    return interpolate_view(doc, pitch, yaw)


def fitted_camera(
    view_at: Callable[[float, float], Any],
    directions: Sequence[Direction],
    width: int,
    height: int,
    margin: float | None = None,
) -> Any:
    """A camera that shows the model whole in every direction (``margin`` None: the renderer's
    own, so a one-direction export frames the model exactly as ``s25d render`` does)."""
    from s25d.render.cpu.camera import fit_camera

    boxes = [view_at(d.pitch, (d.yaw + 180.0) % 360.0 - 180.0).bounds() for d in directions]
    if margin is None:
        return fit_camera(union_bounds(boxes), width, height)
    return fit_camera(union_bounds(boxes), width, height, margin)


def gl_frame_source(
    doc: Any,
    directions: Sequence[Direction],
    width: int,
    height: int,
    samples: int,
    margin: float | None,
    view_at: Callable[[float, float], Any] | None = None,
    **kwargs: Any,
) -> GLFrameSource:
    """The default frame source of an export: the GL renderer, camera fitted to all directions."""
    view_at = view_at or (lambda pitch, yaw: _interpolate(doc, pitch, yaw))
    camera = snap_to_pixel(fitted_camera(view_at, directions, width, height, margin))
    return GLFrameSource(doc, camera, samples, view_at=view_at, **kwargs)
