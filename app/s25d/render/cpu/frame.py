"""The CPU stage of a frame: from a ViewAt and a camera to the arrays the GL passes draw.

Everything is gathered into a few flat numpy arrays (fan triangles for the stencil, cover
quads, stroke triangles, contour samples), each uploaded once per frame; the passes then
draw ranges of them. Python loops here run per part or per path, never per vertex.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from s25d.model.document import Stroke
from s25d.model.view import ShapeAt, ViewAt
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.clip_plan import ClipDraw, add_clips, hidden_behind_clip_parts
from s25d.render.cpu.contour import CONSTRAINT_STEP_PX, SEGMENT_PX, closed_pixel_rings, contour_samples_many, inward_right_sides
from s25d.render.cpu.fringe import FLOATS as FRINGE_FLOATS
from s25d.render.cpu.fringe import fill_fringes, fringe_strip_lengths, miter_normals, stroke_fringe
from s25d.render.cpu.grid import ShadedParts, pack_parts
from s25d.render.cpu.host_block import GridSettings
from s25d.render.cpu.medial import medial_radii_many
from s25d.render.cpu.polyline import Rings, decimate_for_screen, decimated_rings
from s25d.render.cpu.strokes import stroke_triangles

FILL_STEP_PX = 6.0  # stencil contour: a vertex every 6 px (final image) or 8 degrees of turning
COVER_MARGIN_PX = 1.0
STENCIL_INSET_PX = 0.5  # target pixels: the fringe covers the contour's half pixel either side
FLAT_NORMAL = np.array([0.5, 0.5, 1.0, 1.0])  # n = (0, 0, 1) encoded as n * 0.5 + 0.5, opaque

FillKind = Literal["solid", "shaded", "none"]
NO_COLOR = np.zeros(4)  # premultiplied transparent: a part's colour until it is set (read-only, shared)
NO_COLOR.setflags(write=False)
NO_STROKE = (np.zeros((0, 2)), np.zeros((0, FRINGE_FLOATS)))


@dataclass(slots=True)
class PartDraw:
    """What the passes draw for one shape, as ranges into the frame's arrays."""

    shape: ShapeAt
    view_index: int
    fill: FillKind
    fill_rule: str
    rect_px: tuple[float, float, float, float]
    fan: tuple[int, int] = (0, 0)  # the part's triangle fans (one per ring), ``fan_counts`` vertices each
    fan_counts: tuple[int, ...] = ()
    cover_first: int = -1
    shaded_index: int = -1
    stroke_fan: tuple[int, int] = (0, 0)
    stroke_cover_first: int = -1
    fringe: tuple[int, int] = (0, 0)
    stroke_fringe: tuple[int, int] = (0, 0)
    color: np.ndarray = field(default_factory=lambda: NO_COLOR)  # premultiplied RGBA; replaced, never written in place
    stroke_color: np.ndarray = field(default_factory=lambda: NO_COLOR)
    stroke_rect_px: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    clip: ClipDraw | None = None  # a clipped part's stencil work (render/cpu/clip_plan.py)
    clip_rects: list[tuple[float, float, float, float]] | None = None  # what that work covers
    keeps_clip: bool = False  # its cover leaves the clip region of the next clipped run (clip_plan._clip_part_builds)


@dataclass
class FrameGeometry:
    """The per-frame arrays (float32, pixels) and the parts to draw, back to front."""

    parts: list[PartDraw]
    fan_vertices: np.ndarray
    cover_vertices: np.ndarray
    fringe_vertices: np.ndarray
    shaded: ShadedParts


def premultiplied(color: tuple[float, ...], opacity: float) -> np.ndarray:
    """RGBA straight colour times opacity, premultiplied by alpha."""
    r, g, b = color[:3]
    a = (color[3] if len(color) > 3 else 1.0) * opacity
    return np.array([r * a, g * a, b * a, a], dtype=np.float64)


