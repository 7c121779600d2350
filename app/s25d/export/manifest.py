"""The JSON manifest of a baked sprite sheet: what an engine needs to slice and place frames.

Format ``s25d-sprite-sheet`` version 1 (documented in docs/USER_GUIDE.md, "Exporting
sprites and turntables"). Rects are pixels from the sheet's top-left corner, gutter
excluded; the pivot (the model's origin, its ground point or its centre: ``export.pivots``)
is the same whole-pixel point of every cell because every direction is rendered with one
camera. ``read_manifest`` checks what a reader relies on
and names the file and field of anything wrong.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import s25d
from s25d.errors import S25DError, S25DFormatError
from s25d.export.layout import SheetLayout

FORMAT_NAME = "s25d-sprite-sheet"
FORMAT_VERSION = 1


@dataclass(frozen=True)
class Direction:
    """One orientation of the sheet, degrees."""

    pitch: float
    yaw: float

    @property
    def name(self) -> str:
        """A stable label such as ``p0_y45`` or ``p-30_y270``, usable as an animation name."""
        return f"p{self.pitch:g}_y{self.yaw:g}"


@dataclass(frozen=True)
class CellContent:
    """What cell ``index`` of the layout shows: a direction and a frame of the animation."""

    direction: int
    frame: int
    time: float


def build_manifest(
    *,
    model: str,
    layout: SheetLayout,
    cells: list[CellContent],
    directions: list[Direction],
    sheets: dict[str, str],
    fps: float,
    frame_count: int,
    points: dict[str, tuple[int, int]],
    pivot_rule: str,
    camera: dict[str, Any],
    normal_space: str,
    normal_green: str,
    depth_range: tuple[float, float] | None,
    depth_bits: int = 16,
    color_bleed: bool = False,
    engine: str = "generic",
    color_space: str = "srgb",
) -> dict[str, Any]:
    """The manifest as a JSON-ready dict; ``points`` (origin, ground, centre) are whole cell
    pixels, y down, and ``pivot`` is the one ``pivot_rule`` names."""
    frames = []
    for index, cell in enumerate(cells):
        rect = layout.rect(index)
        frames.append(
            {
                "index": index,
                "direction": cell.direction,
                "frame": cell.frame,
                "time": round(cell.time, 6),
                "x": rect.x,
                "y": rect.y,
                "w": rect.w,
                "h": rect.h,
            }
        )
    pivot = points[pivot_rule]
    manifest: dict[str, Any] = {
        "format": FORMAT_NAME,
        "version": FORMAT_VERSION,
        "generator": f"s25d {s25d.__version__}",
        "model": model,
        "engine": engine,
        "sheets": dict(sheets),
        "color_space": {kind: (color_space if kind in ("color", "albedo") else "linear") for kind in sheets},
        "size": {"w": layout.width, "h": layout.height},
        "cell": {"w": layout.cell_width, "h": layout.cell_height},
        "grid": {"columns": layout.columns, "rows": layout.rows},
        "padding": layout.padding,
        "extrude": layout.extrude,
        "alpha": "straight",
        "color_bleed": color_bleed,
        "pivot_rule": pivot_rule,
        "pivot": {"x": pivot[0], "y": pivot[1]},
        "pivot_normalized": {
            "x": round(pivot[0] / layout.cell_width, 6),
            "y": round(1.0 - pivot[1] / layout.cell_height, 6),
        },
        "origin": {"x": points["origin"][0], "y": points["origin"][1]},
        "ground": {"x": points["ground"][0], "y": points["ground"][1]},
        "centre": {"x": points["centre"][0], "y": points["centre"][1]},
        "camera": camera,
        "normal_map": {"space": normal_space, "green": normal_green, "encoding": "rgb = round((n + 1) * 127.5)"},
        "fps": fps,
        "frame_count": frame_count,
        "directions": [
            {"index": i, "pitch": d.pitch, "yaw": d.yaw, "name": d.name} for i, d in enumerate(directions)
        ],
        "frames": frames,
    }
    if depth_range is not None:
        top = (1 << depth_bits) - 1
        manifest["depth"] = {
            "near": depth_range[1],
            "far": depth_range[0],
            "bits": depth_bits,
            "encoding": f"{depth_bits}-bit gray: {top} (white) at near, 1 at far, linear in model units; 0 where nothing is drawn",
        }
    return manifest


def write_manifest(path: Path, manifest: dict[str, Any]) -> None:
    """Write the manifest atomically (a reader never sees half a file)."""
    temporary = path.with_name(path.name + ".tmp")
    try:
        temporary.write_text(json.dumps(manifest, indent=1) + "\n", encoding="utf-8")
        os.replace(temporary, path)
    except OSError as error:
        temporary.unlink(missing_ok=True)
        raise S25DError(f"{path}: cannot write: {error.strerror or error}") from None


def _fail(path: Path, field: str, problem: str) -> S25DFormatError:
    return S25DFormatError(f"{path.name}: {field}: {problem}")


def _int_field(path: Path, obj: dict[str, Any], key: str, where: str, minimum: int = 0) -> int:
    value = obj.get(key)
    if not isinstance(value, int) or isinstance(value, bool) or value < minimum:
        raise _fail(path, f"{where}.{key}" if where else key, f"expected an integer >= {minimum}, got {value!r}")
    return value


def read_manifest(path: Path) -> dict[str, Any]:
    """Load and check a manifest: format, sheet size, and every frame rect inside the sheet."""
    path = Path(path)
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise S25DFormatError(f"{path.name}: not a readable JSON manifest: {error}") from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT_NAME:
        raise _fail(path, "format", f"expected {FORMAT_NAME!r}")
    if manifest.get("version") != FORMAT_VERSION:
        raise _fail(path, "version", f"expected {FORMAT_VERSION}, got {manifest.get('version')!r}")
    size = manifest.get("size")
    if not isinstance(size, dict):
        raise _fail(path, "size", "expected an object with w and h")
    width, height = _int_field(path, size, "w", "size", 1), _int_field(path, size, "h", "size", 1)
    directions = manifest.get("directions")
    if not isinstance(directions, list) or not directions:
        raise _fail(path, "directions", "expected a non-empty list")
    frames = manifest.get("frames")
    if not isinstance(frames, list) or not frames:
        raise _fail(path, "frames", "expected a non-empty list")
    for i, frame in enumerate(frames):
        where = f"frames[{i}]"
        if not isinstance(frame, dict):
            raise _fail(path, where, "expected an object")
        x, y = _int_field(path, frame, "x", where), _int_field(path, frame, "y", where)
        w, h = _int_field(path, frame, "w", where, 1), _int_field(path, frame, "h", where, 1)
        if x + w > width or y + h > height:
            raise _fail(path, where, f"rect {x},{y} {w}x{h} lies outside the {width}x{height} sheet")
        if _int_field(path, frame, "direction", where) >= len(directions):
            raise _fail(path, f"{where}.direction", f"no direction {frame['direction']}")
        if not math.isfinite(float(frame.get("time", 0.0))):
            raise _fail(path, f"{where}.time", "expected a finite number")
    return manifest
