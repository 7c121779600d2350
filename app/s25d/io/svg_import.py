"""SVG drawings in, a Document out: one key view per SVG, or per layer of one SVG (svgelements).

Conventions: y points up, one user unit is one model unit, and the origin is the centre of
each drawing's viewBox, its page or its shapes' bounds (``ORIGINS``). Every closed path or
basic shape becomes a closed contour, open paths open ones; a path with several subpaths
stays one part (holes and fill rule kept). Transforms are applied. A filled shape becomes a
"fill" part (with its outline as ``Part.stroke`` when it is stroked too); a shape that is
only stroked becomes a "stroke" part. Opacity multiplies into the colours' alpha; a gradient
paint becomes its mean colour. The same part across views is matched by the name the artist
gave it (``svg_names.artist_name``: label, data-name, else an id that is not generated); a
named group's unnamed shapes are one part, their subpaths its subpaths. A shape with no
name matches nothing: it is a part of its own view. Two shapes of one drawing with the same
name stay two parts: the later one gets ``-2``, ``-3``... appended and the key view's
``extras["svg"]["renamed"]`` maps each new id to the original. A shape whose coordinates
exceed ``limits.MAX_COORDINATE`` is refused, naming the file and the shape. A ``clip-path``
to another shape becomes the part's clip (svg_clips.py).
"""
from __future__ import annotations

import copy
import io
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import numpy as np
import svgelements as se

from s25d.errors import S25DFormatError
from s25d.io import svg_clips
from s25d.io.limits import MAX_COORDINATE
from s25d.io.svg_layers import SvgLayer, read_layers
from s25d.io.svg_names import INKSCAPE_NS, artist_name, is_layer, own_attributes
from s25d.io.svg_notes import local_name, not_imported
from s25d.model.document import RGBA, BezierPath, Clip, Document, FillRule, KeyView, LineCap, LineJoin, Part, PartKind, PartView, Stroke
from s25d.model.geometry import flatten_path, signed_area
from s25d.model.ids import unique_id
from s25d.model.view_weights import wrap_yaw

MAX_SHAPES_PER_FILE = 100_000
_CAPS: dict[str, LineCap] = {"butt": "butt", "round": "round", "square": "square"}
_JOINS: dict[str, LineJoin] = {"miter": "miter", "round": "round", "bevel": "bevel"}


@dataclass
class ImportedShape:
    """One SVG shape in model coordinates, before it is merged into a Document."""

    id: str
    paths: list[BezierPath]
    fill: RGBA | None
    stroke: Stroke | None
    fill_rule: FillRule
    renamed_from: str | None = None
    named: bool = True  # matched across views by its name (else a part of its own view)
    source: str = ""  # the element's id in the file (or its kind), for messages and the report
    label: str = ""  # the name as the artist wrote it (the id is made safe)
    members: int = 1  # shapes gathered into this part
    group: str | None = None  # the named group this part's shapes came from
    element_id: str | None = None  # the SVG id (a <use href> names it)
    clip_ref: str | None = None  # the id its clip-path names
    clip: Clip | None = None


def gradient_colors(root: ElementTree.Element) -> dict[str, RGBA]:
    """Gradient id -> the mean colour of its stops (following href chains).

    svgelements resolves a gradient paint to black; a flat part takes the gradient's mean colour.
    """
    gradients = {el.get("id", ""): el for el in root.iter() if el.tag.rsplit("}", 1)[-1].endswith("Gradient") and el.get("id")}
    result: dict[str, RGBA] = {}
    for gradient_id in gradients:
        element, hops = gradients[gradient_id], 0
        stops = [el for el in element if el.tag.rsplit("}", 1)[-1] == "stop"]
        while not stops and hops < 8:
            href = element.get("href") or element.get("{http://www.w3.org/1999/xlink}href") or ""
            linked = gradients.get(href.lstrip("#"))
            if linked is None:
                break
            element = linked
            stops = [el for el in element if el.tag.rsplit("}", 1)[-1] == "stop"]
            hops += 1
        colors = [_stop_color(stop) for stop in stops]
        if colors:
            r, g, b, a = (float(c) for c in np.mean(colors, axis=0))
            result[gradient_id] = (r, g, b, a)
    return result