def quad_strips(rects: list[tuple[float, float, float, float]], colors: list) -> np.ndarray:
    """Four vertices (x, y, r, g, b, a) of each rectangle with its colour, as a triangle strip
    each: (4 * len(rects), 6), built in one go (a frame's covers)."""
    out = np.empty((len(rects), 4, 6))
    if not rects:
        return out.reshape(0, 6)
    box = np.array(rects, dtype=np.float64)
    out[:, :, 0] = box[:, [0, 2, 0, 2]]  # strip order: (x0, y0), (x1, y0), (x0, y1), (x1, y1)
    out[:, :, 1] = box[:, [1, 1, 3, 3]]
    out[:, :, 2:] = np.array(colors, dtype=np.float64).reshape(len(rects), 1, 4)
    return out.reshape(-1, 6)


def rect_of(rings: list[np.ndarray], margin: float) -> tuple[float, float, float, float]:
    pts = np.vstack(rings)
    lo = pts.min(axis=0) - margin
    hi = pts.max(axis=0) + margin
    return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])


class FrameBuilder:
    """Collects the arrays of one frame part by part, then hands out one FrameGeometry."""

    def __init__(self) -> None:
        self.fans: list[np.ndarray] = []
        self.fan_count = 0
        self.cover_rects: list[tuple[float, float, float, float]] = []
        self.cover_colors: list = []
        self.cover_count = 0
        self.fringes: list[np.ndarray] = []
        self.fringe_count = 0

    def add_fringe(self, vertices: np.ndarray) -> tuple[int, int]:
        first = self.fringe_count
        self.fringes.append(vertices)
        self.fringe_count += len(vertices)
        return first, len(vertices)

    def add_triangles(self, tris: np.ndarray) -> tuple[int, int]:
        first = self.fan_count
        self.fans.append(tris)
        self.fan_count += len(tris)
        return first, len(tris)

    def add_cover(self, rect: tuple[float, float, float, float], color: np.ndarray) -> int:
        first = self.cover_count
        self.cover_rects.append(rect)  # built all at once by geometry(): quad_strips
        self.cover_colors.append(color)
        self.cover_count += 4
        return first

    def geometry(self, parts: list[PartDraw], shaded: ShadedParts) -> FrameGeometry:
        fans = np.vstack(self.fans).astype(np.float32) if self.fans else np.zeros((0, 2), np.float32)
        covers = quad_strips(self.cover_rects, self.cover_colors).astype(np.float32)
        fringes = np.vstack(self.fringes).astype(np.float32) if self.fringes else np.zeros((0, FRINGE_FLOATS), np.float32)
        return FrameGeometry(parts, fans, covers, fringes, shaded)


@dataclass
class ShapePlan:
    """What the renderer decided for a shape before the CPU stage: shaded or not, solid colour,
    and whether its fill is opaque wherever it is drawn (before the shape's own opacity)."""

    shaded: bool
    color: tuple[float, float, float, float]
    opaque: bool = False


def half_extents(shapes: list[ShapeAt]) -> np.ndarray:
    """Half the longest side of each shape's bounds, model units (the bulge height scale); per
    path by reduceat, then per shape: ``ShapeAt.bounds()`` shape by shape cost ~15 us each."""
    paths = [(k, path) for k, shape in enumerate(shapes) for path in shape.paths if len(path)]
    lo = np.full((len(shapes), 2), np.inf)
    hi = np.full((len(shapes), 2), -np.inf)
    if paths:
        owners = np.array([k for k, _ in paths], dtype=np.int64)
        rings = Rings.of([path for _, path in paths])
        np.minimum.at(lo, owners, np.minimum.reduceat(rings.points, rings.starts))
        np.maximum.at(hi, owners, np.maximum.reduceat(rings.points, rings.starts))
    return 0.5 * np.maximum(hi[:, 0] - lo[:, 0], hi[:, 1] - lo[:, 1])


