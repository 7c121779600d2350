"""Clipping between parts (``Part.clip``): an eye clipped to a head stays inside the head's
silhouette at every yaw from the front to the side view, and would not without the clip;
nested clips, the outside mode, shading, strokes, fur and normal maps respect it."""
from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from clip_faces import EYE, PUPIL, face
from s25d.model.document import Clip, Stroke
from s25d.model.interpolate import interpolate_view
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.frame import ShapePlan, build_frame
from s25d.render.renderer import Renderer, render_image

pytestmark = pytest.mark.gl

CAM = Camera((0.0, 0.0), 4.0, 300, 300)
YAWS = list(range(0, 91, 5))


@pytest.fixture(scope="module")
def renderer(gl_context, effects):
    gl_context.make_current()
    made = Renderer(effects, samples=1)
    yield made
    gl_context.make_current()
    made.release()


def render(doc, yaw: float, renderer: Renderer, mode: str = "color", pitch: float = 0.0) -> np.ndarray:
    from s25d.render.renderer import render_view_image

    return render_view_image(doc, interpolate_view(doc, pitch, yaw), CAM, mode=mode, renderer=renderer)


def beyond(silhouette: np.ndarray) -> np.ndarray:
    """Pixels farther than one pixel from a rendered silhouette (its alpha > 0)."""
    return ~ndimage.binary_dilation(silhouette[..., 3] > 0, iterations=1)


def coloured(image: np.ndarray, rgb: tuple) -> np.ndarray:
    """Pixels drawn (alpha > 0) in a colour nearer ``rgb`` than any other colour of the face."""
    wanted = np.asarray(rgb[:3]) * 255.0
    return (image[..., 3] > 0) & (np.abs(image[..., :3].astype(float) - wanted).max(axis=-1) < 60.0)


def test_a_clipped_eye_never_leaves_the_head(gl, renderer):
    clipped = face(clips={"eye": Clip("head")})
    head_only = face(("head",))
    for yaw in YAWS:
        image = render(clipped, yaw, renderer)
        outside = beyond(render(head_only, yaw, renderer))
        assert not (image[..., 3][outside] > 0).any(), f"eye pixels outside the head's silhouette at yaw {yaw}"


def test_unclipped_the_eye_sticks_out_so_the_test_can_fail(gl, renderer):
    unclipped = face()
    head_only = face(("head",))
    sticking = [yaw for yaw in YAWS if coloured(render(unclipped, yaw, renderer), EYE)[beyond(render(head_only, yaw, renderer))].any()]
    assert sticking and sticking[0] <= 45, sticking


def test_the_clip_keeps_what_is_inside(gl, renderer):
    """In the front view the eye is well inside the head: clipped or not, the same picture;
    at 45 degrees part of it is cut off and part is still seen."""
    clipped = face(clips={"eye": Clip("head")})
    front = render(clipped, 0, renderer)
    assert np.array_equal(front, render(face(), 0, renderer))
    turned_clipped, turned = coloured(render(clipped, 45, renderer), EYE).sum(), coloured(render(face(), 45, renderer), EYE).sum()
    assert 0.3 * turned < turned_clipped < turned


def test_the_clip_edge_is_anti_aliased(gl, renderer):
    """Where the eye is cut by the head's outline its edge blends like the head's own edge: with
    the head transparent, the eye's alpha there falls off as the head's would."""
    doc = face(clips={"eye": Clip("head")})
    for view in doc.part("head").views.values():
        view.fill = (*view.fill[:3], 0.0)
    image = render(doc, 50, renderer)
    head_only = render(face(("head",)), 50, renderer)
    edge = (head_only[..., 3] > 0) & (head_only[..., 3] < 255) & coloured(image, EYE)
    assert edge.sum() >= 5
    alpha = image[..., 3][edge].astype(int)
    assert (alpha < 255).all() and len(np.unique(alpha)) > 3
    assert np.abs(alpha - head_only[..., 3][edge].astype(int)).max() <= 3


def test_nested_clips_keep_the_pupil_inside_the_eye_inside_the_head(gl, renderer):
    clips = {"eye": Clip("head"), "pupil": Clip("eye")}
    doc = face(("head", "eye", "pupil"), clips)
    eye_in_head = face(("eye",), {})
    for yaw in (0, 30, 45, 60, 75):
        image = render(doc, yaw, renderer)
        head = render(face(("head",)), yaw, renderer)
        eye = render(eye_in_head, yaw, renderer)
        pupil = coloured(image, PUPIL)
        assert not pupil[beyond(head)].any() and not pupil[beyond(eye)].any(), yaw
    assert coloured(render(doc, 0, renderer), PUPIL).sum() > 50
    unclipped_pupil = face(("head", "eye", "pupil"), {"eye": Clip("head")})
    assert coloured(render(unclipped_pupil, 60, renderer), PUPIL)[beyond(render(eye_in_head, 60, renderer))].any()


