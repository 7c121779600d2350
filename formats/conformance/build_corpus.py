"""Build the conformance corpus: small valid and invalid .s25d files for any reader to check.

Run ``python formats/conformance/build_corpus.py``; it rewrites valid/*.s25d,
invalid/*.s25d and invalid/EXPECTED.json (file name -> a fragment of the one-line error
s25d gives) deterministically. The archives are written byte by byte here, not with
zipfile, because most invalid ones (duplicate names, overlapping entries, lying sizes)
are things zipfile refuses to write. tests/io/test_conformance.py checks every file
against the reader and the valid ones against formats/s25d.schema.json.
"""
from __future__ import annotations

import copy
import io
import json
import struct
import sys
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
MIMETYPE = b"application/x-s25d"
STORED, DEFLATED = 0, 8


@dataclass
class Member:
    """One entry to write; the overrides make it lie about itself."""

    name: str
    data: bytes
    method: int = DEFLATED
    declared_size: int | None = None
    crc: int | None = None
    flags: int = 0
    local_extra: bytes = b""


def _deflate(data: bytes) -> bytes:
    packer = zlib.compressobj(9, zlib.DEFLATED, -15)
    return packer.compress(data) + packer.flush()


def _local_entries(members: list[Member]) -> tuple[bytes, list[tuple]]:
    """Local headers and data, and the central-directory record of each member."""
    local = bytearray()
    records = []
    for member in members:
        payload = member.data if member.method == STORED else _deflate(member.data)
        name = member.name.encode("utf-8")
        crc = zlib.crc32(member.data) if member.crc is None else member.crc
        size = len(member.data) if member.declared_size is None else member.declared_size
        flags = member.flags | 0x800
        header = struct.pack("<4sHHHHHIIIHH", b"PK\x03\x04", 20, flags, member.method, 0, 33, crc,
                             len(payload), size, len(name), len(member.local_extra))
        records.append((len(local), name, crc, len(payload), size, flags, member.method))
        local += header + name + member.local_extra + payload
    return bytes(local), records


def _central_directory(records: list[tuple], offset: int) -> bytes:
    central = bytearray()
    for at, name, crc, compressed, size, flags, method in records:
        central += struct.pack("<4sHHHHHHIIIHHHHHII", b"PK\x01\x02", 0x031E, 20, flags, method, 0, 33, crc,
                               compressed, size, len(name), 0, 0, 0, 0, 0o100644 << 16, at) + name
    count = len(records)
    return bytes(central) + struct.pack("<4sHHHHIIH", b"PK\x05\x06", 0, 0, count, count, len(central), offset, 0)


def raw_zip(members: list[Member]) -> bytes:
    """A zip archive written field by field (no data descriptors, DOS date 1980-01-01)."""
    local, records = _local_entries(members)
    return local + _central_directory(records, len(local))


def overlapping_zip(document: bytes) -> bytes:
    """Entry 'assets/b.bin' lies inside the stored data of 'assets/a.bin' (the classic zip bomb)."""
    inner, inner_records = _local_entries([Member("assets/b.bin", b"hidden", STORED)])
    members = [Member("mimetype", MIMETYPE, STORED), Member("document.json", document), Member("assets/a.bin", inner, STORED)]
    local, records = _local_entries(members)
    a_data_at = records[2][0] + 30 + len(b"assets/a.bin")
    records.append((a_data_at, *inner_records[0][1:]))
    return local + _central_directory(records, len(local))


def png(width: int, height: int) -> bytes:
    """A real PNG of the given size (a grey gradient)."""
    from PIL import Image

    image = Image.linear_gradient("L").resize((width, height))
    buffer = io.BytesIO()
    image.save(buffer, "PNG")
    return buffer.getvalue()


