"""What the viewport shows at the current orientation, as outlines the tools can hit-test.

Every part shows at every key view (``Editor.view_here``): a part drawn there is its Bézier
paths (what the artist edits); a part not drawn there is its *guess*, the blend of its drawn
views (``Outline.guess``), which editing adopts. Between key views the outlines are what a
render shows there. Outlines are in the model's depth order, back to front,
as the renderer draws them.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from s25d.model.document import Document
from s25d.model.interpolate import interpolate_view
from s25d.ui.geometry import distance_to_polyline, point_in_polygons, sample_path

if TYPE_CHECKING:
    from s25d.ui.editor_state import Editor


@dataclass
class Outline:
    """One part's outline at the current orientation (model units, view plane)."""

    part_id: str
    polylines: list[np.ndarray]
    closed: list[bool]
    evenodd: bool = False
    guess: bool = False

    def contains(self, point: tuple[float, float]) -> bool:
        closed = [poly for poly, c in zip(self.polylines, self.closed) if c]
        return bool(closed) and point_in_polygons(point, closed, self.evenodd)

    def distance(self, point: tuple[float, float]) -> float:
        return min((distance_to_polyline(point, p, c) for p, c in zip(self.polylines, self.closed)), default=np.inf)

    def bounds(self) -> tuple[float, float, float, float]:
        pts = np.vstack(self.polylines)
        return float(pts[:, 0].min()), float(pts[:, 1].min()), float(pts[:, 0].max()), float(pts[:, 1].max())


def editor_outlines(editor: Editor) -> list[Outline]:
    """Every part the editor shows at its orientation, back to front (see the module docstring)."""
    doc, here = editor.doc, editor.key_view_here()
    parts = {part.id: part for part in doc.parts}
    outlines = []
    for shape in editor.view_here().shapes:
        part = parts[shape.part_id]
        evenodd = part.fill_rule == "evenodd"
        drawn = part.views.get(here.id) if here is not None else None
        if drawn is not None and any(len(path.points) >= 2 for path in drawn.paths):
            paths = drawn.paths
            outlines.append(Outline(part.id, [sample_path(path) for path in paths], [path.closed for path in paths], evenodd))
        elif here is not None:  # a guess, in the key view's drawing coordinates
            to_drawing = editor.drawing_roll()
            outlines.append(Outline(part.id, [poly @ to_drawing for poly in shape.paths], list(shape.closed), evenodd, True))
        elif shape.paths:
            outlines.append(Outline(part.id, list(shape.paths), list(shape.closed), evenodd))
    return [outline for outline in outlines if outline.polylines]


def interpolated_outlines(doc: Document, pitch: float, yaw: float) -> list[Outline]:
    """Outlines of the parts as interpolation places them at (pitch, yaw) in a render."""
    view = interpolate_view(doc, pitch, yaw)
    return [
        Outline(shape.part_id, list(shape.paths), list(shape.closed), shape.fill_rule == "evenodd")
        for shape in view.shapes
        if shape.paths
    ]


def hit_part(outlines: list[Outline], point: tuple[float, float], tolerance: float) -> str | None:
    """The front-most part under ``point`` (inside it, or within ``tolerance`` of an open curve)."""
    for outline in reversed(outlines):
        if outline.contains(point) or outline.distance(point) <= tolerance:
            return outline.part_id
    return None
