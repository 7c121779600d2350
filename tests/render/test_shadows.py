"""Cast shadows and self-shadowing (render/cpu/shadows.py, render/gl/shadow_pass.py) against
analytic truth: two spheres of a turning model, one in front of the other, in three key views;
a disc lit head-on."""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from s25d.effects.spec import EffectSpec, Param
from s25d.model.anchors import view_rotation
from s25d.model.document import Clip, Document, Light, Material
from s25d.render.cpu.camera import Camera
from s25d.render.renderer import Renderer, render_image

pytestmark = pytest.mark.gl

ROOT = Path(__file__).resolve().parent.parent.parent
AMBIENT = 0.1
# A white Lambert surface with an ambient floor: in full shadow it is AMBIENT, anywhere else
# AMBIENT + (1 - AMBIENT) * n.l, so the analytic picture is easy to state.
LAMBERT = EffectSpec(
    id="test.shadow_lambert", name="Lambert", version="1.0.0",
    parameters=[Param("ambient", "float", AMBIENT, min=0.0, max=1.0)],
    sphere_glsl=(
        "vec4 effect_sphere(vec3 n, vec3 v) {\n"
        "    float d = 0.0;\n"
        "    for (int i = 0; i < s25d_light_count; ++i) { d += max(dot(n, s25d_light_dir[i]), 0.0); }\n"
        "    return vec4(vec3(p_ambient + (1.0 - p_ambient) * d), 1.0);\n"
        "}\n"
    ),
)
LIGHT = np.array([-1.0, 1.0, 1.0]) / np.sqrt(3.0)  # upper left-front, view space
BACK = ((0.0, 0.0, 0.0), 3.0)  # model-space centre, radius
FRONT = ((-1.0, 1.1, 4.2), 1.0)
KEY_VIEWS = [("front", 0.0, 0.0), ("left", 0.0, -20.0), ("above", 20.0, 0.0)]
CAMERA = Camera((0.0, 0.0), 36.0, 256, 256)


