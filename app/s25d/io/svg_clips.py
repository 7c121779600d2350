"""SVG ``clip-path`` <-> a part's clip (``Part.clip``), for svg_import and svg_export.

Import: a shape whose ``clip-path`` names a ``<clipPath>`` holding one ``<use href="#ID">`` of
another imported shape, or one copy of another shape's outline (what Inkscape's Object > Clip >
Set writes), is clipped inside that shape's part; a copy of the outline together with a
rectangle around it under ``clip-rule="evenodd"`` (what the exporter writes for a hole) is
clipped outside it. Any other clip path is not imported and counted as ``clip-path`` in the
key view's skipped kinds. Export writes those same constructions, so a round trip keeps clips.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any
from xml.etree import ElementTree

import numpy as np
import svgelements as se
from scipy.spatial import cKDTree

from s25d.model.clips import cycle_through
from s25d.model.document import BezierPath, Clip

XLINK_HREF = "{http://www.w3.org/1999/xlink}href"
SKIPPED_KIND = "clip-path"
CHECKED_POINTS = 256  # per path: the points of one outline checked against the other
DENSE_POINTS = 4096  # per path: the other outline, sampled finely enough to measure the distance
MATCH_TOLERANCE = 1e-2  # of the outline's size: a copy of an outline is this close to it


@dataclass
class ClipSource:
    """A ``<clipPath>``'s one child, as written: a ``<use>`` target, or geometry (model units,
    in the user space of the shape it clips) with its clip rule."""

    use: str | None = None
    paths: list[BezierPath] | None = None
    evenodd: bool = False


def clip_reference(element: se.Shape) -> str | None:
    """The id a shape's ``clip-path: url(#id)`` names (attribute or style), or None."""
    value = str(element.values.get("clip-path", "") or "").strip()
    if not value.startswith("url(") or not value.endswith(")"):
        return None if value in ("", "none") else value
    return value[4:-1].strip().strip("'\"").lstrip("#")


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _matrix(element: ElementTree.Element) -> se.Matrix:
    return se.Matrix(element.get("transform")) if element.get("transform") else se.Matrix()


def element_transforms(root: ElementTree.Element) -> dict[str, se.Matrix]:
    """Every element id -> its transform to the SVG's user space (its own and its ancestors')."""
    found: dict[str, se.Matrix] = {}

    def walk(element: ElementTree.Element, outer: se.Matrix) -> None:
        total = _matrix(element) * outer
        if element.get("id"):
            found[str(element.get("id"))] = total
        for child in element:
            if _local(child.tag) not in ("clipPath", "defs", "mask", "pattern", "symbol", "marker"):
                walk(child, total)

    walk(root, se.Matrix())
    return found


def clip_sources(root: ElementTree.Element, transforms: dict[str, se.Matrix], referrers: set[tuple[str, str]],
                 to_model: Any) -> dict[tuple[str, str], ClipSource | None]:
    """For each (``<clipPath>`` id, id of a shape that refers to it): the clip path's one child
    in that shape's user space (None when the clip path has another form: several children,
    text, a mask, units of the bounding box...)."""
    definitions = {element.get("id"): element for element in root.iter() if _local(element.tag) == "clipPath"}
    sources: dict[tuple[str, str], ClipSource | None] = {}
    for clip_id, element_id in referrers:
        sources[(clip_id, element_id)] = _source(definitions.get(clip_id), transforms.get(element_id, se.Matrix()), to_model)
    return sources


def _source(element: ElementTree.Element | None, outer: se.Matrix, to_model: Any) -> ClipSource | None:
    """A clip path's one child, its geometry mapped by ``outer`` (the clipped shape's transform)."""
    if element is None or element.get("clipPathUnits", "userSpaceOnUse") != "userSpaceOnUse":
        return None
    children = [child for child in element if _local(child.tag) not in ("title", "desc")]
    if len(children) != 1:
        return None
    child = children[0]
    if _local(child.tag) == "use":
        href = child.get("href") or child.get(XLINK_HREF)
        offset = any(_number(child.get(key)) for key in ("x", "y")) or child.get("transform")
        return ClipSource(use=href.lstrip("#")) if href and not offset else None
    paths = to_model(child, _matrix(child) * outer)
    rule = child.get("clip-rule") or _style(child).get("clip-rule") or element.get("clip-rule") or "nonzero"
    return ClipSource(paths=paths, evenodd=rule == "evenodd") if paths else None


def _number(value: str | None) -> float:
    try:
        return float(value) if value else 0.0
    except ValueError:
        return 1.0  # a length with units: not the plain offset this reader follows


def _style(element: ElementTree.Element) -> dict[str, str]:
    items = (item.split(":", 1) for item in (element.get("style") or "").split(";") if ":" in item)
    return {key.strip(): value.strip() for key, value in items}