def shaded_half_extents(shapes: list[ShapeAt], indices: list[int], outlines: FillOutlines, camera: Camera) -> list[float]:
    """``half_extents`` of the shaded shapes (model units) from the bounds their stencil rings
    already have (a vertex-thinned subset of their points, which keeps the extremes to within the
    thinning's chord error), except
    for a shape with an open path, which the rings leave out."""
    half_px = outlines.half_px
    if half_px is None or any(not all(shape.closed) for shape in shapes):
        return half_extents(shapes).tolist()
    return [half_px[index] / camera.scale for index in indices]


def stroke_geometry(shape: ShapeAt, camera: Camera, supersampling: int) -> tuple[np.ndarray, np.ndarray]:
    """Stroke triangles and fringe of a shape: every path of a stroke part or of a fill with a
    stroke, and the open paths of a fill (which cannot be filled), with the default stroke if none."""
    stroke = shape.stroke
    chosen = [
        (path, closed)
        for path, closed in zip(shape.paths, shape.closed)
        if len(path) >= 1 and (shape.kind == "stroke" or stroke is not None or not closed)
    ]
    if not chosen:
        return NO_STROKE
    stroke = stroke or Stroke()
    width = stroke.width * camera.scale
    tris, fringes = [], []
    for path, closed in chosen:
        px = decimate_for_screen(camera.to_pixels(path), closed, FILL_STEP_PX * supersampling)
        inset = min(STENCIL_INSET_PX, 0.25 * width)  # the fringe covers the edges' half pixel inside
        body = butt_ends_inset(px, inset) if stroke.cap == "butt" and not closed else px
        tris.append(stroke_triangles(body, closed, width - 2.0 * inset, stroke.cap, stroke.join))
        fringes.append(stroke_fringe(px, closed, 0.5 * width, stroke.join, stroke.cap))
    return np.vstack(tris), np.vstack(fringes)


def butt_ends_inset(px: np.ndarray, inset: float) -> np.ndarray:
    """An open polyline with its two ends moved ``inset`` along it (at most half the end
    segment), so that a butt end's stencil stops half a pixel short, as its sides do."""
    if len(px) < 2:
        return px
    out = np.array(px, dtype=np.float64)
    for end, neighbour in ((0, 1), (-1, -2)):
        step = out[neighbour] - out[end]
        length = float(np.hypot(*step))
        if length > 1e-9:
            out[end] = out[end] + step * (min(inset, 0.5 * length) / length)
    return out


@dataclass
class FillOutlines:
    """Every fill's stencil rings (pixels) and what the frame needs of them, per shape of the
    view, computed for all shapes at once (polyline.Rings) rather than shape by shape."""

    rings: list[list[np.ndarray]]
    rects: list[tuple[float, float, float, float]]  # bounds of the rings plus the cover margin
    flips: list[np.ndarray]  # per ring of the shape: filled on its right (contour.inward_right_sides)
    fans: np.ndarray  # (V, 2) stencil triangle fans of every ring of 3+ points, shape after shape
    fan_ranges: list[tuple[int, int]]  # per shape, into ``fans``: all its fans
    fan_counts: list[tuple[int, ...]]  # per shape, the vertices of each of its fans, in order
    fan_source: np.ndarray | None = None  # (V,) the point of ``thin`` each fan vertex is (inset or not)
    thin: Rings | None = None  # every shape's stencil rings in one array, shape after shape
    ring_owner: np.ndarray | None = None  # (R,) the shape of each ring of ``thin``
    ring_flips: np.ndarray | None = None  # (R,) filled on the ring's right
    offsets: np.ndarray | None = None  # (N, 2) miter normals of ``thin``'s points (fringe.miter_normals)
    half_px: list[float] | None = None  # per shape, half the longest side of its rings' bounds (pixels)
    def shaded_rings(self, shaded_of_shape: np.ndarray) -> tuple[Rings, np.ndarray] | None:
        """The stencil rings of the shapes with ``shaded_of_shape[shape] >= 0``, and each ring's
        shaded index (contour.contour_samples_many's ``pixels``): the contour normals are
        sampled along the very outline that is drawn (at most r (1 - cos 4°) from the unthinned
        one: 0.7 px at a 300 px radius; and a third of its points to resample)."""
        src = self.thin
        if src is None or self.ring_owner is None:
            return None
        shaded = shaded_of_shape[self.ring_owner]
        chosen = shaded >= 0
        if chosen.all():
            return src, shaded
        lengths = src.lengths[chosen]
        points = src.points[chosen[src.ring_of()]]
        return Rings(points, np.cumsum(lengths) - lengths, lengths), shaded[chosen]


