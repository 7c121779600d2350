"""Build the sample models: samples/bunny.s25d, fish.s25d, head.s25d, sphere_torus.s25d.

Run ``python samples/build_samples.py`` (or ``make samples``); it rewrites the files
deterministically. Each part is a 3D ellipsoid (or a torus, or a 3D curve for strokes)
projected orthographically into every key view with the convention of docs/FORMAT.md:
(x', y', z') = Rx(pitch)·Ry(yaw)·(x, y, z), z' toward the viewer. The key views are thus
consistent drawings of one solid, and the 2.5D interpolation between them is faithful.
Outlines are closed cubic Bézier splines of 8 segments; anchors are the projected
centres, depths their z'. Every part is drawn (visible) in every key view, also where
other parts hide it: being behind something is not being absent, and the depth order
from the rotated 3D anchors hides it (strokes too: an eyebrow on the far side of the
head is behind the face). Only a part that truly vanishes may fade; none of these does.
"""
from __future__ import annotations

import io
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT.parent / "app"))

from s25d.io.archive import save_document  # noqa: E402
from s25d.io.limits import THUMBNAIL_SIZE  # noqa: E402
from s25d.model.document import (  # noqa: E402
    BezierPath,
    Document,
    KeyView,
    Light,
    Material,
    Part,
    PartView,
    ShadingConstraint,
    Stroke,
)

SEGMENTS = 8
TURNAROUND = [("front", 0.0, 0.0), ("side", 0.0, 90.0), ("back", 0.0, -180.0), ("side-left", 0.0, -90.0),
              ("top", 90.0, 0.0), ("bottom", -90.0, 0.0)]


def view_rotation(pitch: float, yaw: float) -> np.ndarray:
    """Rx(pitch)·Ry(yaw), degrees: model space to the view's (x', y', z')."""
    p, y = math.radians(pitch), math.radians(yaw)
    ry = np.array([[math.cos(y), 0.0, math.sin(y)], [0.0, 1.0, 0.0], [-math.sin(y), 0.0, math.cos(y)]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, math.cos(p), -math.sin(p)], [0.0, math.sin(p), math.cos(p)]])
    return rx @ ry


def rotation_z(degrees: float) -> np.ndarray:
    a = math.radians(degrees)
    return np.array([[math.cos(a), -math.sin(a), 0.0], [math.sin(a), math.cos(a), 0.0], [0.0, 0.0, 1.0]])


def rotation_x(degrees: float) -> np.ndarray:
    a = math.radians(degrees)
    return np.array([[1.0, 0.0, 0.0], [0.0, math.cos(a), -math.sin(a)], [0.0, math.sin(a), math.cos(a)]])


def unit_circle_bezier(segments: int = SEGMENTS) -> np.ndarray:
    """Closed cubic Bézier control points of the unit circle, counter-clockwise from (1, 0)."""
    handle = 4.0 / 3.0 * math.tan(math.pi / (2 * segments))
    points = []
    for i in range(segments):
        a, b = 2 * math.pi * i / segments, 2 * math.pi * (i + 1) / segments
        pa, pb = np.array([math.cos(a), math.sin(a)]), np.array([math.cos(b), math.sin(b)])
        ta, tb = np.array([-math.sin(a), math.cos(a)]), np.array([-math.sin(b), math.cos(b)])
        points += [pa, pa + handle * ta, pb - handle * tb]
    return np.array(points)


def symmetric_sqrt(matrix: np.ndarray) -> np.ndarray:
    values, vectors = np.linalg.eigh(matrix)
    return vectors @ np.diag(np.sqrt(np.maximum(values, 0.0))) @ vectors.T


def bezier_through(samples: np.ndarray) -> np.ndarray:
    """Control points of the one cubic that passes through 4 samples at t = 0, 1/3, 2/3, 1."""
    t = np.array([0.0, 1 / 3, 2 / 3, 1.0])[:, None]
    basis = np.hstack([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t ** 2 * (1 - t), t ** 3])
    return np.linalg.solve(basis, samples)


