"""Tubes of constant width drawn in one view, and their analytic normals.

A tube is the surface swept by a sphere of radius ``radius`` along a centre line (a
polyline dense enough to stand for a smooth curve whose radius of curvature exceeds the
tube's): seen from the front, its outline is the centre line offset both ways with round
caps, and its normal at a pixel p is ((p - m) / radius, sqrt(1 - |p - m|^2 / radius^2)),
m the point of the centre line nearest p.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from s25d.model.document import Document
    from s25d.render.cpu.camera import Camera

CENTRE_STEP = 0.5  # model units between centre-line points


@dataclass(frozen=True)
class Tube:
    """A centre line (N, 2) in model units and the tube's radius."""

    name: str
    centre: np.ndarray
    radius: float

    def outline(self, cap_points: int = 180) -> np.ndarray:
        """The closed outline, counter-clockwise: left side, end cap, right side back, start cap."""
        c = self.centre
        tangent = np.gradient(c, axis=0)
        tangent /= np.hypot(tangent[:, 0], tangent[:, 1])[:, None]
        left = np.column_stack([-tangent[:, 1], tangent[:, 0]])
        r = self.radius
        sweep = np.linspace(0.0, np.pi, cap_points + 2)[1:-1]
        end_from = np.arctan2(-left[-1, 1], -left[-1, 0]) + sweep  # from the right side round the tip to the left
        start_from = np.arctan2(left[0, 1], left[0, 0]) + sweep  # from the left side round the back to the right
        end_cap = c[-1] + r * np.column_stack([np.cos(end_from), np.sin(end_from)])
        start_cap = c[0] + r * np.column_stack([np.cos(start_from), np.sin(start_from)])
        ring = np.vstack([(c - r * left), end_cap, (c + r * left)[::-1], start_cap])
        twice_area = np.dot(ring[:, 0], np.roll(ring[:, 1], -1)) - np.dot(np.roll(ring[:, 0], -1), ring[:, 1])
        return ring if twice_area > 0 else ring[::-1].copy()

    def normals(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(analytic unit normals (P, 3), distance from each point to the centre line (P,))."""
        a, b = self.centre[:-1], self.centre[1:]
        ab = b - a
        best = np.full(len(points), np.inf)
        foot = np.zeros_like(points)
        for start in range(0, len(a), 256):  # chunks of centre segments: memory stays small
            sa, sab = a[start:start + 256], ab[start:start + 256]
            t = ((points[:, None, :] - sa[None]) * sab[None]).sum(-1) / (sab * sab).sum(-1)[None]
            q = sa[None] + np.clip(t, 0.0, 1.0)[..., None] * sab[None]
            d2 = ((points[:, None, :] - q) ** 2).sum(-1)
            k = np.argmin(d2, axis=1)
            d2k = d2[np.arange(len(points)), k]
            closer = d2k < best
            best[closer] = d2k[closer]
            foot[closer] = q[closer, k[closer]]
        rel = (points - foot) / self.radius
        nz = np.sqrt(np.clip(1.0 - (rel**2).sum(-1), 0.0, None))
        return np.column_stack([rel, nz]), np.sqrt(best)


def polyline(*pieces: np.ndarray) -> np.ndarray:
    """Pieces of centre line joined end to end (each piece's first point dropped after the first)."""
    return np.vstack([pieces[0]] + [p[1:] for p in pieces[1:]])


def straight(start: tuple[float, float], end: tuple[float, float]) -> np.ndarray:
    """A straight piece of centre line."""
    length = float(np.hypot(end[0] - start[0], end[1] - start[1]))
    t = np.linspace(0.0, 1.0, max(2, int(np.ceil(length / CENTRE_STEP)) + 1))[:, None]
    return np.asarray(start) * (1 - t) + np.asarray(end) * t


def arc(centre: tuple[float, float], radius: float, start_deg: float, end_deg: float) -> np.ndarray:
    """A circular piece of centre line from start_deg to end_deg (either way round)."""
    sweep = np.radians(abs(end_deg - start_deg)) * radius
    t = np.radians(np.linspace(start_deg, end_deg, max(2, int(np.ceil(sweep / CENTRE_STEP)) + 1)))
    return np.column_stack([centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t)])


def tubes() -> list[Tube]:
    """The ground-truth set: a straight capsule, a 90 degree bend, a C of 270 degrees, a tight
    C (centre radius 70, tube radius 40), a U and an S of two half turns (centre radius 70)."""
    r = 40.0
    return [
        Tube("capsule", straight((-110, 0), (110, 0)), r),
        Tube("bend-90", polyline(straight((-110, -60), (-10, -60)), arc((-10, 30), 90, -90, 0), straight((80, 30), (80, 110))), r),
        Tube("c-270", arc((0, 0), 100, 45, 315), r),
        Tube("tight-c", arc((0, 0), 70, 45, 315), r),
        Tube("u", polyline(straight((-80, 100), (-80, -20)), arc((0, -20), 80, 180, 360), straight((80, -20), (80, 100))), r),
        Tube("s", polyline(arc((0, 70), 70, 90, 270), arc((0, -70), 70, 90, -90)), r),
    ]


def tube_camera(tube: Tube, margin: float = 12.0) -> Camera:
    """A camera at one pixel per model unit that shows the whole tube."""
    from s25d.render.cpu.camera import Camera

    lo = tube.centre.min(axis=0) - tube.radius - margin
    hi = tube.centre.max(axis=0) + tube.radius + margin
    size = np.ceil(hi - lo).astype(int)
    return Camera(tuple((lo + hi) * 0.5), 1.0, int(size[0]), int(size[1]))


def tube_errors(tube: Tube, field: str, inset: float = 0.1) -> np.ndarray:
    """Angular errors (degrees) of the rendered 8-bit normal map of ``tube`` shaded by
    ``field`` against its analytic normals, on the pixels at least ``inset`` * radius inside
    its outline (the rim, where n_z falls to 0 within a pixel, is left out)."""
    from s25d.model.document import Document
    from s25d.model.view import ShapeAt, ViewAt
    from s25d.render.renderer import render_view_image

    camera = tube_camera(tube)
    shape = ShapeAt(tube.name, [tube.outline()], [True], normal_field=field)  # type: ignore[arg-type]
    image = render_view_image(Document(), ViewAt(0.0, 0.0, [shape]), camera, mode="normals", effects=[])
    ys, xs = np.mgrid[0:camera.height, 0:camera.width]
    pixels = np.column_stack([xs.ravel() + 0.5, camera.height - (ys.ravel() + 0.5)])
    truth, distance = tube.normals(camera.to_view(pixels))
    inside = distance <= tube.radius * (1.0 - inset)
    got = image.reshape(-1, 4)[inside, :3].astype(np.float64) / 255.0 * 2.0 - 1.0
    got /= np.linalg.norm(got, axis=1, keepdims=True)
    return np.degrees(np.arccos(np.clip((got * truth[inside]).sum(axis=1), -1.0, 1.0)))


def tube_document(tube: Tube, field: str = "paper") -> Document:
    """A model of one key view (front) whose one part is the tube's outline, shaded by ``field``."""
    from s25d.model.document import BezierPath, Document, KeyView, Part, PartView

    outline = tube.outline()[::6]  # a point every few model units: the polyline stays round to a pixel
    part = Part(tube.name, tube.name, {"front": PartView([BezierPath.from_polyline(outline, closed=True)])},
                normal_field=field)  # type: ignore[arg-type]
    return Document(key_views=[KeyView("front")], parts=[part])
