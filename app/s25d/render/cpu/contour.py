"""Contour normals (the CPU stage of Section III-A) and the float64 reference of eq. (1)-(3).

Per shaded part: its closed rings resampled by their length on screen, outward 2D normals
(x, y, 0) at their vertices whatever the winding of the input (each ring is tested against
the fill rule), and the normals of its shading constraints (creases and ridges). The GPU
gets them as *segments* (a, b, normal at a, normal at b).

Beyond the paper: eq. (1) sums normals at points weighted by 1/r^2, which ripples near a
coarse contour. We weight each segment by the exact integral of 1/r^2 along it, with the
normal varying linearly between its ends; with h the distance from p to the segment's line
and s0, s1 the ends' coordinates along it:

    I0 = integral ds / (s^2 + h^2)   = atan2(h (s1 - s0), h^2 + s0 s1) / h   (one atan)
    I1 = integral s ds / (s^2 + h^2) = ln((s1^2 + h^2) / (s0^2 + h^2)) / 2

    sum mu / r^2 = mu_a I0 + (mu_b - mu_a) (I1 - s0 I0) / L,   omega = sum I0

The field then equals the contour normal on the contour and is smooth inside, with a few
dozen segments where the point sum needs hundreds (docs/PERFORMANCE.md has the figures).
Constraint normals are point samples with a compact kernel, 1/(r^2 + s^2) fading to zero at
``GridSettings.constraint_radius_px`` (s, the softening, gives the fold a width of a few
pixels), so a crease bends the field near it and nowhere else.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from s25d.model.geometry import as_complex
from s25d.model.view import ConstraintAt, ShapeAt
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.polyline import Rings, as_points, inside, next_points, path_length, previous_points, resample, split_rows, winding_numbers

SEGMENT_PX = 16.0  # target segment length on screen (final image pixels)
MIN_SEGMENTS = 12
MAX_SEGMENTS = 96  # per ring
CONSTRAINT_STEP_PX = 3.0
CONSTRAINT_RADIUS_PX = 40.0  # default of GridSettings.constraint_radius_px
CONSTRAINT_SOFTENING_PX = 5.0  # default of GridSettings.constraint_softening_px
MIN_DISTANCE_PX = 1e-3


@dataclass
class ContourSamples:
    """One part's samples in window pixels: segments (S, 8) and constraint points (C, 4);
    ``radii`` (S, 2), the medial-ball radii at each segment's ends, for a part shaded by the
    shape-aware field (s25d.render.cpu.medial), None for the paper's field."""

    segments: np.ndarray
    constraints: np.ndarray
    radii: np.ndarray | None = None


def segment_count(length_px: float, segment_px: float = SEGMENT_PX) -> int:
    """How many segments a ring of this length on screen gets."""
    return int(segment_counts(np.array([length_px]), segment_px)[0])


def segment_counts(lengths_px: np.ndarray, segment_px: float = SEGMENT_PX) -> np.ndarray:
    """``segment_count`` of many rings at once."""
    return np.clip(np.ceil(np.asarray(lengths_px) / segment_px), MIN_SEGMENTS, MAX_SEGMENTS).astype(np.int64)


def vertex_normals(ring: np.ndarray) -> np.ndarray:
    """Unit normals to the right of the travel direction at each vertex of a closed ring."""
    tangent = next_points(ring) - previous_points(ring)
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])
    length = np.hypot(normal[:, 0], normal[:, 1])
    return normal / np.maximum(length, 1e-12)[:, None]


