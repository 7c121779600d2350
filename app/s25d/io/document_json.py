"""Document <-> the JSON dict of document.json, with every field checked on the way in.

``document_from_json`` is the only gate between a file and the model: it checks types,
ranges, counts (s25d.io.limits), unique ids and references, and names the JSON path of
the first fault (``file: document.json: parts[3].views[1].paths[0]: ...``). Fields it
does not know are kept verbatim in the ``extras`` of the object that held them, and
``document_to_json`` writes them back, so a round trip through any build loses nothing.
docs/FORMAT.md describes every field; formats/s25d.schema.json is its schema.
"""
from __future__ import annotations

import copy
import math
from typing import Any

import numpy as np

import s25d
from s25d.errors import S25DFormatError
from s25d.io import limits
from s25d.io.json_strict import format_path
from s25d.io.migrations import CURRENT, migrate, version_text
from s25d.model.clips import clip_targets, cycle_through
from s25d.model.document import (
    NORMAL_FIELDS,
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

Steps = tuple[str | int, ...]
_REQUIRED = object()
_NUMBER = (int, float)

DOCUMENT_KEYS = frozenset({"format_version", "generator", "name", "background", "light_space", "key_views", "lights", "materials", "parts"})
KEY_VIEW_KEYS = frozenset({"id", "name", "pitch", "yaw"})
LIGHT_KEYS = frozenset({"id", "direction", "color", "intensity", "cast_shadows", "shadow_softness", "shadow_strength"})
MATERIAL_KEYS = frozenset({"id", "name", "effect", "effect_version", "params", "fallback"})
PART_KEYS = frozenset({"id", "name", "kind", "fill_rule", "normal_field", "stroke", "material", "locked", "hidden", "clip", "views"})
CLIP_KEYS = frozenset({"part", "mode"})
STROKE_KEYS = frozenset({"width", "color", "cap", "join"})
PART_VIEW_KEYS = frozenset({"view", "visible", "fill", "material", "depth", "anchor", "paths", "constraints"})
PATH_KEYS = frozenset({"closed", "points"})
CONSTRAINT_KEYS = frozenset({"id", "kind", "flip", "path"})

DEFAULT_FILL = (0.8, 0.8, 0.8, 1.0)
DEFAULT_LIGHT = {"id": "key", "direction": [0.4, 0.5, 0.77], "color": [1.0, 1.0, 1.0], "intensity": 1.0}


class _Reader:
    """Typed access to JSON values that raises with the file and JSON path on any fault."""

    def __init__(self, where: str) -> None:
        self.where = where
        self.total_points = 0

    def fail(self, steps: Steps, problem: str) -> None:
        raise S25DFormatError(f"{self.where}: {format_path(steps)}: {problem}")

    def object(self, value: Any, steps: Steps, known: frozenset[str]) -> tuple[dict[str, Any], dict[str, Any]]:
        """The object and a deep copy of its unknown members (its extras)."""
        if not isinstance(value, dict):
            self.fail(steps, f"must be an object, got {_kind(value)}")
        extras = {key: copy.deepcopy(item) for key, item in value.items() if key not in known}
        return value, extras

    def get(self, obj: dict[str, Any], key: str, steps: Steps, default: Any) -> Any:
        if key not in obj:
            if default is _REQUIRED:
                self.fail(steps + (key,), "missing")
            return default
        return obj[key]

    def number(self, obj: dict, key: str, steps: Steps, default: Any = _REQUIRED, lo: float = -limits.MAX_COORDINATE,
               hi: float = limits.MAX_COORDINATE, nullable: bool = False) -> Any:
        value = self.get(obj, key, steps, default)
        if value is default and key not in obj:
            return value
        if value is None and nullable:
            return None
        return self.check_number(value, steps + (key,), lo, hi)

    def check_number(self, value: Any, steps: Steps, lo: float, hi: float) -> float:
        if type(value) not in _NUMBER:
            self.fail(steps, f"must be a number, got {_kind(value)}")
        try:
            number = float(value)
        except OverflowError:
            number = math.inf
        if not lo <= number <= hi:
            self.fail(steps, f"{value!r:.30} is out of range [{_num(lo)}, {_num(hi)}]")
        return number

    def string(self, obj: dict, key: str, steps: Steps, default: Any = "", max_chars: int = limits.MAX_STRING_CHARS,
               nullable: bool = False) -> Any:
        value = self.get(obj, key, steps, default)
        if value is None and nullable:
            return None
        if not isinstance(value, str):
            self.fail(steps + (key,), f"must be a string, got {_kind(value)}")
        if len(value) > max_chars:
            self.fail(steps + (key,), f"{len(value)} characters is over the limit of {max_chars}")
        return value

    def ident(self, obj: dict, key: str, steps: Steps) -> str:
        value = self.string(obj, key, steps, _REQUIRED, limits.MAX_ID_CHARS)
        if not value:
            self.fail(steps + (key,), "must not be empty")
        return value

    def boolean(self, obj: dict, key: str, steps: Steps, default: bool) -> bool:
        value = self.get(obj, key, steps, default)
        if not isinstance(value, bool):
            self.fail(steps + (key,), f"must be true or false, got {_kind(value)}")
        return value

    def choice(self, obj: dict, key: str, steps: Steps, default: str, choices: tuple[str, ...]) -> Any:
        value = self.get(obj, key, steps, default)
        if value not in choices or not isinstance(value, str):
            self.fail(steps + (key,), f"must be one of {', '.join(choices)}, got {value!r:.40}")
        return value

    def vector(self, obj: dict, key: str, steps: Steps, default: Any, size: int, lo: float, hi: float,
               nullable: bool = False) -> Any:
        value = self.get(obj, key, steps, default)
        if value is default and key not in obj:
            return value
        if value is None and nullable:
            return None
        if not isinstance(value, list) or len(value) != size:
            self.fail(steps + (key,), f"must be an array of {size} numbers, got {_kind(value)}")
        return tuple(self.check_number(item, steps + (key, i), lo, hi) for i, item in enumerate(value))

    def array(self, obj: dict, key: str, steps: Steps, max_items: int, default: Any = ()) -> list[Any]:
        value = self.get(obj, key, steps, list(default) if default is not _REQUIRED else _REQUIRED)
        if not isinstance(value, list):
            self.fail(steps + (key,), f"must be an array, got {_kind(value)}")
        if len(value) > max_items:
            self.fail(steps + (key,), f"{len(value)} items is over the limit of {max_items}")
        return value

    def reference(self, obj: dict, key: str, steps: Steps, targets: dict[str, Any] | set[str], what: str) -> str | None:
        value = self.string(obj, key, steps, None, limits.MAX_ID_CHARS, nullable=True)
        if value is not None and value not in targets:
            self.fail(steps + (key,), f"names {what} {value!r} that is not in the document")
        return value

    def unique(self, seen: dict[str, int], value: str, steps: Steps, collection: str) -> None:
        if value in seen:
            self.fail(steps, f"duplicate id {value!r} (also {collection}[{seen[value]}])")
        seen[value] = steps[-2] if isinstance(steps[-2], int) else 0


def _kind(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return f"the number {value!r:.30}"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return f"an array of {len(value)}"
    return "an object"


def _num(value: float) -> str:
    return f"{value:g}"


def document_from_json(data: Any, source: str = "file") -> Document:
    """The Document described by a parsed document.json; S25DFormatError on any fault.

    ``source`` names the file in messages. Older minor versions are migrated first.
    """
    where = f"{source}: document.json"
    reader = _Reader(where)
    if not isinstance(data, dict):
        reader.fail((), f"must be an object, got {_kind(data)}")
    data = migrate(data, where)
    obj, extras = reader.object(data, (), DOCUMENT_KEYS)
    reader.string(obj, "generator", (), "")
    doc = Document(
        name=reader.string(obj, "name", ()),
        background=reader.vector(obj, "background", (), (1.0, 1.0, 1.0, 0.0), 4, 0.0, 1.0),
        light_space=reader.choice(obj, "light_space", (), "view", ("view", "model")),
        extras=extras,
    )
    doc.key_views = _read_key_views(reader, obj)
    doc.lights = _read_lights(reader, obj)
    doc.materials = _read_materials(reader, obj)
    view_ids = {view.id for view in doc.key_views}
    parts_seen: dict[str, int] = {}
    for index, item in enumerate(reader.array(obj, "parts", (), limits.MAX_PARTS)):
        part = _read_part(reader, item, ("parts", index), view_ids, doc.materials)
        reader.unique(parts_seen, part.id, ("parts", index, "id"), "parts")
        doc.parts.append(part)
    _check_clips(reader, doc.parts)
    return doc


def _check_clips(reader: _Reader, parts: list[Part]) -> None:
    """Every clip names another part of the document, and no chain of clips comes back to
    where it started (model/clips.py)."""
    index_of = {part.id: index for index, part in enumerate(parts)}
    targets = clip_targets(parts)
    for index, part in enumerate(parts):
        if part.clip is None:
            continue
        steps: Steps = ("parts", index, "clip", "part")
        if part.clip.part not in index_of:
            reader.fail(steps, f"names part {part.clip.part!r} that is not in the document")
        cycle = cycle_through(targets, part.id)
        if cycle is not None:
            reader.fail(steps, "clips form a cycle: " + " -> ".join(cycle))


def _read_key_views(reader: _Reader, obj: dict) -> list[KeyView]:
    views: list[KeyView] = []
    seen: dict[str, int] = {}
    orientations: dict[tuple[float, float], int] = {}
    for index, item in enumerate(reader.array(obj, "key_views", (), limits.MAX_KEY_VIEWS)):
        steps: Steps = ("key_views", index)
        value, extras = reader.object(item, steps, KEY_VIEW_KEYS)
        view = KeyView(
            id=reader.ident(value, "id", steps),
            name=reader.string(value, "name", steps),
            pitch=reader.number(value, "pitch", steps, 0.0, -90.0, 90.0),
            yaw=reader.number(value, "yaw", steps, 0.0, -180.0, 180.0),
            extras=extras,
        )
        reader.unique(seen, view.id, steps + ("id",), "key_views")
        orientation = (view.pitch, view.yaw % 360.0)
        if orientation in orientations:
            reader.fail(steps, f"same pitch and yaw as key_views[{orientations[orientation]}]")
        orientations[orientation] = index
        views.append(view)
    return views


def _read_lights(reader: _Reader, obj: dict) -> list[Light]:
    lights: list[Light] = []
    seen: dict[str, int] = {}
    for index, item in enumerate(reader.array(obj, "lights", (), limits.MAX_LIGHTS, [DEFAULT_LIGHT])):
        steps: Steps = ("lights", index)
        value, extras = reader.object(item, steps, LIGHT_KEYS)
        light = Light(
            id=reader.ident(value, "id", steps),
            direction=reader.vector(value, "direction", steps, (0.4, 0.5, 0.77), 3, -limits.MAX_COORDINATE, limits.MAX_COORDINATE),
            color=reader.vector(value, "color", steps, (1.0, 1.0, 1.0), 3, 0.0, 1.0),
            intensity=reader.number(value, "intensity", steps, 1.0, 0.0, limits.MAX_INTENSITY),
            cast_shadows=reader.boolean(value, "cast_shadows", steps, False),
            shadow_softness=reader.number(value, "shadow_softness", steps, 0.3, 0.0, 1.0),
            shadow_strength=reader.number(value, "shadow_strength", steps, 1.0, 0.0, 1.0),
            extras=extras,
        )
        if not any(light.direction):
            reader.fail(steps + ("direction",), "must not be the zero vector")
        reader.unique(seen, light.id, steps + ("id",), "lights")
        lights.append(light)
    return lights


def _read_materials(reader: _Reader, obj: dict) -> dict[str, Material]:
    materials: dict[str, Material] = {}
    seen: dict[str, int] = {}
    for index, item in enumerate(reader.array(obj, "materials", (), limits.MAX_MATERIALS)):
        steps: Steps = ("materials", index)
        value, extras = reader.object(item, steps, MATERIAL_KEYS)
        params = reader.get(value, "params", steps, {})
        if not isinstance(params, dict):
            reader.fail(steps + ("params",), f"must be an object, got {_kind(params)}")
        material = Material(
            id=reader.ident(value, "id", steps),
            effect=reader.ident(value, "effect", steps),
            name=reader.string(value, "name", steps),
            params=copy.deepcopy(params),
            effect_version=reader.string(value, "effect_version", steps, "", limits.MAX_ID_CHARS),
            fallback=reader.vector(value, "fallback", steps, DEFAULT_FILL, 4, 0.0, 1.0),
            extras=extras,
        )
        reader.unique(seen, material.id, steps + ("id",), "materials")
        materials[material.id] = material
    return materials


def _read_part(reader: _Reader, item: Any, steps: Steps, view_ids: set[str], materials: dict[str, Material]) -> Part:
    value, extras = reader.object(item, steps, PART_KEYS)
    part = Part(
        id=reader.ident(value, "id", steps),
        name=reader.string(value, "name", steps),
        kind=reader.choice(value, "kind", steps, "fill", ("fill", "stroke")),
        fill_rule=reader.choice(value, "fill_rule", steps, "nonzero", ("nonzero", "evenodd")),
        normal_field=reader.choice(value, "normal_field", steps, "paper", NORMAL_FIELDS),
        material=reader.reference(value, "material", steps, materials, "material"),
        locked=reader.boolean(value, "locked", steps, False),
        hidden=reader.boolean(value, "hidden", steps, False),
        extras=extras,
    )
    stroke = reader.get(value, "stroke", steps, None)
    if stroke is not None:
        part.stroke = _read_stroke(reader, stroke, steps + ("stroke",))
    clip = reader.get(value, "clip", steps, None)
    if clip is not None:
        part.clip = _read_clip(reader, clip, steps + ("clip",))
    for index, entry in enumerate(reader.array(value, "views", steps, limits.MAX_KEY_VIEWS)):
        view_steps = steps + ("views", index)
        view_id, part_view = _read_part_view(reader, entry, view_steps, view_ids, materials)
        if view_id in part.views:
            reader.fail(view_steps + ("view",), f"key view {view_id!r} is listed twice in this part")
        part.views[view_id] = part_view
    return part


def _read_clip(reader: _Reader, item: Any, steps: Steps) -> Clip:
    """A part's clip; whether its part exists is checked once every part is read."""
    value, extras = reader.object(item, steps, CLIP_KEYS)
    return Clip(
        part=reader.ident(value, "part", steps),
        mode=reader.choice(value, "mode", steps, "inside", ("inside", "outside")),
        extras=extras,
    )


def _read_stroke(reader: _Reader, item: Any, steps: Steps) -> Stroke:
    value, extras = reader.object(item, steps, STROKE_KEYS)
    return Stroke(
        width=reader.number(value, "width", steps, 2.0, 0.0, limits.MAX_COORDINATE),
        color=reader.vector(value, "color", steps, (0.0, 0.0, 0.0, 1.0), 4, 0.0, 1.0),
        cap=reader.choice(value, "cap", steps, "round", ("butt", "round", "square")),
        join=reader.choice(value, "join", steps, "round", ("miter", "round", "bevel")),
        extras=extras,
    )


def _read_part_view(reader: _Reader, item: Any, steps: Steps, view_ids: set[str],
                    materials: dict[str, Material]) -> tuple[str, PartView]:
    value, extras = reader.object(item, steps, PART_VIEW_KEYS)
    view_id = reader.ident(value, "view", steps)
    if view_id not in view_ids:
        reader.fail(steps + ("view",), f"names key view {view_id!r} that is not in the document")
    paths_json = reader.array(value, "paths", steps, limits.MAX_PATHS_PER_VIEW, _REQUIRED)
    if not paths_json:
        reader.fail(steps + ("paths",), "needs at least one path")
    part_view = PartView(
        paths=[_read_path(reader, path, steps + ("paths", i), True) for i, path in enumerate(paths_json)],
        visible=reader.boolean(value, "visible", steps, True),
        fill=reader.vector(value, "fill", steps, DEFAULT_FILL, 4, 0.0, 1.0),
        material=reader.reference(value, "material", steps, materials, "material"),
        depth=reader.number(value, "depth", steps, None, nullable=True),
        anchor=reader.vector(value, "anchor", steps, None, 2, -limits.MAX_COORDINATE, limits.MAX_COORDINATE, nullable=True),
        extras=extras,
    )
    seen: dict[str, int] = {}
    for index, entry in enumerate(reader.array(value, "constraints", steps, limits.MAX_CONSTRAINTS_PER_VIEW)):
        constraint_steps = steps + ("constraints", index)
        constraint = _read_constraint(reader, entry, constraint_steps)
        reader.unique(seen, constraint.id, constraint_steps + ("id",), "constraints")
        part_view.constraints.append(constraint)
    return view_id, part_view


def _read_constraint(reader: _Reader, item: Any, steps: Steps) -> ShadingConstraint:
    value, extras = reader.object(item, steps, CONSTRAINT_KEYS)
    return ShadingConstraint(
        id=reader.ident(value, "id", steps),
        path=_read_path(reader, reader.get(value, "path", steps, _REQUIRED), steps + ("path",), False),
        kind=reader.choice(value, "kind", steps, "crease", ("crease", "ridge")),
        flip=reader.boolean(value, "flip", steps, False),
        extras=extras,
    )


def _read_path(reader: _Reader, item: Any, steps: Steps, closed_default: bool) -> BezierPath:
    value, extras = reader.object(item, steps, PATH_KEYS)
    closed = reader.boolean(value, "closed", steps, closed_default)
    points = reader.array(value, "points", steps, limits.MAX_POINTS_PER_PATH, _REQUIRED)
    count = len(points)
    if closed and (count < 3 or count % 3):
        reader.fail(steps + ("points",), f"a closed path needs 3 control points per segment (3, 6, 9, ...), got {count}")
    if not closed and (count < 4 or (count - 1) % 3):
        reader.fail(steps + ("points",), f"an open path needs 3 control points per segment plus 1 (4, 7, 10, ...), got {count}")
    reader.total_points += count
    if reader.total_points > limits.MAX_TOTAL_POINTS:
        reader.fail(steps + ("points",), f"the document has more than {limits.MAX_TOTAL_POINTS} control points")
    return BezierPath(_read_points(reader, points, steps + ("points",)), closed, extras)


def _read_points(reader: _Reader, points: list[Any], steps: Steps) -> np.ndarray:
    for index, point in enumerate(points):
        if type(point) is not list or len(point) != 2 or type(point[0]) not in _NUMBER or type(point[1]) not in _NUMBER:
            reader.fail(steps + (index,), f"must be an array of 2 numbers, got {_kind(point)}")
    try:
        array = np.array(points, dtype=np.float64).reshape(-1, 2)
    except OverflowError:
        array = np.array([[_clamp(x), _clamp(y)] for x, y in points], dtype=np.float64).reshape(-1, 2)
    bad = ~(np.abs(array) <= limits.MAX_COORDINATE)
    if bad.any():
        index, axis = (int(i) for i in np.argwhere(bad)[0])
        reader.check_number(points[index][axis], steps + (index, axis), -limits.MAX_COORDINATE, limits.MAX_COORDINATE)
    return array


def _clamp(value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf


def document_to_json(doc: Document) -> dict[str, Any]:
    """The document.json dict of a Document (current format version, extras written back)."""
    out: dict[str, Any] = {
        "format_version": version_text(CURRENT),
        "generator": f"s25d {s25d.__version__}",
        "name": doc.name,
        "background": _floats(doc.background),
        "light_space": doc.light_space,
        "key_views": [
            _with_extras({"id": v.id, "name": v.name, "pitch": float(v.pitch), "yaw": float(v.yaw)}, v.extras)
            for v in doc.key_views
        ],
        "lights": [
            _with_extras({"id": light.id, "direction": _floats(light.direction), "color": _floats(light.color),
                          "intensity": float(light.intensity), **_shadow_fields(light)}, light.extras)
            for light in doc.lights
        ],
        "materials": [_material_json(material) for material in doc.materials.values()],
        "parts": [_part_json(part) for part in doc.parts],
    }
    return _with_extras(out, doc.extras)


def _material_json(material: Material) -> dict[str, Any]:
    return _with_extras({
        "id": material.id,
        "name": material.name,
        "effect": material.effect,
        "effect_version": material.effect_version,
        "params": plain_json(material.params),
        "fallback": _floats(material.fallback),
    }, material.extras)


def _part_json(part: Part) -> dict[str, Any]:
    stroke = None
    if part.stroke is not None:
        s = part.stroke
        stroke = _with_extras({"width": float(s.width), "color": _floats(s.color), "cap": s.cap, "join": s.join}, s.extras)
    return _with_extras({
        "id": part.id,
        "name": part.name,
        "kind": part.kind,
        "fill_rule": part.fill_rule,
        "normal_field": part.normal_field,
        "stroke": stroke,
        "material": part.material,
        "locked": bool(part.locked),
        "hidden": bool(part.hidden),
        "clip": None if part.clip is None else _with_extras({"part": part.clip.part, "mode": part.clip.mode}, part.clip.extras),
        "views": [_part_view_json(view_id, view) for view_id, view in part.views.items()],
    }, part.extras)


def _part_view_json(view_id: str, view: PartView) -> dict[str, Any]:
    return _with_extras({
        "view": view_id,
        "visible": bool(view.visible),
        "fill": _floats(view.fill),
        "material": view.material,
        "depth": None if view.depth is None else float(view.depth),
        "anchor": None if view.anchor is None else _floats(view.anchor),
        "paths": [_path_json(path) for path in view.paths],
        "constraints": [
            _with_extras({"id": c.id, "kind": c.kind, "flip": bool(c.flip), "path": _path_json(c.path)}, c.extras)
            for c in view.constraints
        ],
    }, view.extras)


def _path_json(path: BezierPath) -> dict[str, Any]:
    return _with_extras({"closed": bool(path.closed), "points": np.asarray(path.points, dtype=np.float64).tolist()}, path.extras)


def _floats(values: Any) -> list[float]:
    return [float(v) for v in values]


def _shadow_fields(light: Light) -> dict[str, Any]:
    """A light's shadow members (1.1), written only when it casts shadows or they differ from the
    defaults, so that a file without shadows reads as it did in 1.0."""
    default = Light(light.id)
    fields = {"cast_shadows": bool(light.cast_shadows), "shadow_softness": float(light.shadow_softness),
              "shadow_strength": float(light.shadow_strength)}
    if fields == {"cast_shadows": default.cast_shadows, "shadow_softness": default.shadow_softness,
                  "shadow_strength": default.shadow_strength}:
        return {}
    return fields


def _with_extras(known: dict[str, Any], extras: dict[str, Any]) -> dict[str, Any]:
    """Known fields first, then the unknown ones read from a file, unchanged."""
    for key, value in extras.items():
        if key not in known:
            known[key] = plain_json(value)
    return known


def plain_json(value: Any) -> Any:
    """A deep copy of ``value`` made of JSON types only (tuples and numpy values converted)."""
    if isinstance(value, dict):
        return {str(key): plain_json(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain_json(item) for item in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value
