"""The normal field: GPU vs float64 reference, the analytic hemisphere, coverage, creases, splits."""
from __future__ import annotations

import numpy as np
import pytest

from render_shapes import circle, document, ellipse, rect, shape, view
from s25d.model.view import ConstraintAt
from s25d.render.cpu import contour
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.grid import MAX_TES_VERTICES, patch_level, tes_vertices
from s25d.render.cpu.host_block import GridSettings
from s25d.render.gl.grid_capture import capture_grid
from s25d.render.renderer import Renderer, render_view_image

pytestmark = pytest.mark.gl


def angles_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a = a / np.linalg.norm(a, axis=1, keepdims=True)
    b = b / np.linalg.norm(b, axis=1, keepdims=True)
    return np.degrees(np.arccos(np.clip((a * b).sum(axis=1), -1.0, 1.0)))


def decode_normals(image: np.ndarray) -> np.ndarray:
    """The --normals encoding back to unit vectors (H*W, 3)."""
    return image.reshape(-1, 4)[:, :3].astype(np.float64) / 255.0 * 2.0 - 1.0


def pixel_positions(camera: Camera) -> np.ndarray:
    """View-plane positions of every pixel centre (row 0 at the top)."""
    ys, xs = np.mgrid[0 : camera.height, 0 : camera.width]
    px = np.column_stack([xs.ravel() + 0.5, camera.height - (ys.ravel() + 0.5)])
    return camera.to_view(px)


L_SHAPE = np.array([[-90, -70], [90, -70], [90, -10], [-20, -10], [-20, 80], [-90, 80]], dtype=np.float64)


@pytest.mark.parametrize(
    "shapes",
    [
        [shape("ellipse", ellipse(-20, 0, 120, 70))],
        [shape("concave", L_SHAPE[::-1].copy())],
        [shape("holed", rect(-100, -90, 100, 90), circle(10, 0, 45, 200, clockwise=True),
               constraints=[ConstraintAt(np.array([[-80.0, -60], [-40, 0], [-70, 60]]))])],
    ],
    ids=["ellipse", "concave", "hole-and-crease"],
)
def test_gpu_grid_normals_match_the_float64_reference(gl, shapes):
    renderer = Renderer([])
    try:
        grids = capture_grid(renderer, document(), view(*shapes), Camera((0, 0), 1.0, 320, 240))
        settings = renderer.grid.scaled(renderer.supersampling)
        for grid in grids:
            assert len(grid.positions) > 1000
            reference = contour.normal_field(
                grid.positions, grid.samples, settings.constraint_radius_px, settings.constraint_softening_px
            )
            assert angles_deg(grid.normals, reference).max() < 0.5
    finally:
        renderer.release()


@pytest.mark.parametrize("samples", [1, 4])
def test_circle_gives_the_analytic_hemisphere_in_the_8bit_normal_map(gl, samples):
    radius = 200.0
    camera = Camera((0, 0), 1.0, 480, 480)
    circle_view = view(shape("c", circle(0, 0, radius, 1440)))
    image = render_view_image(document(), circle_view, camera, mode="normals", effects=[], samples=samples)
    rel = pixel_positions(camera) / radius
    dist = np.hypot(rel[:, 0], rel[:, 1])
    inside = dist < (radius - 2.0) / radius
    truth = np.column_stack([rel, np.sqrt(np.clip(1 - dist**2, 0, None))])[inside]
    errors = angles_deg(decode_normals(image)[inside], truth)
    assert errors.mean() <= 0.4
    assert np.percentile(errors, 99) <= 3.0
    alpha = image[..., 3].ravel()
    assert np.all(alpha[dist < (radius - 1.0) / radius] == 255)
    assert np.all(alpha[dist > (radius + 1.0) / radius] == 0)


def test_normal_map_encoding_points_up_at_the_top_and_out_at_the_rim(gl):
    camera = Camera((0, 0), 1.0, 200, 200)
    image = render_view_image(document(), view(shape("c", circle(0, 0, 80))), camera, mode="normals", effects=[])
    top = image[100 - 75, 100].astype(int)
    right = image[100, 100 + 75].astype(int)
    centre = image[100, 100].astype(int)
    assert top[1] > 230 and abs(top[0] - 128) < 8, "y up: green high at the top"
    assert right[0] > 230 and abs(right[1] - 128) < 8
    assert centre[2] > 250 and abs(centre[0] - 128) < 4 and abs(centre[1] - 128) < 4


