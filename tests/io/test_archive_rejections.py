"""One test per kind of untrusted input the loader must refuse with a one-line S25DFormatError."""
from __future__ import annotations

import copy
import importlib.util
import io
import struct
import sys
from pathlib import Path

import pytest
from PIL import Image

from s25d.errors import S25DFormatError
from s25d.io import limits
from s25d.io.archive import load_document, read_archive

CORPUS = Path(__file__).resolve().parents[2] / "formats" / "conformance"
_spec = importlib.util.spec_from_file_location("build_corpus", CORPUS / "build_corpus.py")
corpus = importlib.util.module_from_spec(_spec)
sys.modules["build_corpus"] = corpus
_spec.loader.exec_module(corpus)
Member, STORED, archive, changed, MINIMAL = corpus.Member, corpus.STORED, corpus.archive, corpus.changed, corpus.MINIMAL


def rejected(blob: bytes, fragment: str) -> str:
    with pytest.raises(S25DFormatError) as failure:
        read_archive(blob, "model.s25d")
    message = str(failure.value)
    assert "\n" not in message and message.startswith("model.s25d: ")
    assert fragment in message, message
    return message


def test_the_minimal_archive_is_accepted():
    doc = read_archive(archive(MINIMAL))
    assert [p.id for p in doc.parts] == ["disc"]


# The container

def test_absolute_entry_path():
    rejected(archive(MINIMAL, Member("/tmp/evil", b"x")), "entry '/tmp/evil': absolute")


def test_drive_entry_path():
    rejected(archive(MINIMAL, Member("C:/evil", b"x")), "absolute or drive path")


def test_dotdot_entry_path():
    rejected(archive(MINIMAL, Member("assets/../../evil", b"x")), "'..' in entry path")


def test_dot_and_empty_components():
    rejected(archive(MINIMAL, Member("assets//x.png", b"x")), "empty or '.' component")
    rejected(archive(MINIMAL, Member("./x", b"x")), "empty or '.' component")


def test_control_character_in_name():
    rejected(archive(MINIMAL, Member("assets/a\nb", b"x")), "control character")


def test_duplicate_entries():
    other = corpus.document_bytes(changed(("name",), "the second copy"))
    rejected(archive(MINIMAL, Member("document.json", other)), "document.json: duplicate entry")


def test_duplicate_entries_differing_in_case():
    rejected(archive(MINIMAL, Member("assets/A.bin", b"1"), Member("assets/a.bin", b"2")), "differs from another only in case")


def test_missing_mimetype():
    rejected(corpus.raw_zip([Member("document.json", corpus.document_bytes(MINIMAL))]), "mimetype: missing")


def test_wrong_mimetype():
    rejected(archive(MINIMAL, mimetype=Member("mimetype", b"text/plain", STORED)), "expected 'application/x-s25d'")


def test_mimetype_not_first():
    blob = corpus.raw_zip([Member("document.json", corpus.document_bytes(MINIMAL)), Member("mimetype", corpus.MIMETYPE, STORED)])
    rejected(blob, "mimetype: must be the first entry")


def test_mimetype_compressed_or_with_extra_field():
    rejected(archive(MINIMAL, mimetype=Member("mimetype", corpus.MIMETYPE)), "stored uncompressed")
    rejected(archive(MINIMAL, mimetype=Member("mimetype", corpus.MIMETYPE, STORED, local_extra=b"UT\x01\x00\x00")),
             "without extra fields")


def test_declared_entry_size_over_the_cap():
    rejected(archive(MINIMAL, Member("assets/x.bin", b"tiny", declared_size=limits.MAX_ENTRY_BYTES + 1)), "declared size")


def test_declared_total_size_over_the_cap():
    members = [Member(f"assets/{i}.bin", b"tiny", declared_size=limits.MAX_ENTRY_BYTES) for i in range(5)]
    rejected(archive(MINIMAL, *members), "declared uncompressed size over the limit")


