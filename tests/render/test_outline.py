"""contour_px and the cartoon outline: an even, closed ink band of outline_width pixels."""
from __future__ import annotations

import numpy as np
import pytest

from render_shapes import circle, document, rect, shape, view
from s25d.model.document import Material
from s25d.render.cpu.camera import Camera
from s25d.render.renderer import render_view_image

pytestmark = pytest.mark.gl

CAM = Camera((0.0, 0.0), 1.0, 320, 240)
WHITE = (1.0, 1.0, 1.0, 1.0)


def inked(width: float, **paths_kwargs) -> object:
    """A document whose one material is a white cartoon with a black outline of ``width`` px."""
    doc = document()
    doc.materials["ink"] = Material("ink", "s25d.cartoon", params={
        "color": WHITE, "shadow_color": WHITE, "highlight": False, "outline": True,
        "outline_width": width, "outline_color": (0.0, 0.0, 0.0, 1.0)})
    return doc


def ink_area(image: np.ndarray) -> np.ndarray:
    """Per pixel, the area of ink it holds (coverage times darkness), in pixels."""
    alpha = image[..., 3].astype(np.float64) / 255.0
    darkness = 1.0 - image[..., 0].astype(np.float64) / 255.0
    return alpha * darkness


def polar(shape_px: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    ys, xs = np.mgrid[0 : shape_px[0], 0 : shape_px[1]]
    dx, dy = xs + 0.5 - CAM.width / 2, CAM.height / 2 - (ys + 0.5)
    return np.hypot(dx, dy), np.arctan2(dy, dx)


@pytest.mark.parametrize("samples", [1, 4])
@pytest.mark.parametrize("width", [1.5, 4.0])
def test_outline_is_a_closed_band_of_the_right_width_around_a_circle(gl, samples, width):
    radius = 90.0
    v = view(shape("c", circle(0, 0, radius), fill=(1, 0, 0, 1), material="ink"))
    image = render_view_image(inked(width), v, CAM, samples=samples)
    ink = ink_area(image)
    dist, angle = polar(image.shape[:2])
    wedges = 72
    which = ((angle + np.pi) / (2 * np.pi) * wedges).astype(int) % wedges
    near = dist > radius - width - 3.0
    area = np.bincount(which[near], weights=ink[near], minlength=wedges)
    exact = np.clip(radius - dist + 0.5, 0, 1) - np.clip(radius - width - dist + 0.5, 0, 1)  # the ideal band, per pixel
    band_width = width * area / np.bincount(which[near], weights=exact[near], minlength=wedges)
    print(f"ink width per wedge {band_width.min():.2f}..{band_width.max():.2f} px, mean {band_width.mean():.3f}")
    assert np.all(np.abs(band_width - width) < 0.3), f"ink width per wedge {band_width.min():.2f}..{band_width.max():.2f} px"
    inside = dist < radius - width - 1.5
    assert ink[inside].max() < 0.02, "no ink away from the contour"
    solid = (dist > radius - width + 0.7) & (dist < radius - 0.7)
    if solid.any():
        assert np.all(ink[solid] > 0.9), "the band is solid ink between its edges"


def test_outline_follows_holes_and_corners(gl):
    outer, hole = rect(-80, -60, 80, 60), rect(-30, -20, 30, 20, clockwise=True)
    v = view(shape("s", outer, hole, fill=(1, 0, 0, 1), material="ink"))
    image = render_view_image(inked(3.0), v, CAM, samples=1)
    ink = ink_area(image)
    row = CAM.height // 2  # a horizontal line through the middle: outer edge, hole edge, hole edge, outer edge
    line = ink[row]
    col = lambda x: int(x + CAM.width / 2)  # noqa: E731 - pixel column of view x
    for x0, x1 in ((-80, -77), (-33, -30), (30, 33), (77, 80)):
        assert line[col(x0) : col(x1)].sum() == pytest.approx(3.0, abs=0.4), (x0, x1)
    assert line[col(-70) : col(-40)].max() < 0.02
    assert line[col(40) : col(70)].max() < 0.02
    corner = ink[CAM.height // 2 - 60 : CAM.height // 2 - 50, col(-80) : col(-70)]  # top-left corner region
    assert corner[:3, :].min() > 0.5 and corner[:, :3].min() > 0.5, "the line turns the corner without a gap"