def _stop_color(stop: ElementTree.Element) -> tuple[float, float, float, float]:
    style = dict(item.split(":", 1) for item in (stop.get("style") or "").split(";") if ":" in item)
    style = {key.strip(): value.strip() for key, value in style.items()}
    color = se.Color(style.get("stop-color", stop.get("stop-color", "black")))
    opacity = _number(style.get("stop-opacity", stop.get("stop-opacity")), 1.0)
    if color.value is None:
        return (0.0, 0.0, 0.0, 0.0)
    return (color.red / 255.0, color.green / 255.0, color.blue / 255.0, color.alpha / 255.0 * opacity)


def _paint(element: se.Shape, key: str, color: se.Color | None, opacity: float,
           gradients: dict[str, RGBA]) -> RGBA | None:
    """A fill or stroke paint as a flat colour (gradients by their mean colour)."""
    value = str(element.values.get(key, "")).strip()
    if value.startswith("url(") and value.endswith(")"):
        reference = value[4:-1].strip().strip("'\"").lstrip("#")
        flat = gradients.get(reference)
        if flat is not None:
            extra = _number(element.values.get(f"{key}-opacity"), 1.0) * opacity
            return (flat[0], flat[1], flat[2], flat[3] * extra)
    return _color(color, opacity)


def _color(color: se.Color | None, opacity: float) -> RGBA | None:
    if color is None or color.value is None:
        return None
    alpha = (color.alpha / 255.0) * opacity
    return (color.red / 255.0, color.green / 255.0, color.blue / 255.0, float(alpha))


def _number(value: Any, default: float) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return default


def _cubic(segment: se.PathSegment) -> list[tuple[complex, complex, complex, complex]]:
    """A path segment as cubic Bézier control points (complex numbers)."""
    def c(point: se.Point) -> complex:
        return complex(point.x, point.y)

    if isinstance(segment, se.CubicBezier):
        return [(c(segment.start), c(segment.control1), c(segment.control2), c(segment.end))]
    if isinstance(segment, se.QuadraticBezier):
        p0, q, p1 = c(segment.start), c(segment.control), c(segment.end)
        return [(p0, p0 + 2.0 * (q - p0) / 3.0, p1 + 2.0 * (q - p1) / 3.0, p1)]
    if isinstance(segment, se.Arc):
        curves: list[tuple[complex, complex, complex, complex]] = []
        for curve in segment.as_cubic_curves():
            curves.extend(_cubic(curve))
        return curves
    start, end = c(segment.start), c(segment.end)
    return [(start, start + (end - start) / 3.0, start + 2.0 * (end - start) / 3.0, end)]


def _subpath_points(subpath: se.Path) -> tuple[list[complex], bool]:
    """Control points (document convention) of one subpath and whether it is closed."""
    points: list[complex] = []
    closed = False
    for segment in subpath:
        if isinstance(segment, se.Move):
            if segment.end is not None:
                points = [complex(segment.end.x, segment.end.y)]
            continue
        if isinstance(segment, se.Close):
            closed = True
            if segment.start is not None and segment.end is not None and abs(
                    complex(segment.start.x, segment.start.y) - complex(segment.end.x, segment.end.y)) > 1e-9:
                for curve in _cubic(se.Line(segment.start, segment.end)):
                    points.extend(curve[1:])
            break
        if segment.start is None or segment.end is None:
            continue
        if not points:
            points = [complex(segment.start.x, segment.start.y)]
        for curve in _cubic(segment):
            points.extend(curve[1:])
    if closed and len(points) >= 4:
        points = points[:-1]
    return points, closed