def load_builder():
    spec = importlib.util.spec_from_file_location("build_samples", ROOT / "samples" / "build_samples.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["build_samples"] = module
    spec.loader.exec_module(module)
    return module


def two_spheres(cast: bool, softness: float = 0.0, strength: float = 1.0, light: np.ndarray = LIGHT,
                light_space: str = "view") -> Document:
    """Two spheres drawn in three key views, lit from the upper left-front in view space (or
    toward ``light`` in ``light_space``)."""
    build = load_builder()
    solids = [build.Solid(name, name, build.Ellipsoid(center, (r, r, r)), (1.0, 1.0, 1.0, 1.0), "m")
              for name, (center, r) in (("back", BACK), ("front", FRONT))]
    doc = build.build("Two spheres", solids, [Material("m", LAMBERT.id)], KEY_VIEWS)
    doc.lights = [Light("key", tuple(light), cast_shadows=cast, shadow_softness=softness, shadow_strength=strength)]
    doc.light_space = light_space
    return doc


def pixel_grid(camera: Camera) -> tuple[np.ndarray, np.ndarray]:
    """View-plane x, y of every pixel centre, rows top first (as images come back)."""
    xs = (np.arange(camera.width) + 0.5 - camera.width * 0.5) / camera.scale + camera.center[0]
    ys = (camera.height * 0.5 - (np.arange(camera.height) + 0.5)) / camera.scale + camera.center[1]
    return np.meshgrid(xs, ys)


def analytic(pitch: float, yaw: float, camera: Camera, light: np.ndarray = LIGHT) -> dict[str, np.ndarray]:
    """Where the back sphere is seen, its n.l, and where the front sphere shadows it (``light``:
    the view-space direction toward the light)."""
    rotation = view_rotation(pitch, yaw)
    cb, rb = rotation @ np.array(BACK[0]), BACK[1]
    cf, rf = rotation @ np.array(FRONT[0]), FRONT[1]
    x, y = pixel_grid(camera)
    db2 = (x - cb[0]) ** 2 + (y - cb[1]) ** 2
    df2 = (x - cf[0]) ** 2 + (y - cf[1]) ** 2
    seen = (db2 < rb * rb) & (df2 > rf * rf)
    z = cb[2] + np.sqrt(np.maximum(rb * rb - db2, 0.0))
    points = np.stack([x, y, z], axis=-1)
    normal = (points - cb) / rb
    lit = normal @ light
    # The ray p + t L meets the front sphere for some t > 0.
    m = points - cf
    b = m @ light
    c = np.sum(m * m, axis=-1) - rf * rf
    hit = (b * b - c > 0.0) & ((-b + np.sqrt(np.maximum(b * b - c, 0.0))) > 0.0)
    return {"seen": seen, "lit": lit, "shadow": seen & hit}


def grey(image: np.ndarray) -> np.ndarray:
    return image[..., :3].astype(np.float64).mean(axis=-1) / 255.0


def dilate(mask: np.ndarray, steps: int) -> np.ndarray:
    out = mask.copy()
    for _ in range(steps):
        grown = out.copy()
        grown[1:] |= out[:-1]
        grown[:-1] |= out[1:]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        out = grown
    return out


@pytest.fixture(scope="module")
def renderer(gl_context):
    gl_context.make_current()
    renderer = Renderer([LAMBERT], samples=4)  # as `s25d render` draws by default (2x2 supersampling)
    yield renderer
    gl_context.make_current()
    renderer.release()


@pytest.mark.parametrize("key_view", KEY_VIEWS, ids=[k[0] for k in KEY_VIEWS])
def test_the_front_sphere_shadows_the_back_one_as_the_analytic_shadow(gl, renderer, artifacts, key_view):
    _, pitch, yaw = key_view
    truth = analytic(pitch, yaw, CAMERA)
    assert truth["shadow"].sum() > 500, "the set-up must put a real shadow on the back sphere"
    off = grey(render_image(two_spheres(False), pitch, yaw, 0, 0, camera=CAMERA, renderer=renderer))
    on_image = render_image(two_spheres(True), pitch, yaw, 0, 0, camera=CAMERA, renderer=renderer)
    on = grey(on_image)
    from PIL import Image

    Image.fromarray(on_image).save(artifacts / f"shadows-{key_view[0]}.png")
    # Only where the back sphere faces the light: beyond its terminator it is dark anyway.
    region = truth["seen"] & (truth["lit"] > 0.15) & ~dilate(~truth["seen"], 2)
    expected = truth["shadow"] & region
    drop = off - on
    rendered = (drop > 0.5 * (off - AMBIENT)) & region
    iou = (expected & rendered).sum() / max((expected | rendered).sum(), 1)
    print(f"two spheres, {key_view[0]}: IoU {iou:.3f} of the rendered and the analytic shadow")
    assert iou >= 0.7, f"{key_view[0]}: IoU {iou:.3f} of the rendered and the analytic shadow"
    # The rest of the back sphere keeps its light, a band of 5 pixels around the shadow's edge aside
    # (the shadow map is marched at a quarter of the target's resolution, filtered: its edge
    # spreads by about one of its texels, 2 image pixels here, plus the relief's own texel).
    rest = region & ~dilate(truth["shadow"], 5)
    kept = np.abs(drop[rest]) < 0.04
    assert kept.mean() >= 0.99, f"{key_view[0]}: {1 - kept.mean():.3%} of the lit back sphere lost light"
    # In the shadow's core the surface is at the ambient floor.
    core = region & ~dilate(~truth["shadow"], 3)
    assert np.median(on[core]) == pytest.approx(AMBIENT, abs=0.03)


@pytest.mark.parametrize("direction", [(0.0, 0.0, 1.0), (0.3, 0.2, 1.0), (-0.9, 0.4, 0.5)], ids=["head-on", "near", "oblique"])
def test_a_disc_casts_no_shadow_on_itself_where_it_faces_the_light(gl, renderer, direction):
    """A disc's relief is a hemisphere, convex: whatever faces the light sees it, head-on
    everywhere. Its picture with shadows is its picture without them."""
    build = load_builder()
    solid = build.Solid("disc", "disc", build.Ellipsoid((0.0, 0.0, 0.0), (3.0, 3.0, 3.0)), (1.0, 1.0, 1.0, 1.0), "m")
    doc = build.build("Disc", [solid], [Material("m", LAMBERT.id)], [("front", 0.0, 0.0)])
    light = np.array(direction) / np.linalg.norm(direction)
    images = []
    for cast in (False, True):
        doc.lights = [Light("key", tuple(light), cast_shadows=cast, shadow_softness=0.0)]
        images.append(grey(render_image(doc, 0.0, 0.0, 0, 0, camera=CAMERA, renderer=renderer)))
    off, on = images
    x, y = pixel_grid(CAMERA)
    r2 = (x * x + y * y) / 9.0
    inside = r2 < 0.97 ** 2
    normal = np.stack([x / 3.0, y / 3.0, np.sqrt(np.maximum(1.0 - r2, 0.0))], axis=-1)
    facing = inside & (normal @ light > 0.1)
    assert facing.sum() > 20000
    assert np.abs(off - on)[facing].max() < 0.03


def shadow_drop(pitch: float, yaw: float, **options) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, np.ndarray]:
    """The analytic truth, the back sphere's region that faces the light, and the pictures
    without and with shadows (grey levels)."""
    renderer = Renderer([LAMBERT], samples=4)
    try:
        light = options.get("light", LIGHT)
        view_light = view_rotation(pitch, yaw) @ light if options.get("light_space") == "model" else light
        truth = analytic(pitch, yaw, CAMERA, view_light)
        off = grey(render_image(two_spheres(False, **options), pitch, yaw, 0, 0, camera=CAMERA, renderer=renderer))
        on = grey(render_image(two_spheres(True, **options), pitch, yaw, 0, 0, camera=CAMERA, renderer=renderer))
    finally:
        renderer.release()
    region = truth["seen"] & (truth["lit"] > 0.15) & ~dilate(~truth["seen"], 2)
    return truth, region, off, on


