"""The spec (docs/FORMAT.md) against the code: its example loads, a reader written from it
alone reads the samples as s25d does, and the projection convention holds in the samples.
Also strict JSON, the Document <-> JSON mapping and migrations."""
from __future__ import annotations

import copy
import json
import re
import zipfile
from pathlib import Path

import numpy as np
import pytest

from s25d.errors import S25DFormatError
from s25d.io import migrations
from s25d.io.archive import load_document, read_archive, write_archive
from s25d.io.document_json import document_from_json, document_to_json
from s25d.io.json_strict import dump_json, format_path, nesting_depth, parse_json
from s25d.model.document import Document

ROOT = Path(__file__).resolve().parents[2]
FORMAT_MD = (ROOT / "docs" / "FORMAT.md").read_text(encoding="utf-8")
SAMPLES = sorted((ROOT / "samples").glob("*.s25d"))


def minimal_example() -> dict:
    block = FORMAT_MD.split("<!-- minimal-example -->", 1)[1]
    return json.loads(re.search(r"```json\n(.*?)```", block, re.S).group(1))


def test_the_example_in_format_md_loads_with_its_documented_defaults():
    doc = document_from_json(minimal_example(), "FORMAT.md")
    assert [p.id for p in doc.parts] == ["disc"]
    assert doc.parts[0].views["front"].paths[0].segment_count == 4
    assert doc.light_space == "view" and doc.background == (1.0, 1.0, 1.0, 0.0)
    assert [light.id for light in doc.lights] == ["key"] and doc.lights[0].direction == (0.4, 0.5, 0.77)
    assert doc.parts[0].views["front"].visible and doc.parts[0].views["front"].anchor is None
    assert doc.parts[0].normal_field == "paper"


def test_a_parts_normal_field_is_saved_and_read_back():
    data = minimal_example()
    data["parts"][0]["normal_field"] = "shape-aware"
    doc = document_from_json(data, "FORMAT.md")
    assert doc.parts[0].normal_field == "shape-aware"
    again = read_archive(write_archive(doc))
    assert again.parts[0].normal_field == "shape-aware" and "normal_field" not in again.parts[0].extras
    assert document_to_json(again)["parts"][0]["normal_field"] == "shape-aware"
    data["parts"][0]["normal_field"] = "inflated"
    with pytest.raises(S25DFormatError, match=r"^FORMAT\.md: document\.json: parts\[0\]\.normal_field: must be one of paper, shape-aware, got 'inflated'$"):
        document_from_json(data, "FORMAT.md")


def test_the_zip_recipe_in_format_md_makes_a_valid_file(tmp_path):
    (tmp_path / "document.json").write_text(json.dumps(minimal_example()), encoding="utf-8")
    with zipfile.ZipFile(tmp_path / "disc.s25d", "w") as archive:
        archive.writestr(zipfile.ZipInfo("mimetype"), b"application/x-s25d", zipfile.ZIP_STORED)
        archive.writestr("document.json", (tmp_path / "document.json").read_bytes(), zipfile.ZIP_DEFLATED)
    assert load_document(tmp_path / "disc.s25d").name == "Disc"


def test_every_limit_is_documented():
    from s25d.io import limits

    values = {name: getattr(limits, name) for name in dir(limits) if name.startswith(("MAX_", "THUMBNAIL"))}
    assert len(values) >= 20
    for name, value in values.items():
        mib = value // limits.MIB if isinstance(value, int) and value >= limits.MIB else None
        shown = {f"{value:,}", str(value), f"{mib} MiB", f"{value:g}" if isinstance(value, float) else ""} - {""}
        if isinstance(value, float) and value >= 1e6:
            shown.add("1e7")
        assert any(text in FORMAT_MD for text in shown), f"{name} = {value} is not in docs/FORMAT.md"