def _paths(shape: se.Shape, to_user: se.Matrix, centre: complex, keep_dots: bool) -> list[BezierPath]:
    """The subpaths in model coordinates; zero-length ones only where a round or square cap
    draws them as a dot (``keep_dots``)."""
    path = se.Path(shape)
    path.reify()  # a rotated or skewed basic shape keeps its transform until reified
    result = []
    for subpath in path.as_subpaths():
        points, closed = _subpath_points(subpath)
        if len(points) < 4 or (closed and len(points) < 3):
            continue
        array = np.array([[p.real, p.imag] for p in points])
        user = array @ np.array([[to_user.a, to_user.b], [to_user.c, to_user.d]]) + np.array([to_user.e, to_user.f])
        model = np.stack([user[:, 0] - centre.real, centre.imag - user[:, 1]], axis=1)
        if np.ptp(model, axis=0).max() <= 0 and not keep_dots:
            continue
        result.append(BezierPath(model, closed))
    return result


def _stroke(shape: se.Shape, opacity: float, scale: float, gradients: dict[str, RGBA]) -> Stroke | None:
    color = _paint(shape, "stroke", shape.stroke, opacity, gradients)
    width = _number(getattr(shape, "implicit_stroke_width", None) or shape.stroke_width, 1.0) * scale
    if color is None or width <= 0:
        return None
    cap = str(shape.values.get("stroke-linecap", "butt"))
    join = str(shape.values.get("stroke-linejoin", "miter"))
    stroke = Stroke(width=width, color=color, cap=_CAPS.get(cap, "butt"), join=_JOINS.get(join, "miter"))
    drawn_width = _number(shape.values.get("stroke-width"), 0.0)
    dash_scale = width / drawn_width if drawn_width > 0 else scale
    dashes = _dashes(shape.values.get("stroke-dasharray"), dash_scale)
    if dashes:
        stroke.extras["dasharray"] = dashes
    return stroke


def _dashes(value: Any, scale: float) -> list[float]:
    """A stroke-dasharray in model units (kept in Stroke.extras; empty when solid)."""
    if value is None or str(value).strip() in ("", "none"):
        return []
    try:
        numbers = [float(v) * scale for v in str(value).replace(",", " ").split()]
    except ValueError:
        return []
    if not numbers or sum(numbers) <= 0 or min(numbers) < 0:
        return []
    return numbers


def _check_size(name: str, shape_id: str, paths: list[BezierPath], stroke: Stroke | None) -> None:
    """Refuse a shape too large (or not finite) for a .s25d file, naming the file and the shape."""
    worst = max(float(np.max(np.abs(path.points))) if len(path.points) else 0.0 for path in paths)
    if stroke is not None:
        worst = max(worst, abs(stroke.width))
    if not worst <= MAX_COORDINATE:
        size = f"reach {worst:.3g} model units" if np.isfinite(worst) else "overflow (not finite)"
        raise S25DFormatError(
            f"{name}: shape {shape_id!r}: coordinates {size}, beyond the "
            f"{MAX_COORDINATE:g} a model allows (scale the drawing down)"
        )


ORIGINS = ("viewbox-centre", "page-centre", "drawing-centre")
"""Where each drawing's model origin lies: the centre of its viewBox, of its page, or of its shapes."""


@dataclass
class _Found:
    """A drawable shape of the SVG tree and the name it is imported under."""

    element: se.Shape
    name: str | None  # the artist's name: the shape's own, else its named group's
    grouped: bool  # the name is a group's (its unnamed shapes become one part)
    source: str  # the element's id in the file ("" if none)


@dataclass
class SvgDrawing:
    """One drawing read from an SVG file (or one of its layers), in model coordinates."""

    shapes: list[ImportedShape]
    box: tuple[float, float, float, float]  # the viewBox (x, y, w, h), user units
    skipped: dict[str, int]  # what was not imported, by kind (svg_notes.not_imported)
    gradients: int  # gradient paints imported as their mean colour
    page: dict[str, Any]  # the page's width and height as written ("210mm"), for export
    origin: tuple[float, float]  # the model origin, in user units