def png_header_only(width: int, height: int) -> bytes:
    """A PNG signature and IHDR claiming a size, with no image data (an image bomb's header)."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    chunk = struct.pack(">I", len(ihdr)) + b"IHDR" + ihdr + struct.pack(">I", zlib.crc32(b"IHDR" + ihdr))
    return b"\x89PNG\r\n\x1a\n" + chunk


MINIMAL: dict[str, Any] = {
    "format_version": "1.0",
    "key_views": [{"id": "front", "pitch": 0, "yaw": 0}],
    "parts": [{
        "id": "disc",
        "views": [{"view": "front", "paths": [{"points": [[10, 0], [10, 5.5], [5.5, 10], [0, 10], [-5.5, 10], [-10, 5.5],
                                                          [-10, 0], [-10, -5.5], [-5.5, -10], [0, -10], [5.5, -10], [10, -5.5]]}]}],
    }],
}


def full_document() -> dict[str, Any]:
    """Every field of the format, unknown fields and extensions at every level."""
    circle = MINIMAL["parts"][0]["views"][0]["paths"][0]["points"]
    unknown = {"extensions": {"acme.tags": {"tags": ["demo"]}}, "extras": {"note": "kept"}, "x_future": [1, 2.5, None]}
    return {
        "format_version": "1.1", "generator": "conformance corpus", "name": "Every field",
        "background": [1, 1, 1, 0], "light_space": "model",
        "key_views": [{"id": "front", "name": "Front", "pitch": 0, "yaw": 0, **unknown},
                      {"id": "side", "name": "Side", "pitch": 0, "yaw": 90},
                      {"id": "top", "name": "Top", "pitch": 90, "yaw": 0}],
        "lights": [{"id": "key", "direction": [0.4, 0.5, 0.77], "color": [1, 0.95, 0.9], "intensity": 1.2,
                    "cast_shadows": True, "shadow_softness": 0.4, "shadow_strength": 0.8, **unknown},
                   {"id": "fill", "direction": [-0.6, 0.1, 0.8], "cast_shadows": False}],
        "materials": [
            {"id": "chrome", "name": "Chrome", "effect": "s25d.envmap", "effect_version": "1.0.0",
             "params": {"image": "assets/env.png", "reflectivity": 0.8}, "fallback": [0.6, 0.6, 0.65, 1], **unknown},
            {"id": "mystery", "effect": "acme.not_installed", "params": {"anything": {"nested": [1, 2, 3]}}},
        ],
        "parts": [
            {"id": "body", "name": "Body", "kind": "fill", "fill_rule": "evenodd", "normal_field": "shape-aware",
             "stroke": None, "material": "chrome",
             "locked": True, "hidden": False, **unknown,
             "views": [
                 {"view": "front", "visible": True, "fill": [0.9, 0.5, 0.2, 1], "material": "mystery", "depth": 0.0,
                  "anchor": [0, 0], **unknown,
                  "paths": [{"closed": True, "points": circle, **unknown},
                            {"closed": True, "points": [[p[0] / 2, p[1] / 2] for p in circle]}],
                  "constraints": [{"id": "crease-1", "kind": "crease", "flip": True, **unknown,
                                   "path": {"closed": False, "points": [[-5, 0], [-2, 3], [2, 3], [5, 0]]}}]},
                 {"view": "side", "paths": [{"points": circle}]},
                 {"view": "top", "visible": False, "paths": [{"points": circle}]},
             ]},
            {"id": "outline", "kind": "stroke", "stroke": {"width": 1.5, "color": [0, 0, 0, 1], "cap": "butt", "join": "miter", **unknown},
             "clip": {"part": "body", "mode": "inside", **unknown},
             "views": [{"view": "front", "paths": [{"closed": False, "points": [[-12, -12], [-4, -14], [4, -14], [12, -12]]}]}]},
        ],
        **unknown,
    }


def document_bytes(data: Any) -> bytes:
    return json.dumps(data, indent=1).encode("utf-8")


def archive(document: Any, *extra: Member, mimetype: Member | None = None) -> bytes:
    raw = document if isinstance(document, bytes) else document_bytes(document)
    return raw_zip([mimetype or Member("mimetype", MIMETYPE, STORED), Member("document.json", raw), *extra])


def changed(path: tuple[Any, ...], value: Any) -> dict[str, Any]:
    """MINIMAL with the value at ``path`` replaced."""
    data = copy.deepcopy(MINIMAL)
    node = data
    for step in path[:-1]:
        node = node[step]
    node[path[-1]] = value
    return data


def clip_document(clips: dict[str, Any]) -> dict[str, Any]:
    """Four discs (head, eye, pupil, hole) of MINIMAL's circle at different sizes, with the
    ``clip`` of each part named in ``clips``."""
    circle = MINIMAL["parts"][0]["views"][0]["paths"][0]["points"]
    parts = []
    for name, scale, dx in (("head", 1.0, 0.0), ("eye", 0.4, 6.0), ("pupil", 0.2, 8.0), ("hole", 0.3, -5.0)):
        points = [[x * scale + dx, y * scale] for x, y in circle]
        part: dict[str, Any] = {"id": name, "views": [{"view": "front", "paths": [{"points": points}]}]}
        if name in clips:
            part["clip"] = clips[name]
        parts.append(part)
    return {"format_version": "1.1", "key_views": MINIMAL["key_views"], "parts": parts}


NESTED_CLIPS = {"eye": {"part": "head"}, "pupil": {"part": "eye", "mode": "inside"}, "head": {"part": "hole", "mode": "outside"}}


def valid_files() -> dict[str, bytes]:
    newer = full_document()
    newer["format_version"] = "1.7"
    newer["parts"][0]["x_added_in_1_7"] = {"weight": 3}
    return {
        "minimal.s25d": archive(MINIMAL),
        "full.s25d": archive(full_document(), Member("assets/env.png", png(16, 8), STORED),
                             Member("extensions/acme/notes.txt", b"kept as it is"),
                             Member("thumbnail.png", png(32, 32), STORED)),
        "newer_minor.s25d": archive(newer, Member("assets/env.png", png(16, 8), STORED)),
        "clips.s25d": archive(clip_document(NESTED_CLIPS)),
    }


def invalid_files() -> dict[str, tuple[bytes, str]]:
    """File name -> (bytes, a fragment of the expected error)."""
    two_points = changed(("parts", 0, "views", 0, "paths", 0, "points"), [[0, 0], [1, 1]])
    deep: Any = 1
    for _ in range(80):
        deep = [deep]
    mib = 1024 * 1024
    return {
        "absolute_path.s25d": (archive(MINIMAL, Member("/etc/passwd", b"x")), "absolute or drive path"),
        "dotdot_path.s25d": (archive(MINIMAL, Member("assets/../../evil.txt", b"x")), "'..' in entry path"),
        "backslash_path.s25d": (archive(MINIMAL, Member("assets\\..\\evil.txt", b"x")), "absolute or drive path"),
        "duplicate_entry.s25d": (archive(MINIMAL, Member("document.json", document_bytes(changed(("parts",), [])))), "duplicate entry"),
        "missing_mimetype.s25d": (raw_zip([Member("document.json", document_bytes(MINIMAL))]), "mimetype: missing"),
        "wrong_mimetype.s25d": (archive(MINIMAL, mimetype=Member("mimetype", b"application/zip", STORED)), "expected 'application/x-s25d'"),
        "mimetype_not_first.s25d": (raw_zip([Member("document.json", document_bytes(MINIMAL)), Member("mimetype", MIMETYPE, STORED)]),
                                    "must be the first entry"),
        "mimetype_compressed.s25d": (archive(MINIMAL, mimetype=Member("mimetype", MIMETYPE, DEFLATED)), "stored uncompressed"),
        "encrypted_entry.s25d": (archive(MINIMAL, Member("assets/x.bin", b"secret", flags=0x1)), "encrypted"),
        "declared_size_over_cap.s25d": (archive(MINIMAL, Member("assets/big.bin", b"small", declared_size=65 * mib)), "declared size"),
        "total_declared_over_cap.s25d": (archive(MINIMAL, *[Member(f"assets/{i}.bin", b"small", declared_size=60 * mib) for i in range(5)]),
                                         "declared uncompressed size over the limit"),
        "inflates_past_declared.s25d": (archive(MINIMAL, Member("assets/bomb.bin", bytes(200_000), declared_size=1000)), "inflates to more than"),
        "overlapping_entries.s25d": (overlapping_zip(document_bytes(MINIMAL)), "overlaps entry"),
        "truncated.s25d": (archive(MINIMAL)[:-30], "not a zip archive, or truncated"),
        "crc_mismatch.s25d": (archive(MINIMAL, Member("assets/x.bin", b"payload", crc=1234)), "CRC mismatch"),
        "not_a_zip.s25d": (b"this is a text file, not an archive\n", "not a zip archive"),
        "missing_document.s25d": (raw_zip([Member("mimetype", MIMETYPE, STORED)]), "document.json: missing"),
        "json_syntax.s25d": (archive(b'{"format_version": "1.0",}'), "line 1 column"),
        "json_too_deep.s25d": (archive(changed(("extras",), deep)), "over the limit of 64"),
        "json_nan.s25d": (archive(document_bytes(MINIMAL).replace(b'"yaw": 0', b'"yaw": NaN')), "key_views[0].yaw: NaN is not allowed"),
        "json_infinity.s25d": (archive(document_bytes(MINIMAL).replace(b'"pitch": 0', b'"pitch": -Infinity')), "-Infinity is not allowed"),
        "json_huge_number.s25d": (archive(document_bytes(MINIMAL).replace(b'"pitch": 0', b'"pitch": 1e999')), "1e999 is out of range"),
        "json_duplicate_key.s25d": (archive(document_bytes(MINIMAL).replace(b'"id": "disc"', b'"id": "disc", "id": "other"')),
                                    'parts[0]: duplicate key "id"'),
        "newer_major.s25d": (archive(changed(("format_version",), "2.0")), "newer major version"),
        "pitch_out_of_range.s25d": (archive(changed(("key_views", 0, "pitch"), 120)), "key_views[0].pitch: 120 is out of range [-90, 90]"),
        "colour_out_of_range.s25d": (archive(changed(("parts", 0, "views", 0, "fill"), [1.5, 0, 0, 1])), "parts[0].views[0].fill[0]"),
        "too_few_points.s25d": (archive(two_points), "parts[0].views[0].paths[0].points: a closed path needs"),
        "shadow_softness_out_of_range.s25d": (archive(changed(("lights",), [{"id": "key", "cast_shadows": True, "shadow_softness": 2}])),
                                              "lights[0].shadow_softness: 2 is out of range [0, 1]"),
        "cast_shadows_not_bool.s25d": (archive(changed(("lights",), [{"id": "key", "cast_shadows": "yes"}])),
                                       "lights[0].cast_shadows: must be true or false"),
        "unknown_normal_field.s25d": (archive(changed(("parts", 0, "normal_field"), "teddy")),
                                      "parts[0].normal_field: must be one of paper, shape-aware"),
        "dangling_material.s25d": (archive(changed(("parts", 0, "material"), "gold")), "parts[0].material: names material 'gold'"),
        "dangling_view.s25d": (archive(changed(("parts", 0, "views", 0, "view"), "side")), "parts[0].views[0].view: names key view 'side'"),
        "duplicate_part_id.s25d": (archive(changed(("parts",), MINIMAL["parts"] * 2)), "parts[1].id: duplicate id 'disc'"),
        "dangling_asset.s25d": (archive(changed(("materials",), [{"id": "m", "effect": "s25d.envmap", "params": {"image": "assets/env.png"}}])),
                                "materials[0].params.image: names asset 'assets/env.png'"),
        "image_over_pixel_cap.s25d": (archive(MINIMAL, Member("assets/huge.png", png_header_only(100_000, 100_000), STORED)),
                                      "100000x100000 pixels is over the limit"),
        "asset_not_png.s25d": (archive(MINIMAL, Member("assets/fake.png", b"GIF89a....")), "not a PNG image"),
        "dangling_clip.s25d": (archive(clip_document({"eye": {"part": "nose"}})), "parts[1].clip.part: names part 'nose'"),
        "clip_cycle.s25d": (archive(clip_document({**NESTED_CLIPS, "hole": {"part": "pupil"}})),
                            "parts[0].clip.part: clips form a cycle: head -> hole -> pupil -> eye -> head"),
        "clip_itself.s25d": (archive(clip_document({"eye": {"part": "eye"}})), "parts[1].clip.part: clips form a cycle: eye -> eye"),
        "clip_mode.s25d": (archive(clip_document({"eye": {"part": "head", "mode": "around"}})),
                           "parts[1].clip.mode: must be one of inside, outside"),
        "wrong_type.s25d": (archive(changed(("parts", 0, "views"), {"front": {}})), "parts[0].views: must be an array"),
    }


def main() -> int:
    for folder in ("valid", "invalid"):
        (HERE / folder).mkdir(exist_ok=True)
        for old in (HERE / folder).glob("*.s25d"):
            old.unlink()
    for name, blob in valid_files().items():
        (HERE / "valid" / name).write_bytes(blob)
    expected = {}
    for name, (blob, fragment) in invalid_files().items():
        (HERE / "invalid" / name).write_bytes(blob)
        expected[name] = fragment
    (HERE / "invalid" / "EXPECTED.json").write_text(json.dumps(expected, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    print(f"{len(valid_files())} valid, {len(expected)} invalid files in {HERE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
