"""The shape-aware normal field: tubes against their analytic normals, discs, creases, the GPU
against the float64 reference, the medial radii, and parts of both fields in one frame."""
from __future__ import annotations

import numpy as np
import pytest
from test_normal_field import L_SHAPE, angles_deg, decode_normals, pixel_positions

from render_shapes import circle, document, ellipse, rect, shape, view
from s25d.model.view import ConstraintAt
from s25d.render.cpu import medial
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.contour import ContourSamples, contour_samples, normal_field
from s25d.render.cpu.frame import ShapePlan, build_frame
from s25d.render.gl.grid_capture import capture_grid
from s25d.render.renderer import Renderer, render_view_image
from tubes import tube_errors, tubes

TUBES = tubes()


@pytest.mark.gl
@pytest.mark.parametrize("tube", TUBES, ids=[t.name for t in TUBES])
def test_bent_tubes_get_their_own_normals(gl, tube):
    shape_aware = tube_errors(tube, "shape-aware")
    paper = tube_errors(tube, "paper")
    assert shape_aware.mean() <= 3.0 and np.percentile(shape_aware, 95) <= 8.0
    assert paper.mean() > 2.0 * shape_aware.mean(), "the paper's field is measurably worse here"
    assert paper.mean() > 3.0 or np.percentile(paper, 95) > 8.0, "the paper's field misses the same limits"


@pytest.mark.gl
@pytest.mark.parametrize("samples", [1, 4])
def test_a_disc_stays_the_analytic_hemisphere(gl, samples):
    radius = 200.0
    camera = Camera((0, 0), 1.0, 480, 480)
    disc = view(shape("c", circle(0, 0, radius, 1440), normal_field="shape-aware"))
    image = render_view_image(document(), disc, camera, mode="normals", effects=[], samples=samples)
    rel = pixel_positions(camera) / radius
    dist = np.hypot(rel[:, 0], rel[:, 1])
    inside = dist < (radius - 2.0) / radius
    truth = np.column_stack([rel, np.sqrt(np.clip(1 - dist**2, 0, None))])[inside]
    errors = angles_deg(decode_normals(image)[inside], truth)
    print(f"disc, {samples} sample(s): mean {errors.mean():.3f} deg, p99 {np.percentile(errors, 99):.3f} deg")
    assert errors.mean() <= 0.4
    assert np.percentile(errors, 99) <= 3.0


@pytest.mark.gl
def test_a_crease_still_bends_the_shape_aware_field_near_it_only(gl):
    camera = Camera((0, 0), 1.0, 320, 320)
    line = np.array([[-10.0, -60.0], [-10.0, 60.0]])
    outline = ellipse(0, 0, 140, 100, 720)
    plain = shape("p", outline, normal_field="shape-aware")
    creased = shape("p", outline, normal_field="shape-aware", constraints=[ConstraintAt(line, "crease")])
    ridged = shape("p", outline, normal_field="shape-aware", constraints=[ConstraintAt(line, "crease", flip=True)])
    a, b, c = (decode_normals(render_view_image(document(), view(s), camera, mode="normals", effects=[]))
               for s in (plain, creased, ridged))
    pos = pixel_positions(camera)
    inside = (pos[:, 0] / 130) ** 2 + (pos[:, 1] / 90) ** 2 < 1
    near = inside & (np.abs(pos[:, 0] + 10) < 6) & (np.abs(pos[:, 1]) < 50)
    segment_distance = np.hypot(pos[:, 0] + 10, np.clip(np.abs(pos[:, 1]) - 60, 0, None))
    far = inside & (segment_distance > 2 * Renderer([]).grid.constraint_radius_px)
    change = angles_deg(a, b)
    assert change[near].mean() > 20.0
    assert change[far].max() < 1.0
    assert np.mean(b[near, 0]) * np.mean(c[near, 0]) < 0, "flip turns the normals the other way"
    ridge = shape("p", outline, normal_field="shape-aware", constraints=[ConstraintAt(line, "ridge")])
    flipped_ridge = shape("p", outline, normal_field="shape-aware", constraints=[ConstraintAt(line, "ridge", flip=True)])
    d, e = (decode_normals(render_view_image(document(), view(s), camera, mode="normals", effects=[]))
            for s in (ridge, flipped_ridge))
    np.testing.assert_array_equal(d, c, err_msg="a ridge bends the field as a flipped crease does")
    np.testing.assert_array_equal(e, b, err_msg="a flipped ridge is a crease")


