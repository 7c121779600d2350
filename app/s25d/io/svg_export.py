"""The interpolated view as SVG, in the importer's conventions.

One path per visible part, back to front, each with ``id`` and ``inkscape:label`` = the
part's id (the label, which import matches first, keeps a generated-looking id such as
``path12`` matching when the file comes back): fill parts
are filled (and stroked where the part has an outline), stroke parts are stroked only.
Paths are cubic Béziers: at a key view, the part's drawing there as it was drawn; between
views, a spline fitted to the blended outline (``bezier_fit``) within ``FIT_TOLERANCE`` of
the view's size. The origin is the centre of the viewBox and y points up in the model, so
SVG y = -model y. The viewBox is the largest one the key views were imported from
(centred on the origin), else the view's bounds with a margin; ``width`` and ``height``
are in the unit of that drawing's page (``210mm``) where it was imported with one. A
clipped part gets a ``clip-path`` the importer reads back (svg_clips.py); one clipped
inside a part absent from the view is left out.
"""
from __future__ import annotations

import re
from xml.sax.saxutils import escape, quoteattr

import numpy as np

from s25d.io.bezier_fit import fit_path
from s25d.io.svg_clips import export_clips
from s25d.io.svg_names import INKSCAPE_NS
from s25d.model.document import RGBA, BezierPath, Document
from s25d.model.interpolate import interpolator_for
from s25d.model.view import ShapeAt, ViewAt

MARGIN = 0.05
FIT_TOLERANCE = 5e-4
"""Largest distance of a fitted spline from the blended outline, as a fraction of the view's size."""
UNIT = re.compile(r"^\s*([0-9.eE+-]+)\s*([a-z%]*)\s*$")


def _hex(color: RGBA) -> str:
    r, g, b = (int(round(float(np.clip(c, 0.0, 1.0)) * 255)) for c in color[:3])
    return f"#{r:02x}{g:02x}{b:02x}"


def _number(value: float) -> str:
    text = f"{value:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _point(point: np.ndarray) -> str:
    return f"{_number(float(point[0]))},{_number(-float(point[1]))}"


def bezier_data(control: np.ndarray, closed: bool) -> str:
    """SVG path data of one subpath's cubic control points (y flipped to SVG's downward axis)."""
    if len(control) == 0:
        return ""
    points = np.vstack([control, control[:1]]) if closed else control
    curves = [f"{_point(points[i])} {_point(points[i + 1])} {_point(points[i + 2])}" for i in range(1, len(points) - 2, 3)]
    head = f"M{_point(points[0])}"
    return head + (f" C{' '.join(curves)}" if curves else "") + (" Z" if closed else "")


def path_data(shape: ShapeAt, tolerance: float, drawn: list[BezierPath] | None = None) -> str:
    """SVG path data for all subpaths of a shape: its drawing when given, else splines
    fitted to its polylines within ``tolerance``."""
    if drawn is not None:
        return " ".join(bezier_data(path.points, path.closed) for path in drawn if len(path.points))
    return " ".join(bezier_data(fit_path(polyline, closed, tolerance), closed)
                    for polyline, closed in zip(shape.paths, shape.closed) if len(polyline) >= 2)


def drawn_paths(doc: Document, pitch: float, yaw: float) -> dict[str, list[BezierPath]]:
    """At a key view's orientation, each part's drawing there (what the interpolation shows
    there, to write as drawn); empty at any other orientation."""
    for view in doc.key_views:
        if abs(pitch - view.pitch) <= 1e-6 and abs((yaw - view.yaw + 180.0) % 360.0 - 180.0) <= 1e-6:
            return {part.id: part.views[view.id].paths for part in doc.parts if view.id in part.views}
    return {}


def _attributes(shape: ShapeAt) -> list[str]:
    attrs = [f"id={quoteattr(shape.part_id)}", f"inkscape:label={quoteattr(shape.part_id)}"]
    if shape.kind == "fill":
        attrs.append(f'fill="{_hex(shape.fill)}"')
        if shape.fill[3] < 1.0:
            attrs.append(f'fill-opacity="{_number(shape.fill[3])}"')
        attrs.append(f'fill-rule="{shape.fill_rule}"')
    else:
        attrs.append('fill="none"')
    stroke = shape.stroke
    if stroke is not None:
        attrs.append(f'stroke="{_hex(stroke.color)}" stroke-width="{_number(stroke.width)}"')
        attrs.append(f'stroke-linecap="{stroke.cap}" stroke-linejoin="{stroke.join}"')
        dashes = stroke.extras.get("dasharray")
        if isinstance(dashes, list) and dashes:
            attrs.append(f'stroke-dasharray="{" ".join(_number(float(d)) for d in dashes)}"')
        if stroke.color[3] < 1.0:
            attrs.append(f'stroke-opacity="{_number(stroke.color[3])}"')
    if shape.opacity < 1.0:
        attrs.append(f'opacity="{_number(shape.opacity)}"')
    return attrs