def spec_reader(path: Path) -> dict:
    """A reader written from docs/FORMAT.md alone (zipfile + json, no s25d code)."""
    with zipfile.ZipFile(path) as archive:
        first = archive.infolist()[0]
        assert first.filename == "mimetype" and first.compress_type == zipfile.ZIP_STORED
        assert archive.read("mimetype") == b"application/x-s25d"
        data = json.loads(archive.read("document.json"))
        names = set(archive.namelist())
    assert data["format_version"].split(".")[0] == "1"
    views = {v["id"]: (v.get("pitch", 0), v.get("yaw", 0)) for v in data.get("key_views", [])}
    materials = {m["id"]: m for m in data.get("materials", [])}
    for material in materials.values():
        for value in material.get("params", {}).values():
            if isinstance(value, str) and value.startswith("assets/"):
                assert value in names
    parts = {}
    for part in data.get("parts", []):
        assert part.get("material") is None or part["material"] in materials
        drawn = {}
        for pv in part.get("views", []):
            assert pv["view"] in views
            paths = []
            for path in pv["paths"]:
                closed, points = path.get("closed", True), path["points"]
                assert (len(points) % 3 == 0) if closed else (len(points) % 3 == 1)
                paths.append((closed, np.array(points, dtype=float)))
            drawn[pv["view"]] = {"paths": paths, "anchor": pv.get("anchor"), "depth": pv.get("depth"),
                                 "visible": pv.get("visible", True), "fill": pv.get("fill", [0.8, 0.8, 0.8, 1])}
        parts[part["id"]] = drawn
    return {"views": views, "parts": parts, "materials": materials}


@pytest.mark.parametrize("path", SAMPLES, ids=lambda p: p.name)
def test_a_reader_written_from_the_spec_reads_the_samples_as_s25d_does(path):
    spec = spec_reader(path)
    doc = load_document(path)
    assert spec["views"] == {v.id: (v.pitch, v.yaw) for v in doc.key_views}
    assert set(spec["materials"]) == set(doc.materials)
    assert list(spec["parts"]) == [p.id for p in doc.parts]
    for part in doc.parts:
        for view_id, pv in part.views.items():
            seen = spec["parts"][part.id][view_id]
            assert [closed for closed, _ in seen["paths"]] == [p.closed for p in pv.paths]
            for (_, points), path in zip(seen["paths"], pv.paths):
                assert np.array_equal(points, path.points)
            assert tuple(seen["fill"]) == pv.fill and seen["visible"] == pv.visible


def rotation(pitch: float, yaw: float) -> np.ndarray:
    """Rx(pitch)·Ry(yaw) exactly as docs/FORMAT.md writes it."""
    p, y = np.radians(pitch), np.radians(yaw)
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    rx = np.array([[1, 0, 0], [0, np.cos(p), -np.sin(p)], [0, np.sin(p), np.cos(p)]])
    return rx @ ry


@pytest.mark.parametrize("path", SAMPLES, ids=lambda p: p.name)
def test_sample_anchors_are_one_3d_point_seen_through_the_documented_projection(path):
    doc = load_document(path)
    orientation = {v.id: (v.pitch, v.yaw) for v in doc.key_views}
    for part in doc.parts:
        rows, values = [], []
        for view_id, pv in part.views.items():
            r = rotation(*orientation[view_id])
            rows += [r[0], r[1], r[2]]
            values += [pv.anchor[0], pv.anchor[1], pv.depth]
        point, *_ = np.linalg.lstsq(np.array(rows), np.array(values), rcond=None)
        assert np.allclose(np.array(rows) @ point, values, atol=1e-6), part.id


def test_bunny_front_side_and_top_agree_on_the_head():
    doc = load_document(ROOT / "samples" / "bunny.s25d")
    head = doc.part("head").views
    x, y = head["front"].anchor
    z = head["front"].depth
    assert head["side"].anchor == pytest.approx((z, y))
    assert head["top"].anchor == pytest.approx((x, -z))
    assert head["top"].depth == pytest.approx(y)


# Strict JSON

def test_format_path():
    assert format_path(("parts", 3, "views", 1, "paths")) == "parts[3].views[1].paths"
    assert format_path(()) == "(root)"
    assert format_path(("params", "two words")) == 'params["two words"]'