def test_strength_sets_how_much_light_a_shadow_takes(gl):
    truth, region, off, on = shadow_drop(0.0, 0.0, strength=0.5)
    core = region & ~dilate(~truth["shadow"], 3)
    taken = (off - on)[core] / (off - AMBIENT)[core]
    assert np.median(taken) == pytest.approx(0.5, abs=0.06), "half the light, at strength 0.5"


def test_softness_widens_the_shadows_edge(gl):
    def penumbra(softness: float) -> int:
        truth, region, off, on = shadow_drop(0.0, 0.0, softness=softness)
        taken = (off - on) / np.maximum(off - AMBIENT, 1e-3)
        return int((region & (taken > 0.15) & (taken < 0.85)).sum())

    hard, soft = penumbra(0.0), penumbra(1.0)
    assert soft > 1.5 * hard, (hard, soft)


@pytest.mark.parametrize("key_view", KEY_VIEWS[1:], ids=[k[0] for k in KEY_VIEWS[1:]])
def test_shadows_turn_with_the_model_as_its_lights_do(gl, key_view):
    """A light in model space turns with the model: the shadow is where the analytic shadow of
    the turned light falls."""
    _, pitch, yaw = key_view
    truth, region, off, on = shadow_drop(pitch, yaw, light=LIGHT, light_space="model")
    expected = truth["shadow"] & region
    assert expected.sum() > 300
    rendered = ((off - on) > 0.5 * (off - AMBIENT)) & region
    iou = (expected & rendered).sum() / max((expected | rendered).sum(), 1)
    assert iou >= 0.7, f"{key_view[0]}: IoU {iou:.3f}"


def u_shape() -> Document:
    """A U of two round arms (the shape-aware field makes each a tube) joined at the bottom."""
    from s25d.model.document import BezierPath, KeyView, Part, PartView

    corners = np.array([(-1.7, 2.5), (-1.7, -2.5), (1.7, -2.5), (1.7, 2.5), (0.5, 2.5), (0.5, -1.3), (-0.5, -1.3), (-0.5, 2.5)])
    points = []
    for a, b in zip(corners, np.roll(corners, -1, axis=0), strict=True):  # straight cubic segments
        points += [a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0]
    view = PartView([BezierPath(np.array(points))], depth=0.0, anchor=(0.0, 0.0))
    part = Part("u", "U", views={"front": view}, material="m", normal_field="shape-aware")
    return Document(name="U", key_views=[KeyView("front")], materials={"m": Material("m", LAMBERT.id)}, parts=[part])


def test_a_part_shadows_itself_where_the_light_grazes(gl, renderer):
    """Self-shadowing: lit from the left at a grazing angle, the U's left arm shadows the inner
    flank of its right arm (which faces the light); the left arm's outer flank keeps its light."""
    doc = u_shape()
    doc.light_space = "view"
    light = np.array([-1.0, 0.0, 0.15]) / np.linalg.norm([-1.0, 0.0, 0.15])
    images = []
    for cast in (False, True):
        doc.lights = [Light("key", tuple(light), cast_shadows=cast, shadow_softness=0.0)]
        images.append(grey(render_image(doc, 0.0, 0.0, 0, 0, camera=CAMERA, renderer=renderer)))
    off, on = images
    x, y = pixel_grid(CAMERA)
    band = (y > -1.0) & (y < 2.2)
    inner_flank = band & (x > 0.55) & (x < 0.85)
    outer_flank = band & (x > -1.6) & (x < -1.3)
    assert off[inner_flank].mean() > 0.6, "without shadows the inner flank faces the light"
    assert off[inner_flank].mean() - on[inner_flank].mean() > 0.15, "the left arm shadows it"
    assert np.abs(off - on)[outer_flank].max() < 0.03, "nothing stands between the outer flank and the light"
    assert (on - off).max() < 0.02, "a shadow never brightens"


