"""Property tests: any document interpolates at any orientation to finite, well-formed shapes."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from model_builders import ellipse_path, square_path
from s25d.model.document import BezierPath, Document, KeyView, Part, PartView
from s25d.model.interpolate import Interpolator

orientation = st.tuples(st.sampled_from([-90.0, -45.0, 0.0, 30.0, 90.0]), st.sampled_from([-180.0, -90.0, 0.0, 45.0, 90.0, 135.0]))


@st.composite
def documents(draw) -> Document:
    views = draw(st.lists(orientation, min_size=1, max_size=5, unique=True))
    doc = Document(key_views=[KeyView(f"v{k}", p, y) for k, (p, y) in enumerate(views)])
    for n in range(draw(st.integers(1, 4))):
        part = Part(f"p{n}", kind=draw(st.sampled_from(["fill", "stroke"])))
        holders = draw(st.lists(st.sampled_from([kv.id for kv in doc.key_views]), min_size=1, unique=True))
        for view_id in holders:
            shape = draw(st.sampled_from(["ellipse", "square", "open", "holed"]))
            cx, cy = draw(st.floats(-10, 10)), draw(st.floats(-10, 10))
            size = draw(st.floats(0.5, 5))
            if shape == "ellipse":
                paths = [ellipse_path(cx, cy, size, size * draw(st.floats(0.3, 1)), ccw=draw(st.booleans()))]
            elif shape == "square":
                paths = [square_path(cx, cy, size, draw(st.floats(0, 90)))]
            elif shape == "open":
                paths = [BezierPath.from_polyline([[cx, cy], [cx + size, cy + 1], [cx + 2 * size, cy]], closed=False)]
            else:
                paths = [ellipse_path(cx, cy, size, size), ellipse_path(cx, cy, size / 3, size / 3, ccw=False)]
            part.views[view_id] = PartView(paths, visible=draw(st.integers(0, 3)) > 0)
        doc.parts.append(part)
    return doc


@settings(max_examples=60, deadline=None)
@given(documents(), st.lists(st.tuples(st.floats(-90, 90), st.floats(-180, 180)), min_size=1, max_size=6))
def test_any_document_interpolates_to_finite_well_formed_shapes(doc, queries):
    interpolator = Interpolator(doc)
    for pitch, yaw in queries:
        view = interpolator.view_at(pitch, yaw)
        ids = [shape.part_id for shape in view.shapes]
        assert len(ids) == len(set(ids)) and set(ids) <= {p.id for p in doc.parts}
        depths = [shape.depth for shape in view.shapes]
        assert all(np.isfinite(depths))
        for shape in view.shapes:
            assert 0.0 < shape.opacity <= 1.0
            assert len(shape.paths) == len(shape.closed) >= 1
            for path in shape.paths:
                assert path.ndim == 2 and path.shape[1] == 2 and len(path) >= 2 and np.isfinite(path).all()


@settings(max_examples=30, deadline=None)
@given(documents(), st.floats(-89, 89), st.floats(-180, 180))
def test_small_turns_move_shapes_a_little(doc, pitch, yaw):
    interpolator = Interpolator(doc)
    a = {s.part_id: s for s in interpolator.view_at(pitch, yaw).shapes}
    b = {s.part_id: s for s in interpolator.view_at(pitch + 0.01, yaw + 0.01).shapes}
    extent = 1.0 + max(np.abs(path).max() for s in a.values() for path in s.paths) if a else 1.0
    for part_id in set(a) & set(b):
        for pa, pb in zip(a[part_id].paths, b[part_id].paths):
            assert np.abs(pa - pb).max() < 0.05 * extent