@pytest.mark.gl
@pytest.mark.parametrize(
    "shapes",
    [
        [shape("ellipse", ellipse(-20, 0, 120, 70), normal_field="shape-aware")],
        [shape("concave", L_SHAPE[::-1].copy(), normal_field="shape-aware")],
        [shape("holed", rect(-100, -90, 100, 90), circle(10, 0, 45, 200, clockwise=True), normal_field="shape-aware",
               constraints=[ConstraintAt(np.array([[-80.0, -60], [-40, 0], [-70, 60]]))])],
        [shape("tight-c", TUBES[3].outline(), normal_field="shape-aware"), shape("disc", circle(60, 60, 40))],
    ],
    ids=["ellipse", "concave", "hole-and-crease", "tube-beside-a-paper-part"],
)
def test_gpu_grid_normals_match_the_float64_reference(gl, shapes):
    renderer = Renderer([])
    try:
        grids = capture_grid(renderer, document(), view(*shapes), Camera((0, 0), 1.0, 320, 240))
        settings = renderer.grid.scaled(renderer.supersampling)
        assert len(grids) == len(shapes)
        for grid, part in zip(grids, shapes):
            assert len(grid.positions) > 500
            assert (grid.samples.radii is not None) == (part.normal_field == "shape-aware")
            field = medial.shape_aware_field if part.normal_field == "shape-aware" else normal_field
            reference = field(grid.positions, grid.samples, settings.constraint_radius_px, settings.constraint_softening_px)
            assert angles_deg(grid.normals, reference).max() < 0.5
    finally:
        renderer.release()


@pytest.mark.gl
def test_a_paper_part_renders_the_same_beside_a_shape_aware_one(gl):
    camera = Camera((0, 0), 1.0, 400, 300)
    paper_part = shape("e", ellipse(-90, 0, 80, 50))
    both = [render_view_image(document(), view(paper_part, shape("c", TUBES[3].outline() * 0.6 + (90, 0), normal_field=field)),
                              camera, mode="normals", effects=[]) for field in ("paper", "shape-aware")]
    left = slice(0, 180)
    assert np.array_equal(both[0][:, left], both[1][:, left])
    assert not np.array_equal(both[0][:, 220:], both[1][:, 220:])


def test_medial_radii_are_exact_on_a_circle_and_a_band():
    camera = Camera((0, 0), 1.0, 400, 400)
    disc = contour_samples(shape("c", circle(0, 0, 120, 720)), camera)
    assert np.allclose(medial.medial_radii(disc.segments), 120.0, rtol=2e-3)
    band = contour_samples(shape("b", rect(-150, -30, 150, 30)), camera)
    radii = medial.medial_radii(band.segments)
    middle = np.abs(band.segments[:, 0] - 200) < 100
    assert np.allclose(radii[middle], 30.0, atol=0.3)


def test_each_segment_end_gets_the_radius_of_the_next_segments_start_in_its_own_ring():
    camera = Camera((0, 0), 1.0, 400, 400)
    holed = contour_samples(shape("h", rect(-150, -120, 150, 120), circle(0, 0, 50, 300, clockwise=True)), camera)
    following = medial.following_vertices(holed.segments)
    assert np.array_equal(holed.segments[following, 0:2], holed.segments[:, 2:4])
    radii = medial.medial_radii(holed.segments)
    assert np.array_equal(radii[following, 0], radii[:, 1])


def test_the_shape_aware_field_is_the_disc_normal_wherever_the_weights_fall():
    camera = Camera((0, 0), 1.0, 400, 400)
    samples = contour_samples(shape("c", circle(0, 0, 150, 720)), camera)
    rng = np.random.default_rng(3)
    rel = rng.uniform(-1, 1, (400, 2)) * 140
    rel = rel[np.hypot(rel[:, 0], rel[:, 1]) < 140]
    truth = np.column_stack([rel / 150, np.sqrt(1 - (rel**2).sum(1) / 150**2)])
    got = medial.shape_aware_field(rel + 200, ContourSamples(samples.segments, samples.constraints))
    assert angles_deg(got, truth).max() < 0.2


def test_only_shape_aware_parts_carry_radii_in_the_frame():
    camera = Camera((0, 0), 1.0, 400, 300)
    v = view(shape("a", ellipse(-90, 0, 80, 50)), shape("b", ellipse(90, 0, 80, 50), normal_field="shape-aware"))
    frame = build_frame(v, camera, [ShapePlan(True, (1.0, 1.0, 1.0, 1.0)) for _ in v.shapes])
    texels = frame.shaded.texels
    records = texels[:8].reshape(2, 4, 4)
    assert records[0, 3, 3] == 0.0 and records[1, 3, 3] == 1.0
    first = int(records[1, 3, 2])
    count = len(frame.shaded.samples[1].segments)
    assert first + count == len(texels)
    assert np.allclose(texels[first:first + count, :2], frame.shaded.samples[1].radii)
