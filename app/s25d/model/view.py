"""What interpolation hands the renderer: every visible part at one orientation.

Produced by ``s25d.model.interpolate.interpolate_view(doc, pitch, yaw)``; consumed by the
renderer, the SVG exporter and the editor. Coordinates are model units in the screen
plane of the orientation (x right, y up), already placed at each part's rotated anchor.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from s25d.model.document import RGBA, Clip, ConstraintKind, FillRule, NormalField, PartKind, Stroke


@dataclass
class ConstraintAt:
    """A crease or ridge stroke at this orientation: an open polyline (M, 2)."""

    polyline: np.ndarray
    kind: ConstraintKind = "crease"
    flip: bool = False


@dataclass
class ShapeAt:
    """One part at one orientation.

    ``paths`` are dense polylines (N_i, 2), float64; ``closed[i]`` says whether path i is
    closed (the last point is *not* repeated). Several paths form one shape with holes,
    filled by ``fill_rule``. ``depth`` is the rotated anchor's z' (larger is in front).
    ``opacity`` in [0, 1] fades a part that exists only in some key views. ``guess``: the part
    is not wholly drawn here and this is the blend of its drawn views (the editor's view only).
    ``clip`` is the part's clip (the clip part is found among the view's shapes by its id).
    """

    part_id: str
    paths: list[np.ndarray]
    closed: list[bool]
    kind: PartKind = "fill"
    fill_rule: FillRule = "nonzero"
    fill: RGBA = (0.8, 0.8, 0.8, 1.0)
    stroke: Stroke | None = None
    material: str | None = None
    depth: float = 0.0
    opacity: float = 1.0
    constraints: list[ConstraintAt] = field(default_factory=list)
    guess: bool = False
    clip: Clip | None = None
    normal_field: NormalField = "paper"

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) over all paths."""
        pts = np.vstack(self.paths) if self.paths else np.zeros((1, 2))
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])


@dataclass
class ViewAt:
    """The whole model at (pitch, yaw), degrees: shapes back to front."""

    pitch: float
    yaw: float
    shapes: list[ShapeAt] = field(default_factory=list)

    def bounds(self) -> tuple[float, float, float, float]:
        if not self.shapes:
            return (-1.0, -1.0, 1.0, 1.0)
        boxes = np.array([shape.bounds() for shape in self.shapes])
        return (float(boxes[:, 0].min()), float(boxes[:, 1].min()), float(boxes[:, 2].max()), float(boxes[:, 3].max()))
