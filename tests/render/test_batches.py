"""Consecutive parts drawn as one batch (render/cpu/batches.py) give the very same picture as part by
part, with fewer draw calls, and parts that could overlap are never batched."""
from __future__ import annotations

import numpy as np
import pytest

from s25d.bench import scenarios
from s25d.model.interpolate import interpolate_view
from s25d.render.cpu.batches import APART_PX
from s25d.render.renderer import Renderer, fit_camera, render_view_image

pytestmark = pytest.mark.gl
ORIENTATIONS = [(0.0, 0.0), (15.0, 35.0), (-20.0, 140.0), (40.0, -100.0)]


def _both(doc, effects, pitch, yaw, mode="color"):
    view = interpolate_view(doc, pitch, yaw)
    camera = fit_camera(view, 320, 400)
    renderer = Renderer(effects, samples=1)
    try:
        batched = render_view_image(doc, view, camera, time=0.5, mode=mode, renderer=renderer)
        batched_calls = renderer.timing.draw_calls
        renderer.batch_parts = False
        single = render_view_image(doc, view, camera, time=0.5, mode=mode, renderer=renderer)
        return batched, single, batched_calls, renderer.timing.draw_calls
    finally:
        renderer.release()


@pytest.mark.parametrize("effect", ["s25d.phong", "s25d.solid", "s25d.envmap"])
def test_batched_parts_draw_the_same_picture_with_fewer_draws(gl, bunny, effects, effect):
    doc = scenarios.with_effect_everywhere(bunny, effects.get(effect))
    fewer = 0
    for pitch, yaw in ORIENTATIONS:
        batched, single, batched_calls, single_calls = _both(doc, effects, pitch, yaw)
        assert np.array_equal(batched, single), f"{effect} at ({pitch}, {yaw}): batching changed pixels"
        assert batched_calls <= single_calls
        fewer += single_calls - batched_calls
    assert fewer > 0, "no part was ever batched"


def test_the_bunny_as_drawn_and_its_normal_map_are_unchanged_by_batching(gl, bunny, effects):
    for pitch, yaw in ORIENTATIONS[:2]:
        batched, single, _, _ = _both(bunny, effects, pitch, yaw)
        assert np.array_equal(batched, single)
        batched, single, _, _ = _both(bunny, effects, pitch, yaw, mode="normals")
        assert np.array_equal(batched, single)


def test_only_parts_whose_rectangles_are_apart_share_a_batch(gl, bunny, effects):
    doc = scenarios.with_effect_everywhere(bunny, effects.get("s25d.phong"))
    renderer = Renderer(effects, samples=1)
    try:
        for pitch, yaw in ORIENTATIONS:
            view = interpolate_view(doc, pitch, yaw)
            plan = renderer.plan(renderer.scene(doc, view), fit_camera(view, 640, 800))
            frame, batches = plan.frame, plan.batches
            assert [p for b in batches for p in b.parts] == frame.parts, "drawing order kept"
            assert len(batches) < len(frame.parts)
            for batch in batches:
                for i, a in enumerate(batch.parts):
                    for b in batch.parts[i + 1:]:
                        ax0, ay0, ax1, ay1 = a.rect_px
                        bx0, by0, bx1, by1 = b.rect_px
                        assert (ax1 + APART_PX < bx0 or bx1 + APART_PX < ax0 or ay1 + APART_PX < by0
                                or by1 + APART_PX < ay0), "overlapping parts batched"
    finally:
        renderer.release()


def test_fur_batches_only_parts_apart_by_its_strand_length_and_draws_the_same_strands(gl, bunny, effects):
    """Fur's strands reach past their part by at most the declared ``geometry_reach`` (the
    strand length): parts that much farther apart share a batch, and every strand is where it
    is when each part is drawn alone (each part's triangles are numbered from 0 either way)."""
    from s25d.render.cpu.batches import geometry_margin
    from s25d.render.renderer import STRAND_WIDTH_PX

    spec = effects.get("s25d.fur")
    assert spec.geometry_reach == "length"
    doc = scenarios.with_effect_everywhere(bunny, spec)
    renderer = Renderer(effects, samples=1)
    try:
        joined = 0
        for pitch, yaw in ORIENTATIONS:
            view = interpolate_view(doc, pitch, yaw)
            plan = renderer.plan(renderer.scene(doc, view), fit_camera(view, 320, 400))
            camera = plan.camera
            reach = geometry_margin(plan.batches[0].shading, camera.scale, 2.0 * STRAND_WIDTH_PX)
            assert reach == pytest.approx(6.0 * camera.scale + 2.4)  # the default length, 6 model units
            for batch in plan.batches:
                joined += len(batch.parts) - 1
                for i, a in enumerate(batch.parts):
                    for b in batch.parts[i + 1:]:
                        ax0, ay0, ax1, ay1 = a.rect_px
                        bx0, by0, bx1, by1 = b.rect_px
                        gap = APART_PX + reach
                        assert ax1 + gap < bx0 or bx1 + gap < ax0 or ay1 + gap < by0 or by1 + gap < ay0
        assert joined > 0, "no fur part was ever batched"
    finally:
        renderer.release()
    for pitch, yaw in ORIENTATIONS:
        batched, single, batched_calls, single_calls = _both(doc, effects, pitch, yaw)
        assert np.array_equal(batched, single), f"fur at ({pitch}, {yaw}): batching moved strands"
        assert batched_calls <= single_calls


