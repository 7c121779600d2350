"""The shape-aware normal field: contour normals carried inward along the medial axis.

Eq. (1) averages every contour normal with 1/r^2 weights, so where the contour bends back
on itself (a C, a U, an arm bent at the elbow) samples seen across the gap pull the
normals, and round caps flatten. The shape-aware field reads the part as a tube of
varying radius instead, the way an inflated silhouette is built from its medial axis:

- Each contour vertex q (outward normal mu) gets the radius R of its *medial ball*, the
  largest disc inside the part that touches the contour at q (the shrinking-ball rule:
  R = min over the other vertices q_j below q's tangent of |q_j - q|^2 / (2 (q - q_j).mu),
  exact for vertices on a circle). Its centre c = q - R mu lies on the medial axis.
- A segment (a, b) spans the medial piece from c_a to c_b. For a point p, its vote is the
  normal of the sphere of its piece nearest p: nu = (p - c) / R, with c the point of the
  piece nearest p and R interpolated there, scaled to unit length where it exceeds it.
- Votes are weighted by the segment's integral of 1/r^2 (eq. (1)'s weight, so that the
  field meets the contour normal on the contour) times exp(-(x - x_min) / SOFTNESS), with
  x = |nu| and x_min its least value over the part's segments: the balls that hold p most
  deeply win, which are the ones on p's own stretch of tube, never those across a gap.

On a disc every ball is the disc itself, so every vote is the hemisphere's normal and the
field is exact whatever the weights; on a straight band each ball's normal across the band
is exact too. Creases and ridges are added to the result with the same weights as in the
paper's field (contour.constraint_field against eq. (2)'s omega), so they bend it as much.
The GPU evaluates the same sums in shaders/lib/normal_field.glsl (one pass, the soft
minimum kept by rescaling as x_min falls); this module is the float64 reference and the
per-frame radii (numpy, all pairs of vertices within each shape-aware part).
"""
from __future__ import annotations

import numpy as np

from s25d.render.cpu.contour import CONSTRAINT_RADIUS_PX, CONSTRAINT_SOFTENING_PX, MIN_DISTANCE_PX, ContourSamples, complete_normal, constraint_field

SOFTNESS = 0.25
"""Width of the soft minimum over |nu| (S25D_SHAPE_SOFTNESS in normal_field.glsl): smaller follows
the tube more closely, larger blends more segments (smoother on shapes that are no tube)."""
MIN_RADIUS_PX = 0.5
ROWS_PER_BLOCK = 256  # rows of one all-pairs step: memory stays under a few MB for any part
MAX_BLOCK_PAIRS = 1 << 18  # vertex pairs of the parts padded into one block


def following_vertices(segments: np.ndarray, part_starts: np.ndarray | None = None) -> np.ndarray:
    """For each segment (S, 8), the index of the segment that starts where it ends: the next
    one in its ring, the ring's first after its last (contour.contour_samples_many lays each
    ring's segments in order, and a segment's end is a copy of the next one's start).
    ``part_starts``: the first segment of each part when several parts' segments are laid end
    to end (a ring never runs on into the next part, even where the two touch)."""
    count = len(segments)
    if count == 0:
        return np.zeros(0, dtype=np.int64)
    ends = np.ones(count, dtype=bool)
    ends[:-1] = np.any(segments[:-1, 2:4] != segments[1:, 0:2], axis=1)
    if part_starts is not None:
        ends[np.asarray(part_starts)[1:] - 1] = True
    begins = np.concatenate([[True], ends[:-1]])
    starts = np.flatnonzero(begins)
    ring = np.cumsum(begins) - 1
    following = np.arange(1, count + 1)
    following[ends] = starts[ring[ends]]
    return following


