"""Proxy spheres, materials and lights: cached spheres, uniforms not recompiles, light spaces,
the solid fast path, missing effects, and GL objects that do not pile up."""
from __future__ import annotations

import gc
import resource

import numpy as np
import pytest

from render_shapes import circle, document, ellipse, shape, view
from s25d.effects.spec import EffectSpec, Param
from s25d.model.document import Light, Material
from s25d.render.cpu.camera import Camera
from s25d.render.gl.objects import LIVE, live_objects
from s25d.render.gl.targets import RenderTarget
from s25d.render.renderer import Renderer, render_view_image

pytestmark = pytest.mark.gl

CAM = Camera((0.0, 0.0), 1.0, 160, 120)

LAMBERT = EffectSpec(
    id="test.lambert", name="Lambert", version="1.0.0",
    parameters=[Param("color", "color", (1.0, 0.5, 0.2, 1.0)), Param("gain", "float", 1.0, min=0.0, max=4.0)],
    sphere_glsl=(
        "vec4 effect_sphere(vec3 n, vec3 v) {\n"
        "    float d = 0.0;\n"
        "    for (int i = 0; i < s25d_light_count; ++i) { d += max(dot(n, s25d_light_dir[i]), 0.0); }\n"
        "    return vec4(p_color.rgb * d * p_gain, 1.0);\n"
        "}\n"
    ),
)
STRIPES = EffectSpec(
    id="test.stripes", name="Stripes", version="1.0.0",
    parameters=[Param("period", "float", 8.0, min=1.0, max=64.0)],
    sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(1.0); }\n",
    surface_glsl=(
        "vec4 effect_surface(vec4 lit, S25DSurface s) {\n"
        "    float k = step(0.5, fract(s.screen_px.x / p_period));\n"
        "    return vec4(lit.rgb * k, lit.a);\n"
        "}\n"
    ),
)


SPIKES = EffectSpec(
    id="test.spikes", name="Spikes", version="1.0.0",
    parameters=[Param("length", "float", 12.0, min=0.0, max=50.0)],
    sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(0.2, 0.2, 0.2, 1.0); }\n",
    geometry_glsl=(
        "void effect_geometry(S25DGrid g) {\n"
        "    vec2 root = (g.view_pos[0] + g.view_pos[1] + g.view_pos[2]) / 3.0;\n"
        "    s25d_emit_strand(root, vec3(1.0, 0.0, 0.0), p_length, vec4(1.0, 0.0, 0.0, 1.0), vec4(1.0, 0.0, 0.0, 1.0));\n"
        "}\n"
    ),
)


def lambert_doc(**kwargs) -> tuple:
    doc = document(materials={"m": Material("m", "test.lambert", params=kwargs.pop("params", {}))}, **kwargs)
    return doc, view(shape("a", circle(0, 0, 50), material="m"))


@pytest.fixture
def target(gl):
    """A framebuffer the size of CAM to render into (a surfaceless context has none)."""
    fbo = RenderTarget(CAM.width, CAM.height)
    yield fbo.id
    fbo.release()