@dataclass
class _Frame:
    """How svgelements' output maps back to the file's user units, and the page's size."""

    box: tuple[float, float, float, float]
    to_user: se.Matrix
    scale: float
    page: dict[str, Any]
    page_centre: tuple[float, float]


def _parse(name: str) -> tuple[se.SVG, ElementTree.Element]:
    """The drawing parsed by svgelements (geometry) and by ElementTree (structure, notes)."""
    try:
        svg = se.SVG.parse(name)
        root = ElementTree.parse(name).getroot()
    except FileNotFoundError:
        raise S25DFormatError(f"{name}: no such file") from None
    except Exception as error:  # noqa: BLE001 - svgelements raises many kinds on malformed XML
        raise S25DFormatError(f"{name}: not a readable SVG ({type(error).__name__}: {error})") from None
    if not isinstance(svg, se.SVG) or local_name(root.tag) != "svg":
        raise S25DFormatError(f"{name}: not a readable SVG (its root element is not <svg>)")
    return svg, root


def _frame(svg: se.SVG, root: ElementTree.Element) -> _Frame:
    page = {key: root.get(key) for key in ("width", "height") if root.get(key)}
    if svg.viewbox is not None and svg.viewbox.width and svg.viewbox.height:
        box = (float(svg.viewbox.x), float(svg.viewbox.y), float(svg.viewbox.width), float(svg.viewbox.height))
        to_user = ~se.Matrix(svg.viewbox_transform) if svg.viewbox_transform else se.Matrix()
    else:
        box = (0.0, 0.0, _number(svg.width, 0.0), _number(svg.height, 0.0))
        to_user = se.Matrix()
    scale = float(np.sqrt(abs(to_user.a * to_user.d - to_user.b * to_user.c)))
    centre = to_user.point_in_matrix_space(se.Point(_number(svg.width, 0.0) / 2.0, _number(svg.height, 0.0) / 2.0))
    return _Frame(box, to_user, scale, page, _inkscape_page_centre(root) or (float(centre.x), float(centre.y)))


def _inkscape_page_centre(root: ElementTree.Element) -> tuple[float, float] | None:
    """The centre of the first page of an Inkscape multi-page document, user units."""
    for element in root.iter(f"{{{INKSCAPE_NS}}}page"):
        x, y, w, h = (_number(element.get(key), float("nan")) for key in ("x", "y", "width", "height"))
        if all(np.isfinite(v) for v in (x, y, w, h)):
            return (x + w / 2.0, y + h / 2.0)
    return None


def _found_shapes(node: se.Group, group: str | None, top_level: bool, named_use: bool = False) -> Iterator[_Found]:
    """The drawable shapes under ``node``, in drawing order, with the names they import under.

    A group's name (not a layer's) goes to its shapes that have none of their own; a named
    ``<use>`` (a clone) names all it shows."""
    for child in node:
        attributes = own_attributes(child.values)
        if isinstance(child, (se.Group, se.Use)):
            name = None if is_layer(attributes, top_level) else artist_name(attributes)
            clone = isinstance(child, se.Use) and name is not None
            yield from _found_shapes(child, name or group, False, named_use or clone)
        elif isinstance(child, se.Shape):
            own = None if named_use else artist_name(attributes)
            yield _Found(child, own or group, own is None and group is not None, str(attributes.get("id") or ""))