def test_outside_mode_cuts_a_hole(gl, renderer):
    """An eye clipped outside the head shows only where the head is not."""
    doc = face(clips={"eye": Clip("head", "outside")})
    seen = 0
    for yaw in (0, 45, 75, 90):
        image = render(doc, yaw, renderer)
        head = render(face(("head",)), yaw, renderer)
        inside = ndimage.binary_erosion(head[..., 3] == 255, iterations=1)
        assert not coloured(image, EYE)[inside].any(), yaw
        seen += int(coloured(image, EYE).sum())
    assert coloured(render(doc, 0, renderer), EYE).sum() == 0
    assert seen > 50


def test_two_eyes_clipped_to_one_head(gl, renderer):
    """Both eyes are drawn and stay inside; where an eye is well inside the head its clip has no
    effect and it is drawn (and batched) as unclipped, with the very same picture."""
    both = face(("head", "eye", "eye-left"), {"eye": Clip("head"), "eye-left": Clip("head")})
    for yaw in (0, 60):
        image = render(both, yaw, renderer)
        assert not (image[..., 3][beyond(render(face(("head",)), yaw, renderer))] > 0).any()
    front = coloured(render(both, 0, renderer), EYE)
    assert front[:, :150].sum() > 100 and front[:, 150:].sum() > 100
    assert np.array_equal(render(both, 0, renderer), render(face(("head", "eye", "eye-left")), 0, renderer))
    plans = [ShapePlan(False, (1, 1, 1, 1))] * 3
    front_frame = build_frame(interpolate_view(both, 0, 0), CAM, plans)
    assert all(part.clip is None for part in front_frame.parts)
    turned = build_frame(interpolate_view(both, 0, 60), CAM, plans)
    assert {part.shape.part_id for part in turned.parts if part.clip is not None} == {"eye"}


@pytest.mark.parametrize("material", ["s25d.phong", "s25d.toon"])
def test_shaded_parts_respect_the_clip(gl, renderer, material):
    clipped = face(clips={"eye": Clip("head")}, material=material)
    head_only = face(("head",), material=material)
    for yaw in (30, 50, 70, 90):
        image = render(clipped, yaw, renderer)
        assert not (image[..., 3][beyond(render(head_only, yaw, renderer))] > 0).any(), yaw


@pytest.mark.parametrize("mode, material", [("normals", None), ("albedo", "s25d.phong")])
def test_the_normal_map_and_albedo_sheets_respect_the_clip(gl, renderer, mode, material):
    clipped = face(clips={"eye": Clip("head")}, material=material)
    for yaw in (45, 70):
        image = render(clipped, yaw, renderer, mode=mode)
        head = render(face(("head",), material=material), yaw, renderer, mode=mode)
        assert not (image[..., 3][beyond(head)] > 0).any(), yaw
    unclipped = render(face(material=material), 70, renderer, mode=mode)
    assert (unclipped[..., 3][beyond(render(face(("head",), material=material), 70, renderer, mode=mode))] > 0).any()


def test_fur_strands_are_cut_at_the_clip(gl, renderer):
    """Fur on the eye grows past the eye's outline but never past the head's."""
    doc = face(clips={"eye": Clip("head")})
    doc_fur = face(clips={"eye": Clip("head")}, material="s25d.fur")
    doc_fur.part("head").material = None
    doc.materials.update(doc_fur.materials)
    doc.part("eye").material = "s25d.fur"
    for yaw in (40, 60):
        image = render(doc, yaw, renderer)
        assert not (image[..., 3][beyond(render(face(("head",)), yaw, renderer))] > 0).any(), yaw
    unclipped = face()
    unclipped.materials.update(doc_fur.materials)
    unclipped.part("eye").material = "s25d.fur"
    assert (render(unclipped, 60, renderer)[..., 3][beyond(render(face(("head",)), 60, renderer))] > 0).any()


def test_a_clipped_stroke_stays_inside(gl, renderer):
    doc = face(clips={"eye": Clip("head")})
    doc.part("eye").stroke = Stroke(width=1.5, color=(0.0, 0.5, 0.0, 1.0))
    for yaw in (0, 60, 80):
        image = render(doc, yaw, renderer)
        assert not (image[..., 3][beyond(render(face(("head",)), yaw, renderer))] > 0).any(), yaw
    assert (coloured(render(doc, 0, renderer), (0.0, 0.5, 0.0))).sum() > 30