def centre(image: np.ndarray) -> np.ndarray:
    return image[CAM.height // 2, CAM.width // 2].astype(int)


def test_the_sphere_is_cached_and_parameters_do_not_recompile(target):
    renderer = Renderer([LAMBERT])
    try:
        doc, v = lambert_doc()
        renderer.render(doc, v, CAM, framebuffer=target)
        assert renderer.timing.proxy_renders == 1
        programs = LIVE["program"]
        for _ in range(3):
            renderer.render(doc, v, CAM, framebuffer=target)
            assert renderer.timing.proxy_renders == 0, "nothing changed: the cached sphere is used"
        doc.materials["m"].params["gain"] = 2.0
        renderer.render(doc, v, CAM, framebuffer=target)
        assert renderer.timing.proxy_renders == 1, "a parameter change re-renders the sphere"
        assert LIVE["program"] == programs, "and compiles nothing"
        doc.lights[0].direction = (0.0, 0.0, 1.0)
        renderer.render(doc, v, CAM, framebuffer=target)
        assert renderer.timing.proxy_renders == 1, "so does a light change"
    finally:
        renderer.release()


def test_view_space_lights_stay_with_the_camera_model_space_lights_turn(gl):
    renderer = Renderer([LAMBERT])
    try:
        for space, changes in (("view", False), ("model", True)):
            doc, v = lambert_doc(lights=[Light("key", (0.0, 0.0, 1.0))], light_space=space)
            front = render_view_image(doc, v, CAM, renderer=renderer)
            turned = view(*v.shapes)
            turned.yaw = 60.0
            side = render_view_image(doc, turned, CAM, renderer=renderer)
            assert renderer.timing.proxy_renders == int(changes)
            assert (abs(centre(front)[0] - centre(side)[0]) > 40) == changes
            assert centre(front)[0] > 240
    finally:
        renderer.release()


def test_surface_snippets_run_per_fragment(gl):
    doc = document(materials={"s": Material("s", "test.stripes", params={"period": 8.0})})
    image = render_view_image(doc, view(shape("a", circle(0, 0, 50), material="s")), CAM, effects=[STRIPES], samples=1)
    row = image[CAM.height // 2, CAM.width // 2 - 30 : CAM.width // 2 + 30, 0].astype(int)
    assert row.max() > 240 and row.min() < 15
    assert np.count_nonzero(np.abs(np.diff(row)) > 200) >= 6, "stripes every 4 pixels"


def test_geometry_snippets_grow_strands_past_the_contour(gl):
    doc = document(materials={"f": Material("f", "test.spikes")})
    v = view(shape("a", circle(-20, 0, 40), material="f"))
    before = live_objects()
    renderer = Renderer([SPIKES])
    try:
        image = render_view_image(doc, v, CAM, renderer=renderer)
        again = render_view_image(doc, v, CAM, renderer=renderer)
        assert np.array_equal(image, again)
        rows = slice(CAM.height // 2 - 15, CAM.height // 2 + 15)
        centre_x = CAM.width // 2 - 20
        outside = image[rows, centre_x + 44 : centre_x + 50]
        assert outside[..., 3].max() > 60 and outside[..., 0].max() > 200, "strands reach past the rim"
        assert image[rows, centre_x + 56 :, 3].max() == 0, "but only as far as they are long"
        assert image[rows, : centre_x - 42, 3].max() == 0, "and point the way the snippet says"
    finally:
        renderer.release()
    assert live_objects() == before


def test_solid_parts_skip_normals_grid_and_sphere(target):
    renderer = Renderer([LAMBERT])
    try:
        doc, v = lambert_doc()
        solid = view(shape("a", circle(0, 0, 50)), shape("b", ellipse(20, 0, 30, 20), fill=(0, 1, 0, 1)))
        renderer.render(doc, solid, CAM, framebuffer=target)
        assert renderer.timing.draw_calls == 6, "stencil, fringe and cover per part"
        assert renderer.timing.proxy_renders == 0
        renderer.render(doc, v, CAM, framebuffer=target)
        assert renderer.timing.draw_calls == 3, "stencil, fringe and one grid draw"
        assert renderer.timing.proxy_renders == 1
    finally:
        renderer.release()


def test_missing_effects_use_the_fallback_colour(gl):
    doc = document(materials={"m": Material("m", "nobody.missing", fallback=(0.0, 0.0, 1.0, 1.0))})
    image = render_view_image(doc, view(shape("a", circle(0, 0, 50), material="m")), CAM, effects=[])
    assert tuple(centre(image)) == (0, 0, 255, 255)


def test_an_effect_that_does_not_compile_falls_back_and_says_where(gl):
    broken = EffectSpec(id="test.broken", name="Broken", version="1.0.0", sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) {\n  return nope;\n}\n",
                        glsl_labels={"sphere": "broken.glsl"})
    doc = document(materials={"m": Material("m", "test.broken", fallback=(1.0, 0.0, 1.0, 1.0))})
    renderer = Renderer([broken])
    try:
        image = render_view_image(doc, view(shape("a", circle(0, 0, 50), material="m")), CAM, renderer=renderer)
        assert tuple(centre(image)) == (255, 0, 255, 255)
        assert renderer.effect_errors["test.broken"].startswith("test.broken: broken.glsl:2: ")
    finally:
        renderer.release()


def test_every_gl_object_is_released_with_its_owner(gl):
    before = live_objects()
    renderer = Renderer([LAMBERT, STRIPES])
    doc, v = lambert_doc()
    render_view_image(doc, v, CAM, renderer=renderer, mode="normals")
    render_view_image(doc, v, CAM, renderer=renderer)
    assert live_objects() > before
    renderer.release()
    assert live_objects() == before, dict(LIVE)


def test_a_thousand_renders_leave_memory_flat(target):
    doc = document(materials={"m": Material("m", "test.lambert"), "s": Material("s", "test.stripes")})
    renderer = Renderer([LAMBERT, STRIPES])
    try:
        def frame(i: int) -> None:
            v = view(
                shape("a", circle(np.sin(i) * 10, 0, 40 + i % 7), material="m"),
                shape("b", ellipse(20, 5, 25, 15 + i % 5), material="s"),
                shape("c", circle(-30, -20, 15)),
            )
            doc.materials["m"].params["gain"] = 1.0 + (i % 3) * 0.1
            renderer.render(doc, v, CAM, framebuffer=target, time=i * 0.01)

        for i in range(100):
            frame(i)
        gc.collect()
        objects = live_objects()
        rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        for i in range(1000):
            frame(i)
        gc.collect()
        assert live_objects() == objects
        grown_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss
        assert grown_kib < 20 * 1024, f"peak RSS grew by {grown_kib} KiB over 1000 renders"
    finally:
        renderer.release()