BUILTIN_LIT = ["s25d.phong", "s25d.cartoon", "s25d.gooch", "s25d.envmap", "s25d.fur", "s25d.animated",
               "s25d.hatch_object", "s25d.hatch_screen", "s25d.matcap"]


@pytest.fixture(scope="module")
def builtin_renderer(gl_context):
    from s25d.plugin_host.manager import load_effects

    gl_context.make_current()
    renderer = Renderer(load_effects(disable="third-party"), samples=4)
    yield renderer
    gl_context.make_current()
    renderer.release()


def builtin_pair(renderer: Renderer, effect_id: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The two spheres in one built-in effect's default material, without and with shadows
    (grey levels), and the core of the analytic shadow on the back sphere."""
    off, on = (grey(render_image(two_spheres(cast), 0.0, 0.0, 0, 0, camera=CAMERA, effect=effect_id, renderer=renderer))
               for cast in (False, True))
    truth = analytic(0.0, 0.0, CAMERA)
    region = truth["seen"] & (truth["lit"] > 0.15) & ~dilate(~truth["seen"], 2)
    return off, on, region & ~dilate(~truth["shadow"], 3)


@pytest.mark.parametrize("effect_id", BUILTIN_LIT)
def test_every_builtin_effect_darkens_in_a_cast_shadow(gl, builtin_renderer, effect_id):
    """Every effect receives the shadow term through its surface inputs (or the host's default
    mix): where the front sphere shadows the back one, each built-in effect is darker (the
    environment map hardly: what it reflects is not the light's; fur's strands cover the sphere)."""
    off, on, core = builtin_pair(builtin_renderer, effect_id)
    assert core.sum() > 300
    assert off[core].mean() - on[core].mean() > 0.02, f"{effect_id}: {off[core].mean():.3f} -> {on[core].mean():.3f}"


def test_the_cartoon_effect_bands_the_shadow_flat(gl, builtin_renderer):
    _, on, core = builtin_pair(builtin_renderer, "s25d.cartoon")
    _, phong, _ = builtin_pair(builtin_renderer, "s25d.phong")
    assert on[core].std() < 0.02, "one flat tone in the shadow's core"
    assert on[core].std() < phong[core].std(), "flatter than Phong's shading there"


@pytest.mark.parametrize("effect_id", ["s25d.hatch_object", "s25d.hatch_screen"])
def test_hatching_densifies_in_a_cast_shadow(gl, builtin_renderer, effect_id):
    off, on, core = builtin_pair(builtin_renderer, effect_id)
    ink_off, ink_on = (float((image[core] < 0.5).mean()) for image in (off, on))
    assert ink_on > 2.0 * ink_off and ink_on > ink_off + 0.04, f"more ink in the shadow: {ink_off:.3f} -> {ink_on:.3f}"


def test_a_clipped_part_takes_the_shadow_that_falls_under_it(gl, renderer):
    """A patch clipped inside the back sphere, covering most of it: it adds no relief, and it
    is shadowed where the front sphere's shadow falls on the back sphere under it."""
    build = load_builder()
    doc = two_spheres(True)
    patched = build.build("Patched", [build.Solid("patch", "patch", build.Ellipsoid((0.0, 0.0, 0.2), (2.9, 2.9, 2.9)),
                                                  (1.0, 1.0, 1.0, 1.0), "m")], [Material("m", LAMBERT.id)], KEY_VIEWS)
    patch = patched.part("patch")
    patch.clip = Clip("back")
    doc.parts.append(patch)
    _, pitch, yaw = KEY_VIEWS[0]
    truth = analytic(pitch, yaw, CAMERA)
    off_doc = two_spheres(False)
    off_doc.parts.append(patch)
    off = grey(render_image(off_doc, pitch, yaw, 0, 0, camera=CAMERA, renderer=renderer))
    on = grey(render_image(doc, pitch, yaw, 0, 0, camera=CAMERA, renderer=renderer))
    region = truth["seen"] & (truth["lit"] > 0.15) & ~dilate(~truth["seen"], 4)  # the patch, inside the back sphere
    expected = truth["shadow"] & region
    rendered = ((off - on) > 0.5 * (off - AMBIENT)) & region
    iou = (expected & rendered).sum() / max((expected | rendered).sum(), 1)
    print(f"clipped patch: IoU {iou:.3f} of its shadow and the analytic one")
    assert expected.sum() > 300 and iou >= 0.7, f"IoU {iou:.3f} of the patch's shadow and the analytic one"