def test_a_hidden_clip_part_hides_what_is_inside_it(gl, renderer):
    doc = face(clips={"eye": Clip("head")})
    doc.part("head").hidden = True
    assert render(doc, 0, renderer)[..., 3].max() == 0
    doc.part("eye").clip = Clip("head", "outside")
    assert coloured(render(doc, 0, renderer), EYE).sum() > 100


def test_supersampled_clip_stays_inside(gl):
    image = render_image(face(clips={"eye": Clip("head")}), 0, 60, 300, 300, camera=CAM, samples=4, effects=[])
    head = render_image(face(("head",)), 0, 60, 300, 300, camera=CAM, samples=4, effects=[])
    assert not (image[..., 3][beyond(head)] > 0).any()
    assert coloured(image, EYE).sum() > 20


def test_a_clipped_shape_aware_part_keeps_its_field_and_its_clip(gl, renderer):
    """Clipping and the shape-aware normal field together: in the front view (nothing cut) the
    clipped face's normal map is the unclipped one's, and turned, the eye stays in the head."""
    from s25d.model.document import with_normal_field

    clipped = with_normal_field(face(clips={"eye": Clip("head")}), "shape-aware")
    unclipped = with_normal_field(face(), "shape-aware")
    front = render(clipped, 0, renderer, mode="normals")
    assert front[..., 3].any()
    assert np.array_equal(front, render(unclipped, 0, renderer, mode="normals"))
    assert not np.array_equal(front, render(face(clips={"eye": Clip("head")}), 0, renderer, mode="normals")), \
        "the shape-aware field should differ from the paper's somewhere"
    head_only = with_normal_field(face(("head",)), "shape-aware")
    for yaw in (30, 45, 60):
        outside = beyond(render(head_only, yaw, renderer))
        assert not (render(clipped, yaw, renderer)[..., 3][outside] > 0).any(), f"eye outside the head at yaw {yaw}"


@pytest.mark.parametrize("material, mode", [(None, "color"), ("s25d.phong", "color"), ("s25d.fur", "color"),
                                            ("s25d.phong", "normals"), ("s25d.phong", "albedo")])
def test_a_clip_region_built_by_the_clip_parts_cover_draws_the_same_picture(gl, renderer, monkeypatch, material, mode):
    """The eye drawn after the head with a nose between them: the head's cover leaves the clip
    region and the nose's passes keep it. The picture is the one the eye's own clip fans give,
    pixel for pixel, with strands and a stroke on the head too."""
    from clip_faces import ellipsoid_part
    from s25d.render.cpu import clip_plan

    doc = face(("head", "eye"), {"eye": Clip("head")}, material=material)
    nose = ellipsoid_part("nose", (9, 3, 18), (5, 4, 4), doc.key_views, (0.8, 0.3, 0.3, 1.0))
    nose.material = doc.part("head").material
    doc.parts.insert(1, nose)
    doc.part("head").stroke = Stroke(2.0, (0.2, 0.1, 0.0, 1.0))
    for yaw in (20, 40):
        view = interpolate_view(doc, 0.0, yaw)
        frame = build_frame(view, CAM, [ShapePlan(material is not None, (1, 1, 1, 1))] * 3)
        assert [part.shape.part_id for part in frame.parts] == ["head", "nose", "eye"], yaw
        assert frame.parts[2].clip is not None and frame.parts[2].clip.built_by == 0, yaw  # the case under test
        kept = render(doc, yaw, renderer, mode=mode)
        with monkeypatch.context() as patched:
            patched.setattr(clip_plan, "_clip_part_builds", lambda *args: None)
            built = render(doc, yaw, renderer, mode=mode)
        assert np.array_equal(kept, built), (yaw, int((kept != built).any(axis=-1).sum()))


@pytest.mark.parametrize("material", [None, "s25d.phong"])
def test_a_run_that_takes_the_region_of_the_run_before_draws_the_same_picture(gl, renderer, monkeypatch, material):
    """A cheek and the eye clipped to the head with the nose between them: the cheek's run
    leaves the region, the nose keeps it, the eye's run takes it; the same picture as when each
    run builds its own."""
    from clip_faces import ellipsoid_part
    from s25d.render.cpu import clip_plan

    doc = face(("head", "eye"), {"eye": Clip("head")}, material=material)
    cheek = ellipsoid_part("cheek", (16, -6, 20), (6, 4, 3), doc.key_views, (0.9, 0.5, 0.5, 1.0))
    nose = ellipsoid_part("nose", (9, 3, 23), (5, 4, 4), doc.key_views, (0.8, 0.3, 0.3, 1.0))
    for part in (cheek, nose):
        part.material = doc.part("head").material
    cheek.clip = Clip("head")
    doc.parts[1:1] = [cheek, nose]
    for yaw in (20, 30):
        view = interpolate_view(doc, 0.0, yaw)
        frame = build_frame(view, CAM, [ShapePlan(material is not None, (1, 1, 1, 1))] * 4)
        order = [part.shape.part_id for part in frame.parts]
        assert order == ["head", "cheek", "nose", "eye"], (yaw, order)
        runs = [part.clip for part in frame.parts if part.clip is not None]
        assert len(runs) == 2, yaw
        assert runs[0].holds and not runs[0].clears and not runs[1].builds, yaw  # the case under test
        kept = render(doc, yaw, renderer)
        with monkeypatch.context() as patched:
            patched.setattr(clip_plan, "_clip_part_builds", lambda *args: None)
            patched.setattr(clip_plan, "_takes_region", lambda *args: False)
            built = render(doc, yaw, renderer)
        assert np.array_equal(kept, built), (yaw, int((kept != built).any(axis=-1).sum()))