def test_a_geometry_effect_without_a_declared_reach_is_drawn_part_by_part(gl, bunny, effects):
    import dataclasses

    spec = dataclasses.replace(effects.get("s25d.fur"), geometry_reach="")
    doc = scenarios.with_effect_everywhere(bunny, spec)
    renderer = Renderer([spec], samples=1)
    try:
        view = interpolate_view(doc, 10.0, 30.0)
        plan = renderer.plan(renderer.scene(doc, view), fit_camera(view, 320, 400))
        assert len(plan.batches) == len(plan.frame.parts), "every part a batch of its own"
    finally:
        renderer.release()


def test_the_gpu_draws_exactly_the_grid_triangles_the_cpu_counts(gl, bunny, effects):
    """The control shader takes each patch's tessellation levels from the patch buffer, so the
    triangles the CPU counts (the capture's size, a geometry pass's numbering, llvmpipe's
    evaluation-vertex budget) are the ones drawn, at every size and orientation."""
    from s25d.render.gl.grid_capture import capture_grid

    doc = scenarios.with_effect_everywhere(bunny, effects.get("s25d.phong"))
    renderer = Renderer(effects, samples=1)
    try:
        for (pitch, yaw), size in zip(ORIENTATIONS, [(320, 400), (641, 333), (1024, 768), (97, 211)]):
            view = interpolate_view(doc, pitch, yaw)
            camera = fit_camera(view, *size)
            grids = capture_grid(renderer, doc, view, camera)
            frame = renderer.plan(renderer.scene(doc, view), camera, mode="normals").frame
            assert [len(grid.positions) for grid in grids] == [3 * t for t in frame.shaded.triangles]
    finally:
        renderer.release()


def test_the_plan_is_complete_when_made_and_drawing_it_changes_nothing(gl, bunny, effects):
    """A FramePlan holds the triangle numbering of a batched geometry effect when it is made
    (not written into the frame after batching), and the GL stage draws it without changing it."""
    from s25d.render.cpu.grid import RECORD_TEXELS
    from s25d.render.gl.readback import Readback

    doc = scenarios.with_effect_everywhere(bunny, effects.get("s25d.fur"))
    renderer = Renderer(effects, samples=1)
    view = interpolate_view(doc, *ORIENTATIONS[1])
    camera = fit_camera(view, 320, 400)
    readback = Readback(camera.width, camera.height)
    try:
        plan = renderer.plan(renderer.scene(doc, view), camera, time=0.5)
        joined = [batch for batch in plan.batches if len(batch.parts) > 1]
        assert joined, "some fur parts share a batch"
        shaded = plan.frame.shaded
        for batch in joined:
            base = 0
            for part in batch.parts:
                assert shaded.texels[part.shaded_index * RECORD_TEXELS + 3, 1] == base
                base += shaded.triangles[part.shaded_index]
        arrays = [plan.frame.fan_vertices, plan.frame.cover_vertices, plan.frame.fringe_vertices, shaded.texels,
                  shaded.patches, plan.host_block]
        kept = [array.copy() for array in arrays]
        first = None
        for _ in range(2):
            renderer.draw(plan, readback.framebuffer)
            image = readback.read()
            first = image if first is None else first
            assert np.array_equal(image, first), "the same plan draws the same picture"
        assert all(np.array_equal(a, b) for a, b in zip(arrays, kept)), "drawing changed the plan"
        assert np.array_equal(first, render_view_image(doc, view, camera, time=0.5, renderer=renderer))
    finally:
        readback.release()
        renderer.release()