def inward_right_sides(rings: list[np.ndarray], fill_rule: str) -> np.ndarray:
    """For each ring, whether the filled region lies to the right of its travel direction.

    A point just to the right of its longest edge is tested against the whole shape under
    its fill rule. The answer depends on the path, not on how finely it is sampled, so the
    stencil rings and the contour-normal rings of one shape share it. A single ring (most
    parts) is answered by the sign of its area instead: clockwise means filled on the right
    under either rule, the same answer as the probe for any ring that does not cross itself.
    """
    if len(rings) == 1:
        ring = rings[0]
        nxt = next_points(ring)
        twice_area = float(np.dot(ring[:, 0], nxt[:, 1]) - np.dot(nxt[:, 0], ring[:, 1]))
        return np.array([twice_area < 0.0])
    probes = []
    for ring in rings:
        nxt = next_points(ring)
        edge = nxt - ring
        i = int(np.argmax(np.hypot(edge[:, 0], edge[:, 1])))
        length = max(float(np.hypot(*edge[i])), 1e-9)
        right = np.array([edge[i, 1], -edge[i, 0]]) / length
        probes.append((ring[i] + nxt[i]) * 0.5 + right * min(1e-3, 0.01 * length))
    return inside(winding_numbers(np.array(probes), rings), fill_rule)


def outward_normals(rings: list[np.ndarray], fill_rule: str, flips: np.ndarray | None = None) -> list[np.ndarray]:
    """Vertex normals of every ring pointing out of the filled region, whatever the winding.

    ``flips`` (from ``inward_right_sides``) may be passed in when already known.
    """
    if not rings:
        return []
    if flips is None:
        flips = inward_right_sides(rings, fill_rule)
    return [-vertex_normals(ring) if flip else vertex_normals(ring) for ring, flip in zip(rings, flips)]


def constraint_points(constraint: ConstraintAt, camera: Camera, step_px: float = CONSTRAINT_STEP_PX) -> np.ndarray:
    """(C, 4) points and normals of a crease or ridge: right of the stroke for a crease,
    left for a ridge, the other way round when ``flip`` is set."""
    px = camera.to_pixels(constraint.polyline)
    if len(px) < 2:
        return np.zeros((0, 4))
    count = int(np.clip(np.ceil(path_length(px, False) / step_px) + 1, 2, 512))
    pts = resample(px, False, count)
    tangent = np.gradient(pts, axis=0)
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])
    normal /= np.maximum(np.hypot(normal[:, 0], normal[:, 1]), 1e-12)[:, None]
    if (constraint.kind == "ridge") != bool(constraint.flip):
        normal = -normal
    return np.hstack([pts, normal])


def closed_pixel_rings(shapes: list[ShapeAt], camera: Camera, fills_only: bool = False) -> tuple[Rings, np.ndarray]:
    """Every closed path of three or more points of ``shapes`` (of fill shapes only, with
    ``fills_only``) in window pixels, as one Rings, and the index of each ring's shape."""
    paths, owners = [], []
    for index, shape in enumerate(shapes):
        if fills_only and shape.kind != "fill":
            continue
        for path, closed in zip(shape.paths, shape.closed):
            if closed and len(path) >= 3:
                paths.append(path)
                owners.append(index)
    raw = Rings.of(paths)
    return Rings(camera.to_pixels(raw.points), raw.starts, raw.lengths), np.array(owners, dtype=np.int64)


def contour_samples(
    shape: ShapeAt,
    camera: Camera,
    segment_px: float = SEGMENT_PX,
    constraint_step_px: float = CONSTRAINT_STEP_PX,
    flips: np.ndarray | None = None,
) -> ContourSamples:
    """Everything the normal field of one part needs, in pixels (``flips``: see outward_normals)."""
    return contour_samples_many([shape], camera, segment_px, constraint_step_px, [flips])[0]


