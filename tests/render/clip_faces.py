"""A head with eyes and a pupil drawn in a front and a side view, for the clipping tests."""
from __future__ import annotations

import numpy as np

from s25d.model.anchors import view_rotation
from s25d.model.document import BezierPath, Clip, Document, KeyView, Material, Part, PartView

HEAD = (0.9, 0.8, 0.6, 1.0)
EYE = (0.0, 0.0, 1.0, 1.0)
PUPIL = (1.0, 0.0, 0.0, 1.0)


def ellipse_path(cx: float, cy: float, rx: float, ry: float) -> BezierPath:
    t = np.linspace(0.0, 2.0 * np.pi, 16, endpoint=False)
    return BezierPath.smooth_through(np.column_stack([cx + rx * np.cos(t), cy + ry * np.sin(t)]))


def ellipsoid_part(part_id: str, center: tuple, radii: tuple, views: list[KeyView], fill: tuple) -> Part:
    """The part an artist would draw for an axis-aligned ellipsoid: its outline in each view."""
    part = Part(part_id)
    for view in views:
        rotation = view_rotation(view.pitch, view.yaw)
        c = rotation @ np.asarray(center, dtype=float)
        shape = (rotation @ np.diag(np.square(radii)) @ rotation.T)[:2, :2]
        part.views[view.id] = PartView([ellipse_path(c[0], c[1], np.sqrt(shape[0, 0]), np.sqrt(shape[1, 1]))], fill=fill)
    return part


def face(parts: tuple[str, ...] = ("head", "eye"), clips: dict[str, Clip] | None = None, material: str | None = None) -> Document:
    """The head (a sphere), its right eye near the front, the left eye and the right pupil,
    of which ``parts`` are kept, with ``clips`` by part id; ``material`` shades every part."""
    views = [KeyView("front", 0, 0), KeyView("side", 0, 90)]
    made = {
        "head": ellipsoid_part("head", (0, 0, 0), (30, 30, 30), views, HEAD),
        "eye": ellipsoid_part("eye", (12, 8, 26), (7, 8, 4), views, EYE),
        "eye-left": ellipsoid_part("eye-left", (-12, 8, 26), (7, 8, 4), views, EYE),
        "pupil": ellipsoid_part("pupil", (14, 8, 29.5), (3, 4, 2), views, PUPIL),
    }
    doc = Document(key_views=views, parts=[made[name] for name in made if name in parts])
    for part_id, clip in (clips or {}).items():
        doc.part(part_id).clip = clip
    if material is not None:
        doc.materials[material] = Material(material, material)
        for part in doc.parts:
            part.material = material
    return doc
