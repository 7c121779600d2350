"""Polyline helpers of the CPU stage, vectorised with numpy: resampling, winding, fan triangles.

All coordinates here are window pixels (float64), so densities follow the size on screen.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from s25d.model.geometry import as_complex


def as_points(values: np.ndarray) -> np.ndarray:
    """(N,) complex x + iy as (N, 2) float64 points (a view)."""
    return np.ascontiguousarray(values, dtype=np.complex128).view(np.float64).reshape(-1, 2)


def next_points(points: np.ndarray) -> np.ndarray:
    """Each vertex's successor around a closed ring: ``np.roll(points, -1, axis=0)``, several
    times cheaper on the short arrays of the per-frame CPU stage."""
    return np.concatenate((points[1:], points[:1]))


def previous_points(points: np.ndarray) -> np.ndarray:
    """Each vertex's predecessor around a closed ring: ``np.roll(points, 1, axis=0)``."""
    return np.concatenate((points[-1:], points[:-1]))


def path_length(points: np.ndarray, closed: bool) -> float:
    """Arc length of a polyline (closing edge included when ``closed``)."""
    if len(points) < 2:
        return 0.0
    ends = next_points(points) if closed else points[1:]
    starts = points if closed else points[:-1]
    return float(np.hypot(*(ends - starts).T).sum())