def contour_samples_many(
    shapes: list[ShapeAt],
    camera: Camera,
    segment_px: float = SEGMENT_PX,
    constraint_step_px: float = CONSTRAINT_STEP_PX,
    flips: list[np.ndarray | None] | None = None,
    pixels: tuple[Rings, np.ndarray] | None = None,
) -> list[ContourSamples]:
    """``contour_samples`` of many shapes at once, the same arrays: every ring of every shape
    is measured, resampled and given normals by a fixed number of numpy calls (polyline.Rings),
    which is what keeps the per-frame CPU stage small with many parts.

    ``pixels``: the shapes' closed rings of three or more points already in window pixels,
    with the shape (index into ``shapes``) of each ring, when the caller has them."""
    flips = flips if flips is not None else [None] * len(shapes)
    px, owner = pixels if pixels is not None else closed_pixel_rings(shapes, camera)
    edges = px.edge_lengths()
    counts = segment_counts(np.bincount(px.ring_of(), weights=edges, minlength=len(px.lengths)), segment_px)
    rings = px.resampled(counts, edges)
    # Rings are stored shape after shape: a shape's flips are a slice (given, else probed).
    ring_counts = np.bincount(owner, minlength=len(shapes)).tolist() if len(owner) else [0] * len(shapes)
    pieces: list[np.ndarray] = []
    resampled: list[np.ndarray] | None = None
    first = 0
    for shape, given, n in zip(shapes, flips, ring_counts):
        if n and given is not None and len(given) == n:
            pieces.append(np.asarray(given, dtype=bool))
        elif n:
            resampled = resampled if resampled is not None else rings.split(rings.points)
            pieces.append(np.asarray(inward_right_sides(resampled[first:first + n], shape.fill_rule), dtype=bool))
        first += n
    ring_flips = np.concatenate(pieces) if pieces else np.zeros(0, dtype=bool)
    normals = rings.vertex_normals(ring_flips)
    segments = np.concatenate([rings.points, rings.following(rings.points), normals, rings.following(normals)], axis=1)
    rows = np.bincount(owner, weights=counts, minlength=len(shapes)).astype(np.int64) if len(owner) else np.zeros(len(shapes), np.int64)
    per_shape = split_rows(segments, rows)
    per_constraints = constraint_points_many(shapes, camera, constraint_step_px)
    return [ContourSamples(shape_segments.reshape(-1, 8), points) for shape_segments, points in zip(per_shape, per_constraints)]


def constraint_points_many(shapes: list[ShapeAt], camera: Camera, step_px: float = CONSTRAINT_STEP_PX) -> list[np.ndarray]:
    """Every shape's constraint points (C, 4), as ``constraint_points`` gives them stroke by
    stroke (``np.zeros((0, 4))`` for a shape without any), for all strokes at once: the strokes
    are laid end to end on one arc-length axis (apart by a gap) and resampled by one
    interpolation, their tangents taken as np.gradient does (central inside, one-sided at the ends)."""
    empty = np.zeros((0, 4))
    items = [(k, c) for k, shape in enumerate(shapes) for c in shape.constraints if len(c.polyline) >= 2]
    if not items:
        return [empty] * len(shapes)
    lines = Rings.of([c.polyline for _, c in items])  # open polylines, end to end
    px = as_complex(camera.to_pixels(lines.points))  # x + iy: no (N, 2) broadcasting below
    line_of = lines.ring_of()
    step = np.zeros(len(px))
    step[1:] = np.abs(px[1:] - px[:-1])
    step[lines.starts] = 0.0
    along = np.cumsum(step)
    along -= along[lines.starts][line_of]  # arc length from each stroke's start
    totals = along[lines.starts + lines.lengths - 1]
    counts = np.clip(np.ceil(totals / step_px) + 1, 2, 512).astype(np.int64)
    offsets = np.cumsum(totals + 1.0) - (totals + 1.0)  # strokes apart on one axis
    first = np.cumsum(counts) - counts
    wanted = np.repeat(np.arange(len(items)), counts)
    local = np.arange(counts.sum()) - first[wanted]
    at = offsets[wanted] + local * (totals / np.maximum(counts - 1, 1))[wanted]
    xp = along + offsets[line_of]
    pts = np.interp(at, xp, px)  # x and y in one interpolation
    last = first + counts - 1
    ahead, behind = np.arange(len(pts)) + 1, np.arange(len(pts)) - 1
    ahead[last], behind[first] = last, first  # one-sided differences at each stroke's ends
    tangent = pts[ahead] - pts[behind]
    normal = tangent * -1j / np.maximum(np.abs(tangent), 1e-12)  # (ty, -tx) / |t|
    away = np.array([(c.kind == "ridge") != bool(c.flip) for _, c in items])
    normal[away[wanted]] *= -1.0
    rows = np.empty((len(pts), 4))
    rows[:, 0:2], rows[:, 2:4] = as_points(pts), as_points(normal)
    per_item = split_rows(rows, counts)
    out: list[list[np.ndarray]] = [[] for _ in shapes]
    for (k, _), block in zip(items, per_item):
        out[k].append(block)
    return [np.vstack(blocks) if len(blocks) > 1 else blocks[0] if blocks else empty for blocks in out]