def test_nesting_depth_skips_strings():
    assert nesting_depth('{"a": [1, {"b": "[[[["}]}') == 3
    assert nesting_depth('"just a string"') == 0


def test_parse_json_refusals():
    where = "f.s25d: document.json"
    for raw, fragment in [
        (b'{"a": NaN}', "a: NaN is not allowed"),
        (b'{"a": [1, Infinity]}', "a[1]: Infinity is not allowed"),
        (b'{"a": {"b": 1, "b": 2}}', 'a: duplicate key "b"'),
        (b'{"a": 1e400}', "a: 1e400 is out of range"),
        (b'{"a": }', "line 1 column 7"),
        (b"\xef\xbb\xbf{}", "line 1 column 1"),
    ]:
        with pytest.raises(S25DFormatError, match=re.escape(f"{where}: ") + ".*" + re.escape(fragment)):
            parse_json(raw, where)


def test_dump_json_is_strict_readable_and_stable():
    data = {"points": [[1.0, 2.5], [3, -4e-05]], "text": "[\n1,\n2\n]", "nested": [{"a": []}]}
    raw = dump_json(data)
    assert b"[1.0, 2.5]" in raw
    assert parse_json(raw, "x") == data
    with pytest.raises(ValueError):
        dump_json({"bad": float("nan")})


# Mapping details

def test_defaults_fill_in_missing_fields():
    doc = document_from_json({"format_version": "1.0"})
    assert doc == Document()


def test_lights_empty_list_means_no_lights():
    assert document_from_json({"format_version": "1.0", "lights": []}).lights == []


def test_written_json_names_every_field_and_its_version():
    doc = load_document(ROOT / "samples" / "bunny.s25d")
    data = document_to_json(doc)
    assert data["format_version"] == "1.1" and data["generator"].startswith("s25d ")
    assert set(data["parts"][0]) >= {"id", "name", "kind", "fill_rule", "normal_field", "stroke", "material", "locked", "hidden", "clip",
                                     "views"}
    assert set(data["parts"][0]["views"][0]) >= {"view", "visible", "fill", "material", "depth", "anchor", "paths", "constraints"}


def test_source_names_the_file():
    with pytest.raises(S25DFormatError, match=r"^my\.s25d: document\.json: key_views\[0\]\.id: missing$"):
        document_from_json({"format_version": "1.0", "key_views": [{}]}, "my.s25d")


# Migrations

def test_current_version_needs_no_migration():
    data = {"format_version": "1.1", "name": "x"}
    assert migrations.migrate(dict(data), "f") == data


def test_1_0_reads_as_1_1_unchanged():
    data = {"format_version": "1.0", "name": "x", "parts": [{"id": "a"}]}
    assert migrations.migrate(copy.deepcopy(data), "f") == {**data, "format_version": "1.1"}
    assert document_from_json(data).parts[0].clip is None


def test_newer_minor_is_read_as_it_is():
    data = {"format_version": "1.9", "x_new": 1}
    assert migrations.migrate(dict(data), "f") == data
    assert document_from_json(data).extras == {"x_new": 1}


def test_older_minor_versions_are_migrated_step_by_step(monkeypatch):
    """The machinery with two made-up steps 1.0 -> 1.1 -> 1.2 (1.0 is the first real version)."""
    calls = []

    def rename_title(data):
        calls.append("1.0->1.1")
        data["name"] = data.pop("title", "")
        return data

    def add_default(data):
        calls.append("1.1->1.2")
        data.setdefault("background", [0, 0, 0, 1])
        return data

    monkeypatch.setattr(migrations, "CURRENT", (1, 2))
    monkeypatch.setattr(migrations, "STEPS", {(1, 0): ((1, 1), rename_title), (1, 1): ((1, 2), add_default)})
    result = migrations.migrate({"format_version": "1.0", "title": "Old"}, "f")
    assert calls == ["1.0->1.1", "1.1->1.2"]
    assert result == {"format_version": "1.2", "name": "Old", "background": [0, 0, 0, 1]}
    calls.clear()
    assert migrations.migrate({"format_version": "1.1", "name": "Mid"}, "f")["format_version"] == "1.2"
    assert calls == ["1.1->1.2"]


