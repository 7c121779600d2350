"""Ground truth from real 3D geometry: axis-aligned ellipsoids projected orthographically.

An ellipsoid with centre c and radii r seen at (pitch, yaw) projects to the ellipse with
centre (R c)[:2] and shape matrix S = (R diag(r^2) R^T)[:2, :2], R = Rx(pitch) Ry(yaw)
(the convention of docs/FORMAT.md). Key-view drawings are written as SVG <ellipse>
elements in the importer's conventions (origin at the viewBox centre, y up).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import svgelements as se
from matplotlib.path import Path as MplPath

from s25d.model.anchors import view_rotation

SIX_VIEWS = {"front": (0.0, 0.0), "back": (0.0, 180.0), "right": (0.0, 90.0), "left": (0.0, -90.0),
             "top": (90.0, 0.0), "bottom": (-90.0, 0.0)}
VIEWBOX = 60.0


@dataclass
class Ellipsoid:
    id: str
    center: tuple[float, float, float]
    radii: tuple[float, float, float]
    color: str = "#808080"

    def projection(self, pitch: float, yaw: float) -> tuple[np.ndarray, np.ndarray, float]:
        """(centre 2D, 2x2 shape matrix, centre depth z') at an orientation."""
        rotation = view_rotation(pitch, yaw)
        shape = rotation @ np.diag(np.square(self.radii)) @ rotation.T
        centre = rotation @ np.asarray(self.center, dtype=float)
        return centre[:2], shape[:2, :2], float(centre[2])

    def mask(self, pitch: float, yaw: float, points: np.ndarray) -> np.ndarray:
        """Which (M, 2) screen points the ellipsoid covers."""
        centre, shape, _ = self.projection(pitch, yaw)
        rel = points - centre
        return np.einsum("mi,ij,mj->m", rel, np.linalg.inv(shape), rel) <= 1.0

    def front_depth(self, pitch: float, yaw: float, points: np.ndarray) -> np.ndarray:
        """z' of the front surface over (M, 2) screen points (-inf where not covered)."""
        rotation = view_rotation(pitch, yaw)
        q = rotation @ np.diag(1.0 / np.square(self.radii)) @ rotation.T  # quadric in view space
        centre = rotation @ np.asarray(self.center, dtype=float)
        rel = points - centre[:2]
        a = q[2, 2]
        b = 2.0 * (rel @ q[:2, 2])
        c = np.einsum("mi,ij,mj->m", rel, q[:2, :2], rel) - 1.0
        disc = b * b - 4.0 * a * c
        depth = np.full(len(points), -np.inf)
        ok = disc >= 0
        depth[ok] = centre[2] + (-b[ok] + np.sqrt(disc[ok])) / (2.0 * a)
        return depth

    def svg_element(self, pitch: float, yaw: float) -> str:
        """The outline in a key view as an SVG <ellipse> (key views see axis-aligned ellipses)."""
        centre, shape, _ = self.projection(pitch, yaw)
        assert abs(shape[0, 1]) < 1e-9, "key views of axis-aligned ellipsoids are axis-aligned"
        rx, ry = np.sqrt(shape[0, 0]), np.sqrt(shape[1, 1])
        return (f'<ellipse id="{self.id}" cx="{centre[0]:.6f}" cy="{-centre[1]:.6f}" rx="{rx:.6f}" '
                f'ry="{ry:.6f}" fill="{self.color}"/>')


SPHERES = [
    Ellipsoid("big", (0.0, 0.0, 0.0), (6.0, 6.0, 6.0), "#cc3333"),
    Ellipsoid("east", (9.5, 3.0, 4.0), (3.5, 3.5, 3.5), "#33cc33"),
    Ellipsoid("west", (-8.0, -4.0, -5.0), (4.0, 4.0, 4.0), "#3333cc"),
    Ellipsoid("low", (3.0, -9.0, 8.0), (3.0, 3.0, 3.0), "#cccc33"),
]
ELLIPSOIDS = [
    Ellipsoid("body", (0.0, 0.0, 0.0), (9.0, 4.5, 3.0), "#aa5533"),
    Ellipsoid("head", (13.0, 6.0, 4.0), (3.0, 4.5, 3.5), "#33aa55"),
    Ellipsoid("tail", (-12.0, -3.0, 6.0), (4.5, 2.0, 3.0), "#5533aa"),
    Ellipsoid("foot", (2.0, -9.0, -6.0), (2.5, 2.5, 6.0), "#aaaa33"),
]


def write_key_views(scene: list[Ellipsoid], folder: Path, views: dict[str, tuple[float, float]]) -> list[str]:
    """SVG files of the scene's key views; returns the ``--view PITCH,YAW=FILE`` arguments."""
    arguments = []
    half = VIEWBOX / 2.0
    for name, (pitch, yaw) in views.items():
        body = "\n".join(part.svg_element(pitch, yaw) for part in scene)
        path = folder / f"{name}.svg"
        path.write_text(f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{-half} {-half} {VIEWBOX} {VIEWBOX}">\n'
                        f"{body}\n</svg>\n", encoding="utf-8")
        arguments.append(f"--view={pitch:g},{yaw:g}={path}")
    return arguments


def read_exported(svg_file: Path) -> list[tuple[str, list[np.ndarray]]]:
    """(id, polylines in model coordinates) of each path of an exported SVG, in file order."""
    svg = se.SVG.parse(str(svg_file), reify=False)
    shapes = []
    for element in svg.elements():
        if not isinstance(element, se.Path):
            continue
        polylines = []
        for sub in element.as_subpaths():
            points = []
            for seg in sub:  # curves (export writes cubic Béziers) sampled densely
                if isinstance(seg, se.Move) or seg.start is None or seg.end is None:
                    continue
                for t in np.linspace(0.0, 1.0, 16, endpoint=False):
                    point = seg.point(float(t))
                    points.append((point.x, -point.y))
            if len(points) >= 3:
                polylines.append(np.array(points))
        shapes.append((element.id, polylines))
    return shapes


def polygon_mask(polylines: list[np.ndarray], points: np.ndarray) -> np.ndarray:
    """Even-odd coverage of (M, 2) points by closed polylines (one shape, its holes included)."""
    inside = np.zeros(len(points), dtype=bool)
    for poly in polylines:
        inside ^= MplPath(poly).contains_points(points)
    return inside


def grid(bounds: tuple[float, float, float, float], size: int = 160) -> np.ndarray:
    """(size*size, 2) pixel centres over (xmin, ymin, xmax, ymax)."""
    xs = np.linspace(bounds[0], bounds[2], size)
    ys = np.linspace(bounds[1], bounds[3], size)
    gx, gy = np.meshgrid(xs, ys)
    return np.stack([gx.ravel(), gy.ravel()], axis=1)


def iou(a: np.ndarray, b: np.ndarray) -> float:
    union = np.count_nonzero(a | b)
    return np.count_nonzero(a & b) / union if union else 1.0


def sphere_orientations(count: int = 40) -> list[tuple[float, float]]:
    """A Fibonacci spread over the view sphere plus the poles and the yaw seam."""
    k = np.arange(count) + 0.5
    pitch = np.degrees(np.arcsin(1.0 - 2.0 * k / count))
    yaw = (np.degrees(k * np.pi * (3.0 - np.sqrt(5.0))) + 180.0) % 360.0 - 180.0
    spread = [(float(p), float(y)) for p, y in zip(pitch, yaw)]
    poles = [(90.0, y) for y in (0.0, 37.0, 90.0, 145.0, -180.0, -60.0)] + [(-90.0, y) for y in (0.0, 110.0, -135.0)]
    seam = [(p, y) for p in (-45.0, 0.0, 30.0, 75.0) for y in (180.0, -180.0, 179.9, -179.9)]
    near_pole = [(88.0, 20.0), (-87.0, -160.0), (70.0, 135.0), (-65.0, 45.0)]
    return spread + poles + seam + near_pole
