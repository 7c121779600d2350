"""Anti-aliasing fringes (CPU side): a thin strip across each contour, as NanoVG does it.

The fill is stencilled and covered at pixel centres (aliased); before the cover, a strip
``FRINGE_PX`` either side of the contour is drawn where the stencil says *outside*, its
coverage falling linearly from 1/2 at the contour to 0 a half pixel out. That costs a few
triangles per contour vertex instead of shading every pixel several times: on llvmpipe,
4x MSAA or 2x2 supersampling cost 3-5 times the whole frame. Each vertex also carries the
outward contour normal, which is where the normal field ends (n = (mu, 0)), so shaded
parts get their own rim colour in the fringe.
"""
from __future__ import annotations

import numpy as np

from s25d.model.geometry import as_complex
from s25d.render.cpu.contour import inward_right_sides
from s25d.render.cpu.polyline import Rings, as_points
from s25d.render.cpu.strokes import MITER_LIMIT

FRINGE_PX = 1.0
FLOATS = 6  # x, y, nx, ny, signed distance to the contour (px), part index


def fringe_quads(
    p0: np.ndarray, p1: np.ndarray, n0: np.ndarray, n1: np.ndarray, part: float | np.ndarray, width: float,
    shade0: np.ndarray | None = None, shade1: np.ndarray | None = None,
) -> np.ndarray:
    """Fringe triangles (6 vertices per edge) for edges p0 -> p1 with outward offsets n0, n1
    (``width`` times them either side) and the unit normals the vertices carry for shading
    (``shade0``, ``shade1``; the offsets when not given).

    Written corner by corner into one preallocated array: five times faster than stacking
    the six corners and broadcasting over them.
    """
    out = np.empty((len(p0), 6, FLOATS))
    inner0, outer0 = p0 - n0 * width, p0 + n0 * width
    inner1, outer1 = p1 - n1 * width, p1 + n1 * width
    out[:, 0, 0:2] = inner0  # triangles (inner0, outer0, outer1) and (inner0, outer1, inner1)
    out[:, 1, 0:2] = outer0
    out[:, 2, 0:2] = outer1
    out[:, 3, 0:2] = inner0
    out[:, 4, 0:2] = outer1
    out[:, 5, 0:2] = inner1
    for corner in (0, 1, 3):  # slices: a fancy-indexed assignment costs about twice as much
        out[:, corner, 2:4] = n0 if shade0 is None else shade0
    for corner in (2, 4, 5):
        out[:, corner, 2:4] = n1 if shade1 is None else shade1
    out[:, :, 4] = (-width, width, width, -width, width, -width)
    out[:, :, 5] = np.reshape(part, (-1, 1)) if np.ndim(part) else part
    return out.reshape(-1, FLOATS)


def fill_fringe(
    rings: list[np.ndarray], fill_rule: str, part: int = 0, width: float = FRINGE_PX, flips: np.ndarray | None = None
) -> np.ndarray:
    """Fringe vertices (V, 6) around every ring of a filled shape, one triangle strip (see fill_fringes)."""
    if not rings:
        return np.zeros((0, FLOATS))
    if flips is None:
        flips = inward_right_sides(rings, fill_rule)
    return fill_fringes(Rings.of(rings), flips, np.full(len(rings), float(part)), width)