def test_normals_are_deterministic(gl):
    v = view(shape("e", ellipse(0, 0, 90, 60)), shape("c", circle(30, 20, 40)))
    camera = Camera((0, 0), 1.0, 240, 180)
    first = render_view_image(document(), v, camera, mode="normals", effects=[])
    second = render_view_image(document(), v, camera, mode="normals", effects=[])
    assert np.array_equal(first, second)


def test_a_crease_bends_the_field_near_it_and_nowhere_far(gl):
    camera = Camera((0, 0), 1.0, 320, 320)
    line = np.array([[-10.0, -60.0], [-10.0, 60.0]])
    plain = shape("p", circle(0, 0, 140, 720))
    creased = shape("p", circle(0, 0, 140, 720), constraints=[ConstraintAt(line, "crease")])
    ridged = shape("p", circle(0, 0, 140, 720), constraints=[ConstraintAt(line, "crease", flip=True)])
    a = decode_normals(render_view_image(document(), view(plain), camera, mode="normals", effects=[]))
    b = decode_normals(render_view_image(document(), view(creased), camera, mode="normals", effects=[]))
    c = decode_normals(render_view_image(document(), view(ridged), camera, mode="normals", effects=[]))
    pos = pixel_positions(camera)
    inside = np.hypot(pos[:, 0], pos[:, 1]) < 130
    near = inside & (np.abs(pos[:, 0] + 10) < 6) & (np.abs(pos[:, 1]) < 50)
    segment_distance = np.hypot(pos[:, 0] + 10, np.clip(np.abs(pos[:, 1]) - 60, 0, None))
    far = inside & (segment_distance > 2 * Renderer([]).grid.constraint_radius_px)
    change = angles_deg(a, b)
    assert change[near].mean() > 20.0
    assert change[far].max() < 1.0
    assert np.mean(b[near, 0]) * np.mean(c[near, 0]) < 0, "flip turns the normals the other way"


def test_draws_are_split_under_llvmpipes_tes_vertex_limit(gl):
    radius = 300.0
    camera = Camera((0, 0), 1.0, 640, 640)
    renderer = Renderer([], samples=0, grid=GridSettings(cell_px=1.5))
    try:
        v = view(shape("c", circle(0, 0, radius, 1440)))
        image = render_view_image(document(), v, camera, mode="normals", renderer=renderer)
        grid = renderer.grid
        frame = renderer.plan(renderer.scene(document(), v), camera, mode="normals").frame
        rects = frame.shaded.patches["rect"]
        cell = float(frame.shaded.texels[2, 3])
        costs = [tes_vertices(patch_level(r[2] - r[0], r[3] - r[1], cell, grid)) for r in rects]
        assert sum(costs) > 2 * MAX_TES_VERTICES, "the part needs several draws"
        for first, count in frame.shaded.draws[0]:
            assert sum(costs[first : first + count]) <= MAX_TES_VERTICES
        assert len(frame.shaded.draws[0]) >= 3
        assert renderer.timing.draw_calls == 2 + len(frame.shaded.draws[0]), "stencil, fringe, grid draws"
    finally:
        renderer.release()
    rel = pixel_positions(camera) / radius
    dist = np.hypot(rel[:, 0], rel[:, 1])
    inside = dist < (radius - 2) / radius
    truth = np.column_stack([rel, np.sqrt(np.clip(1 - dist**2, 0, None))])[inside]
    errors = angles_deg(decode_normals(image)[inside], truth)
    assert np.percentile(errors, 99) < 2.0, "no garbage from over-long tessellated draws"


def test_the_grid_covers_only_what_is_on_screen(gl):
    camera = Camera((0, 0), 1.0, 200, 200)
    whole = view(shape("c", circle(0, 0, 80)))
    half_off = view(shape("c", circle(100, 0, 80)))
    off = view(shape("c", circle(400, 0, 80)))
    renderer = Renderer([])
    try:
        counts = []
        for v in (whole, half_off, off):
            frame = renderer.plan(renderer.scene(document(), v), camera, mode="normals").frame
            rects = frame.shaded.patches["rect"]
            cell = float(frame.shaded.texels[2, 3])
            counts.append(sum(tes_vertices(patch_level(r[2] - r[0], r[3] - r[1], cell, renderer.grid)) for r in rects))
            assert np.all(rects[:, 2] <= camera.width + 1.0)
        assert counts[1] < 0.7 * counts[0] and counts[2] == 0
        image = render_view_image(document(), half_off, camera, mode="normals", renderer=renderer)
        assert image[100, 150, 3] == 255 and image[100, 199, 2] > 200
    finally:
        renderer.release()