def fill_outlines(view: ViewAt, camera: Camera, step_px: float, margin_px: float, inset_px: float = 0.0) -> FillOutlines:
    """The closed fill paths of every shape in pixels, thinned for the stencil (decimate_for_screen's
    rule), with their bounds, orientation and stencil fans: triangles (anchor, p_i, p_i+1) over every
    ring of three or more points (moved ``inset_px`` inward), anchored at the first point of the
    shape's first such ring, so they stay inside its bounding rectangle; front faces add one to the
    winding count and back faces subtract one, so any anchor gives the right winding numbers."""
    count = len(view.shapes)
    pixels, owner = closed_pixel_rings(view.shapes, camera, fills_only=True)
    owners = owner.tolist()
    thin = decimated_rings(pixels, step_px)
    per_ring = thin.split(thin.points)
    rings: list[list[np.ndarray]] = [[] for _ in range(count)]
    for index, ring in zip(owners, per_ring):
        rings[index].append(ring)
    if not len(thin.points):
        return FillOutlines(rings, [(0.0, 0.0, 0.0, 0.0)] * count, [np.zeros(0, dtype=bool)] * count, np.zeros((0, 2)),
                            [(0, 0)] * count, [()] * count)
    ring_of = thin.ring_of()
    lo = np.full((count, 2), np.inf)
    hi = np.full((count, 2), -np.inf)
    nonempty = thin.lengths > 0  # per ring by reduceat, then per shape: ufunc.at per point costs ~50 times more
    np.minimum.at(lo, owner[nonempty], np.minimum.reduceat(thin.points, thin.starts[nonempty]))
    np.maximum.at(hi, owner[nonempty], np.maximum.reduceat(thin.points, thin.starts[nonempty]))
    following = thin.following(thin.points)  # each point's successor, by slicing (not a gather)
    cross = thin.points[:, 0] * following[:, 1] - following[:, 0] * thin.points[:, 1]
    ring_flips = np.bincount(ring_of, weights=cross, minlength=len(per_ring)) < 0.0  # clockwise: filled on the right
    ring_counts = np.bincount(owner, minlength=count)
    ring_first = (np.cumsum(ring_counts) - ring_counts).tolist()  # rings are stored shape after shape
    counts_of = ring_counts.tolist()
    bounds = np.hstack([lo - margin_px, hi + margin_px]).tolist()
    half_px = (0.5 * np.maximum(hi[:, 0] - lo[:, 0], hi[:, 1] - lo[:, 1])).tolist()
    rects: list[tuple[float, float, float, float]] = [
        tuple(box) if n else (0.0, 0.0, 0.0, 0.0) for box, n in zip(bounds, counts_of)]  # type: ignore[misc]
    # A shape of one ring is filled on the ring's right when the ring is clockwise (either
    # rule); one of several rings asks inward_right_sides (a probe under its fill rule).
    for index, n in enumerate(counts_of):
        if n > 1:
            first = ring_first[index]
            ring_flips[first:first + n] = inward_right_sides(rings[index], view.shapes[index].fill_rule)
    flips = [ring_flips[first:first + n] for first, n in zip(ring_first, counts_of)]
    # Fans: anchored at the first point of each shape's first ring of three or more points, over
    # the rings moved inward by ``inset_px`` (the fringe shades the half pixel inside the contour).
    offsets = miter_normals(thin, ring_flips)  # the stencil inset now, the fringes later
    corners = thin.points - offsets * inset_px if inset_px else thin.points
    # One GL_TRIANGLE_FAN per ring of three or more points, (anchor, p0, ..., p_n-1, p0): n + 2
    # vertices where separate triangles took 3n, written by one gather.
    usable_ring = thin.lengths >= 3  # a shape's first usable point starts its first usable ring
    first_usable = np.full(count, len(thin.points) - 1, dtype=np.int64)
    np.minimum.at(first_usable, owner[usable_ring], thin.starts[usable_ring])
    block = np.where(usable_ring, thin.lengths + 2, 0)
    block_start = np.cumsum(block) - block
    source = np.empty(int(block.sum()), dtype=np.int64)
    usable_points = np.flatnonzero(usable_ring[ring_of])
    point_ring = ring_of[usable_points]
    source[block_start[point_ring] + 1 + usable_points - thin.starts[point_ring]] = usable_points
    used = np.flatnonzero(usable_ring)
    source[block_start[used]] = first_usable[owner[used]]
    source[block_start[used] + thin.lengths[used] + 1] = thin.starts[used]
    fans = np.take(corners, source, axis=0)  # row copies: a fancy index of (N, 2) rows costs ~8 times more
    blocks = block.tolist()
    starts = block_start.tolist()
    fan_ranges: list[tuple[int, int]] = []
    fan_counts: list[tuple[int, ...]] = []
    for first, n in zip(ring_first, counts_of):
        if n == 1:
            size = blocks[first]
            fan_counts.append((size,) if size else ())
            fan_ranges.append((starts[first] if size else 0, size))
        else:
            sizes = tuple(b for b in blocks[first:first + n] if b)
            fan_counts.append(sizes)
            fan_ranges.append((starts[first] if sizes else 0, sum(sizes)))
    return FillOutlines(rings, rects, flips, fans, fan_ranges, fan_counts, source, thin, owner, ring_flips, offsets, half_px)