def fill_fringes(
    rings: Rings, flips: np.ndarray, parts: np.ndarray, width: float = FRINGE_PX, offsets: np.ndarray | None = None
) -> np.ndarray:
    """Fringe vertices of many closed rings at once as one triangle strip, with a fixed number
    of numpy calls; ``flips`` (see contour.outward_normals) and ``parts`` (the shaded-part index
    the vertices carry) are given per ring, ``offsets`` (``miter_normals``) when already known.

    Every ring point gives two vertices, outer then inner (2 per point where separate
    triangles took 6); ring r is the strip (o0, i0, o1, i1, ..., o0, i0) after a pair (the
    previous ring's i0, this ring's o0) whose triangles are degenerate, so any range of whole
    rings (a part's) draws on its own as GL_TRIANGLE_STRIP: 2 (n + 2) vertices per ring. The
    triangles are those of the quads (inner0, outer0, outer1), (inner0, outer1, inner1) per edge.
    """
    if not len(rings.points):
        return np.zeros((0, FLOATS))
    if offsets is None:
        offsets = miter_normals(rings, flips)
    count, ring_count = len(rings.points), len(rings.lengths)
    ring_of = rings.ring_of()
    # Each point's pair, written contiguously as complex numbers (position, unit offset,
    # width + i part: three per vertex), columns of one point at a time: numpy's arithmetic on
    # (N, 2) arrays against (2,) or (N, 1) ones runs an inner loop of two and costs ~5 times more.
    z, offset = as_complex(rings.points), as_complex(offsets)
    part = np.asarray(parts, dtype=np.float64)[ring_of]
    per_point = np.empty((count, 2, FLOATS))
    slots = per_point.view(np.complex128)  # (count, 2, 3)
    slots[:, 0, 0] = z + offset * width
    slots[:, 1, 0] = z - offset * width
    slots[:, 0, 1] = slots[:, 1, 1] = offset / np.maximum(np.abs(offset), 1e-12)
    slots[:, 0, 2] = width + 1j * part
    slots[:, 1, 2] = -width + 1j * part
    ring_index = np.arange(ring_count)
    joins = rings.starts + 2 * ring_index
    source = np.empty(count + 2 * ring_count, dtype=np.int64)
    source[np.arange(count) + 2 * ring_of + 1] = np.arange(count)  # the pair of each point
    source[rings.starts + rings.lengths + 2 * ring_index + 1] = rings.starts  # closing pair
    source[joins] = rings.starts
    pairs = np.take(per_point, source, axis=0)  # row copies: a fancy index of rows costs ~8 times more
    pairs[joins, 1] = per_point[rings.starts, 0]  # joins: (previous ring's i0, this ring's o0)
    pairs[joins[1:], 0] = per_point[rings.starts[:-1], 1]
    pairs[joins[0], 0] = per_point[rings.starts[0], 0]
    return pairs.reshape(-1, FLOATS)


def fringe_strip_lengths(lengths: np.ndarray) -> np.ndarray:
    """Vertices of each ring's strip in ``fill_fringes``."""
    return 2 * (np.asarray(lengths, dtype=np.int64) + 2)


def miter_normals(rings: Rings, flips: np.ndarray, limit: float = MITER_LIMIT) -> np.ndarray:
    """Outward offsets per ring vertex (see ``Rings.vertex_normals``) along the bisector of its
    two edges, scaled so that moving by one of them moves both edges by one (up to ``limit``):
    fringes and the stencil inset keep their width at sharp corners.

    In complex numbers (x + iy): the edge normal of edge e is -i e / |e| (right of travel),
    about half the numpy calls of the same on (N, 2) columns."""
    z = as_complex(rings.points)
    edge = rings.following(z) - z
    normal = edge * -1j / np.maximum(np.abs(edge), 1e-12)
    normal *= np.where(np.asarray(flips, dtype=bool), -1.0, 1.0)[rings.ring_of()]
    before = np.empty_like(normal)  # each vertex's incoming edge normal, by slicing
    before[1:] = normal[:-1]
    used = rings.lengths > 0
    before[rings.starts[used]] = normal[(rings.starts + rings.lengths - 1)[used]]
    bisector = normal + before
    size = np.abs(bisector)
    unit = np.where(size > 1e-9, bisector / np.maximum(size, 1e-12), normal)
    cos_half = (unit * normal.conj()).real
    return as_points(unit / np.maximum(cos_half, 1.0 / limit))