def resample(points: np.ndarray, closed: bool, count: int) -> np.ndarray:
    """``count`` points spaced evenly by arc length along the polyline (closed: no repeat)."""
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) < 2 or count < 2:
        return pts.copy()
    ring = np.vstack([pts, pts[:1]]) if closed else pts
    seg = np.hypot(*np.diff(ring, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    total = cum[-1]
    if total <= 0.0:
        return pts[:1].repeat(count, axis=0)
    if closed:
        at = np.arange(count) * (total / count)
    else:
        at = np.linspace(0.0, total, count)
    x = np.interp(at, cum, ring[:, 0])
    y = np.interp(at, cum, ring[:, 1])
    return np.column_stack([x, y])


def decimate_for_screen(
    points: np.ndarray, closed: bool, step_px: float, turn_deg: float = 8.0, max_points: int = 4096
) -> np.ndarray:
    """Keep a vertex each ``step_px`` of arc length or ``turn_deg`` of turning, whichever comes first.

    Vectorised: each vertex gets a budget coordinate (arc length / step + accumulated
    turning / turn_deg) and a vertex is kept where its integer part changes, so straight
    runs thin out, curves keep a vertex every few degrees and corners are always kept.
    The chord error of a circle of radius r is then at most r (1 - cos(turn / 2)).
    """
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) <= 8:
        return pts
    nxt = next_points(pts) if closed else np.vstack([pts[1:], pts[-1:]])
    prv = previous_points(pts) if closed else np.vstack([pts[:1], pts[:-1]])
    edge_in = pts - prv
    edge_out = nxt - pts
    turn = np.abs(np.arctan2(
        edge_in[:, 0] * edge_out[:, 1] - edge_in[:, 1] * edge_out[:, 0], (edge_in * edge_out).sum(axis=1)
    ))
    length = np.hypot(edge_in[:, 0], edge_in[:, 1])
    budget = np.cumsum(length / step_px + np.degrees(turn) / turn_deg)
    cell = np.floor(budget)
    keep = np.empty(len(pts), dtype=bool)
    keep[0] = True
    keep[1:] = cell[1:] != cell[:-1]
    if not closed:
        keep[-1] = True
    kept = pts[keep]
    if len(kept) > max_points:
        return resample(pts, closed, max_points)
    return kept


def split_rows(values: np.ndarray, counts: np.ndarray) -> list[np.ndarray]:
    """``values`` cut into consecutive blocks of ``counts`` rows, as views (what ``np.split``
    at the cumulative counts gives, by plain slices: np.split costs ~1 us a piece more)."""
    ends = np.cumsum(counts).tolist()
    return [values[start:end] for start, end in zip([0] + ends[:-1], ends)]


def decimated_rings(rings: Rings, step_px: float, turn_deg: float = 8.0, max_points: int = 4096) -> Rings:
    """``decimate_for_screen`` of many closed rings at once (the same rule), kept in one array."""
    if not len(rings.points):
        return Rings(np.zeros((0, 2)), np.zeros(0, np.int64), np.zeros(0, np.int64))
    pts = rings.points
    # Edges by slicing, as complex x + iy: edge i ends at point i (its ring's first point
    # closes the ring); the edge out of a point is the next one's edge in.
    z = as_complex(pts)
    used = rings.lengths > 0
    firsts, ends = rings.starts[used], (rings.starts + rings.lengths - 1)[used]
    edge_in = np.empty_like(z)
    edge_in[1:] = z[1:] - z[:-1]
    edge_in[firsts] = z[firsts] - z[ends]
    edge_out = np.empty_like(z)
    edge_out[:-1] = edge_in[1:]
    edge_out[ends] = edge_in[firsts]
    turn = np.abs(np.angle(edge_out * edge_in.conj()))  # atan2(cross, dot) of the two edges
    steps = np.abs(edge_in) / step_px + np.degrees(turn) / turn_deg
    ring_of = rings.ring_of()
    budget = np.cumsum(steps)
    budget -= (budget[rings.starts] - steps[rings.starts])[ring_of]  # each ring's own running sum
    cell = np.floor(budget)
    keep = np.empty(len(pts), dtype=bool)
    keep[1:] = cell[1:] != cell[:-1]
    keep[rings.starts] = True
    keep[rings.lengths[ring_of] <= 8] = True  # short rings are kept as they are
    kept_per_ring = np.zeros(len(rings.lengths), dtype=np.int64)
    kept_per_ring[used] = np.add.reduceat(keep, firsts)  # rings with points, in order: one sum each
    points = np.compress(keep, pts, axis=0)  # a boolean index of (N, 2) rows costs ~6 times more
    if kept_per_ring.max(initial=0) > max_points:  # rare: such rings are resampled instead
        kept = split_rows(points, kept_per_ring)
        originals = rings.split(pts)
        return Rings.of([resample(original, True, max_points) if len(ring) > max_points else ring
                         for ring, original in zip(kept, originals)])
    return Rings(points, np.cumsum(kept_per_ring) - kept_per_ring, kept_per_ring)


def winding_numbers(test_points: np.ndarray, rings: list[np.ndarray]) -> np.ndarray:
    """Winding number of every test point (P, 2) with respect to closed rings (int, (P,))."""
    if not rings:
        return np.zeros(len(test_points), dtype=np.int64)
    a = np.vstack(rings)
    b = np.vstack([next_points(ring) for ring in rings])
    px = test_points[:, 0:1]
    py = test_points[:, 1:2]
    side = (b[:, 0] - a[:, 0]) * (py - a[:, 1]) - (px - a[:, 0]) * (b[:, 1] - a[:, 1])
    up = (a[:, 1] <= py) & (b[:, 1] > py) & (side > 0)
    down = (a[:, 1] > py) & (b[:, 1] <= py) & (side < 0)
    return up.sum(axis=1) - down.sum(axis=1)


@dataclass
class Rings:
    """Many closed rings in one array, so the per-frame CPU stage handles every part's rings
    with a fixed number of numpy calls instead of a few dozen per ring.

    ``points`` (N, 2); ring r is ``points[starts[r]:starts[r] + lengths[r]]``.
    """

    points: np.ndarray
    starts: np.ndarray
    lengths: np.ndarray

    @staticmethod
    def of(rings: list[np.ndarray]) -> Rings:
        lengths = np.array([len(ring) for ring in rings], dtype=np.int64)
        points = np.concatenate(rings) if rings else np.zeros((0, 2))
        return Rings(np.asarray(points, dtype=np.float64), np.cumsum(lengths) - lengths, lengths)

    def ring_of(self) -> np.ndarray:
        """The ring index of every point (computed once: a frame asks each Rings several times;
        ``points``, ``starts`` and ``lengths`` are not changed after a Rings is made)."""
        kept = self.__dict__.get("_ring_of")
        if kept is None:
            kept = self.__dict__["_ring_of"] = np.repeat(np.arange(len(self.lengths)), self.lengths)
        return kept

    def next_index(self) -> np.ndarray:
        """The index of every point's successor around its ring."""
        index = np.arange(len(self.points)) + 1
        ends = self.starts + self.lengths - 1
        index[ends[self.lengths > 0]] = self.starts[self.lengths > 0]
        return index

    def previous_index(self) -> np.ndarray:
        """The index of every point's predecessor around its ring."""
        index = np.arange(len(self.points)) - 1
        ok = self.lengths > 0
        index[self.starts[ok]] = (self.starts + self.lengths - 1)[ok]
        return index

    def split(self, values: np.ndarray) -> list[np.ndarray]:
        """``values`` (one row per point) cut back into one array per ring."""
        return split_rows(values, self.lengths)

    def split_points(self) -> list[np.ndarray]:
        """The points, one array per ring."""
        return split_rows(self.points, self.lengths)

    def edge_lengths(self) -> np.ndarray:
        """Length of the edge from every point to its successor (closing edges included)."""
        z = as_complex(self.points)
        return np.abs(self.following(z) - z)

    def following(self, values: np.ndarray) -> np.ndarray:
        """``values[self.next_index()]`` (one row per point), by slicing: each point's
        successor's row, the ring's first row after its last."""
        out = np.empty_like(values)
        out[:-1] = values[1:]
        used = self.lengths > 0
        out[(self.starts + self.lengths - 1)[used]] = values[self.starts[used]]
        return out

    def edge_vectors(self) -> tuple[np.ndarray, np.ndarray]:
        """(dx, dy): every point's edge to its successor, closing edges included, as
        contiguous arrays, by slicing (a gather of the points costs several times more)."""
        x, y = np.ascontiguousarray(self.points[:, 0]), np.ascontiguousarray(self.points[:, 1])
        dx, dy = np.empty_like(x), np.empty_like(y)
        dx[:-1], dy[:-1] = x[1:] - x[:-1], y[1:] - y[:-1]
        used = self.lengths > 0
        firsts, ends = self.starts[used], (self.starts + self.lengths - 1)[used]
        dx[ends], dy[ends] = x[firsts] - x[ends], y[firsts] - y[ends]
        return dx, dy

    def perimeters(self) -> np.ndarray:
        """Each ring's length, closing edge included."""
        return np.bincount(self.ring_of(), weights=self.edge_lengths(), minlength=len(self.lengths))

    def vertex_normals(self, flips: np.ndarray) -> np.ndarray:
        """Unit normals to the right of the travel direction, negated on rings where ``flips``."""
        z = as_complex(self.points)
        tangent = np.empty_like(z)  # by slicing inside the rings, gathers only at their ends
        tangent[1:-1] = z[2:] - z[:-2]
        ends = np.concatenate([self.starts, self.starts + self.lengths - 1])[np.tile(self.lengths > 0, 2)]
        tangent[ends] = z[self.next_index()[ends]] - z[self.previous_index()[ends]]
        normal = tangent * -1j / np.maximum(np.abs(tangent), 1e-12)  # (ty, -tx) / |t|
        normal *= np.where(np.asarray(flips, dtype=bool), -1.0, 1.0)[self.ring_of()]
        return as_points(normal)

    def resampled(self, counts: np.ndarray, edges: np.ndarray | None = None) -> Rings:
        """Every ring resampled to ``counts[r]`` points evenly spaced by arc length (as
        ``resample(ring, True, count)`` does ring by ring), with one interpolation for all;
        ``edges``: ``edge_lengths()`` when already known."""
        counts = np.asarray(counts, dtype=np.int64)
        if not len(self.points):
            return Rings(np.zeros((0, 2)), np.zeros(0, np.int64), np.zeros(0, np.int64))
        edges = self.edge_lengths() if edges is None else edges
        ring_of = self.ring_of()
        cumulative = np.cumsum(edges) - edges  # arc length at each point, from its ring's start
        cumulative -= (cumulative[self.starts] if len(self.points) else cumulative[:0])[ring_of]
        perimeters = np.bincount(ring_of, weights=edges, minlength=len(counts))
        offsets = np.cumsum(perimeters + 1.0) - (perimeters + 1.0)  # rings apart on one axis
        # Each ring with its first point repeated at the end, at arc length = its perimeter.
        slots = np.arange(len(self.points)) + ring_of
        closing = self.starts + self.lengths + np.arange(len(counts))
        size = len(self.points) + len(counts)
        z = as_complex(self.points)
        xp, fp = np.empty(size), np.empty(size, dtype=np.complex128)
        xp[slots], fp[slots] = cumulative + offsets[ring_of], z
        xp[closing], fp[closing] = perimeters + offsets, z[self.starts]
        wanted_ring = np.repeat(np.arange(len(counts)), counts)
        first = np.cumsum(counts) - counts
        step = np.where(counts > 0, perimeters / np.maximum(counts, 1), 0.0)
        at = offsets[wanted_ring] + (np.arange(counts.sum()) - first[wanted_ring]) * step[wanted_ring]
        return Rings(as_points(np.interp(at, xp, fp)), first, counts)  # x and y in one interpolation


def inside(winding: np.ndarray, fill_rule: str) -> np.ndarray:
    """Whether a winding number is filled under ``fill_rule`` ("nonzero" or "evenodd")."""
    if fill_rule == "evenodd":
        return (winding % 2) != 0
    return winding != 0