def test_the_migration_table_is_consistent():
    """Every registered step goes up by one minor, and the chain ends at CURRENT."""
    for (major, minor), ((to_major, to_minor), function) in migrations.STEPS.items():
        assert (to_major, to_minor) == (major, minor + 1) and callable(function)
    assert all(step < migrations.CURRENT for step in migrations.STEPS)


def test_other_majors_are_refused():
    with pytest.raises(S25DFormatError, match=r"2\.0 is a newer major version than this s25d reads \(1\.1\)"):
        migrations.migrate({"format_version": "2.0"}, "f")
    with pytest.raises(S25DFormatError, match=r"0\.3 is older than this s25d can migrate"):
        migrations.migrate({"format_version": "0.3"}, "f")
    with pytest.raises(S25DFormatError, match='must be a string "MAJOR.MINOR"'):
        migrations.migrate({"format_version": "01.0"}, "f")


def test_a_newer_minor_file_round_trips_its_unknown_fields():
    blob = (ROOT / "formats" / "conformance" / "valid" / "newer_minor.s25d").read_bytes()
    doc = read_archive(blob)
    again = json.loads(zipfile.ZipFile(__import__("io").BytesIO(write_archive(doc))).read("document.json"))
    assert again["parts"][0]["x_added_in_1_7"] == {"weight": 3}
    assert again["extensions"] == {"acme.tags": {"tags": ["demo"]}}


def test_literals_that_only_look_huge_parse_normally():
    assert parse_json(b"[1e-400, 1e30, 5e+300, 0.000001]", "x") == [0.0, 1e30, 5e300, 1e-6]
    assert parse_json(b'{"e999": "1e999"}', "x") == {"e999": "1e999"}
    with pytest.raises(S25DFormatError, match=r"\[1\]: 9{5}"):
        parse_json(b"[1, " + b"9" * 400 + b".5]", "x")


def test_every_field_the_reader_knows_is_documented():
    from s25d.io import document_json

    sets = [value for name, value in vars(document_json).items() if name.endswith("_KEYS")]
    assert len(sets) == 10
    for keys in sets:
        for key in keys:
            assert f"| `{key}` |" in FORMAT_MD, f"field {key!r} has no row in docs/FORMAT.md"


# Clips between parts

def _clipped(clips: dict[str, dict]) -> dict:
    parts = [{"id": name, **({"clip": clips[name]} if name in clips else {})} for name in ("head", "eye", "pupil")]
    return {"format_version": "1.1", "parts": parts}


def test_clips_read_with_their_default_mode_and_extras():
    doc = document_from_json(_clipped({"eye": {"part": "head", "x_kept": 1}, "pupil": {"part": "eye", "mode": "outside"}}))
    assert (doc.part("eye").clip.part, doc.part("eye").clip.mode, doc.part("eye").clip.extras) == ("head", "inside", {"x_kept": 1})
    assert doc.part("pupil").clip.mode == "outside" and doc.part("head").clip is None
    assert document_to_json(doc)["parts"][1]["clip"] == {"part": "head", "mode": "inside", "x_kept": 1}


@pytest.mark.parametrize("clips, message", [
    ({"eye": {"part": "head"}, "head": {"part": "pupil"}, "pupil": {"part": "eye"}},
     r"^f: document\.json: parts\[0\]\.clip\.part: clips form a cycle: head -> pupil -> eye -> head$"),
    ({"pupil": {"part": "pupil"}}, r"parts\[2\]\.clip\.part: clips form a cycle: pupil -> pupil$"),
    ({"eye": {"part": "nose"}}, r"parts\[1\]\.clip\.part: names part 'nose' that is not in the document$"),
    ({"eye": {"mode": "inside"}}, r"parts\[1\]\.clip\.part: missing$"),
    ({"eye": "head"}, r"parts\[1\]\.clip: must be an object, got a string$"),
])
def test_bad_clips_are_refused_naming_the_json_path(clips, message):
    with pytest.raises(S25DFormatError, match=message):
        document_from_json(_clipped(clips), "f")