def test_entry_inflating_past_its_declared_size():
    rejected(archive(MINIMAL, Member("assets/bomb.bin", bytes(1_000_000), declared_size=10)), "inflates to more than the declared 10 bytes")


def test_entry_smaller_than_declared():
    rejected(archive(MINIMAL, Member("assets/x.bin", b"abc", declared_size=3000)), "size differs from the declared 3000 bytes")


def test_overlapping_entries():
    rejected(corpus.overlapping_zip(corpus.document_bytes(MINIMAL)), "overlaps entry assets/a.bin")


def test_encrypted_entry():
    rejected(archive(MINIMAL, Member("assets/x.bin", b"x", flags=1)), "encrypted entries are not supported")


def test_unsupported_compression_method():
    rejected(archive(MINIMAL, Member("assets/x.bin", b"x", method=12)), "compression method 12 is not supported")


def test_too_many_entries(monkeypatch):
    monkeypatch.setattr(limits, "MAX_ENTRIES", 3)
    rejected(archive(MINIMAL, Member("a.bin", b"1"), Member("b.bin", b"2")), "4 entries is over the limit of 3")


def test_archive_over_the_size_cap(monkeypatch):
    monkeypatch.setattr(limits, "MAX_ARCHIVE_BYTES", 200)
    rejected(archive(MINIMAL), "bytes is over the limit of 200")


