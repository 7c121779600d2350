"""Consecutive parts drawn as one batch (render/batches.py) give the very same picture as part by
part, with fewer draw calls, and parts that could overlap are never batched."""
from __future__ import annotations

import copy

import numpy as np
import pytest

from s25d.bench import scenarios
from s25d.model.document import Material
from s25d.model.interpolate import interpolate_view
from s25d.render.batches import APART_PX, group_parts
from s25d.render.frame import build_frame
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
            camera = renderer.scene_camera(fit_camera(view, 640, 800))
            plans, shadings = renderer.plan(doc, view, "color")
            frame = build_frame(view, camera, plans, renderer.grid, renderer.segment_px)
            batches = group_parts(frame.parts, shadings)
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
    from s25d.render.batches import geometry_margin
    from s25d.render.renderer import STRAND_WIDTH_PX

    spec = effects.get("s25d.fur")
    assert spec.geometry_reach == "length"
    doc = scenarios.with_effect_everywhere(bunny, spec)
    renderer = Renderer(effects, samples=1)
    try:
        joined = 0
        for pitch, yaw in ORIENTATIONS:
            view = interpolate_view(doc, pitch, yaw)
            camera = renderer.scene_camera(fit_camera(view, 320, 400))
            plans, shadings = renderer.plan(doc, view, "color")
            frame = build_frame(view, camera, plans, renderer.grid, renderer.segment_px)
            reach = geometry_margin(shadings[frame.parts[0].view_index], camera.scale, 2.0 * STRAND_WIDTH_PX)
            assert reach == pytest.approx(6.0 * camera.scale + 2.4)  # the default length, 6 model units
            for batch in group_parts(frame.parts, shadings, reach_scale=camera.scale, reach_extra=2.0 * STRAND_WIDTH_PX):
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
        camera = renderer.scene_camera(fit_camera(view, 320, 400))
        plans, shadings = renderer.plan(doc, view, "color")
        frame = build_frame(view, camera, plans, renderer.grid, renderer.segment_px)
        batches = group_parts(frame.parts, shadings, reach_scale=camera.scale, reach_extra=2.4)
        assert all(len(batch.parts) == 1 for batch in batches)
    finally:
        renderer.release()


def test_the_gpu_draws_exactly_the_grid_triangles_the_cpu_counts(gl, bunny, effects):
    """The control shader takes each patch's tessellation levels from the patch buffer, so the
    triangles the CPU counts (the capture's size, a geometry pass's numbering, llvmpipe's
    evaluation-vertex budget) are the ones drawn, at every size and orientation."""
    from s25d.render.grid_capture import capture_grid

    doc = scenarios.with_effect_everywhere(bunny, effects.get("s25d.phong"))
    renderer = Renderer(effects, samples=1)
    try:
        for (pitch, yaw), size in zip(ORIENTATIONS, [(320, 400), (641, 333), (1024, 768), (97, 211)]):
            view = interpolate_view(doc, pitch, yaw)
            camera = fit_camera(view, *size)
            grids = capture_grid(renderer, doc, view, camera)
            plans, _ = renderer.plan(doc, view, "normals")
            frame = build_frame(view, renderer.scene_camera(camera), plans, renderer.grid, renderer.segment_px)
            assert [len(grid.positions) for grid in grids] == [3 * t for t in frame.shaded.triangles]
    finally:
        renderer.release()