def add_fill_fringes(builder: FrameBuilder, outlines: FillOutlines, parts_by_shape: dict[int, PartDraw]) -> None:
    """Every fill's fringe in one batch, one triangle strip (fringe.fill_fringes) over the
    stencil rings and their miter normals of ``outlines``; each part is given its range of
    whole rings, and the vertices of a shaded part carry its shaded index."""
    thin, owner = outlines.thin, outlines.ring_owner
    if thin is None or owner is None or outlines.ring_flips is None or not len(thin.points):
        return
    shaded_index = np.zeros(len(outlines.rings))
    for index, part in parts_by_shape.items():
        shaded_index[index] = max(part.shaded_index, 0)
    first, _ = builder.add_fringe(fill_fringes(thin, outlines.ring_flips, shaded_index[owner], offsets=outlines.offsets))
    per_shape = np.bincount(owner, weights=fringe_strip_lengths(thin.lengths), minlength=len(outlines.rings))
    starts = first + np.cumsum(per_shape) - per_shape
    for index, part in parts_by_shape.items():
        part.fringe = (int(starts[index]), int(per_shape[index]))


def build_frame(
    view: ViewAt,
    camera: Camera,
    plans: list[ShapePlan],
    grid: GridSettings | None = None,
    segment_px: float = SEGMENT_PX,
    supersampling: int = 1,
    normal_map: bool = False,
) -> FrameGeometry:
    """The frame's geometry, back to front; shaded shapes also get contour samples and patches.

    ``camera`` is the (supersampled) camera of the target; ``supersampling`` is its factor
    over the final image, which every on-screen density here is given in. For a
    ``normal_map`` strokes get the flat normal (0, 0, 1) as their colour, fully opaque.
    """
    grid = grid or GridSettings()
    builder = FrameBuilder()
    parts: list[PartDraw] = []
    shaded_shapes: list[ShapeAt] = []
    shaded_flips: list[np.ndarray | None] = []
    fringes: dict[int, PartDraw] = {}  # shape index -> its part, for the shapes with rings
    rects: list[tuple[float, float, float, float]] = []
    outlines = fill_outlines(view, camera, FILL_STEP_PX * supersampling, COVER_MARGIN_PX * supersampling, STENCIL_INSET_PX)
    fans_first, _ = builder.add_triangles(outlines.fans)
    clipped = any(shape.clip is not None for shape in view.shapes)
    hidden = hidden_behind_clip_parts(view, plans, [bool(rings) for rings in outlines.rings]) if clipped else set()
    for index, (shape, plan) in enumerate(zip(view.shapes, plans)):
        if index in hidden:
            continue
        rings = outlines.rings[index]
        if shape.kind == "stroke" or shape.stroke is not None or not all(shape.closed):
            stroke_tris, stroke_fringe_vertices = stroke_geometry(shape, camera, supersampling)
        else:  # a closed fill without a stroke (most parts): no stroke geometry to make
            stroke_tris, stroke_fringe_vertices = NO_STROKE
        if not rings and not len(stroke_tris):
            continue
        rect = outlines.rects[index]
        fill: FillKind = "none" if not rings else "shaded" if plan.shaded else "solid"
        part = PartDraw(shape, index, fill, shape.fill_rule, rect)
        flips = outlines.flips[index]
        if fill == "shaded":
            part.shaded_index = len(shaded_shapes)
            shaded_shapes.append(shape)
            shaded_flips.append(flips)
            rects.append(rect)
        elif fill == "solid":
            part.color = premultiplied(plan.color, shape.opacity)
            part.cover_first = builder.add_cover(rect, part.color)
        if len(stroke_tris):
            part.stroke_fan = builder.add_triangles(stroke_tris)
            stroke = shape.stroke or Stroke()
            # The cover clears the fringe's stencil marks too: they reach half a pixel past the
            # stroke's edge, which is half a pixel past its (inset) triangles, more at miter tips.
            stroke_rect = rect_of([stroke_tris], (COVER_MARGIN_PX + 1.0) * supersampling)
            part.stroke_color = FLAT_NORMAL.copy() if normal_map else premultiplied(stroke.color, shape.opacity)
            part.stroke_cover_first = builder.add_cover(stroke_rect, part.stroke_color)
            part.stroke_rect_px = stroke_rect
            part.stroke_fringe = builder.add_fringe(stroke_fringe_vertices)
        if rings:
            first, length = outlines.fan_ranges[index]
            part.fan = (fans_first + first, length)
            part.fan_counts = outlines.fan_counts[index]
            fringes[index] = part
        parts.append(part)
    add_fill_fringes(builder, outlines, fringes)
    if clipped:
        add_clips(builder, view, outlines, parts, fans_first, STENCIL_INSET_PX)
    shaded_of_shape = np.full(len(view.shapes), -1, dtype=np.int64)
    shaded_indices = [0] * len(shaded_shapes)  # the view index of each shaded shape
    for index, part in fringes.items():
        shaded_of_shape[index] = part.shaded_index
        if part.shaded_index >= 0:
            shaded_indices[part.shaded_index] = index
    samples = contour_samples_many(
        shaded_shapes, camera, segment_px * supersampling, CONSTRAINT_STEP_PX * supersampling, shaded_flips,
        outlines.shaded_rings(shaded_of_shape),
    )
    shape_aware = [kept for shape, kept in zip(shaded_shapes, samples) if shape.normal_field == "shape-aware"]
    for aware, radii in zip(shape_aware, medial_radii_many([aware.segments for aware in shape_aware])):
        aware.radii = radii
    screen = (-COVER_MARGIN_PX, -COVER_MARGIN_PX, camera.width + COVER_MARGIN_PX, camera.height + COVER_MARGIN_PX)
    rules = [shape.fill_rule for shape in shaded_shapes]
    extras = [(float(shape.opacity), float(shape.depth), float(half))
              for shape, half in zip(shaded_shapes, shaded_half_extents(shaded_shapes, shaded_indices, outlines, camera))]
    return builder.geometry(parts, pack_parts(samples, rects, extras, grid, screen, rules))
