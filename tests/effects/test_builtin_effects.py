"""Every built-in effect compiles and its proxy ball looks like what its name promises.

The ball is drawn by tests/effects/effect_harness.py (the effect's snippets in a host program
written to the GLSL contract): 160 px, one key light from the upper right, in front.
"""
from __future__ import annotations

import numpy as np
import pytest

from effect_harness import compile_effect, draw_effect
from s25d.effects import EffectSpec, Param
from s25d.plugin_host import hookimpl
from s25d.plugin_host.manager import load_effects

pytestmark = pytest.mark.gl


@pytest.fixture(scope="module")
def effects():
    return load_effects(disable="third-party")


def luminance(image: np.ndarray) -> np.ndarray:
    return image[..., :3].astype(float) @ np.array([0.299, 0.587, 0.114])


def inside(image: np.ndarray) -> np.ndarray:
    """Pixels well inside the ball (not its anti-aliased edge)."""
    size = image.shape[0]
    yy, xx = np.mgrid[0:size, 0:size]
    r = np.hypot(xx - size / 2 + 0.5, yy - size / 2 + 0.5) / (size / 2)
    return r < 0.9


def lit_and_dark(image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Masks of the upper-right (toward the light) and lower-left (away) regions of the ball."""
    size = image.shape[0]
    yy, xx = np.mgrid[0:size, 0:size]
    x, y = (xx - size / 2) / (size / 2), (size / 2 - yy) / (size / 2)
    return (inside(image) & (x > 0.15) & (y > 0.15) & (x < 0.6) & (y < 0.6)), \
        (inside(image) & (x < -0.45) & (y < -0.45))


def test_every_builtin_compiles(gl, effects):
    registry = load_effects(disable="third-party", glsl_check=compile_effect)
    assert registry.report == [] and len(registry) == 10


def test_glsl_that_fails_to_compile_disables_the_plugin_naming_file_and_line(gl):
    class Broken:
        @hookimpl
        def s25d_register_effects(self):
            return [EffectSpec(id="acme.broken", name="Broken", version="1.0.0", glsl_labels={"sphere": "broken.glsl"},
                               parameters=[Param("gain", "float", 1.0, min=0.0, max=1.0)],
                               sphere_glsl="// a comment\nvec4 effect_sphere(vec3 n, vec3 v) {\n"
                                           "    return vec4(n * p_gian, 1.0);\n}\n")]

    registry = load_effects(disable="third-party", glsl_check=compile_effect, plugins=[("acme", Broken())])
    assert registry.get("acme.broken") is None and registry.get("s25d.phong") is not None
    [line] = registry.report
    assert line.startswith("plugin 'acme': effect 'acme.broken' disabled: acme.broken: broken.glsl:3: ")
    assert ":3: " in line and "p_gian" in line, "the plugin, the line and the fault"


def test_solid_is_one_flat_colour(gl, effects):
    image = draw_effect(effects.get("s25d.solid"), {"color": (0.2, 0.4, 0.6, 1.0)})
    colours = image[inside(image)][:, :3]
    assert np.all(np.abs(colours.astype(int) - [51, 102, 153]) <= 1)


def test_phong_has_a_highlight_toward_the_light_and_dark_shadow(gl, effects):
    spec = effects.get("s25d.phong")
    image = draw_effect(spec)
    lum = luminance(image)
    lit, dark = lit_and_dark(image)
    peak = np.unravel_index(np.argmax(np.where(inside(image), lum, 0)), lum.shape)
    assert lum.max() > 240 and peak[1] > 80 and peak[0] < 80, "highlight up and to the right"
    assert lum[lit].mean() > 2.5 * lum[dark].mean()
    sharp = luminance(draw_effect(spec, {"shininess": 200.0}))
    assert (sharp > 230).sum() < 0.5 * (lum > 230).sum(), "a larger exponent gives a smaller highlight"


def test_rim_light_brightens_the_silhouette(gl, effects):
    for effect_id in ("s25d.phong", "s25d.cartoon", "s25d.matcap"):
        spec = effects.get(effect_id)
        plain, rim = luminance(draw_effect(spec)), luminance(draw_effect(spec, {"rim": True, "rim_width": 0.4}))
        size = plain.shape[0]
        yy, xx = np.mgrid[0:size, 0:size]
        ring = np.abs(np.hypot(xx - size / 2 + 0.5, yy - size / 2 + 0.5) / (size / 2) - 0.93) < 0.03
        assert rim[ring].mean() > plain[ring].mean() + 20, effect_id


def test_cartoon_is_a_few_flat_bands(gl, effects):
    spec = effects.get("s25d.cartoon")
    image = draw_effect(spec, {"bands": 3, "softness": 0.0, "highlight": False})
    colours, counts = np.unique(image[inside(image)][:, :3].reshape(-1, 3), axis=0, return_counts=True)
    top = np.sort(counts)[::-1]
    assert top[:3].sum() > 0.95 * counts.sum(), "three flat tones cover the ball"
    soft = draw_effect(spec, {"bands": 3, "softness": 1.0, "highlight": False})
    assert len(np.unique(soft[inside(soft)][:, :3].reshape(-1, 3), axis=0)) > 3 * len(colours)
    outlined = luminance(draw_effect(spec, {"outline": True, "highlight": False, "bands": 3, "softness": 0.0}))
    size = outlined.shape[0]
    yy, xx = np.mgrid[0:size, 0:size]
    ring = np.abs(size / 2 - np.hypot(xx - size / 2 + 0.5, yy - size / 2 + 0.5) - 1.25) < 0.75  # in the 2.5 px line
    assert outlined[ring].mean() < 40 < luminance(image)[ring].mean(), "a dark ink line along the silhouette"


def test_gooch_is_warm_toward_the_light_and_cool_away(gl, effects):
    image = draw_effect(effects.get("s25d.gooch"), {"highlight": False}).astype(float)
    lit, dark = lit_and_dark(image)
    assert (image[lit][:, 0] - image[lit][:, 2]).mean() > 60, "warm: red over blue"
    assert (image[dark][:, 2] - image[dark][:, 0]).mean() > 30, "cool: blue over red"


def test_envmap_reflects_sky_above_and_ground_below(gl, effects):
    spec = effects.get("s25d.envmap")
    image = draw_effect(spec, {"fresnel": False, "reflectivity": 1.0}).astype(float)
    size = image.shape[0]
    upper, lower = image[size // 4, size // 2], image[int(size * 0.8), size // 2]
    assert upper[2] > upper[0] + 40, "sky: blue"
    assert lower[0] >= lower[2] and lower[2] < 170, "ground: brown"
    turned = draw_effect(spec, {"fresnel": False, "reflectivity": 1.0}, yaw=90.0).astype(float)
    assert np.abs(turned - image).mean() > 5, "the reflection slides as the model turns"
    sphere_map = draw_effect(spec, {"mapping": "sphere map"}).astype(float)
    assert np.abs(sphere_map - image).mean() > 5


def test_fur_grows_strands_past_the_silhouette(gl, effects):
    spec = effects.get("s25d.fur")
    size = 160
    yy, xx = np.mgrid[0:size, 0:size]
    outside = np.hypot(xx - size / 2 + 0.5, yy - size / 2 + 0.5) / (size / 2) > 1.03

    def hair_outside(values):
        return int((draw_effect(spec, values, size)[..., 3][outside] > 0).sum())

    assert hair_outside({"length": 0.0}) == 0
    dense = hair_outside({"length": 10.0, "density": 16, "stiffness": 1.0})
    assert dense > 150, "strands stand out past the silhouette"
    assert hair_outside({"length": 10.0, "density": 2, "stiffness": 1.0}) < dense * 0.5, "density"
    assert hair_outside({"length": 4.0, "density": 16, "stiffness": 1.0}) < dense * 0.6, "length"


def test_fur_skin_is_fibrous(gl, effects):
    spec = effects.get("s25d.fur")
    image = draw_effect(spec, {"length": 6.0})
    smooth = draw_effect(effects.get("s25d.phong"), {"color": spec.param("skin_color").default, "specular": 0.0})
    detail = np.abs(np.diff(luminance(image), axis=1))[inside(image)[:, 1:]].mean()
    assert detail > 3 * np.abs(np.diff(luminance(smooth), axis=1))[inside(smooth)[:, 1:]].mean()


def test_animated_texture_moves_with_time(gl, effects):
    spec = effects.get("s25d.animated")
    for pattern in ("flowing noise", "stripes"):
        a = draw_effect(spec, {"pattern": pattern}, time=0.0).astype(float)
        b = draw_effect(spec, {"pattern": pattern}, time=1.0).astype(float)
        assert np.abs(a - b)[inside(a)].mean() > 10, pattern
        assert np.abs(a - draw_effect(spec, {"pattern": pattern}, time=0.0)).max() == 0, "deterministic"
    stripes = draw_effect(spec, {"pattern": "stripes", "shading": 0.0})
    colour_a = np.array(spec.param("color_a").default[:3]) * 255
    near_a = np.linalg.norm(stripes[inside(stripes)][:, :3] - colour_a, axis=-1) < 30
    assert 0.3 < near_a.mean() < 0.7, "stripes: half of each colour"


def ink_fraction(image: np.ndarray, mask: np.ndarray) -> float:
    return float((luminance(image)[mask] < 128).mean())


@pytest.mark.parametrize("effect_id", ["s25d.hatch_object", "s25d.hatch_screen"])
def test_hatching_inks_the_shadows_and_leaves_the_light(gl, effects, effect_id):
    image = draw_effect(effects.get(effect_id))
    lit, dark = lit_and_dark(image)
    lum = luminance(image)[inside(image)]
    assert ((lum < 80) | (lum > 200)).mean() > 0.75, "ink lines on paper, few greys"
    assert ink_fraction(image, dark) > ink_fraction(image, lit) + 0.25


def test_object_space_hatching_turns_with_the_model_screen_space_does_not(gl, effects):
    obj, screen = effects.get("s25d.hatch_object"), effects.get("s25d.hatch_screen")
    assert np.abs(draw_effect(obj).astype(float) - draw_effect(obj, yaw=25.0)).mean() > 10
    assert np.abs(draw_effect(screen).astype(float) - draw_effect(screen, yaw=25.0)).max() == 0


def test_matcap_shows_the_lit_sphere_image(gl, effects):
    spec = effects.get("s25d.matcap")
    import io

    from PIL import Image

    texture = np.asarray(Image.open(io.BytesIO(spec.default_texture("image"))).convert("RGB")).astype(float)
    image = draw_effect(spec).astype(float)
    size = image.shape[0]
    for fx, fy in ((0.5, 0.5), (0.3, 0.3), (0.7, 0.65)):
        drawn = image[int(size * fy), int(size * fx), :3]
        expected = texture[int(texture.shape[0] * fy), int(texture.shape[1] * fx)]
        assert np.abs(drawn - expected).max() < 25
    tinted = draw_effect(spec, {"tint": (1.0, 0.0, 0.0, 1.0)})
    assert tinted[..., 1].max() == 0 and tinted[..., 0].max() > 200


def test_envmap_has_no_seam_or_pole_dashes(gl, effects):
    """Reflections toward the viewer cross u = 0/1 on the ball's vertical centre line and
    the zenith sits near its top: the hardware's derivatives of the wrapping u draw a line
    and dashes there (the old lookup: 17.8 levels of luminance above the neighbours).
    Turned by 7 degrees, so the jump falls inside the rasteriser's 2x2 pixel quads."""
    image = draw_effect(effects.get("s25d.envmap"), {"fresnel": False, "reflectivity": 1.0}, size=200, yaw=7.0)
    lum = luminance(image)
    size = image.shape[0]
    yy, xx = np.mgrid[0:size, 0:size]
    central = np.hypot(xx - size / 2 + 0.5, yy - size / 2 + 0.5) < 0.8 * size / 2
    bump = np.abs(lum[:, 1:-1] - (lum[:, :-2] + lum[:, 2:]) / 2) * central[:, 1:-1]
    sky = bump[15:95]
    assert sky.max() < 9, "no column of the sky (seam, zenith) stands out from its neighbours"


def test_envmap_highlights_add_the_lights_reflection(gl, effects):
    spec = effects.get("s25d.envmap")
    dull = luminance(draw_effect(spec, {"reflectivity": 0.2, "fresnel": False}))
    glossy = luminance(draw_effect(spec, {"reflectivity": 0.2, "fresnel": False, "highlight": 1.0}))
    lit, dark = lit_and_dark(draw_effect(spec))
    assert glossy[lit].max() > dull[lit].max() + 60, "a bright highlight toward the light"
    assert np.abs(glossy[dark] - dull[dark]).max() < 3, "nothing away from it"