def samples(paths: list[BezierPath], count: int = CHECKED_POINTS) -> np.ndarray:
    """``count`` points along each path, evenly in its segments' parameter (model units)."""
    chunks = []
    for path in paths:
        seg = path.segments()
        if not len(seg):
            continue
        u = np.linspace(0.0, len(seg), count, endpoint=False)
        index = np.minimum(u.astype(np.int64), len(seg) - 1)
        t = (u - index)[:, None]
        p0, p1, p2, p3 = seg[index, 0], seg[index, 1], seg[index, 2], seg[index, 3]
        chunks.append((1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3)
    return np.vstack(chunks) if chunks else np.zeros((0, 2))


def same_outline(a: list[BezierPath], b: list[BezierPath]) -> bool:
    """Whether two outlines trace the same curves (each within MATCH_TOLERANCE of their size of
    the other), however their segments are laid out (a circle as written, or as a path)."""
    pa, pb = samples(a), samples(b)
    if len(a) != len(b) or not len(pa) or not len(pb):
        return False
    lo_a, hi_a, lo_b, hi_b = pa.min(axis=0), pa.max(axis=0), pb.min(axis=0), pb.max(axis=0)
    tolerance = MATCH_TOLERANCE * float(max((hi_a - lo_a).max(), (hi_b - lo_b).max(), 1e-9))
    if np.abs(lo_a - lo_b).max() > tolerance or np.abs(hi_a - hi_b).max() > tolerance:
        return False
    return _near(pa, samples(b, DENSE_POINTS), tolerance) and _near(pb, samples(a, DENSE_POINTS), tolerance)


def _near(points: np.ndarray, curve: np.ndarray, tolerance: float) -> bool:
    """Whether every point lies within ``tolerance`` of the sampled curve."""
    distance, _ = cKDTree(curve).query(points, distance_upper_bound=tolerance)
    return bool(np.isfinite(distance).all())


def _is_box_around(path: BezierPath, others: list[BezierPath]) -> bool:
    """Whether ``path`` is an axis-aligned rectangle enclosing ``others``."""
    points = samples([path])
    lo, hi = points.min(axis=0), points.max(axis=0)
    on_side = np.minimum(np.abs(points - lo), np.abs(points - hi)).min(axis=1)
    inner = samples(others)
    return bool(len(inner)) and on_side.max() <= 1e-6 * max(float(np.ptp(points)), 1.0) \
        and bool((inner.min(axis=0) > lo).all() and (inner.max(axis=0) < hi).all())


def clip_of(source: ClipSource | None, element_ids: dict[str, str], outlines: dict[str, list[BezierPath]]) -> Clip | None:
    """The clip a shape gets from its clip path's one child, or None (not an importable form).
    ``element_ids``: SVG element id -> imported shape id; ``outlines``: shape id -> its paths."""
    if source is None:
        return None
    if source.use is not None:
        target = element_ids.get(source.use)
        return Clip(target) if target is not None else None
    paths = source.paths or []
    for shape_id, outline in outlines.items():
        if same_outline(paths, outline):
            return Clip(shape_id)
    if source.evenodd and len(paths) >= 2:
        for box in range(len(paths)):
            rest = paths[:box] + paths[box + 1:]
            if not _is_box_around(paths[box], rest):
                continue
            for shape_id, outline in outlines.items():
                if same_outline(rest, outline):
                    return Clip(shape_id, "outside")
    return None


def drop_cycles(clips: dict[str, Clip]) -> list[str]:
    """Remove clips (shape id -> clip) that name the shape itself or close a cycle; the ids
    whose clip was removed."""
    dropped = []
    for shape_id in list(clips):
        targets = {key: clip.part for key, clip in clips.items()}
        if cycle_through(targets, shape_id) is not None:
            del clips[shape_id]
            dropped.append(shape_id)
    return dropped


def export_clips(shapes: list, box: tuple[float, float, float, float], outline_data: Any) -> tuple[list[str], dict[str, str], set[str]]:
    """The ``<clipPath>`` definitions of a view's clipped shapes (ShapeAt, back to front), the
    ``clip-path`` attribute text per clipped part id, and the ids of the parts not drawn at all
    (clipped inside a part absent from the view). ``outline_data(shape)`` is a shape's path data;
    ``box`` the exported viewBox, around which an ``outside`` clip's rectangle is drawn."""
    present = {shape.part_id: shape for shape in shapes if shape.paths and shape.kind == "fill"}
    hidden = _left_out(shapes, present)
    defs: list[str] = []
    attributes: dict[str, str] = {}
    made: dict[tuple[str, str], str] = {}
    for shape in shapes:
        clip = shape.clip
        if clip is None or shape.part_id in hidden:
            continue
        target = present.get(clip.part)
        if target is None or clip.part in hidden:
            continue
        key = (clip.part, clip.mode)
        if key not in made:
            made[key] = clip_id = f"s25d-clip-{len(made) + 1}"
            defs.append(_clip_path(clip_id, target, clip.mode, box, outline_data))
        attributes[shape.part_id] = f'clip-path="url(#{made[key]})"'
    return defs, attributes, hidden


def _left_out(shapes: list, present: dict) -> set[str]:
    """The parts clipped inside a part that has no filled region in the view, or inside one of
    those (they are not seen)."""
    clips = {shape.part_id: shape.clip for shape in shapes if shape.clip is not None}
    hidden: set[str] = set()
    changed = True
    while changed:
        changed = False
        for part_id, clip in clips.items():
            if part_id not in hidden and clip.mode == "inside" and (clip.part not in present or clip.part in hidden):
                hidden.add(part_id)
                changed = True
    return hidden


def _clip_path(clip_id: str, target: Any, mode: str, box: tuple[float, float, float, float], outline_data: Any) -> str:
    """One ``<clipPath>``: a ``<use>`` of the clip part, or (outside) a rectangle well around the
    view with a copy of the clip part's outline cut out of it by the even-odd rule."""
    if mode == "inside":
        href = f"#{target.part_id}"
        return f'    <clipPath id="{clip_id}"><use href={_quote(href)} xlink:href={_quote(href)}/></clipPath>'
    x, y, width, height = box
    x0, y0, x1, y1 = x - width, y - height, x + 2.0 * width, y + 2.0 * height
    rect = f"M{x0:g},{y0:g} L{x1:g},{y0:g} L{x1:g},{y1:g} L{x0:g},{y1:g} Z"
    return f'    <clipPath id="{clip_id}"><path clip-rule="evenodd" d="{rect} {outline_data(target)}"/></clipPath>'


def _quote(text: str) -> str:
    from xml.sax.saxutils import quoteattr

    return quoteattr(text)