def vertex_radii(points: np.ndarray, normals: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """The medial-ball radius at each contour vertex (P,) against all the vertices of its part:
    ``points`` and ``normals`` (P, 2) hold the parts' vertices end to end, ``counts`` how many
    each part has. Parts of one power-of-two size class are padded to one (parts, n, n) block
    (up to MAX_BLOCK_PAIRS pairs), so a frame costs a few numpy calls per size class."""
    radii = np.empty(len(points))
    starts = np.cumsum(counts) - counts
    size_class = np.ceil(np.log2(np.maximum(counts, 1))).astype(np.int64)
    for bucket in np.unique(size_class[counts > 0]).tolist():
        members = np.flatnonzero((size_class == bucket) & (counts > 0))
        per_block = max(1, MAX_BLOCK_PAIRS // int(counts[members].max()) ** 2)
        for first in range(0, len(members), per_block):
            group = members[first:first + per_block]
            rows = np.concatenate([np.arange(starts[k], starts[k] + counts[k]) for k in group.tolist()])
            radii[rows] = _block_radii(points[rows], normals[rows], counts[group])
    return radii


def _block_radii(points: np.ndarray, normals: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """``vertex_radii`` of the parts of one padded block (parts, n, n); the rows of a part of
    more than ROWS_PER_BLOCK vertices are taken that many at a time. Padding vertices are NaN
    (never below a tangent) and their rows are dropped."""
    n = int(counts.max())
    part = np.repeat(np.arange(len(counts)), counts)
    local = np.arange(len(points)) - (np.cumsum(counts) - counts)[part]
    x = np.full((len(counts), n), np.nan, dtype=np.float32)  # float32: the all-pairs pass is memory-bound
    y = np.full((len(counts), n), np.nan, dtype=np.float32)
    mx, my = np.zeros_like(x), np.zeros_like(x)
    x[part, local], y[part, local] = points[:, 0], points[:, 1]
    mx[part, local], my[part, local] = normals[:, 0], normals[:, 1]
    radii = np.empty((len(counts), n), dtype=np.float32)
    with np.errstate(invalid="ignore", divide="ignore"):
        for row in range(0, n, ROWS_PER_BLOCK):
            rows = slice(row, row + ROWS_PER_BLOCK)
            dx = x[:, None, :] - x[:, rows, None]  # (parts, i, j): q_j - q_i
            dy = y[:, None, :] - y[:, rows, None]
            along = dx * mx[:, rows, None]
            along += dy * my[:, rows, None]  # (q_j - q_i).mu_i: negative below q_i's tangent
            dx *= dx
            dy *= dy
            dx += dy  # |q_j - q_i|^2
            dx /= along
            ratio = np.where(along < -1e-6, dx, -np.inf)  # false for the padding (NaN) and q_i itself
            radii[:, rows] = -0.5 * ratio.max(axis=2)
    span = np.maximum(np.nanmax(x, axis=1) - np.nanmin(x, axis=1), np.nanmax(y, axis=1) - np.nanmin(y, axis=1))
    return np.clip(radii[part, local].astype(np.float64), MIN_RADIUS_PX, np.maximum(span, MIN_RADIUS_PX)[part])


def medial_radii(segments: np.ndarray) -> np.ndarray:
    """(S, 2) medial-ball radii at each segment's two ends (pixels, as the segments)."""
    return medial_radii_many([segments])[0]


def medial_radii_many(parts: list[np.ndarray]) -> list[np.ndarray]:
    """``medial_radii`` of many parts' segments at once (one frame's shape-aware parts)."""
    if not parts:
        return []
    counts = np.array([len(s) for s in parts], dtype=np.int64)
    starts = np.cumsum(counts) - counts
    every = np.concatenate(parts) if counts.sum() else np.zeros((0, 8))
    flat = vertex_radii(every[:, 0:2], every[:, 4:6], counts)
    pairs = np.column_stack([flat, flat[following_vertices(every, starts)]])
    return np.split(pairs, starts[1:].tolist())


def medial_votes(points: np.ndarray, segments: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(nu (P, S, 2) scaled to at most unit length, x = |nu| before scaling (P, S))."""
    p = points[:, None, :]
    ca = segments[None, :, 0:2] - radii[None, :, 0:1] * segments[None, :, 4:6]
    cb = segments[None, :, 2:4] - radii[None, :, 1:2] * segments[None, :, 6:8]
    piece = cb - ca
    t = np.clip(((p - ca) * piece).sum(-1) / np.maximum((piece * piece).sum(-1), 1e-12), 0.0, 1.0)
    radius = radii[None, :, 0] * (1.0 - t) + radii[None, :, 1] * t
    nu = (p - ca - t[..., None] * piece) / radius[..., None]
    x = np.hypot(nu[..., 0], nu[..., 1])
    return nu / np.maximum(x, 1.0)[..., None], x


def segment_weights(points: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Each segment's integral of 1/r^2 seen from each point (P, S): eq. (2)'s terms."""
    p = points[:, None, :]
    a, b = segments[None, :, 0:2], segments[None, :, 2:4]
    ab = b - a
    length = np.maximum(np.hypot(ab[..., 0], ab[..., 1]), 1e-12)
    u = ab / length[..., None]
    d = a - p
    s0 = (d * u).sum(-1)
    h = np.maximum(np.abs(d[..., 0] * u[..., 1] - d[..., 1] * u[..., 0]), MIN_DISTANCE_PX)
    return np.arctan2(h * length, h * h + s0 * (s0 + length)) / h


def shape_aware_field(
    points: np.ndarray,
    samples: ContourSamples,
    radius_px: float = CONSTRAINT_RADIUS_PX,
    softening_px: float = CONSTRAINT_SOFTENING_PX,
    radii: np.ndarray | None = None,
) -> np.ndarray:
    """The float64 reference normals (P, 3) of the shape-aware field at ``points`` (pixels);
    ``radii`` (S, 2) as medial_radii gives them (computed when not given)."""
    segments = samples.segments
    radii = medial_radii(segments) if radii is None else radii
    omega = segment_weights(points, segments)
    nu, x = medial_votes(points, segments, radii)
    w = omega * np.exp(-(x - x.min(axis=1, keepdims=True)) / SOFTNESS)
    contour_xy = (nu * w[..., None]).sum(axis=1) / np.maximum(w.sum(axis=1), 1e-30)[:, None]
    total = omega.sum(axis=1)
    cnum, comega = constraint_field(points, samples.constraints, radius_px, softening_px)
    nxy = (contour_xy * total[:, None] + cnum) / np.maximum(total + comega, 1e-30)[:, None]
    return complete_normal(nxy)
