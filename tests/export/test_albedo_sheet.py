"""The unlit albedo sheet: every built-in effect's base colour, unshaded, whatever the lights."""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
from PIL import Image

from s25d import resources
from s25d.cli.main import main
from s25d.errors import ShaderCompileError
from s25d.model.document import Document, Light, Material
from s25d.model.view import ShapeAt, ViewAt
from s25d.render.cpu.camera import Camera
from s25d.render.gl.shaded_pass import renderer_glsl_check
from s25d.render.renderer import Renderer, render_view_image

pytestmark = pytest.mark.gl

CAMERA = Camera((0.0, 0.0), 10.0, 96, 96)


def ring(radius: float = 4.0, n: int = 256) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([radius * np.cos(t), radius * np.sin(t)])


def disc_of(effect_id: str, light: tuple[float, float, float]) -> tuple[Document, ViewAt]:
    doc = Document(materials={"m": Material("m", effect_id, fallback=(1.0, 0.0, 1.0, 1.0))}, lights=[Light("key", light)])
    return doc, ViewAt(0.0, 0.0, [ShapeAt("disc", [ring()], [True], fill=(0.2, 0.9, 0.2, 1.0), material="m")])


def builtin_ids(effects) -> list[str]:
    return [spec.id for spec in effects.all() if spec.id.startswith("s25d.")]


def test_every_builtin_effect_declares_an_albedo(effects):
    ids = builtin_ids(effects)
    assert len(ids) == 10
    for effect_id in ids:
        assert effects.get(effect_id).albedo, effect_id


@pytest.mark.parametrize("effect_id", ["s25d.solid", "s25d.phong", "s25d.cartoon", "s25d.gooch", "s25d.envmap", "s25d.fur",
                                       "s25d.animated", "s25d.hatch_object", "s25d.hatch_screen", "s25d.matcap"])
def test_albedo_is_unlit_and_is_the_effects_base_colour(gl, effects, effect_id):
    renderer = Renderer(effects, samples=1)
    try:
        images, lit = [], []
        for light in ((-0.8, 0.3, 0.5), (0.8, -0.3, 0.5)):
            doc, view = disc_of(effect_id, light)
            images.append(render_view_image(doc, view, CAMERA, mode="albedo", renderer=renderer))
            lit.append(render_view_image(doc, view, CAMERA, mode="color", renderer=renderer))
        assert not renderer.effect_errors, renderer.effect_errors
    finally:
        renderer.release()
    inside = images[0][..., 3] == 255
    assert inside.sum() > 0.9 * np.pi * 40**2
    assert np.array_equal(images[0], images[1])  # the lights do not reach the albedo
    assert not (images[0][inside][:, :3] == (255, 0, 255)).all(axis=-1).any()  # never the fallback
    spec = effects.get(effect_id)
    if spec.albedo.isidentifier():  # a parameter: exactly its colour
        expected = np.rint(np.asarray(spec.param(spec.albedo).default[:3]) * 255)
        if spec.solid:  # the solid fast path: the shape's fill, unless the material sets a colour
            expected = np.array([51, 230, 51])
        assert np.abs(images[0][inside][:, :3].astype(int) - expected).max() <= 1, effect_id
    if effect_id not in ("s25d.solid", "s25d.matcap", "s25d.hatch_screen", "s25d.hatch_object"):
        assert not np.array_equal(lit[0], lit[1])  # while the lit colour follows the lights


def test_animated_albedo_moves_with_time(gl, effects):
    doc, view = disc_of("s25d.animated", (0.0, 0.0, 1.0))
    renderer = Renderer(effects, samples=1)
    try:
        a = render_view_image(doc, view, CAMERA, time=0.0, mode="albedo", renderer=renderer)
        b = render_view_image(doc, view, CAMERA, time=1.0, mode="albedo", renderer=renderer)
    finally:
        renderer.release()
    assert np.abs(a.astype(int) - b.astype(int)).max() > 40


def test_an_effect_without_albedo_is_its_fallback_colour_and_a_broken_one_is_caught(gl, effects):
    phong = effects.get("s25d.phong")
    plain = replace(phong, id="test.plain", albedo="")
    broken = replace(phong, id="test.broken", albedo="vec4 effect_albedo(S25DSurface s) { return p_nothing; }")
    table = [plain, broken]
    renderer = Renderer(table, samples=1)
    try:
        for spec in table:
            doc, view = disc_of(spec.id, (0.0, 0.0, 1.0))
            image = render_view_image(doc, view, CAMERA, mode="albedo", renderer=renderer)
            inside = image[..., 3] == 255
            assert (image[inside][:, :3] == (255, 0, 255)).all()
    finally:
        renderer.release()
    assert "test.broken albedo" in renderer.effect_errors and "p_nothing" in renderer.effect_errors["test.broken albedo"]
    with pytest.raises(ShaderCompileError, match="test.broken: albedo.glsl:1"):
        renderer_glsl_check(broken)


def test_bake_writes_the_albedo_sheet_in_the_shared_layout(gl, tmp_path):
    bunny = str(resources.sample("bunny.s25d"))
    assert main(["bake", bunny, "--yaws", "2", "--size", "64", "--maps", "albedo,color", "-o", str(tmp_path), "-q"]) == 0
    manifest = json.loads((tmp_path / "bunny.json").read_text())
    assert set(manifest["sheets"]) == {"albedo", "color"}
    albedo = np.asarray(Image.open(tmp_path / manifest["sheets"]["albedo"]))
    color = np.asarray(Image.open(tmp_path / manifest["sheets"]["color"]))
    assert albedo.shape == color.shape
    for frame in manifest["frames"]:
        box = np.s_[frame["y"] : frame["y"] + frame["h"], frame["x"] : frame["x"] + frame["w"]]
        a, c = albedo[box], color[box]
        assert (a[..., 3] == 255).sum() > 300
        body = (a[..., 3] == 255) & (c[..., 3] == 255)
        assert not np.array_equal(a[body], c[body])  # unlit is not the shaded colour