@dataclass
class Ellipsoid:
    """A solid: centre, radii along its own axes and an orientation (model units)."""

    center: tuple[float, float, float]
    radii: tuple[float, float, float]
    orientation: np.ndarray = field(default_factory=lambda: np.eye(3))

    @property
    def frame(self) -> np.ndarray:
        return self.orientation @ np.diag(self.radii)

    def outline(self, rotation: np.ndarray) -> np.ndarray:
        """The projected outline in a view: an ellipse, as closed Bézier control points."""
        spread = (rotation @ self.frame)[:2]
        shape = symmetric_sqrt(spread @ spread.T)
        return (rotation @ self.center)[:2] + unit_circle_bezier() @ shape.T

    def normal_toward_viewer(self, rotation: np.ndarray, point: np.ndarray) -> float:
        """z' of the unit surface normal at a model-space point on (or near) the surface."""
        inverse = np.linalg.inv(self.frame)
        normal = inverse.T @ (inverse @ (point - np.asarray(self.center)))
        return float((rotation @ normal)[2] / np.linalg.norm(normal))

    def surface_point(self, direction: Any) -> np.ndarray:
        u = np.asarray(direction, dtype=float)
        return np.asarray(self.center) + self.frame @ (u / np.linalg.norm(u))


TORUS_SEGMENTS = 32
"""Bézier segments of each torus outline: enough to follow the pointed ends of a tilted hole."""

SLIVER = (1.5, 0.3)
"""Half length and half width of the hole drawn where the ring is seen (nearly) edge-on."""


@dataclass
class Torus:
    """A ring facing the front view (axis along z): major radius R, tube radius r.

    Orthographic projection maps the tube's spine circle to an ellipse, and every sphere of
    radius r along it to a disk of radius r, so the outline is that ellipse widened by r on
    both sides: the outer edge is the ellipse's outer offset, the hole the set of points
    farther than r from the ellipse inside it (a circle seen face-on, a lens with pointed
    ends when tilted, nothing near edge-on, where a small sliver stands in for it so that
    the hole shrinks smoothly toward those views). The outer edge is sampled by its normal
    direction (even along its curvature, also when it is a long slot), the hole by rays
    from the centre (it is convex).
    """

    center: tuple[float, float, float]
    major: float
    minor: float

    def outlines(self, pitch: float, yaw: float) -> list[np.ndarray]:
        rotation = view_rotation(pitch, yaw)
        spread = self.major * rotation[:2, :2]
        t = np.linspace(0.0, 2.0 * np.pi, 1440, endpoint=False)
        ellipse = np.column_stack([np.cos(t), np.sin(t)]) @ spread.T
        angles = np.linspace(0.0, 2.0 * np.pi, TORUS_SEGMENTS, endpoint=False)
        rays = np.column_stack([np.cos(angles), np.sin(angles)])
        form = np.linalg.inv(spread @ spread.T + 1e-9 * np.eye(2))
        on_ellipse = 1.0 / np.sqrt(np.einsum("ij,jk,ik->i", rays, form, rays))
        outer = support_point(spread, rays) + self.minor * rays
        hole = sliver(spread, rays)
        if np.linalg.svd(spread, compute_uv=False).min() > self.minor:
            found = rays * bisect_radius(ellipse, rays, self.minor, np.zeros(len(rays)), on_ellipse)[:, None]
            if np.linalg.norm(found, axis=1).max() > SLIVER[0]:
                hole = found
        center = (rotation @ np.asarray(self.center))[:2]
        return [center + smooth_closed_bezier(outer), center + reversed_closed(smooth_closed_bezier(hole))]