def _imported(found: _Found, frame: _Frame, gradients: dict[str, RGBA]) -> ImportedShape | None:
    """One shape in model coordinates about the user-space origin (y up); None if not drawn."""
    element = found.element
    if str(element.values.get("visibility", "")) in ("hidden", "collapse"):
        return None
    opacity = _number(element.values.get("opacity"), 1.0)
    fill = _paint(element, "fill", element.fill, opacity, gradients)
    stroke = _stroke(element, opacity, frame.scale, gradients)
    if fill is None and stroke is None:
        return None
    dots = fill is None and stroke is not None and stroke.cap != "butt"
    paths = _paths(element, frame.to_user, 0j, dots)
    if not paths:
        return None
    kind = type(element).__name__.lower()
    rule: FillRule = "evenodd" if str(element.values.get("fill-rule", "nonzero")) == "evenodd" else "nonzero"
    wanted = found.name or found.source or kind
    return ImportedShape(wanted, paths, fill, stroke, rule, named=found.name is not None,
                         source=found.source or kind, label=wanted, element_id=found.source or None,
                         clip_ref=svg_clips.clip_reference(element))


def _paint_key(shape: ImportedShape) -> tuple[Any, ...]:
    """What must agree for two shapes to be drawn as one part: fill, fill rule and stroke."""
    stroke = shape.stroke
    stroke_key = None if stroke is None else (stroke.width, stroke.color, stroke.cap, stroke.join,
                                              tuple(stroke.extras.get("dasharray", ())))
    return (shape.fill, shape.fill_rule if shape.fill is not None else None, stroke_key)


def _group_into(shapes: list[ImportedShape], groups: dict[str, int], shape: ImportedShape) -> None:
    """Add a named group's shape to its part. Consecutive shapes painted alike are one part;
    a change of paint starts the next (``NAME``, ``NAME-2``, ``NAME-3``... in drawing order),
    so every shape keeps its paint and its place in the stacking order."""
    last = shapes[-1] if shapes else None
    mergeable = shape.fill is None or shape.fill_rule == "nonzero"
    if last is not None and mergeable and last.group == shape.id and _paint_key(last) == _paint_key(shape):
        last.paths = _counter_clockwise(last.paths) if last.members == 1 else last.paths
        last.paths.extend(_counter_clockwise(shape.paths))
        last.members += 1
        return
    count = groups.get(shape.id, 0) + 1
    groups[shape.id] = count
    shape.group = shape.id
    if count > 1:
        shape.id = shape.label = f"{shape.id}-{count}"
    shapes.append(shape)


def _counter_clockwise(paths: list[BezierPath]) -> list[BezierPath]:
    """A shape's subpaths turned so that its largest (a fill closes open ones) runs
    counter-clockwise: shapes gathered into one nonzero-filled part then add up where they
    overlap instead of cutting holes."""
    areas = [signed_area(flatten_path(path)) for path in paths]
    if not areas or areas[int(np.argmax(np.abs(areas)))] >= 0:
        return list(paths)
    return [BezierPath(np.roll(p.points[::-1], 1, axis=0) if p.closed else p.points[::-1], p.closed) for p in paths]


def _origin(choice: str, frame: _Frame, shapes: list[ImportedShape]) -> tuple[float, float]:
    """The model origin in user units (y down) for ``choice`` (one of ``ORIGINS``)."""
    if choice == "page-centre":
        return frame.page_centre
    if choice == "drawing-centre":
        points = np.vstack([flatten_path(path) for shape in shapes for path in shape.paths])
        low, high = points.min(axis=0), points.max(axis=0)
        return (float(low[0] + high[0]) / 2.0, -float(low[1] + high[1]) / 2.0)
    x, y, w, h = frame.box
    return (x + w / 2.0, y + h / 2.0)


def _placed(shapes: list[ImportedShape], origin: tuple[float, float]) -> None:
    """Move the shapes so that ``origin`` (user units) is the model's origin."""
    offset = np.array([-origin[0], origin[1]])
    for shape in shapes:
        shape.paths = [BezierPath(path.points + offset, path.closed) for path in shape.paths]


def _unique_names(shapes: list[ImportedShape]) -> None:
    """Two named shapes of one drawing with the same name stay two parts: the later is renamed."""
    taken: set[str] = set()
    for shape in shapes:
        wanted = shape.id
        shape.id = unique_id(wanted, taken)
        taken.add(shape.id)
        if shape.named and shape.id != unique_id(wanted, ()):
            shape.renamed_from = wanted


