"""Measure both normal fields on the ground-truth tubes and draw them side by side.

    .venv/bin/python tools/normal_field_errors.py [--image docs/images/normal-fields-tubes.png]

For each tube of tests/render/tubes.py (a straight capsule, a 90 degree bend, a C of 270
degrees, a tight C, a U, an S) it renders the 8-bit normal map with the paper's field and
with the shape-aware one, and prints a Markdown table of the mean and 95th-percentile angle
to the tube's analytic normals on the pixels at least a tenth of the radius inside the
outline (as the tests measure them). With --image it also writes one row per tube: the
normal maps and the Phong-shaded parts, paper's field on the left of each pair. With
--shapes-image it draws shapes that are no tube (an ellipse, a rectangle, an L, a star, a
trefoil, a square with a hole), Phong-shaded, the paper's field above the shape-aware one.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "render"))

from s25d.render.gl import platform as _platform  # noqa: F401  (EGL before OpenGL.GL)

# isort: split
from s25d.render.cpu.camera import Camera
from tubes import Tube, tube_camera, tube_errors, tubes

FIELDS = ("paper", "shape-aware")
SCALE = 0.6
GAP = 8


def rendered(tube: Tube, field: str, mode: str) -> np.ndarray:
    """The tube's normal map or Phong picture with ``field``, on white."""
    return rendered_paths([tube.outline()], tube_camera(tube), field, mode)


def rendered_paths(paths: list[np.ndarray], camera: Camera, field: str, mode: str) -> np.ndarray:
    """One part of these closed paths, as a normal map or Phong-shaded with ``field``, on white."""
    from s25d.model.document import Document
    from s25d.model.view import ShapeAt, ViewAt
    from s25d.render.cpu.materials import with_effect_everywhere
    from s25d.render.renderer import render_view_image

    shape = ShapeAt("part", paths, [True] * len(paths), normal_field=field)  # type: ignore[arg-type]
    doc, view = Document(), ViewAt(0.0, 0.0, [shape])
    if mode == "color":
        doc, view = with_effect_everywhere(doc, view, "s25d.phong")
    image = render_view_image(doc, view, camera, mode=mode).astype(np.float64) / 255.0  # type: ignore[arg-type]
    alpha = image[..., 3:4]
    return image[..., :3] * alpha + (1.0 - alpha)


def pictures(tube: Tube, scale: float) -> list[np.ndarray]:
    """One tube's four pictures (paper and shape-aware normal maps, then Phong), scaled by ``scale``."""
    from PIL import Image

    out = []
    for mode in ("normals", "color"):
        for field in FIELDS:
            image = Image.fromarray((rendered(tube, field, mode) * 255).round().astype(np.uint8))
            size = (round(image.width * scale), round(image.height * scale))
            out.append(np.asarray(image.resize(size, Image.Resampling.LANCZOS)))
    return out


def sheet(rows: list[np.ndarray], column: int) -> np.ndarray:
    """The rows one under the other, under a header naming the four columns ``column`` apart."""
    from PIL import Image, ImageDraw

    width = max(r.shape[1] for r in rows)
    header = Image.new("RGB", (width, 28), "white")
    draw = ImageDraw.Draw(header)
    for k, title in enumerate(("paper: normals", "shape-aware: normals", "paper: Phong", "shape-aware: Phong")):
        draw.text((k * column + 4, 8), title, fill="black")
    padded = [np.pad(r, ((0, GAP), (0, width - r.shape[1]), (0, 0)), constant_values=255) for r in rows]
    return np.vstack([np.asarray(header)] + padded)


def other_shapes() -> list[list[np.ndarray]]:
    """Closed paths (model units, about 300 across) of shapes that are no tube."""
    from render_shapes import circle, ellipse, rect

    t = np.linspace(0.0, 2.0 * np.pi, 400, endpoint=False)
    trefoil = np.column_stack([(110 + 30 * np.sin(3 * t)) * np.cos(t), (110 + 30 * np.sin(3 * t)) * np.sin(t)])
    star = np.array([[(140 if k % 2 == 0 else 60) * np.cos(k * np.pi / 5 + np.pi / 2),
                      (140 if k % 2 == 0 else 60) * np.sin(k * np.pi / 5 + np.pi / 2)] for k in range(10)])
    ell = np.array([[-130, -120], [130, -120], [130, -40], [-50, -40], [-50, 130], [-130, 130]], dtype=np.float64)
    return [[ellipse(0, 0, 150, 70)], [rect(-140, -90, 140, 90)], [ell], [star], [trefoil],
            [rect(-130, -130, 130, 130), circle(0, 0, 55, 200, clockwise=True)]]


def shapes_sheet() -> np.ndarray:
    """The shapes of other_shapes, Phong-shaded: the paper's field in the top row, shape-aware below."""
    camera = Camera((0.0, 0.0), 0.8, 260, 260)
    rows = []
    for field in FIELDS:
        cells = [(rendered_paths(paths, camera, field, "color") * 255).round().astype(np.uint8) for paths in other_shapes()]
        rows.append(np.hstack(cells))
    return np.vstack(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--image", default=None, help="also write the side-by-side pictures to this PNG")
    parser.add_argument("--shapes-image", default=None, help="also write shapes that are no tube, both fields, to this PNG")
    args = parser.parse_args()
    print("| shape | paper mean | paper p95 | shape-aware mean | shape-aware p95 |")
    print("|---|---|---|---|---|")
    for tube in tubes():
        cells = []
        for field in FIELDS:
            errors = tube_errors(tube, field)
            cells += [f"{errors.mean():.1f}°", f"{np.percentile(errors, 95):.1f}°"]
        print(f"| {tube.name} | " + " | ".join(cells) + " |")
    if args.image:
        from PIL import Image

        every = tubes()
        column = max(round(tube_camera(t).width * SCALE) for t in every) + GAP
        rows = [np.hstack([np.pad(p, ((0, 0), (0, column - p.shape[1]), (0, 0)), constant_values=255)
                           for p in pictures(tube, SCALE)]) for tube in every]
        Image.fromarray(sheet(rows, column)).save(args.image)
        print(f"wrote {args.image}")
    if args.shapes_image:
        from PIL import Image

        Image.fromarray(shapes_sheet()).save(args.shapes_image)
        print(f"wrote {args.shapes_image}")


if __name__ == "__main__":
    main()
