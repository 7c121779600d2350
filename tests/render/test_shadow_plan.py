"""The CPU part of cast shadows (render/cpu/shadows.py): which lights cast, the shadow block,
the parts that cast, all in the FramePlan when it is made; and the GL stage only reads it."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from s25d.model.document import Light, with_lights
from s25d.model.interpolate import interpolate_view
from s25d.render.cpu.camera import Camera, fit_camera
from s25d.render.cpu.host_block import GridSettings, LightState
from s25d.render.cpu.plan import PlanSettings, plan_frame
from s25d.render.cpu.scene import build_scene
from s25d.render.cpu.shadows import (
    MAP_SCALE,
    MAX_SHADOW_LIGHTS,
    NO_SHADOWS,
    RELIEF_SCALE,
    covered_box,
    pack_shadows,
    shadow_lights,
    unshadowed_lights,
)

SIDE = (-1.0, 0.6, 0.5)


def _plan(doc, effects, mode="color", size=(320, 400)):
    view = interpolate_view(doc, 15.0, 35.0)
    scene = build_scene(doc, view, effects)
    camera = fit_camera(view, *size)
    return plan_frame(scene, camera, 1, PlanSettings(GridSettings()), lambda effect, mode: True, mode)


def test_only_a_colour_frame_with_a_casting_light_plans_shadows(bunny, effects):
    assert _plan(bunny, effects).shadows is None, "the bunny's own lights cast none"
    doc = with_lights(bunny, shadows=True)
    assert _plan(doc, effects).shadows is not None
    assert _plan(doc, effects, "normals").shadows is None and _plan(doc, effects, "albedo").shadows is None


def test_the_shadow_plan_holds_the_casting_parts_their_box_and_the_lights_in_shadow(bunny, effects):
    doc = replace(bunny, lights=[replace(bunny.lights[0], cast_shadows=True), bunny.lights[1]])
    plan = _plan(doc, effects)
    shadows = plan.shadows
    assert shadows is not None
    shaded = [p for p in plan.frame.parts if p.fill == "shaded" and p.clip is None]
    assert list(shadows.parts) == shaded and shaded, "every shaded unclipped part, back to front"
    x0, y0, x1, y1 = shadows.box
    assert all(x0 <= p.rect_px[0] and y0 <= p.rect_px[1] and p.rect_px[2] <= x1 and p.rect_px[3] <= y1 for p in shaded)
    assert 0 <= x0 < x1 <= plan.camera.width and 0 <= y0 < y1 <= plan.camera.height
    assert shadows.relief_size == (int(np.ceil(320 * RELIEF_SCALE)), int(np.ceil(400 * RELIEF_SCALE)))
    assert shadows.map_size == (int(np.ceil(320 * MAP_SCALE)), int(np.ceil(400 * MAP_SCALE)))
    assert shadows.block[44:45].view(np.int32)[0] == 1 and np.allclose(shadows.block[40:44], shadows.box)
    assert shadows.lights == LightState(plan.lights.directions[1:], plan.lights.colors[1:]), "the fill light stays"
    count = slice(77, 78)  # the host block's light count (render/cpu/host_block.pack)
    assert shadows.host_block[count].view(np.int32)[0] == 1 and plan.host_block[count].view(np.int32)[0] == 2
    assert np.array_equal(shadows.host_block[78:], plan.host_block[78:]), "the same camera and grid"


def test_each_casting_light_weighs_its_share_of_the_brightness_times_its_strength():
    lights = [Light("a", (0.0, 0.0, 1.0), cast_shadows=True, shadow_strength=1.0),
              Light("b", (1.0, 0.0, 0.0), cast_shadows=False),
              Light("c", (0.0, 1.0, 0.0), cast_shadows=True, shadow_strength=0.5, shadow_softness=0.0)]
    state = LightState(((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)), ((1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (0.5, 0.5, 0.5)))
    casting = shadow_lights(lights, state)
    assert [light.direction for light in casting] == [(0.0, 0.0, 1.0), (0.0, 1.0, 0.0)]
    assert [round(light.weight, 6) for light in casting] == [round(2 / 3, 6), round(0.5 / 3, 6)]
    assert casting[1].spread < casting[0].spread, "softness 0 gives the narrowest penumbra"
    assert unshadowed_lights(lights, state) == LightState(((1.0, 0.0, 0.0),), ((1.0, 1.0, 1.0),))


def test_at_most_four_lights_cast_and_the_rest_light_the_shadowed_sphere():
    lights = [Light(f"l{i}", (0.0, 0.0, 1.0), cast_shadows=True) for i in range(MAX_SHADOW_LIGHTS + 2)]
    state = LightState(tuple((0.0, 0.0, 1.0) for _ in lights), tuple((1.0, 1.0, 1.0) for _ in lights))
    assert len(shadow_lights(lights, state)) == MAX_SHADOW_LIGHTS
    assert len(unshadowed_lights(lights, state).directions) == 2


def test_the_block_layout_and_the_empty_block():
    camera = Camera((0.0, 0.0), 2.0, 300, 400)
    lights = shadow_lights([Light("a", (0.0, 0.0, 1.0), cast_shadows=True)], LightState(((0.0, 0.0, 1.0),), ((1.0, 1.0, 1.0),)))
    data = pack_shadows(lights, camera, 7.0, (1.0, 2.0, 3.0, 4.0))
    assert data.dtype == np.float32 and data.nbytes % 16 == 0
    assert np.allclose(data[0:4], (0.0, 0.0, 1.0, lights[0].spread)) and data[16] == pytest.approx(1.0)
    assert data[17] == pytest.approx(500.0) and data[33] == 7.0 and data[36] == MAP_SCALE
    assert NO_SHADOWS[44:45].view(np.int32)[0] == 0 and not NO_SHADOWS.flags.writeable
    assert covered_box([], camera) == (0.0, 0.0, 0.0, 0.0)


@pytest.mark.gl
def test_a_plan_with_shadows_is_complete_and_drawing_it_changes_nothing(gl, bunny, effects):
    from s25d.render.gl.readback import Readback
    from s25d.render.renderer import Renderer, render_view_image

    doc = with_lights(bunny, shadows=True, light=SIDE)
    renderer = Renderer(effects, samples=1)
    view = interpolate_view(doc, 15.0, 35.0)
    camera = fit_camera(view, 240, 300)
    readback = Readback(camera.width, camera.height)
    try:
        plan = renderer.plan(renderer.scene(doc, view), camera)
        assert plan.shadows is not None
        arrays = [plan.shadows.block, plan.shadows.host_block, plan.host_block]
        kept = [array.copy() for array in arrays]
        images = []
        for _ in range(2):
            renderer.draw(plan, readback.framebuffer)
            images.append(readback.read())
        assert np.array_equal(images[0], images[1]), "the same plan draws the same picture"
        assert all(np.array_equal(a, b) for a, b in zip(arrays, kept, strict=True)), "drawing changed the plan"
        assert renderer.timing.shadow_ms > 0
        plain = render_view_image(with_lights(bunny, light=SIDE), view, camera, renderer=renderer)
        assert not np.array_equal(plain, images[0]) and renderer.timing.shadow_ms == 0
    finally:
        readback.release()
        renderer.release()


def test_the_shaders_constants_are_the_python_ones():
    """The shadow block's light count, the lightless effects' darkening and the texture units
    are written twice, in Python and in GLSL: they must agree."""
    import re

    from s25d.render.cpu.shadows import LIGHTLESS_SHADOW
    from s25d.render.gl.shadow_pass import RELIEF_UNIT, SHADOW_MAP_UNIT, SHADOW_SPHERE_UNIT
    from s25d.resources import read_shader

    def number(path: str, pattern: str) -> float:
        found = re.search(pattern, read_shader(path))
        assert found, (path, pattern)
        return float(found.group(1))

    assert number("lib/shadow_block.glsl", r"S25D_MAX_SHADOW_LIGHTS = (\d+);") == MAX_SHADOW_LIGHTS
    assert number("core/shape.frag", r"S25D_LIGHTLESS_SHADOW = ([\d.]+);") == LIGHTLESS_SHADOW
    assert number("lib/shadow.glsl", r"binding = (\d+)\) uniform sampler2D s25d_shadow_map") == SHADOW_MAP_UNIT
    for path in ("core/shape.frag", "core/fur.geom"):
        assert number(path, r"binding = (\d+)\) uniform sampler2D s25d_shadow_sphere") == SHADOW_SPHERE_UNIT
    for path in ("lib/shadow_march.glsl", "core/shadow_blur.frag"):
        assert number(path, r"binding = (\d+)\) uniform sampler2D s25d_\w+;") == RELIEF_UNIT