def drawn_parts(doc, yaw: float, renderer: Renderer) -> list[str]:
    """The part ids the colour frame at ``yaw`` draws, back to front."""
    from s25d.render.cpu.plan import shape_plans

    view = interpolate_view(doc, 0.0, yaw)
    plans = shape_plans(renderer.scene(doc, view), "color", renderer.effect_compiles)[0]
    return [part.shape.part_id for part in build_frame(view, CAM, plans).parts]


@pytest.mark.parametrize("material", [None, "s25d.phong", "s25d.fur"])
def test_a_part_behind_its_opaque_clip_part_is_left_out_and_nothing_changes(gl, renderer, monkeypatch, material):
    """The eye on the far side of the turned head, clipped inside it: the head covers all of it,
    so the frame leaves it out (clip_plan.hidden_behind_clip_parts). The picture is the one that
    drawing it gives, but on the head's anti-aliased outline, where the drawn eye's clip edge
    showed through faintly."""
    from s25d.render.cpu import frame as frame_module

    doc = face(clips={"eye": Clip("head")}, material=material)
    for yaw in (120, 150, 180, -150):
        assert drawn_parts(doc, yaw, renderer) == ["head"], yaw
        shown = render(doc, yaw, renderer)
        with monkeypatch.context() as patched:
            patched.setattr(frame_module, "hidden_behind_clip_parts", lambda *args: set())
            drawn = render(doc, yaw, renderer)
        outline = ndimage.binary_dilation((shown[..., 3] > 0) & (shown[..., 3] < 255), iterations=1)
        changed = np.abs(shown.astype(int) - drawn.astype(int)).max(axis=-1) > 1
        assert not changed[~outline].any(), (yaw, int(changed[~outline].sum()))
    assert drawn_parts(doc, 30, renderer) == ["head", "eye"]  # in front of the head: drawn


@pytest.mark.parametrize("material", [None, "s25d.phong"])
def test_a_translucent_clip_part_hides_nothing(gl, renderer, material):
    """Seen through a head of alpha 0.5, the eye behind it is drawn, and shows."""
    doc = face(clips={"eye": Clip("head")}, material=material)
    if material is None:
        for view in doc.part("head").views.values():
            view.fill = (*view.fill[:3], 0.5)
    else:
        doc.materials[material].params["color"] = (0.9, 0.8, 0.6, 0.5)
    assert drawn_parts(doc, 150, renderer) == ["eye", "head"]
    without_eye = face(("head",), material=material)
    without_eye.materials = doc.materials
    without_eye.part("head").views = doc.part("head").views
    assert (render(doc, 150, renderer) != render(without_eye, 150, renderer)).any()


@pytest.mark.parametrize("effect_id", ["s25d.phong", "s25d.cartoon", "s25d.gooch", "s25d.envmap", "s25d.matcap",
                                       "s25d.fur", "s25d.animated", "s25d.hatch_object", "s25d.hatch_screen"])
def test_builtin_effects_draw_the_alpha_they_declare(gl, renderer, effects, effect_id):
    """What the renderer relies on to leave hidden parts out (``EffectSpec.alpha``): each
    built-in effect draws a part opaque inside its outline, and one whose alpha is a colour
    parameter's draws that parameter's alpha."""
    spec = effects.get(effect_id)
    assert spec is not None and spec.alpha, effect_id
    doc = face(("head",), material=effect_id)
    inside = ndimage.binary_erosion(render(face(("head",)), 30, renderer)[..., 3] > 0, iterations=3)  # fur reaches out
    assert inside.sum() > 5000 and (render(doc, 30, renderer)[..., 3][inside] == 255).all(), effect_id
    if spec.alpha != "1":
        doc.materials[effect_id].params[spec.alpha] = (*spec.param(spec.alpha).default[:3], 0.5)
        alpha = render(doc, 30, renderer)[..., 3][inside].astype(int)
        assert np.abs(alpha - 128).max() <= 2, (effect_id, alpha.min(), alpha.max())