def read_drawing(name: str, svg: se.Group, frame: _Frame, gradients: dict[str, RGBA], origin: str,
                 notes: tuple[dict[str, int], int], root: ElementTree.Element, top_level: bool = True) -> SvgDrawing:
    """The drawable shapes under ``svg`` (a file's root or one of its layers) as a drawing;
    ``root`` is the file's XML tree, where clip paths are looked up."""
    if origin not in ORIGINS:
        raise S25DFormatError(f"{name}: origin {origin!r} is not one of {', '.join(ORIGINS)}")
    shapes: list[ImportedShape] = []
    groups: dict[str, int] = {}
    for found in _found_shapes(svg, None, top_level):
        shape = _imported(found, frame, gradients)
        if shape is None:
            continue
        _check_size(name, shape.source, shape.paths, shape.stroke)
        if found.grouped:
            _group_into(shapes, groups, shape)
        else:
            shapes.append(shape)
        if len(shapes) > MAX_SHAPES_PER_FILE:
            raise S25DFormatError(f"{name}: more than {MAX_SHAPES_PER_FILE} shapes")
    if not shapes:
        raise S25DFormatError(f"{name}: no shapes (paths or basic shapes with a fill or a stroke) found")
    _unique_names(shapes)
    resolve_clips(root, shapes, notes[0])
    centre = _origin(origin, frame, shapes)
    _placed(shapes, centre)
    for shape in shapes:
        _check_size(name, shape.source, shape.paths, shape.stroke)
    return SvgDrawing(shapes, frame.box, notes[0], notes[1], frame.page, centre)


def read_svg_drawing(path: str | Path, origin: str = "viewbox-centre") -> SvgDrawing:
    """The drawable shapes of one SVG file, in model coordinates about ``origin``."""
    name = str(path)
    svg, root = _parse(name)
    return read_drawing(name, svg, _frame(svg, root), gradient_colors(root), origin, not_imported(root), root)


def read_svg_layers(path: str | Path, origin: str = "drawing-centre") -> list[tuple[SvgLayer, SvgDrawing]]:
    """Each visible top-level layer of one SVG file as a drawing (svg_layers names the rules)."""
    name = str(path)
    svg, root = _parse(name)
    frame, gradients = _frame(svg, root), gradient_colors(root)
    groups = [child for child in svg if type(child) is se.Group]
    result = []
    for layer in read_layers(name, root):
        if layer.index is None:
            continue
        if layer.index >= len(groups):
            raise S25DFormatError(f"{name}: layer {layer.label!r}: its content could not be read")
        where = f"{name}: layer {layer.label!r}"
        result.append((layer, read_drawing(where, groups[layer.index], frame, gradients, origin,
                                           not_imported(layer.element, root), root, top_level=False)))
    return result


def resolve_clips(root: ElementTree.Element, shapes: list[ImportedShape], skipped: dict[str, int]) -> None:
    """Give the shapes whose clip-path is another shape of the drawing their clip (svg_clips.py).

    Runs before the drawing is moved to its origin: clip sources and outlines are compared in
    the same frame (user units, y up). ``skipped["clip-path"]`` (svg_notes counts every use)
    keeps only the clip paths not imported: other forms, and clips that would close a cycle."""
    referrers = {(shape.clip_ref, shape.element_id or "") for shape in shapes if shape.clip_ref}
    if not referrers:
        return
    transforms = svg_clips.element_transforms(root)
    sources = svg_clips.clip_sources(root, transforms, referrers, _element_paths)
    element_ids = {shape.element_id: shape.id for shape in shapes if shape.element_id}
    outlines = {shape.id: shape.paths for shape in shapes if shape.fill is not None}
    clips: dict[str, Clip] = {}
    for shape in shapes:
        if shape.clip_ref is None:
            continue
        clip = svg_clips.clip_of(sources.get((shape.clip_ref, shape.element_id or "")), element_ids, outlines)
        if clip is not None and clip.part != shape.id:
            clips[shape.id] = clip
    svg_clips.drop_cycles(clips)
    for shape in shapes:
        shape.clip = clips.get(shape.id)
    left = skipped.get(svg_clips.SKIPPED_KIND, 0) - len(clips)
    if left > 0:
        skipped[svg_clips.SKIPPED_KIND] = left
    else:
        skipped.pop(svg_clips.SKIPPED_KIND, None)