def bisect_radius(curve: np.ndarray, rays: np.ndarray, distance: float, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Per ray from the origin, the radius in [low, high] where the distance to the closed
    convex ``curve`` around it falls to ``distance`` (it shrinks outward from the centre)."""
    for _ in range(30):
        middle = (low + high) / 2
        points = rays * middle[:, None]
        nearest = np.sqrt(((points[:, None, :] - curve[None, :, :]) ** 2).sum(axis=-1)).min(axis=1)
        beyond = nearest < distance
        high, low = np.where(beyond, middle, high), np.where(beyond, low, middle)
    return (low + high) / 2


def support_point(spread: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """The point of the ellipse {spread @ u : |u| = 1} whose outward normal is each of ``normals``."""
    u = normals @ spread
    return (u / np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-12)) @ spread.T


def sliver(spread: np.ndarray, rays: np.ndarray) -> np.ndarray:
    """The small lens that stands in for a hole seen edge-on, along the ring's long axis."""
    vectors = np.linalg.svd(spread)[0]
    angle = np.arctan2(rays[:, 1], rays[:, 0])
    return np.outer(SLIVER[0] * np.cos(angle), vectors[:, 0]) + np.outer(SLIVER[1] * np.sin(angle), vectors[:, 1])


def smooth_closed_bezier(points: np.ndarray) -> np.ndarray:
    """Closed cubic Bézier control points through every sample (Catmull-Rom tangents)."""
    on = points
    before, after = np.roll(on, 1, axis=0), np.roll(on, -1, axis=0)
    tangent = (after - before) / 6.0
    control = []
    for i in range(len(on)):
        j = (i + 1) % len(on)
        control += [on[i], on[i] + tangent[i], on[j] - tangent[j]]
    return np.array(control)


def reversed_closed(points: np.ndarray) -> np.ndarray:
    """The same closed Bézier path run the other way (on-curve points stay at 0, 3, 6...)."""
    return np.roll(points[::-1], 1, axis=0)


@dataclass
class Solid:
    """One part of a sample: its solid, its look and optional creases or a stroke curve."""

    id: str
    name: str
    shape: Ellipsoid | Torus
    fill: tuple[float, float, float, float]
    material: str | None = None
    creases: list[tuple[str, np.ndarray, str]] = field(default_factory=list)
    curve: np.ndarray | None = None
    stroke: Stroke | None = None


def crease_path(shape: Ellipsoid, directions: list[Any], rotation: np.ndarray) -> BezierPath | None:
    """An open one-segment crease through surface points, or None where it faces away."""
    points3 = np.array([shape.surface_point(d) for d in directions])
    if min(shape.normal_toward_viewer(rotation, p) for p in points3) < 0.1:
        return None
    return BezierPath(bezier_through((points3 @ rotation.T)[:, :2]), closed=False)


def build(name: str, solids: list[Solid], materials: list[Material], views: list[tuple[str, float, float]],
          assets: dict[str, bytes] | None = None) -> Document:
    """Project every solid into every key view."""
    doc = Document(
        name=name,
        key_views=[KeyView(view_id, pitch, yaw, view_id.replace("-", " ").title()) for view_id, pitch, yaw in views],
        materials={m.id: m for m in materials},
        lights=[Light("key", (0.4, 0.55, 0.73), (1.0, 0.97, 0.92), 1.0), Light("fill", (-0.6, 0.1, 0.8), (0.55, 0.6, 0.7), 0.45)],
        assets=dict(assets or {}),
    )
    for solid in solids:
        part = Part(solid.id, solid.name, material=solid.material,
                    kind="stroke" if solid.curve is not None else "fill",
                    fill_rule="evenodd" if isinstance(solid.shape, Torus) else "nonzero", stroke=solid.stroke)
        for view_id, pitch, yaw in views:
            rotation = view_rotation(pitch, yaw)
            part.views[view_id] = project(solid, pitch, yaw, rotation)
        doc.parts.append(part)
    return doc


def project(solid: Solid, pitch: float, yaw: float, rotation: np.ndarray) -> PartView:
    if solid.curve is not None:
        points = solid.curve @ rotation.T
        return PartView([BezierPath(points[:, :2], closed=False)], visible=True, fill=solid.fill,
                        depth=float(points[:, 2].mean()), anchor=tuple(points[:, :2].mean(axis=0)))
    center = rotation @ np.asarray(solid.shape.center)
    if isinstance(solid.shape, Torus):
        paths = [BezierPath(p) for p in solid.shape.outlines(pitch, yaw)]
    else:
        paths = [BezierPath(solid.shape.outline(rotation))]
    view = PartView(paths, visible=True, fill=solid.fill,
                    depth=float(center[2]), anchor=(float(center[0]), float(center[1])))
    for crease_id, directions, kind in solid.creases:
        path = crease_path(solid.shape, list(directions), rotation)
        if path is not None:
            view.constraints.append(ShadingConstraint(crease_id, path, kind))
    return view


def mirrored(x: float, *rest: Any) -> tuple[tuple[Any, ...], tuple[Any, ...]]:
    return (-x, *rest), (x, *rest)


def bunny() -> Document:
    """The bunny of the paper's Figure 5: 17 parts, seven effects, creases on the hips."""
    fur, skin, white, pink, dark = (0.78, 0.68, 0.58, 1.0), (0.84, 0.75, 0.66, 1.0), (0.97, 0.96, 0.94, 1.0), (0.95, 0.62, 0.68, 1.0), (0.12, 0.1, 0.12, 1.0)
    materials = [
        Material("fur", "s25d.fur", "Soft fur", {"color": [0.7, 0.64, 0.6, 1.0], "tip_color": [0.97, 0.96, 0.94, 1.0],
                                                 "skin_color": [0.72, 0.66, 0.62, 1.0]}),
        Material("toon", "s25d.cartoon", "Cartoon skin", {"color": [0.94, 0.9, 0.86, 1.0], "shadow_color": [0.68, 0.6, 0.6, 1.0]}),
        Material("gooch", "s25d.gooch", "Gooch belly", {"color": [0.97, 0.96, 0.94, 1.0]}),
        Material("pink", "s25d.phong", "Glossy pink", {"color": [0.95, 0.58, 0.65, 1.0]}),
        Material("eye", "s25d.envmap", "Shiny eye", {"color": [0.08, 0.06, 0.08, 1.0], "reflectivity": 0.35}),
        Material("cheek", "s25d.hatch_object", "Hatched cheek", {"paper": [1.0, 0.93, 0.93, 1.0]}),
        Material("tail", "s25d.animated", "Animated tail", {"color_a": [0.98, 0.97, 0.95, 1.0], "color_b": [0.76, 0.72, 0.7, 1.0]}),
        Material("paw", "s25d.matcap", "Clay paw", {"tint": [1.0, 0.95, 0.9, 1.0]}),
        Material("heel", "s25d.hatch_screen", "Screen hatching", {"paper": [0.95, 0.91, 0.87, 1.0]}),
    ]
    hip = [(0.75, 0.15, 0.65), (0.82, -0.12, 0.55), (0.86, -0.38, 0.35), (0.85, -0.52, 0.1)]
    solids = [
        Solid("tail", "Tail", Ellipsoid((0, -30, -58), (18, 18, 16)), white, "tail"),
        Solid("body", "Body", Ellipsoid((0, 0, 0), (60, 70, 55)), fur, "fur",
              creases=[("hip-left", [(-x, y, z) for x, y, z in hip], "crease"), ("hip-right", hip, "crease")]),
        Solid("belly", "Belly", Ellipsoid((0, -5, 40), (36, 45, 18)), white, "gooch"),
    ]
    left, right = mirrored(45, -68, 5)
    solids += [Solid("back-foot-left", "Back foot left", Ellipsoid(left, (16, 10, 32)), skin, "heel"),
               Solid("back-foot-right", "Back foot right", Ellipsoid(right, (16, 10, 32)), skin, "heel")]
    left, right = mirrored(25, -65, 35)
    solids += [Solid("front-foot-left", "Front foot left", Ellipsoid(left, (13, 9, 22)), skin, "paw"),
               Solid("front-foot-right", "Front foot right", Ellipsoid(right, (13, 9, 22)), skin, "paw")]
    for side, sign in (("left", -1), ("right", 1)):
        tilt = rotation_z(-10.0 * sign)
        solids.append(Solid(f"ear-{side}", f"Ear {side}", Ellipsoid((18 * sign, 158, 5), (12, 45, 7), tilt), skin, "toon"))
        solids.append(Solid(f"inner-ear-{side}", f"Inner ear {side}", Ellipsoid((18 * sign, 158, 10), (6, 34, 3), tilt), pink, "pink"))
    solids.append(Solid("head", "Head", Ellipsoid((0, 85, 15), (45, 40, 40)), skin, "toon"))
    for side, sign in (("left", -1), ("right", 1)):
        solids.append(Solid(f"cheek-{side}", f"Cheek {side}", Ellipsoid((14 * sign, 72, 47), (14, 11, 8)), white, "cheek"))
    for side, sign in (("left", -1), ("right", 1)):
        solids.append(Solid(f"eye-{side}", f"Eye {side}", Ellipsoid((17 * sign, 95, 47), (7, 9, 5)), dark, "eye"))
    solids.append(Solid("nose", "Nose", Ellipsoid((0, 81, 55), (7, 5, 5)), pink, "pink"))
    return build("Bunny", solids, materials, TURNAROUND)


def sea_panorama() -> bytes:
    """A 512 x 256 equirectangular sky over a sunlit sea for the fish's environment map.

    Smooth everywhere and tiling left to right (no seam at u = 0/1): a blue sky paling
    into the sea through a wide soft horizon (a sharp one reflects as a hard line), a sun
    with a wide glow in front of the model, and a turquoise sea. Reflected untinted at a
    low reflectivity (Fresnel on), the skin stays orange, with sky on its back, the sun as
    a highlight and sea light at the belly's rim.
    """
    from PIL import Image

    height, width = 256, 512
    latitude = np.linspace(math.pi / 2, -math.pi / 2, height)[:, None]
    longitude = np.linspace(-math.pi, math.pi, width, endpoint=False)[None, :]
    up = np.sin(latitude)[:, 0]
    heights = [-1.0, -0.6, -0.25, 0.25, 0.65, 1.0]
    colors = np.array([[0.2, 0.4, 0.58], [0.32, 0.6, 0.72], [0.55, 0.8, 0.82], [0.86, 0.93, 1.0], [0.5, 0.7, 0.95], [0.3, 0.52, 0.9]])
    column = np.stack([np.interp(up, heights, colors[:, c]) for c in range(3)], axis=-1)
    image = np.broadcast_to(column[:, None, :], (height, width, 3))
    sun = np.array([math.cos(0.6) * math.sin(0.4), math.sin(0.6), math.cos(0.6) * math.cos(0.4)])
    direction = np.stack([np.cos(latitude) * np.sin(longitude), np.broadcast_to(np.sin(latitude), (height, width)),
                          -np.cos(latitude) * np.cos(longitude)], axis=-1)
    closeness = np.clip(direction @ sun, -1.0, 1.0)[..., None]
    image = image + np.array([1.0, 0.95, 0.8]) * (0.4 * np.exp((closeness - 1.0) / 0.1) + 2.0 * np.exp((closeness - 1.0) / 0.03))
    buffer = io.BytesIO()
    Image.fromarray((np.clip(image, 0.0, 1.0) * 255).round().astype(np.uint8), "RGB").save(buffer, "PNG", optimize=True)
    return buffer.getvalue()


def fish() -> Document:
    """A goldfish seen in profile from the front view: body, fins, eyes; a reflective skin."""
    gold, fin, white, dark = (0.95, 0.55, 0.18, 1.0), (0.98, 0.7, 0.35, 0.9), (0.97, 0.97, 0.95, 1.0), (0.05, 0.05, 0.08, 1.0)
    materials = [
        Material("scales", "s25d.envmap", "Wet scales", {"image": "assets/sea.png", "mapping": "equirectangular",
                                                           "color": [1.0, 0.42, 0.04, 1.0], "reflectivity": 0.3,
                                                           "highlight": 0.9}),
        Material("fin", "s25d.animated", "Rippling fin"), Material("eye", "s25d.phong", "Glossy eye", {"color": [0.97, 0.97, 0.95, 1.0]}),
        Material("dorsal", "s25d.gooch", "Dorsal fin", {"color": [0.98, 0.6, 0.25, 1.0]}),
    ]
    solids = [
        Solid("tail-fin", "Tail fin", Ellipsoid((-78, 0, 0), (24, 30, 3), rotation_z(0)), fin, "fin"),
        Solid("dorsal-fin", "Dorsal fin", Ellipsoid((-5, 32, 0), (28, 14, 2.5), rotation_z(-12)), fin, "dorsal"),
        Solid("belly-fin", "Belly fin", Ellipsoid((-10, -30, 0), (16, 9, 2.5), rotation_z(15)), fin, "fin"),
        Solid("body", "Body", Ellipsoid((0, 0, 0), (65, 35, 20)), gold, "scales",
              creases=[("gill", [(0.62, 0.75, 0.3), (0.5, 0.3, 0.82), (0.5, -0.3, 0.82), (0.62, -0.75, 0.3)], "crease"),
                       ("gill-far", [(0.62, 0.75, -0.3), (0.5, 0.3, -0.82), (0.5, -0.3, -0.82), (0.62, -0.75, -0.3)], "crease")]),
    ]
    for side, sign in (("near", 1), ("far", -1)):
        solids.append(Solid(f"pectoral-fin-{side}", f"Pectoral fin {side}",
                            Ellipsoid((18, -12, 19 * sign), (14, 7, 2), rotation_x(20 * sign) @ rotation_z(-25)), fin, "fin"))
        solids.append(Solid(f"eye-{side}", f"Eye {side}", Ellipsoid((42, 7, 14 * sign), (7, 7, 4)), white, "eye"))
        solids.append(Solid(f"pupil-{side}", f"Pupil {side}", Ellipsoid((44, 7, 16.5 * sign), (3.5, 3.5, 2)), dark))
    return build("Goldfish", solids, materials, TURNAROUND[:5], {"assets/sea.png": sea_panorama()})


def head() -> Document:
    """A cartoon character head with ears, eyes, nose, mouth, hair and two eyebrow strokes."""
    skin, hair, white, dark, lips = (0.96, 0.8, 0.66, 1.0), (0.35, 0.2, 0.12, 1.0), (0.98, 0.98, 0.98, 1.0), (0.1, 0.12, 0.2, 1.0), (0.8, 0.35, 0.35, 1.0)
    materials = [
        Material("skin", "s25d.cartoon", "Toon skin", {"color": [0.98, 0.82, 0.68, 1.0], "shadow_color": [0.82, 0.58, 0.5, 1.0]}),
        Material("hair", "s25d.hatch_screen", "Inked hair", {"paper": [0.5, 0.33, 0.22, 1.0]}),
        Material("eye", "s25d.phong", "Eye white", {"color": [0.97, 0.97, 0.95, 1.0]}),
        Material("shiny", "s25d.phong", "Shiny", {"color": [0.95, 0.72, 0.6, 1.0]}),
        Material("lips", "s25d.phong", "Lips", {"color": [0.8, 0.35, 0.35, 1.0]}),
        Material("neck", "s25d.gooch", "Neck", {"color": [0.98, 0.82, 0.68, 1.0]}), Material("ink", "s25d.solid", "Ink"),
    ]
    head_shape = Ellipsoid((0, 0, 0), (48, 60, 46))
    solids = [
        # The neck's centre lies straight below the face's: level views tie (the drawing
        # order keeps the neck behind from every side), views from above put it behind,
        # views from below in front, as the chin and the back of the head demand.
        Solid("neck", "Neck", Ellipsoid((0, -62, 0), (20, 28, 20)), skin, "neck"),
        Solid("hair", "Hair", Ellipsoid((0, 24, -18), (52, 42, 44), rotation_x(-12)), hair, "hair"),
    ]
    for side, sign in (("left", -1), ("right", 1)):
        solids.append(Solid(f"ear-{side}", f"Ear {side}", Ellipsoid((47 * sign, 2, -4), (6, 14, 10)), skin, "skin"))
    solids.append(Solid("face", "Face", head_shape, skin, "skin",
                        creases=[("chin", [(-0.3, -0.8, 0.52), (-0.1, -0.88, 0.46), (0.1, -0.88, 0.46), (0.3, -0.8, 0.52)], "ridge")]))
    for side, sign in (("left", -1), ("right", 1)):
        solids.append(Solid(f"eye-{side}", f"Eye {side}", Ellipsoid((17 * sign, 10, 39), (10, 8, 6)), white, "eye"))
        solids.append(Solid(f"pupil-{side}", f"Pupil {side}", Ellipsoid((17 * sign, 9, 44), (4, 5, 2.5)), dark, "ink"))
    solids.append(Solid("nose", "Nose", Ellipsoid((0, -6, 48), (7, 11, 8)), skin, "shiny"))
    solids.append(Solid("mouth", "Mouth", Ellipsoid((0, -30, 37), (16, 4, 6)), lips, "lips"))
    for side, sign in (("left", -1), ("right", 1)):
        brow = np.array([head_shape.surface_point((sign * x, 0.42, z)) * 1.02 for x, z in
                         ((0.12, 0.9), (0.25, 0.86), (0.38, 0.8), (0.5, 0.72))])
        solids.append(Solid(f"brow-{side}", f"Eyebrow {side}", head_shape, dark, curve=brow,
                            stroke=Stroke(width=4.0, color=dark, cap="round")))
    return build("Character head", solids, materials, TURNAROUND)


def sphere_torus() -> Document:
    """The test model: a sphere beside a ring (a part with a hole, even-odd filled)."""
    materials = [Material("phong", "s25d.phong", "Phong", {"color": [0.3, 0.55, 0.9, 1.0]}), Material("clay", "s25d.matcap", "Clay")]
    solids = [
        Solid("sphere", "Sphere", Ellipsoid((-65, 0, -30), (40, 40, 40)), (0.3, 0.55, 0.9, 1.0), "phong"),
        Solid("torus", "Torus", Torus((55, 0, 30), 35, 12), (0.9, 0.6, 0.25, 1.0), "clay"),
    ]
    sides = [("front-right", 45.0), ("back-right", 135.0), ("back-left", -135.0), ("front-left", -45.0)]
    turned = sides + [("front", 0.0), ("right", 90.0), ("back", 180.0), ("left", -90.0)]
    diagonals = [(f"level-{side}", 0.0, yaw) for side, yaw in sides]
    diagonals += [(f"{name}-{side}", pitch, yaw) for name, pitch in (("above", 45.0), ("below", -45.0)) for side, yaw in turned]
    # A ring changes its outline fast as it tilts (the hole closes near edge-on, which is
    # the whole meridian yaw = +-90), so it is drawn every 45 degrees of yaw, level and
    # 45 degrees up and down, besides the turnaround.
    return build("Sphere and torus", solids, materials, TURNAROUND + diagonals)


SAMPLES = {"bunny.s25d": bunny, "fish.s25d": fish, "head.s25d": head, "sphere_torus.s25d": sphere_torus}


def renderer_thumbnail() -> Callable[[Document], bytes] | None:
    """A ``doc -> PNG`` thumbnailer on a headless GL context, or None where there is no GL."""
    from s25d.errors import GLContextError

    try:
        from s25d.render.context import headless_context
        from s25d.render.renderer import render_image

        headless_context().make_current()
    except (GLContextError, ImportError, OSError) as error:
        print(f"no thumbnails: {error}")
        return None

    def thumbnail(doc: Document) -> bytes:
        from PIL import Image

        buffer = io.BytesIO()
        Image.fromarray(render_image(doc, 15.0, -30.0, THUMBNAIL_SIZE, THUMBNAIL_SIZE), "RGBA").save(buffer, "PNG")
        return buffer.getvalue()

    return thumbnail


def main() -> int:
    thumbnail = renderer_thumbnail()
    for filename, make in SAMPLES.items():
        doc = make()
        save_document(doc, ROOT / filename, thumbnail=thumbnail)
        print(f"{filename}: {len(doc.parts)} parts, {len(doc.key_views)} key views")
    return 0


if __name__ == "__main__":
    sys.exit(main())
