"""Property tests: random documents survive save and load unchanged (twice), and every
document.json the program writes matches formats/s25d.schema.json."""
from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from s25d.io.archive import load_document, read_archive, save_document, write_archive
from s25d.io.document_json import document_from_json, document_to_json
from s25d.model.document import (
    BezierPath,
    Clip,
    Document,
    KeyView,
    Light,
    Material,
    Part,
    PartView,
    ShadingConstraint,
    Stroke,
)

ROOT = Path(__file__).resolve().parents[2]
VALIDATOR = jsonschema.Draft202012Validator(json.loads((ROOT / "formats" / "s25d.schema.json").read_text(encoding="utf-8")))

ids = st.text(alphabet="abcdefghijklmnopqrstuvwxyz0123456789-_.é ", min_size=1, max_size=12)
names = st.text(max_size=20)
unit = st.floats(0.0, 1.0)
coordinate = st.floats(-1e4, 1e4, allow_nan=False, allow_infinity=False)
rgba = st.tuples(unit, unit, unit, unit)
json_leaf = st.none() | st.booleans() | st.integers(-10**12, 10**12) | st.floats(allow_nan=False, allow_infinity=False) | st.text(max_size=8)
json_value = st.recursive(json_leaf, lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner, max_size=3),
                          max_leaves=8)
extras = st.dictionaries(st.sampled_from(["extras", "extensions", "x_future", "acme"]), json_value, max_size=2)


@st.composite
def bezier_paths(draw, closed=None):
    is_closed = draw(st.booleans()) if closed is None else closed
    segments = draw(st.integers(1, 4))
    count = 3 * segments if is_closed else 3 * segments + 1
    points = draw(st.lists(st.tuples(coordinate, coordinate), min_size=count, max_size=count))
    return BezierPath(np.array(points, dtype=np.float64), is_closed, draw(extras))


@st.composite
def documents(draw) -> Document:
    view_ids = draw(st.lists(ids, min_size=1, max_size=4, unique=True))
    orientations = draw(st.lists(st.tuples(st.floats(-90, 90), st.floats(-180, 179.9)), min_size=len(view_ids),
                                 max_size=len(view_ids), unique=True))
    key_views = [KeyView(v, p, y, draw(names), draw(extras)) for v, (p, y) in zip(view_ids, orientations)]
    material_ids = draw(st.lists(ids, max_size=3, unique=True))
    materials = {
        m: Material(m, draw(st.sampled_from(["s25d.phong", "s25d.fur", "acme.unknown"])), draw(names),
                    draw(st.dictionaries(st.text(min_size=1, max_size=6), json_value, max_size=3)),
                    draw(st.sampled_from(["", "1.0.0"])), draw(rgba), draw(extras))
        for m in material_ids
    }
    material_ref = st.none() | st.sampled_from(material_ids) if material_ids else st.none()
    parts = []
    for part_id in draw(st.lists(ids, max_size=4, unique=True)):
        views = {}
        for view_id in draw(st.lists(st.sampled_from(view_ids), max_size=len(view_ids), unique=True)):
            constraints = [ShadingConstraint(c, draw(bezier_paths(closed=False)), draw(st.sampled_from(["crease", "ridge"])),
                                             draw(st.booleans()), draw(extras))
                           for c in draw(st.lists(ids, max_size=2, unique=True))]
            views[view_id] = PartView(
                draw(st.lists(bezier_paths(), min_size=1, max_size=2)), draw(st.booleans()), draw(rgba), draw(material_ref),
                draw(st.none() | coordinate), draw(st.none() | st.tuples(coordinate, coordinate)), constraints, draw(extras))
        stroke = draw(st.none() | st.builds(Stroke, st.floats(0, 100), rgba, st.sampled_from(["butt", "round", "square"]),
                                            st.sampled_from(["miter", "round", "bevel"]), extras))
        earlier = [part.id for part in parts]  # clips to earlier parts only: chains that end
        clip = draw(st.none() | st.builds(Clip, st.sampled_from(earlier), st.sampled_from(["inside", "outside"]), extras)) \
            if earlier else None
        parts.append(Part(part_id, draw(names), views, draw(st.sampled_from(["fill", "stroke"])),
                          draw(st.sampled_from(["nonzero", "evenodd"])), stroke, draw(material_ref), draw(st.booleans()),
                          draw(st.booleans()), draw(extras), clip, normal_field=draw(st.sampled_from(["paper", "shape-aware"]))))
    lights = [Light(light_id, draw(st.tuples(coordinate, coordinate, coordinate).filter(any)), draw(st.tuples(unit, unit, unit)),
                    draw(st.floats(0, 10)), draw(extras), cast_shadows=draw(st.booleans()),
                    shadow_softness=draw(unit), shadow_strength=draw(unit))
              for light_id in draw(st.lists(ids, max_size=3, unique=True))]
    assets = {f"assets/{i}.png": png for i, png in enumerate(draw(st.lists(st.sampled_from(PNGS), max_size=2)))}
    unknown = draw(st.dictionaries(st.sampled_from(["notes.txt", "extensions/acme/data.bin", "assets/raw.bin"]),
                                   st.binary(max_size=64), max_size=2))
    return Document(key_views, parts, materials, lights, draw(st.sampled_from(["view", "model"])), draw(names), draw(rgba),
                    assets, unknown, draw(extras))


def _png(width: int, height: int) -> bytes:
    import io

    from PIL import Image

    buffer = io.BytesIO()
    Image.new("RGBA", (width, height), (10, 20, 30, 255)).save(buffer, "PNG")
    return buffer.getvalue()


PNGS = [_png(2, 2), _png(5, 3)]
FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@FAST
@given(documents())
def test_random_documents_round_trip_through_archives_twice(doc):
    first = read_archive(write_archive(doc), "first")
    assert first == doc
    second_bytes = write_archive(first)
    assert read_archive(second_bytes, "second") == doc
    assert write_archive(read_archive(second_bytes)) == second_bytes


@FAST
@given(documents())
def test_written_json_matches_the_schema_and_reads_back(doc):
    data = document_to_json(doc)
    VALIDATOR.validate(data)
    again = document_from_json(json.loads(json.dumps(data)), "again")
    again.assets, again.unknown_assets = doc.assets, doc.unknown_assets  # archive entries, not JSON
    assert again == doc


@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(documents())
def test_random_documents_round_trip_through_files(tmp_path, doc):
    path = tmp_path / "random.s25d"
    save_document(doc, path)
    assert load_document(path) == doc
    save_document(load_document(path), path)
    assert load_document(path) == doc