def _element_paths(child: ElementTree.Element, matrix: se.Matrix) -> list[BezierPath]:
    """A clip path's child element (a path or basic shape) in model coordinates about the
    user-space origin (y up, as ``_imported`` reads shapes), drawn in a user space that
    ``matrix`` maps to the SVG's."""
    child = copy.deepcopy(child)
    child.attrib.pop("transform", None)
    for node in child.iter():
        node.tag = node.tag.rsplit("}", 1)[-1]  # plain names inside the wrapper's SVG namespace
        for key in [key for key in node.attrib if key.startswith("{")]:
            del node.attrib[key]
    text = (f'<svg xmlns="http://www.w3.org/2000/svg"><g transform="matrix({matrix.a},{matrix.b},{matrix.c},'
            f'{matrix.d},{matrix.e},{matrix.f})">{ElementTree.tostring(child, encoding="unicode")}</g></svg>')
    try:
        parsed = se.SVG.parse(io.StringIO(text))
    except Exception:  # noqa: BLE001 - svgelements raises many kinds on odd input: not an importable clip
        return []
    found = [element for element in parsed.elements() if isinstance(element, se.Shape)]
    return _paths(found[0], se.Matrix(), 0j, False) if len(found) == 1 else []


def _insert_order(order: list[str], ids: list[str]) -> list[str]:
    """Merge a view's drawing order into the parts' order: new ids go after their predecessor."""
    merged = list(order)
    previous: str | None = None
    for part_id in ids:
        if part_id not in merged:
            at = merged.index(previous) + 1 if previous is not None else 0
            merged.insert(at, part_id)
        previous = part_id
    return merged


def _stored_yaw(yaw: float) -> float:
    """A key view's yaw as the file stores it: as given within [-180, 180], else wrapped."""
    return yaw if -180.0 <= yaw <= 180.0 else wrap_yaw(yaw)


@dataclass
class _View:
    """A key view to be: its orientation, names and drawing."""

    pitch: float
    yaw: float
    name: str
    source: str  # what the report and errors call it: the file, or the file and layer
    drawing: SvgDrawing
    extras: dict[str, Any]


def _check_orientation(source: str, pitch: float, yaw: float, seen: dict[tuple[float, float], str]) -> None:
    if not -90.0 <= float(pitch) <= 90.0:
        raise S25DFormatError(f"{source}: pitch {pitch} is outside [-90, 90]")
    if not np.isfinite(float(yaw)):
        raise S25DFormatError(f"{source}: yaw {yaw} is not a finite number of degrees")
    key = (round(float(pitch), 6), round(wrap_yaw(float(yaw)), 6) if abs(pitch) < 90 else 0.0)
    if key in seen:
        raise S25DFormatError(f"{source}: view {pitch:g},{yaw:g} given twice (also {seen[key]})")
    seen[key] = source


def _view_extras(drawing: SvgDrawing, file: str, origin: str) -> dict[str, Any]:
    extras: dict[str, Any] = {"file": file, "viewBox": list(drawing.box), "skipped": drawing.skipped,
                              "origin": origin, "origin_at": list(drawing.origin)}
    if drawing.gradients:
        extras["gradients"] = drawing.gradients
    if drawing.page:
        extras["page"] = dict(drawing.page)
    renamed = {shape.id: shape.renamed_from for shape in drawing.shapes if shape.renamed_from is not None}
    if renamed:
        extras["renamed"] = renamed
    return extras


