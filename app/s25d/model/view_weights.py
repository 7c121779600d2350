"""Barycentric weights of the key views at any orientation (Rivers et al. 2010, sec. 4.1).

The key views are points of the (yaw, pitch) plane, in degrees, triangulated by Delaunay
(scipy.spatial). Yaw is periodic: every point is also placed at yaw +-360 before
triangulating, so orbiting through +-180 crosses triangles like anywhere else.

A pole view (pitch +-90: top, bottom) is one orientation for every yaw, since there yaw
only turns the picture in its own plane. It is placed at pitch +-90 once halfway between
each two neighbouring yaws of the other key views, and every copy's weight goes to the
one pole view; the caller turns the pole drawing to the query's yaw (see
``anchors.pole_roll``).

Outside the triangulated hull (e.g. below a model drawn from the front, side and top) the
query is moved to the nearest point of the hull and weighted there. With all key views at
one pitch the plane degenerates to periodic linear interpolation in yaw; with one key
view it has all the weight.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.spatial import Delaunay

from s25d.model.anchors import is_pole

DUPLICATE_TOLERANCE_DEG = 1e-6
DEFAULT_POLE_YAWS = (-180.0, -60.0, 60.0)
"""Where pole copies go when no key view off the poles gives a yaw."""


def wrap_yaw(yaw: float) -> float:
    """Yaw in [-180, 180)."""
    return (yaw + 180.0) % 360.0 - 180.0


class ViewWeights:
    """Weights of key views (given as (pitch, yaw) in degrees) at any orientation."""

    def __init__(self, orientations: Sequence[tuple[float, float]]) -> None:
        self.count = len(orientations)
        self._tables: dict[tuple[float, tuple[float, ...]], np.ndarray] = {}
        self.primary = self._primaries(orientations)
        usable = sorted(set(self.primary))
        self._single: int | None = usable[0] if len(usable) == 1 else None
        self._delaunay: Delaunay | None = None
        self._ring: tuple[np.ndarray, np.ndarray] | None = None
        if self._single is not None or not usable:
            return
        poles = [i for i in usable if is_pole(orientations[i][0])]
        sides = [i for i in usable if i not in poles]
        side_yaws = sorted({wrap_yaw(orientations[i][1]) for i in sides})
        pole_yaws = self._midpoints(side_yaws) if side_yaws else list(DEFAULT_POLE_YAWS)
        points: list[tuple[float, float]] = []
        owners: list[int] = []
        for i in sides:
            points.append((wrap_yaw(orientations[i][1]), float(orientations[i][0])))
            owners.append(i)
        for i in poles:
            for yaw in pole_yaws:
                points.append((yaw, 90.0 if orientations[i][0] > 0 else -90.0))
                owners.append(i)
        if not poles and len({round(orientations[i][0], 9) for i in sides}) == 1:
            order = np.argsort([p[0] for p in points])
            yaws = np.array([points[k][0] for k in order])
            self._ring = (np.concatenate([yaws - 360.0, yaws, yaws + 360.0]), np.tile(np.array(owners)[order], 3))
            return
        base = np.array(points)
        shifted = [base + np.array([shift, 0.0]) for shift in (-360.0, 0.0, 360.0)]
        self._points = np.vstack(shifted)
        self._owners = np.tile(np.array(owners), 3)
        self._delaunay = Delaunay(self._points)
        self._simplices = self._delaunay.simplices
        inverses, origins = self._barycentric_maps(self._points[self._simplices])
        # The maps as plain floats, per triangle (m00, m01, m10, m11, cx, cy, owners of a, b, c):
        # a query is a few dozen float operations, where numpy calls on arrays this small cost
        # more (and far more when a frame finds numpy's code out of the cache).
        # Per triangle: its inverse barycentric matrix (4 floats), its origin (2) and its three key views.
        self._rows: list[tuple[float, float, float, float, float, float, int, int, int]] = [
            (float(m[0, 0]), float(m[0, 1]), float(m[1, 0]), float(m[1, 1]), float(origin[0]), float(origin[1]),
             int(owners[0]), int(owners[1]), int(owners[2]))
            for m, origin, owners in zip(inverses, origins, self._owners[self._simplices])
        ]
        self._last = 0  # the triangle of the last query: an orbit usually stays in it
        hull = self._delaunay.convex_hull
        self._hull_a = self._points[hull[:, 0]]
        self._hull_b = self._points[hull[:, 1]]
        self._hull_owners = self._owners[hull]

    @staticmethod
    def _midpoints(yaws: list[float]) -> list[float]:
        """Yaws halfway between consecutive ones, around the circle.

        Pole copies there make every triangle between two side views and a pole
        split the non-pole weight between both sides, close to bilinear weights; copies at
        the side views' own yaws would leave one side out of half of each cell.
        """
        ring = yaws + [yaws[0] + 360.0]
        return [wrap_yaw((a + b) / 2.0) for a, b in zip(ring[:-1], ring[1:])]

    @staticmethod
    def _primaries(orientations: Sequence[tuple[float, float]]) -> list[int]:
        """For each key view, the first key view at the same orientation (itself if unique)."""
        primary: list[int] = []
        for i, (pitch, yaw) in enumerate(orientations):
            match = i
            for j in range(i):
                other_pitch, other_yaw = orientations[j]
                if is_pole(pitch) and is_pole(other_pitch) and (pitch > 0) == (other_pitch > 0):
                    match = primary[j]
                    break
                same_yaw = abs(wrap_yaw(yaw - other_yaw)) <= DUPLICATE_TOLERANCE_DEG
                if abs(pitch - other_pitch) <= DUPLICATE_TOLERANCE_DEG and same_yaw:
                    match = primary[j]
                    break
            primary.append(match)
        return primary

    def table(self, pitch: float, yaws: np.ndarray) -> np.ndarray:
        """Weights (len(yaws), count) at one pitch, remembered (preprocessing asks often)."""
        key = (float(pitch), tuple(float(y) for y in yaws))
        if key not in self._tables:
            self._tables[key] = np.array([self(pitch, float(yaw)) for yaw in yaws]).reshape(len(yaws), self.count)
        return self._tables[key]

    def __call__(self, pitch: float, yaw: float) -> np.ndarray:
        """Weights (count,), non-negative, summing to 1 (all zero with no key views)."""
        weights = np.zeros(self.count)
        if self.count == 0:
            return weights
        if self._single is not None:
            weights[self._single] = 1.0
            return weights
        yaw = wrap_yaw(float(yaw))
        pitch = min(max(float(pitch), -90.0), 90.0)  # plain floats: np.clip on one value is many times slower
        if self._ring is not None:
            return self._ring_weights(yaw, weights)
        found = self._triangle(yaw, pitch)
        if found is None:
            return self._nearest_edge_weights(np.array([yaw, pitch]), weights)
        u, v, w, owner_a, owner_b, owner_c = found
        total = u + v + w
        weights[owner_a] += u / total
        weights[owner_b] += v / total
        weights[owner_c] += w / total
        return weights

    def _triangle(self, yaw: float, pitch: float) -> tuple[float, float, float, int, int, int] | None:
        """The barycentric coordinates (clipped at 0) and owners of the triangle holding the
        query, the one whose smallest coordinate is largest; None outside the hull. The last
        query's triangle is tried first: a query strictly inside a triangle is in no other."""
        rows = self._rows
        m00, m01, m10, m11, cx, cy, a, b, c = rows[self._last]
        dx, dy = yaw - cx, pitch - cy
        u, v = m00 * dx + m01 * dy, m10 * dx + m11 * dy
        w = 1.0 - u - v
        if u > 0.0 and v > 0.0 and w > 0.0:
            return u, v, w, a, b, c
        best, best_worst = -1, -np.inf
        for index, (m00, m01, m10, m11, cx, cy, _a, _b, _c) in enumerate(rows):
            dx, dy = yaw - cx, pitch - cy
            u, v = m00 * dx + m01 * dy, m10 * dx + m11 * dy
            worst = min(u, v, 1.0 - u - v)
            if worst > best_worst:
                best, best_worst = index, worst
        if best_worst < -1e-9:
            return None
        self._last = best
        m00, m01, m10, m11, cx, cy, a, b, c = rows[best]
        dx, dy = yaw - cx, pitch - cy
        u, v = m00 * dx + m01 * dy, m10 * dx + m11 * dy
        return max(u, 0.0), max(v, 0.0), max(1.0 - u - v, 0.0), a, b, c

    @staticmethod
    def _barycentric_maps(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per triangle (a, b, c): the inverse of the 2x2 matrix [a - c, b - c], and c.

        Written out instead of calling LAPACK (Delaunay.transform), whose threads can stall
        for a long time on a busy machine; this runs on every query.
        """
        a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
        m = np.stack([a - c, b - c], axis=2)  # columns: a - c, b - c
        det = m[:, 0, 0] * m[:, 1, 1] - m[:, 0, 1] * m[:, 1, 0]
        inverse = np.empty_like(m)
        inverse[:, 0, 0] = m[:, 1, 1] / det
        inverse[:, 0, 1] = -m[:, 0, 1] / det
        inverse[:, 1, 0] = -m[:, 1, 0] / det
        inverse[:, 1, 1] = m[:, 0, 0] / det
        return inverse, c

    def _ring_weights(self, yaw: float, weights: np.ndarray) -> np.ndarray:
        assert self._ring is not None
        yaws, owners = self._ring
        right = int(np.searchsorted(yaws, yaw, side="right"))
        left = right - 1
        span = yaws[right] - yaws[left]
        t = 0.0 if span <= 0 else (yaw - yaws[left]) / span
        weights[owners[left]] += 1.0 - t
        weights[owners[right]] += t
        return weights

    def _nearest_edge_weights(self, query: np.ndarray, weights: np.ndarray) -> np.ndarray:
        edge = self._hull_b - self._hull_a
        length2 = np.maximum((edge * edge).sum(axis=1), 1e-300)
        t = np.clip(((query - self._hull_a) * edge).sum(axis=1) / length2, 0.0, 1.0)
        nearest = self._hull_a + t[:, None] * edge
        best = int(np.argmin(((nearest - query) ** 2).sum(axis=1)))
        owner_a, owner_b = self._hull_owners[best]
        weights[owner_a] += 1.0 - t[best]
        weights[owner_b] += t[best]
        return weights