def test_truncated_archives():
    blob = archive(MINIMAL, Member("assets/x.bin", bytes(range(256)) * 20))
    rejected(blob[:-10], "not a zip archive, or truncated")
    for cut in (len(blob) // 3, len(blob) // 2, 40, 5, 0):
        rejected(blob[:cut], "model.s25d: ")


def test_corrupt_data_and_crc():
    rejected(archive(MINIMAL, Member("assets/x.bin", b"payload", crc=7)), "CRC mismatch")
    blob = bytearray(archive(MINIMAL))
    start = blob.index(b"document.json") + len("document.json")
    blob[start + 2: start + 6] = b"\xff\xff\xff\xff"
    rejected(bytes(blob), "document.json: corrupt")


def test_trailing_data_after_the_archive():
    rejected(archive(MINIMAL) + b"garbage", "trailing data after the end of central directory")


def test_zip64_and_multi_disk_archives_are_refused():
    blob = archive(MINIMAL)
    eocd = blob.rindex(b"PK\x05\x06")
    multi = blob[:eocd + 4] + struct.pack("<H", 1) + blob[eocd + 6:]
    rejected(multi, "multi-disk")
    zip64 = blob[:eocd + 16] + struct.pack("<I", 0xFFFFFFFF) + blob[eocd + 20:]
    rejected(zip64, "zip64")


def test_not_a_zip_at_all():
    rejected(b"\x89PNG\r\n\x1a\n" + bytes(100), "not a zip archive")


# document.json

def test_missing_document():
    rejected(corpus.raw_zip([Member("mimetype", corpus.MIMETYPE, STORED)]), "document.json: missing")


def test_json_too_large(monkeypatch):
    monkeypatch.setattr(limits, "MAX_JSON_BYTES", 300)
    raw = corpus.document_bytes(changed(("name",), "n" * 400))
    rejected(archive(raw), f"document.json: {len(raw)} bytes is over the limit of 300")
    from s25d.io.json_strict import parse_json

    with pytest.raises(S25DFormatError, match=f"model.s25d: document.json: {len(raw)} bytes is over the limit of 300"):
        parse_json(raw, "model.s25d: document.json")


def test_json_too_deep():
    deep = {"x": 1}
    for _ in range(limits.MAX_JSON_DEPTH):
        deep = {"x": deep}
    rejected(archive(changed(("extras",), deep)), f"over the limit of {limits.MAX_JSON_DEPTH}")


def test_json_depth_ignores_brackets_inside_strings():
    doc = read_archive(archive(changed(("name",), "[" * 500 + "{" * 500)))
    assert doc.name.startswith("[[[")


def test_nan_and_infinity():
    raw = corpus.document_bytes(MINIMAL)
    rejected(archive(raw.replace(b'"pitch": 0', b'"pitch": NaN')), "key_views[0].pitch: NaN is not allowed")
    rejected(archive(raw.replace(b'"yaw": 0', b'"yaw": Infinity')), "key_views[0].yaw: Infinity is not allowed")
    marked = corpus.document_bytes(changed(("parts", 0, "views", 0, "paths", 0, "points", 0), [10, "MARK"]))
    rejected(archive(marked.replace(b'"MARK"', b"-1e400")), "parts[0].views[0].paths[0].points[0][1]: -1e400 is out of range")


def test_duplicate_keys():
    raw = corpus.document_bytes(MINIMAL).replace(b'"view": "front"', b'"view": "front", "view": "front"')
    rejected(archive(raw), 'parts[0].views[0]: duplicate key "view"')


def test_invalid_utf8_and_syntax():
    rejected(archive(b'{"format_version": "1.0", "name": "\xff"}'), "not valid UTF-8")
    rejected(archive(b'{"format_version": "1.0"'), "line 1 column")
    rejected(archive(b'[1, 2]'), "document.json: (root): must be an object")


def test_newer_major_version_says_so():
    message = rejected(archive(changed(("format_version",), "3.1")), "3.1 is a newer major version than this s25d reads (1.1)")
    assert "update s25d" in message


def test_bad_or_missing_version():
    rejected(archive(changed(("format_version",), "one")), 'format_version: must be a string "MAJOR.MINOR"')
    data = copy.deepcopy(MINIMAL)
    del data["format_version"]
    rejected(archive(data), "format_version: missing")
    rejected(archive(changed(("format_version",), "0.9")), "0.9 is older than this s25d can migrate")


@pytest.mark.parametrize("path, value, fragment", [
    (("key_views", 0, "pitch"), 91, "key_views[0].pitch: 91 is out of range [-90, 90]"),
    (("key_views", 0, "yaw"), -181, "key_views[0].yaw: -181 is out of range [-180, 180]"),
    (("parts", 0, "views", 0, "fill"), [0, 0, 2, 1], "parts[0].views[0].fill[2]: 2 is out of range [0, 1]"),
    (("parts", 0, "views", 0, "fill"), [0, 0, 1], "parts[0].views[0].fill: must be an array of 4 numbers"),
    (("parts", 0, "views", 0, "depth"), 1e9, "parts[0].views[0].depth: 1000000000.0 is out of range"),
    (("parts", 0, "views", 0, "paths", 0, "points", 3), [0, 1e8], "parts[0].views[0].paths[0].points[3][1]"),
    (("parts", 0, "views", 0, "paths", 0, "points", 3), [0, True], "points[3]: must be an array of 2 numbers, got an array of 2"),
    (("parts", 0, "views", 0, "paths", 0, "points", 3), ["1", 2], "points[3]: must be an array of 2 numbers"),
    (("parts", 0, "kind"), "blob", "parts[0].kind: must be one of fill, stroke"),
    (("parts", 0, "locked"), 1, "parts[0].locked: must be true or false"),
    (("parts", 0, "id"), "", "parts[0].id: must not be empty"),
    (("parts", 0, "name"), "n" * (limits.MAX_STRING_CHARS + 1), "parts[0].name: 10001 characters"),
    (("lights",), [{"id": "l", "direction": [0, 0, 0]}], "lights[0].direction: must not be the zero vector"),
    (("lights",), [{"id": "l", "intensity": -1}], "lights[0].intensity: -1 is out of range"),
    (("lights",), [{"id": str(i)} for i in range(9)], "lights: 9 items is over the limit of 8"),
    (("parts", 0, "views", 0, "paths"), [], "parts[0].views[0].paths: needs at least one path"),
])
def test_out_of_range_and_wrong_type_values(path, value, fragment):
    rejected(archive(changed(path, value)), fragment)


def test_path_point_counts():
    open_two = changed(("parts", 0, "views", 0, "paths", 0), {"closed": False, "points": [[0, 0], [1, 1]]})
    rejected(archive(open_two), "paths[0].points: an open path needs 3 control points per segment plus 1 (4, 7, 10, ...), got 2")
    closed_four = changed(("parts", 0, "views", 0, "paths", 0, "points"), [[0, 0], [1, 0], [1, 1], [0, 1]])
    rejected(archive(closed_four), "a closed path needs 3 control points per segment (3, 6, 9, ...), got 4")


def test_total_point_cap(monkeypatch):
    monkeypatch.setattr(limits, "MAX_TOTAL_POINTS", 20)
    two_views = changed(("parts",), [MINIMAL["parts"][0], {**MINIMAL["parts"][0], "id": "disc-2"}])
    rejected(archive(two_views), "parts[1].views[0].paths[0].points: the document has more than 20 control points")


def test_dangling_references():
    rejected(archive(changed(("parts", 0, "material"), "gold")), "parts[0].material: names material 'gold' that is not in the document")
    rejected(archive(changed(("parts", 0, "views", 0, "material"), "gold")), "parts[0].views[0].material: names material 'gold'")
    rejected(archive(changed(("parts", 0, "views", 0, "view"), "side")), "parts[0].views[0].view: names key view 'side'")
    materials = [{"id": "m", "effect": "s25d.matcap", "params": {"image": "assets/clay.png"}}]
    rejected(archive(changed(("materials",), materials)), "materials[0].params.image: names asset 'assets/clay.png'")


def test_duplicate_ids_and_views():
    rejected(archive(changed(("key_views",), MINIMAL["key_views"] * 2)), "key_views[1].id: duplicate id 'front'")
    twice = changed(("key_views",), [{"id": "a"}, {"id": "b", "yaw": 0}])
    rejected(archive(twice), "key_views[1]: same pitch and yaw as key_views[0]")
    views = MINIMAL["parts"][0]["views"] * 2
    rejected(archive(changed(("parts", 0, "views"), views)), "parts[0].views[1].view: key view 'front' is listed twice")


# Images

def png_of(width: int, height: int) -> bytes:
    buffer = io.BytesIO()
    Image.new("L", (width, height), 128).save(buffer, "PNG")
    return buffer.getvalue()


def test_image_over_the_pixel_cap_is_refused_before_decoding():
    rejected(archive(MINIMAL, Member("assets/bomb.png", corpus.png_header_only(60_000, 60_000), STORED)),
             "assets/bomb.png: 60000x60000 pixels is over the limit")
    rejected(archive(MINIMAL, Member("thumbnail.png", corpus.png_header_only(9000, 10), STORED)), "thumbnail.png: 9000x10 pixels")


def test_image_pixel_cap_applies_to_real_pngs(monkeypatch):
    monkeypatch.setattr(limits, "MAX_IMAGE_PIXELS", 99)
    rejected(archive(MINIMAL, Member("assets/t.png", png_of(10, 10), STORED)), "10x10 pixels is over the limit")


def test_corrupt_or_fake_png():
    good = png_of(4, 4)
    damaged = good[:-20] + bytes(20)
    rejected(archive(MINIMAL, Member("assets/t.png", damaged, STORED)), "assets/t.png: corrupt PNG")
    rejected(archive(MINIMAL, Member("assets/t.png", b"not a png")), "assets/t.png: not a PNG image")
    rejected(archive(MINIMAL, Member("assets/t.png", good[:8] + b"\x00\x00\x00\x04JUNK" + good[16:])), "no IHDR")


# Loading writes nothing

def test_loading_never_writes(tmp_path, monkeypatch):
    hostile = tmp_path / "hostile.s25d"
    hostile.write_bytes(archive(MINIMAL, Member("evil.txt", b"x"), Member("assets/raw.bin", b"y")))
    monkeypatch.chdir(tmp_path)
    before = sorted(p.name for p in tmp_path.rglob("*"))
    doc = load_document(hostile)
    assert doc.unknown_assets == {"evil.txt": b"x", "assets/raw.bin": b"y"}
    assert sorted(p.name for p in tmp_path.rglob("*")) == before