def _source_box(doc: Document) -> tuple[tuple[float, float, float, float], dict] | None:
    """The largest viewBox the key views were imported from, with its drawing's page size."""
    found = []
    for kv in doc.key_views:
        svg = kv.extras.get("svg", {})
        box = svg.get("viewBox")
        if isinstance(box, (list, tuple)) and len(box) == 4:
            found.append(((float(box[2]) * float(box[3]), float(box[2]), float(box[3])), svg.get("page") or {}))
    if not found:
        return None
    (_, width, height), page = max(found, key=lambda item: item[0])
    return (-width / 2.0, -height / 2.0, width, height), page


def frame(doc: Document, view: ViewAt) -> tuple[float, float, float, float]:
    """The exported viewBox (x, y, width, height) in SVG coordinates."""
    source = _source_box(doc)
    if source is not None:
        return source[0]
    xmin, ymin, xmax, ymax = view.bounds()
    half_w = max(abs(xmin), abs(xmax)) * (1.0 + MARGIN) or 1.0
    half_h = max(abs(ymin), abs(ymax)) * (1.0 + MARGIN) or 1.0
    return (-half_w, -half_h, 2.0 * half_w, 2.0 * half_h)


def page_size(doc: Document, width: float, height: float) -> tuple[str, str]:
    """``width`` and ``height`` attributes: in the source page's unit (``210mm``) where the
    drawing was imported with a page size in a unit, else in user units."""
    source = _source_box(doc)
    page = source[1] if source is not None else {}
    sizes = [UNIT.match(str(page.get(key, ""))) for key in ("width", "height")]
    if source is None or not all(sizes):
        return _number(width), _number(height)
    box = source[0]
    (w, w_unit), (h, h_unit) = ((float(m.group(1)), m.group(2)) for m in sizes if m is not None)
    if w_unit == "%" or h_unit == "%" or box[2] <= 0 or box[3] <= 0:
        return _number(width), _number(height)
    return (f"{_number(width * w / box[2])}{w_unit}", f"{_number(height * h / box[3])}{h_unit}")


def view_to_svg(doc: Document, view: ViewAt, drawn: dict[str, list[BezierPath]] | None = None) -> str:
    """An interpolated view as an SVG document (text); ``drawn``: parts' drawings to write as drawn."""
    x, y, width, height = frame(doc, view)
    tolerance = FIT_TOLERANCE * max(width, height)
    page_w, page_h = page_size(doc, width, height)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
        f'xmlns:inkscape="{INKSCAPE_NS}" viewBox="{_number(x)} {_number(y)} {_number(width)} '
        f'{_number(height)}" width="{page_w}" height="{page_h}">',
        f"  <title>{escape(doc.name or 's25d')} at pitch {_number(view.pitch)}, yaw {_number(view.yaw)}</title>",
    ]
    defs, clip_attributes, left_out = export_clips(
        view.shapes, (x, y, width, height),
        lambda shape: path_data(shape, tolerance, (drawn or {}).get(shape.part_id)))
    if defs:
        lines += ["  <defs>", *defs, "  </defs>"]
    clip_targets = {shape.clip.part for shape in view.shapes if shape.clip is not None}
    for shape in view.shapes:
        if not shape.paths or shape.part_id in left_out:
            continue
        data = path_data(shape, tolerance, (drawn or {}).get(shape.part_id))
        attributes = _attributes(shape)
        if shape.part_id in clip_attributes:
            attributes.append(clip_attributes[shape.part_id])
        if shape.part_id in clip_targets and shape.fill_rule == "evenodd":
            attributes.append('clip-rule="evenodd"')  # what a <use> of it clips by
        lines.append(f"  <path {' '.join(attributes)} d=\"{data}\"/>")
    lines.append("</svg>")
    return "\n".join(lines) + "\n"


def export_svg(doc: Document, pitch: float, yaw: float) -> str:
    """The document interpolated at (pitch, yaw) degrees, as SVG text."""
    return view_to_svg(doc, interpolator_for(doc).view_at(pitch, yaw), drawn_paths(doc, pitch, yaw))