def segment_field(points: np.ndarray, segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(sum mu/r^2 (P, 2), omega (P,)) over segments, exact integrals, float64."""
    p = points[:, None, :]
    a = segments[None, :, 0:2]
    b = segments[None, :, 2:4]
    mu_a = segments[None, :, 4:6]
    mu_b = segments[None, :, 6:8]
    ab = b - a
    length = np.maximum(np.hypot(ab[..., 0], ab[..., 1]), 1e-12)
    u = ab / length[..., None]
    d = a - p
    s0 = (d * u).sum(-1)
    s1 = s0 + length
    h = np.maximum(np.abs(d[..., 0] * u[..., 1] - d[..., 1] * u[..., 0]), MIN_DISTANCE_PX)
    i0 = np.arctan2(h * length, h * h + s0 * s1) / h
    i1 = 0.5 * np.log((s1 * s1 + h * h) / (s0 * s0 + h * h))
    weighted = mu_a * i0[..., None] + (mu_b - mu_a) * ((i1 - s0 * i0) / length)[..., None]
    return weighted.sum(axis=1), i0.sum(axis=1)


def constraint_field(
    points: np.ndarray,
    constraints: np.ndarray,
    radius_px: float = CONSTRAINT_RADIUS_PX,
    softening_px: float = CONSTRAINT_SOFTENING_PX,
) -> tuple[np.ndarray, np.ndarray]:
    """(sum mu w (P, 2), sum w (P,)) of constraint points, w = (1 - r^2/R^2)^2 / (r^2 + s^2) for r < R."""
    if len(constraints) == 0:
        return np.zeros((len(points), 2)), np.zeros(len(points))
    delta = points[:, None, :] - constraints[None, :, 0:2]
    r2 = (delta**2).sum(-1) + softening_px**2
    fade = np.clip(1.0 - r2 / radius_px**2, 0.0, None) ** 2
    w = fade / r2
    return (w[..., None] * constraints[None, :, 2:4]).sum(axis=1), w.sum(axis=1)


def normal_field(
    points: np.ndarray,
    samples: ContourSamples,
    radius_px: float = CONSTRAINT_RADIUS_PX,
    softening_px: float = CONSTRAINT_SOFTENING_PX,
) -> np.ndarray:
    """The float64 reference normals (P, 3) of eq. (1)-(3) with segment weights, at ``points``."""
    num, omega = segment_field(points, samples.segments)
    cnum, comega = constraint_field(points, samples.constraints, radius_px, softening_px)
    nxy = (num + cnum) / np.maximum(omega + comega, 1e-30)[:, None]
    return complete_normal(nxy)


def point_sum_field(points: np.ndarray, samples_xy: np.ndarray, normals_xy: np.ndarray) -> np.ndarray:
    """The paper's eq. (1)-(3) with point samples, float64 (for comparison)."""
    delta = points[:, None, :] - samples_xy[None, :, :]
    w = 1.0 / np.maximum((delta**2).sum(-1), MIN_DISTANCE_PX**2)
    nxy = (w[..., None] * normals_xy[None]).sum(1) / w.sum(1)[:, None]
    return complete_normal(nxy)


def complete_normal(nxy: np.ndarray) -> np.ndarray:
    """Eq. (3): n_z = sqrt(1 - n_x^2 - n_y^2), n_xy scaled to unit length where it exceeds it."""
    length = np.hypot(nxy[:, 0], nxy[:, 1])
    nxy = nxy / np.maximum(length, 1.0)[:, None]
    nz = np.sqrt(np.clip(1.0 - (nxy**2).sum(-1), 0.0, None))
    return np.column_stack([nxy, nz])