def stroke_fringe(
    points: np.ndarray, closed: bool, half_width: float, join: str = "round", cap: str = "round", width: float = FRINGE_PX
) -> np.ndarray:
    """Fringe around the outline of a stroke of ``half_width``: along both sides of every
    segment, around round joins and caps, along the outer edges of bevel and miter joins
    (as strokes.stroke_triangles builds them) and across butt and square ends."""
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) < 2:
        return np.zeros((0, FLOATS))
    a = pts if closed else pts[:-1]
    b = np.roll(pts, -1, axis=0) if closed else pts[1:]
    direction = b - a
    length = np.hypot(direction[:, 0], direction[:, 1])
    ok = length > 1e-9
    a, b, unit = a[ok], b[ok], direction[ok] / length[ok, None]
    if not len(a):
        return np.zeros((0, FLOATS))
    left = np.column_stack([-unit[:, 1], unit[:, 0]])
    a_ext, b_ext = a.copy(), b.copy()
    if not closed and cap == "square":
        a_ext[0] -= unit[0] * half_width
        b_ext[-1] += unit[-1] * half_width
    strips = [fringe_quads(a_ext + side * half_width, b_ext + side * half_width, side, side, 0.0, width) for side in (left, -left)]
    round_joins = join == "round"
    if round_joins or (cap == "round" and not closed):
        centres = pts if closed else np.vstack([pts[1:-1]] * round_joins + [pts[[0, -1]]] * (cap == "round"))
        n = int(np.clip(np.ceil(2.0 * np.pi * half_width / 3.0), 8, 48))
        t = np.linspace(0.0, 2.0 * np.pi, n + 1)
        radial = np.column_stack([np.cos(t), np.sin(t)])
        r0 = np.tile(radial[:-1], (len(centres), 1))
        r1 = np.tile(radial[1:], (len(centres), 1))
        at = np.repeat(centres, n, axis=0)
        strips.append(fringe_quads(at + r0 * half_width, at + r1 * half_width, r0, r1, 0.0, width))
    if not round_joins and len(a) > 1:
        strips.append(_join_edges(a, unit, left, closed, half_width, join, width))
    if not closed and cap != "round":
        ends = np.array([a_ext[0], b_ext[-1]])
        across = np.array([left[0], left[-1]]) * half_width
        outward = np.array([-unit[0], unit[-1]])
        strips.append(fringe_quads(ends - across, ends + across, outward, outward, 0.0, width))
    return np.vstack(strips)


def _join_edges(
    a: np.ndarray, unit: np.ndarray, left: np.ndarray, closed: bool, hw: float, join: str, width: float
) -> np.ndarray:
    """Fringe along the outer edges of bevel and miter joins (strokes._joins' geometry)."""
    if closed:
        joints, d_in, d_out, n_in, n_out = a, np.roll(unit, 1, axis=0), unit, np.roll(left, 1, axis=0), left
    else:
        joints, d_in, d_out, n_in, n_out = a[1:], unit[:-1], unit[1:], left[:-1], left[1:]
    turn = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
    outer = np.where(turn > 0, -1.0, 1.0)[:, None]
    e_in, e_out = joints + n_in * hw * outer, joints + n_out * hw * outer
    bisector = n_in + n_out
    size = np.hypot(bisector[:, 0], bisector[:, 1])
    cos_half = np.clip(0.5 * size, 1e-9, 1.0)
    direction = bisector / np.maximum(size, 1e-12)[:, None] * outer
    miter = (join == "miter") & (1.0 / cos_half <= MITER_LIMIT) & (size > 1e-9)
    tip = joints + direction * (hw / cos_half)[:, None]
    starts = [e_in[~miter], e_in[miter], tip[miter]]
    ends = [e_out[~miter], tip[miter], e_out[miter]]
    normals = [direction[~miter], _outward(e_in[miter], tip[miter], joints[miter]), _outward(tip[miter], e_out[miter], joints[miter])]
    p0, p1, n = np.vstack(starts), np.vstack(ends), np.vstack(normals)
    return fringe_quads(p0, p1, n, n, 0.0, width)


def _outward(p0: np.ndarray, p1: np.ndarray, inner: np.ndarray) -> np.ndarray:
    """Unit normals of edges p0 -> p1 on the side away from ``inner``."""
    edge = p1 - p0
    normal = np.column_stack([edge[:, 1], -edge[:, 0]])
    normal /= np.maximum(np.hypot(normal[:, 0], normal[:, 1]), 1e-12)[:, None]
    flip = np.einsum("ij,ij->i", normal, p0 - inner) < 0.0
    normal[flip] *= -1.0
    return normal
