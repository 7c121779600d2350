"""The effects through the real renderer on the bunny sample: each one changes the picture,
a missing effect falls back, and tuning a parameter re-renders one sphere and compiles nothing."""
from __future__ import annotations

import copy

import numpy as np
import pytest

from s25d.io.archive import load_document
from s25d.model.document import Material
from s25d.model.interpolate import interpolate_view
from s25d.render.renderer import Renderer, fit_camera, render_image, render_view_image

pytestmark = pytest.mark.gl
SIZE = (120, 150)


def coverage(image: np.ndarray) -> np.ndarray:
    return image[..., 3] > 250


def test_every_effect_changes_the_bunny(gl, bunny, effects):
    solid = render_image(bunny, 0, 20, *SIZE, effect="s25d.solid", effects=effects, samples=1).astype(float)
    for spec in effects.all():
        if spec.solid:
            continue
        image = render_image(bunny, 0, 20, *SIZE, time=1.0, effect=spec.id, effects=effects, samples=1).astype(float)
        both = coverage(image) & coverage(solid)
        assert both.sum() > 0.9 * coverage(solid).sum(), f"{spec.id}: same silhouette"
        assert np.abs(image - solid)[both].mean() > 20, f"{spec.id} looks like the solid fill"
        lum = image[..., :3] @ [0.299, 0.587, 0.114]
        assert lum[both].std() > 15, f"{spec.id}: shaded, not flat"


def with_material(doc, material: Material):
    doc = copy.deepcopy(doc)
    doc.materials[material.id] = material
    for part in doc.parts:
        part.material = material.id
        for view in part.views.values():
            view.material = None
    return doc


def test_solid_draws_the_fill_or_its_own_colour(gl, bunny, effects):
    doc = with_material(bunny, Material("ink", "s25d.solid", params={"color": [0.1, 0.2, 0.9, 1.0]}))
    image = render_image(doc, 0, 0, *SIZE, effects=effects, samples=1)
    colours = image[coverage(image)][:, :3].astype(int)
    assert np.all(np.abs(colours - [26, 51, 230]) <= 2)
    fills = render_image(with_material(bunny, Material("fill", "s25d.solid")), 0, 0, *SIZE, effects=effects, samples=1)
    plain = render_image(bunny, 0, 0, *SIZE, effect="s25d.solid", effects=effects, samples=1)
    assert np.array_equal(fills, plain), "a solid material without a colour draws each part's fill"


def test_an_effect_that_is_not_installed_draws_the_fallback_colour(gl, bunny, effects):
    gone = Material("gone", "acme.hologram", params={"flicker": 3}, fallback=(0.9, 0.1, 0.1, 1.0))
    doc = with_material(bunny, gone)
    image = render_image(doc, 0, 0, *SIZE, effects=effects, samples=1)
    assert np.all(np.abs(image[coverage(image)][:, :3].astype(int) - [230, 26, 26]) <= 2)
    assert doc.materials["gone"] == Material("gone", "acme.hologram", params={"flicker": 3}, fallback=(0.9, 0.1, 0.1, 1.0))


def test_dragging_a_parameter_rerenders_one_sphere_and_compiles_nothing(gl, bunny, effects):
    doc = copy.deepcopy(bunny)
    view = interpolate_view(doc, 0.0, 20.0)
    camera = fit_camera(view, *SIZE)
    renderer = Renderer(effects, samples=1)
    try:
        render_view_image(doc, view, camera, renderer=renderer)
        programs = len(renderer.programs._programs)
        for shininess in (10.0, 20.0, 40.0):
            doc.materials["pink"].params["shininess"] = shininess
            before = renderer.spheres.renders
            render_view_image(doc, view, camera, renderer=renderer)
            assert renderer.spheres.renders - before == 1, "only the dragged material's sphere"
        assert len(renderer.programs._programs) == programs, "no shader compiled while dragging"
        doc.materials["pink"] = Material("pink", "s25d.gooch", params={})
        before = renderer.spheres.renders
        render_view_image(doc, view, camera, renderer=renderer)
        assert renderer.spheres.renders - before == 1, "switching a material re-renders its sphere only"
    finally:
        renderer.release()


def test_a_material_of_a_missing_effect_survives_save_and_load(gl, bunny, effects, tmp_path):
    from s25d.io.archive import save_document

    gone = Material("gone", "acme.hologram", "Hologram", {"flicker": 3, "tint": [0.2, 0.9, 1.0]}, "2.1.0",
                    (0.9, 0.1, 0.1, 1.0), {"acme": {"seed": 7}})
    doc = with_material(bunny, gone)
    render_image(doc, 0, 0, *SIZE, effects=effects, samples=1)
    save_document(doc, tmp_path / "hologram.s25d")
    again = load_document(tmp_path / "hologram.s25d")
    assert again.materials["gone"] == gone


def test_s25d_render_warns_about_missing_effects_and_bad_values(gl, bunny, tmp_path, capsys):
    from s25d.cli.main import main
    from s25d.io.archive import save_document

    doc = with_material(bunny, Material("gone", "acme.hologram", fallback=(0.9, 0.1, 0.1, 1.0)))
    doc.materials["pink"] = Material("pink", "s25d.phong", params={"shininess": 1000, "color": "red"})
    doc.parts[0].material = "pink"
    save_document(doc, tmp_path / "odd.s25d")
    assert main(["render", str(tmp_path / "odd.s25d"), "-o", str(tmp_path / "odd.png"), "--size", "64x80"]) == 0
    err = capsys.readouterr().err.splitlines()
    assert "s25d: warning: odd.s25d: materials.gone: effect 'acme.hologram' is not installed: drawn with the " \
           "fallback colour, the material is kept as it is" in err
    assert "s25d: warning: odd.s25d: materials.pink: params.shininess: 1000 is out of range [1.0, 256.0]: " \
           "clamped to 256.0" in err
    assert any("materials.pink: params.color: 'red' is not a colour" in line and "refused" in line for line in err)


def test_a_user_supplied_lit_sphere_image_shades_the_matcap(gl, bunny, effects):
    import io

    from PIL import Image

    png = io.BytesIO()
    Image.new("RGB", (64, 64), (20, 200, 60)).save(png, format="PNG")
    doc = with_material(bunny, Material("green", "s25d.matcap", params={"image": "assets/green.png"}))
    doc.assets["assets/green.png"] = png.getvalue()
    image = render_image(doc, 0, 20, *SIZE, effects=effects, samples=1)
    colours = image[coverage(image)][:, :3].astype(int)
    assert np.abs(colours - [20, 200, 60]).max(axis=1).mean() < 4, "the proxy sphere is the user's image"
