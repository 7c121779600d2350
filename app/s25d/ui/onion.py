"""The onion skin: the selected parts' drawings in the neighbouring key views, to trace against.

Each drawing is shown alone, placed at its part's anchor turned to the current orientation
(``Interpolator.drawing_at``), in the coordinates the editor's outlines use here.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from s25d.model.anchors import view_rotation
from s25d.model.interpolate import interpolator_for
from s25d.ui.scene import Outline

if TYPE_CHECKING:
    from s25d.ui.editor_state import Editor

ONION_VIEWS = 2
"""How many of a part's other key views the onion skin shows: the nearest in angle."""


def angle_between(a: tuple[float, float], b: tuple[float, float]) -> float:
    """The angle in degrees between the viewing directions of two (pitch, yaw) orientations."""
    za, zb = view_rotation(*a)[2], view_rotation(*b)[2]
    return math.degrees(math.acos(max(-1.0, min(1.0, float(za @ zb)))))


def onion_outlines(editor: Editor) -> list[Outline]:
    """The selected parts' drawings in their nearest other key views, at the current orientation."""
    doc = editor.doc
    here = editor.key_view_here()
    interpolator = interpolator_for(doc)
    to_drawing = editor.drawing_roll()
    outlines = []
    for part_id in editor.selection:
        part = doc.part(part_id)
        others = [(index, view) for index, view in enumerate(doc.key_views)
                  if view.id in part.views and (here is None or view.id != here.id)]
        others.sort(key=lambda item: angle_between((item[1].pitch, item[1].yaw), (editor.pitch, editor.yaw)))
        for index, _view in others[:ONION_VIEWS]:
            drawing = interpolator.drawing_at(part_id, index, editor.pitch, editor.yaw)
            if drawing:
                outlines.append(Outline(part_id, [poly @ to_drawing for poly, _ in drawing], [closed for _, closed in drawing]))
    return outlines
