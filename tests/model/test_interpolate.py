"""interpolate_view: key views reproduced, poles, seam, single view, appear threshold, depth order."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model_builders import bunny_like, ellipse_path, ellipsoid_doc, ellipsoid_part, six_views, square_path, three_views
from s25d.commands.operations import History, SetValue
from s25d.model.anchors import view_rotation
from s25d.model.document import BezierPath, Document, KeyView, Part, PartView, ShadingConstraint
from s25d.model.interpolate import APPEAR_THRESHOLD, FADE, Interpolator, interpolate_view, invalidate


def _on_ellipse(points: np.ndarray, center, radii, pitch: float, yaw: float) -> np.ndarray:
    """(u - c)^T S^-1 (u - c) for each point: 1 on the true projected outline."""
    rotation = view_rotation(pitch, yaw)
    c = (rotation @ np.asarray(center, dtype=float))[:2]
    shape = (rotation @ np.diag(np.square(radii)) @ rotation.T)[:2, :2]
    rel = points - c
    return np.einsum("mi,ij,mj->m", rel, np.linalg.inv(shape), rel)


def _shape(view, part_id):
    return next(s for s in view.shapes if s.part_id == part_id)


ellipsoids = st.tuples(
    st.tuples(*[st.floats(-8, 8)] * 3),
    st.tuples(*[st.floats(1, 4)] * 3),
    st.integers(0, 3), st.booleans(),
)


@settings(max_examples=40, deadline=None)
@given(ellipsoids)
def test_interpolation_at_a_key_view_reproduces_it(spec):
    center, radii, start, ccw = spec
    views = six_views()
    part = ellipsoid_part("e", center, radii, views)
    for view in views[::2]:  # drawn from another start point and winding: alignment must cope
        path = part.views[view.id].paths[0]
        c = path.points.mean(axis=0)
        rx, ry = np.ptp(path.points[::3], axis=0) / 2
        part.views[view.id].paths = [ellipse_path(c[0], c[1], rx, ry, ccw=ccw, start=start)]
    doc = Document(key_views=views, parts=[part])
    for view in views:
        shape = _shape(interpolate_view(doc, view.pitch, view.yaw), "e")
        assert shape.opacity == 1.0
        np.testing.assert_allclose(_on_ellipse(shape.paths[0], center, radii, view.pitch, view.yaw), 1.0, atol=2e-3)


@settings(max_examples=30, deadline=None)
@given(st.floats(-85, 85))
def test_orbiting_through_the_yaw_seam_is_continuous(pitch):
    doc = bunny_like(5)
    a = interpolate_view(doc, pitch, 179.9999)
    b = interpolate_view(doc, pitch, -180.0)
    for sa, sb in zip(sorted(a.shapes, key=lambda s: s.part_id), sorted(b.shapes, key=lambda s: s.part_id)):
        np.testing.assert_allclose(sa.paths[0], sb.paths[0], atol=1e-3)


@pytest.mark.parametrize("pitch", [90.0, -90.0])
def test_pole_views_turn_with_yaw_and_match_the_truth_at_every_yaw(pitch):
    center, radii = (2.0, 3.0, -1.0), (4.0, 2.0, 1.5)  # the top view is a 4 x 1.5 ellipse: its turn shows
    doc = ellipsoid_doc(six_views(), [("e", center, radii)])
    for yaw in np.arange(-180.0, 180.0, 7.5):
        shape = _shape(interpolate_view(doc, pitch, yaw), "e")
        np.testing.assert_allclose(_on_ellipse(shape.paths[0], center, radii, pitch, yaw), 1.0, atol=5e-3)


def test_near_the_pole_the_picture_is_continuous_at_every_yaw():
    doc = ellipsoid_doc(six_views(), [("e", (1.0, 0.0, 2.0), (4.0, 2.0, 1.5))])
    for yaw in np.arange(-180.0, 180.0, 15.0):
        at_pole = _shape(interpolate_view(doc, 90.0, yaw), "e").paths[0]
        near = _shape(interpolate_view(doc, 89.9, yaw), "e").paths[0]
        assert np.abs(at_pole - near).max() < 0.05, yaw


def test_single_key_view_rotates_rigidly_with_its_anchors():
    doc = Document(key_views=[KeyView("front")], parts=[
        Part("a", views={"front": PartView([ellipse_path(-5, 1, 2, 1)])}),
        Part("b", views={"front": PartView([square_path(4, -2, 1.5, 20)])}),
    ])
    drawn = {p.id: interpolate_view(doc, 0, 0).shapes[k].paths[0] for k, p in enumerate(doc.parts)}
    for pitch, yaw in [(0, 60), (40, -120), (90, 33), (-70, 180)]:
        view = interpolate_view(doc, pitch, yaw)
        for part_id, anchor in (("a", (-5, 1, 0)), ("b", (4, -2, 0))):
            shape = _shape(view, part_id)
            placed = (view_rotation(pitch, yaw) @ np.array(anchor, dtype=float))[:2]
            original_anchor = np.array(anchor[:2], dtype=float)
            np.testing.assert_allclose(shape.paths[0] - placed, drawn[part_id] - original_anchor, atol=1e-7)


def test_single_view_drawing_keeps_its_drawing_order_at_every_orientation():
    doc = Document(key_views=[KeyView("front")], parts=[
        Part(f"p{k}", views={"front": PartView([ellipse_path(3 * k - 6, k % 2, 4, 3)])}) for k in range(5)])
    for pitch in (-60, 0, 30, 90):
        for yaw in range(-180, 180, 20):
            assert [s.part_id for s in interpolate_view(doc, pitch, yaw).shapes] == [f"p{k}" for k in range(5)]


def test_depth_hints_order_a_single_view_drawing():
    doc = Document(key_views=[KeyView("front")], parts=[
        Part("near", views={"front": PartView([ellipse_path(0, 0, 2, 2)], depth=5.0)}),
        Part("far", views={"front": PartView([ellipse_path(1, 0, 2, 2)], depth=-5.0)}),
    ])
    assert [s.part_id for s in interpolate_view(doc, 0, 40).shapes] == ["far", "near"]


def test_depth_order_swaps_once_each_way_in_a_full_orbit():
    views = six_views()
    doc = ellipsoid_doc(views, [("a", (-5.0, 0.0, 0.0), (2, 2, 2)), ("b", (5.0, 0.0, 0.0), (2, 2, 2))])
    orders = [tuple(s.part_id for s in interpolate_view(doc, 20.0, yaw).shapes) for yaw in np.arange(-180, 180, 0.5)]
    changes = sum(1 for x, y in zip(orders, orders[1:] + orders[:1]) if x != y)
    assert changes == 2


def test_equal_depths_tie_in_drawing_order_without_flicker():
    views = six_views()
    parts = [("first", (0.0, 0.0, 0.0), (3, 3, 3)), ("second", (0.0, 0.0, 0.0), (2, 2, 2))]
    doc = ellipsoid_doc(views, parts)  # same anchor: equal depth everywhere
    for yaw in np.arange(-180, 180, 3.7):
        for pitch in (-90, -33.3, 0, 47, 90):
            assert [s.part_id for s in interpolate_view(doc, pitch, yaw).shapes] == ["first", "second"]


def test_part_missing_from_views_fades_at_the_threshold():
    views = three_views()
    doc = ellipsoid_doc(views, [("body", (0, 0, 0), (3, 3, 3)), ("ear", (1, 4, 0), (1, 1, 1))])
    del doc.parts[1].views["side"]
    del doc.parts[1].views["top"]
    interpolator = Interpolator(doc)
    for yaw in np.linspace(0, 90, 91):
        presence = interpolator.weights(0, yaw)[0]
        ids = [s.part_id for s in interpolator.view_at(0, yaw).shapes]
        expected = np.clip((presence - (APPEAR_THRESHOLD - FADE)) / (2 * FADE), 0, 1)
        if expected > 0:
            assert _shape(interpolator.view_at(0, yaw), "ear").opacity == pytest.approx(expected)
        else:
            assert "ear" not in ids
    ear = _shape(interpolator.view_at(0, 10), "ear")
    assert ear.opacity == 1.0 and ear.paths[0].shape[0] >= 64  # its shape comes from the front alone


def test_invisible_part_view_counts_against_presence():
    doc = ellipsoid_doc(three_views(), [("a", (0, 0, 0), (2, 2, 2))])
    doc.parts[0].views["side"].visible = False
    assert [s.part_id for s in interpolate_view(doc, 0, 0).shapes] == ["a"]
    assert interpolate_view(doc, 0, 90).shapes == []


def test_edits_through_commands_are_seen_and_undone():
    doc = ellipsoid_doc(three_views(), [("a", (0, 0, 0), (2, 2, 2))])
    before = interpolate_view(doc, 10, 20).shapes[0].paths[0].copy()
    history = History(doc)
    history.push(SetValue(("parts", "a", "views", "front", "paths"), [ellipse_path(0, 0, 6, 2)]))
    after = interpolate_view(doc, 10, 20).shapes[0].paths[0]
    assert np.abs(after - before).max() > 0.5
    history.undo()
    np.testing.assert_allclose(interpolate_view(doc, 10, 20).shapes[0].paths[0], before)


def test_a_command_applied_without_a_history_is_seen_too():
    doc = ellipsoid_doc(three_views(), [("a", (0, 0, 0), (2, 2, 2))])
    before = interpolate_view(doc, 10, 20).shapes[0].paths[0].copy()
    command = SetValue(("parts", "a", "views", "front", "paths"), [ellipse_path(0, 0, 6, 2)])
    command.apply(doc)
    assert np.abs(interpolate_view(doc, 10, 20).shapes[0].paths[0] - before).max() > 0.5
    command.revert(doc)
    np.testing.assert_allclose(interpolate_view(doc, 10, 20).shapes[0].paths[0], before)


def test_steady_frames_skip_the_full_fingerprint(monkeypatch):
    import s25d.model.interpolate as interpolate_module

    doc = ellipsoid_doc(three_views(), [("a", (0, 0, 0), (2, 2, 2)), ("b", (1, 1, 0), (1, 1, 1))])
    interpolator = Interpolator(doc)
    interpolator.view_at(0, 0)
    taken = []
    real = interpolate_module.document_signature
    monkeypatch.setattr(interpolate_module, "document_signature", lambda d: taken.append(1) or real(d))
    for yaw in range(0, 90, 10):
        interpolator.view_at(5, yaw)
    assert taken == []  # nothing was edited: only the shallow check ran
    SetValue(("parts", "a", "views", "front", "fill"), (1.0, 0.0, 0.0, 1.0)).apply(doc)
    assert _shape(interpolator.view_at(0, 0), "a").fill == pytest.approx((1.0, 0.0, 0.0, 1.0))
    assert taken == [1]  # the edit was noticed by one full check
    del doc.parts[1]  # a part removed by hand, no command: the shallow check sees it
    assert [s.part_id for s in interpolator.view_at(0, 0).shapes] == ["a"]


def test_pole_views_dense_sampling_is_fine_enough(monkeypatch):
    import s25d.model.correspondence as correspondence

    doc = bunny_like(6)
    angles = [(pitch, yaw) for pitch in (40, 70, 85, 90) for yaw in range(-180, 180, 15)]
    used = [np.vstack([s.paths[0] for s in Interpolator(doc).view_at(p, y).shapes]) for p, y in angles]
    monkeypatch.setattr(correspondence, "POLE_OVERSAMPLING", 16)
    fine = [np.vstack([s.paths[0] for s in Interpolator(doc).view_at(p, y).shapes]) for p, y in angles]
    extent = np.ptp(np.vstack(fine), axis=0).max()
    assert max(np.abs(a - b).max() for a, b in zip(used, fine)) < 5e-5 * extent  # once over: 8e-5


def test_invalidate_after_editing_arrays_in_place():
    doc = ellipsoid_doc(three_views(), [("a", (0, 0, 0), (2, 2, 2))])
    before = interpolate_view(doc, 0, 0).shapes[0].bounds()
    doc.parts[0].views["front"].paths[0].points *= 2.0
    invalidate(doc)
    after = interpolate_view(doc, 0, 0).shapes[0].bounds()
    assert after[2] - after[0] == pytest.approx(2 * (before[2] - before[0]), rel=1e-6)


def test_front_side_top_model_behaves_sensibly_all_around():
    doc = bunny_like(6)
    extent = max(np.abs(pv.paths[0].points).max() for p in doc.parts for pv in p.views.values())
    previous = None
    for pitch in (-90, -45, 0, 45, 90):
        for yaw in range(-180, 181, 10):
            view = interpolate_view(doc, pitch, yaw)
            assert len(view.shapes) == 6
            points = np.vstack([s.paths[0] for s in sorted(view.shapes, key=lambda s: s.part_id)])
            assert np.isfinite(points).all() and np.abs(points).max() < 2 * extent
            if previous is not None and yaw != -180:
                assert np.abs(points - previous).max() < 0.25 * extent  # no jumps between 10-degree steps
            previous = points
    below = {s.part_id: s.paths[0] for s in interpolate_view(doc, -60, 30).shapes}
    level = {s.part_id: s.paths[0] for s in interpolate_view(doc, 0, 30).shapes}
    for part_id, points in below.items():  # outside the drawn range the shapes are the nearest drawn ones
        np.testing.assert_allclose(points - points.mean(0), level[part_id] - level[part_id].mean(0), atol=1e-9)


def test_holes_constraints_and_open_strokes_survive_interpolation():
    views = three_views()
    doc = Document(key_views=views)
    ring = Part("ring", fill_rule="evenodd")
    stroke = Part("whisker", kind="stroke")
    for view, r in zip(views, (4.0, 3.0, 5.0)):
        crease = ShadingConstraint("crease", BezierPath.from_polyline([[-r / 2, 0], [0, r / 3], [r / 2, 0]], closed=False))
        ring.views[view.id] = PartView([ellipse_path(0, 0, r, r), ellipse_path(0, 0, r / 2, r / 2, ccw=False)],
                                       constraints=[crease])
        stroke.views[view.id] = PartView([BezierPath.from_polyline([[r, 0], [r + 2, 1], [r + 4, 0]], closed=False)])
    doc.parts = [ring, stroke]
    view = interpolate_view(doc, 30, 40)
    ring_at = _shape(view, "ring")
    assert ring_at.closed == [True, True] and ring_at.fill_rule == "evenodd"
    radii = [np.hypot(*(path - path.mean(0)).T).mean() for path in ring_at.paths]
    assert radii[1] == pytest.approx(radii[0] / 2, rel=0.02)
    assert len(ring_at.constraints) == 1 and ring_at.constraints[0].kind == "crease"
    whisker = _shape(view, "whisker")
    assert whisker.closed == [False] and whisker.kind == "stroke"


def test_a_subpath_missing_from_one_view_shrinks_to_a_point_there():
    views = three_views()
    part = Part("donut", fill_rule="evenodd")
    for view in views:
        paths = [ellipse_path(0, 0, 4, 4)] + ([ellipse_path(0, 0, 2, 2)] if view.id != "side" else [])
        part.views[view.id] = PartView(paths)
    doc = Document(key_views=views, parts=[part])
    at_side = _shape(interpolate_view(doc, 0, 90), "donut")
    assert len(at_side.paths) == 2 and np.ptp(at_side.paths[1], axis=0).max() < 1e-6
    halfway = _shape(interpolate_view(doc, 0, 45), "donut")
    assert 0.5 < np.ptp(halfway.paths[1], axis=0).max() < 4.0


def test_hidden_parts_and_empty_documents():
    doc = ellipsoid_doc(three_views(), [("a", (0, 0, 0), (2, 2, 2)), ("b", (3, 0, 0), (1, 1, 1))])
    doc.parts[0].hidden = True
    assert [s.part_id for s in interpolate_view(doc, 0, 0).shapes] == ["b"]
    assert interpolate_view(Document(), 0, 0).shapes == []
    assert interpolate_view(Document(key_views=[KeyView("front")]), 10, 10).shapes == []


def test_an_edit_redoes_only_the_edited_part():
    from s25d.model.prepared import prepare

    doc = bunny_like(4)
    cache = {}
    prepare(doc, cache)
    before = {key[1][1]: data for key, (data, _) in cache.items()}
    old_path = doc.parts[2].views["front"].paths[0]
    doc.parts[2].views["front"].paths = [ellipse_path(0, 0, 1, 1)]
    model = prepare(doc, cache)
    after = {key[1][1]: data for key, (data, _) in cache.items()}
    assert [after[p.id] is before[p.id] for p in doc.parts] == [True, True, False, True]
    assert len(model.parts) == 4
    # every cached part holds the objects its key names by id, so none of those ids can be
    # taken by a new object that would then pass for the old one
    held = {id(obj) for _, objects in cache.values() for obj in objects}
    assert id(doc.parts[2].views["front"].paths[0].points) in held and id(old_path) not in held


def test_a_lone_top_view_spins_with_yaw():
    bar = BezierPath.from_polyline([[-4, -1], [4, -1], [4, 1], [-4, 1]])
    doc = Document(key_views=[KeyView("top", 90, 0)], parts=[Part("bar", views={"top": PartView([bar])})])
    for yaw in (0, 30, 90, -120):
        xs, ys = interpolate_view(doc, 90, yaw).shapes[0].paths[0].T
        axis = np.linalg.eigh(np.cov(xs, ys))[1][:, -1]  # the bar's long axis
        expected = (view_rotation(90, yaw) @ [1.0, 0.0, 0.0])[:2]  # where the model's x axis appears
        difference = np.degrees(np.arctan2(axis[1], axis[0]) - np.arctan2(expected[1], expected[0]))
        assert (difference + 90) % 180 - 90 == pytest.approx(0.0, abs=1.0)


def test_a_part_field_set_by_a_command_shows_at_the_next_call():
    """The interpolation tables what its preparation fixed, not the part's own fields: a stroke,
    a clip, a kind or a normal field set by a command (in place) shows at once."""
    from s25d.model.document import Clip, Stroke

    doc = ellipsoid_doc(three_views(), [("body", (0, 0, 0), (4, 3, 2)), ("eye", (0, 0, 3), (1, 1, 1))])
    history = History(doc)
    first, second = doc.parts[0].id, doc.parts[1].id
    before = _shape(interpolate_view(doc, 10.0, 20.0), second)
    assert before.clip is None and before.stroke is None and before.normal_field == "paper"
    history.push(SetValue(("parts", second, "clip"), Clip(first)))
    history.push(SetValue(("parts", second, "stroke"), Stroke(width=3.0)))
    history.push(SetValue(("parts", second, "normal_field"), "shape-aware"))
    after = _shape(interpolate_view(doc, 10.0, 20.0), second)
    assert after.clip == Clip(first) and after.stroke == Stroke(width=3.0) and after.normal_field == "shape-aware"
    np.testing.assert_array_equal(after.paths[0], before.paths[0])