def _name_unnamed(views: list[_View]) -> None:
    """Unnamed shapes never match across views: each gets a part id of its own, after the
    named ones (its generated id where that is free); clips naming it follow."""
    taken = {shape.id for view in views for shape in view.drawing.shapes if shape.named}
    for view in views:
        moved: dict[str, str] = {}
        for shape in view.drawing.shapes:
            if not shape.named:
                new_id = unique_id(shape.id, taken)
                moved[shape.id] = new_id
                shape.id = new_id
                taken.add(new_id)
        for shape in view.drawing.shapes:
            if shape.clip is not None and shape.clip.part in moved:
                shape.clip = replace(shape.clip, part=moved[shape.clip.part])


def _document(views: list[_View]) -> Document:
    """The key views and their parts, matched by name (``svg_names``)."""
    _name_unnamed(views)
    doc = Document()
    parts: dict[str, Part] = {}
    order: list[str] = []
    for view in views:
        view_id = unique_id(view.name or "view", [kv.id for kv in doc.key_views])
        doc.key_views.append(KeyView(view_id, float(view.pitch), _stored_yaw(float(view.yaw)), name=view.name,
                                     extras={"svg": view.extras}))
        for shape in view.drawing.shapes:
            part = parts.get(shape.id)
            if part is None:
                kind: PartKind = "fill" if shape.fill is not None else "stroke"
                part = Part(shape.id, name=shape.id if shape.renamed_from else (shape.label or shape.id), kind=kind,
                            fill_rule=shape.fill_rule, stroke=shape.stroke)
                parts[shape.id] = part
            if part.clip is None:
                part.clip = shape.clip
            fill = shape.fill if shape.fill is not None else (shape.stroke.color if shape.stroke else (0, 0, 0, 1))
            source: dict[str, Any] = {"id": shape.source}
            if shape.members > 1:
                source["shapes"] = shape.members
            if not shape.named:
                source["unnamed"] = True
            part.views[view_id] = PartView(paths=shape.paths, fill=fill, extras={"svg": source})
        order = _insert_order(order, [shape.id for shape in view.drawing.shapes])
    doc.parts = [parts[part_id] for part_id in order]
    _drop_clip_cycles(doc)
    return doc


def _drop_clip_cycles(doc: Document) -> None:
    """Clips that different views give in opposite directions (a cycle) are not kept."""
    clips = {part.id: part.clip for part in doc.parts if part.clip is not None}
    for part_id in svg_clips.drop_cycles(clips):
        doc.part(part_id).clip = None


def import_svg_views(views: Mapping[tuple[float, float], str | Path], origin: str = "viewbox-centre") -> Document:
    """A Document with one key view per SVG file, keyed by (pitch, yaw) in degrees."""
    if not views:
        raise S25DFormatError("import-svg: no views given")
    seen: dict[tuple[float, float], str] = {}
    pending: list[_View] = []
    for (pitch, yaw), path in views.items():
        _check_orientation(str(path), pitch, yaw, seen)
        drawing = read_svg_drawing(path, origin)
        pending.append(_View(float(pitch), float(yaw), Path(path).stem, str(path), drawing,
                             _view_extras(drawing, Path(path).name, origin)))
    return _document(pending)


def import_svg_layers(path: str | Path, origin: str = "drawing-centre") -> Document:
    """A Document with one key view per visible top-level layer of one SVG file (``svg_layers``)."""
    seen: dict[tuple[float, float], str] = {}
    pending: list[_View] = []
    for layer, drawing in read_svg_layers(path, origin):
        assert layer.orientation is not None  # read_layers refuses a visible layer without one
        pitch, yaw = layer.orientation
        source = f"{path}: layer {layer.label!r}"
        _check_orientation(source, pitch, yaw, seen)
        extras = _view_extras(drawing, Path(path).name, origin)
        extras["layer"] = layer.label
        pending.append(_View(pitch, yaw, layer.label, source, drawing, extras))
    return _document(pending)
