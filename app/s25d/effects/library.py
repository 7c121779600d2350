"""The material library: every installed effect's presets plus the user's own materials.

User materials are one JSON file each in ``<data dir>/materials/`` (platformdirs' user data
folder for "s25d"; ``S25D_DATA_DIR`` overrides it, e.g. for tests). A file reads::

    {"s25d_material": "1.0", "id": "user.red-plastic", "name": "Red plastic",
     "effect": "s25d.phong", "effect_version": "1.0.0",
     "params": {"color": [0.8, 0.3, 0.25, 1.0]}, "fallback": [0.8, 0.3, 0.25, 1.0]}

the same fields as a material inside a ``.s25d`` file, so a material moves between files and
the library unchanged. Presets are read-only; everything the editor does to the library
goes through ``MaterialLibrary`` (save-as-new, update, rename, duplicate, delete, import,
export). Bad files never stop the library: they are skipped and listed in ``messages``;
parameter values are clamped or refused as ``s25d.effects.params`` documents.
"""
from __future__ import annotations

import json
import os
import re
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import platformdirs

from s25d.effects.params import coerce_params, parse_color
from s25d.effects.spec import EffectSpec, Preset
from s25d.errors import S25DError, S25DFormatError
from s25d.model.document import RGBA, Material

DATA_DIR_ENV = "S25D_DATA_DIR"
FORMAT_KEY = "s25d_material"
FORMAT_VERSION = "1.0"
MAX_FILE_BYTES = 1_000_000
USER_PREFIX = "user."
PRESET_PREFIX = "preset."
GREY: RGBA = (0.8, 0.8, 0.8, 1.0)


class EffectLookup(Protocol):
    """What the library needs of the effect registry."""

    def get(self, effect_id: str) -> EffectSpec | None: ...

    def all(self) -> list[EffectSpec]: ...


def data_dir() -> Path:
    """s25d's user data folder (``S25D_DATA_DIR`` or platformdirs' user data dir)."""
    override = os.environ.get(DATA_DIR_ENV)
    return Path(override) if override else Path(platformdirs.user_data_dir("s25d", appauthor=False))


def materials_dir() -> Path:
    """Where user materials are stored, one JSON file each."""
    return data_dir() / "materials"


@dataclass
class LibraryEntry:
    """One material of the library; ``builtin`` entries are presets and cannot be changed."""

    id: str
    name: str
    effect: str
    params: dict[str, Any] = field(default_factory=dict)
    effect_version: str = ""
    fallback: RGBA = (0.8, 0.8, 0.8, 1.0)
    builtin: bool = False
    path: Path | None = None
    extras: dict[str, Any] = field(default_factory=dict)

    def to_material(self, material_id: str) -> Material:
        """A document material with this entry's effect and values (copied)."""
        return Material(material_id, self.effect, self.name, json.loads(json.dumps(self.params)),
                        self.effect_version, self.fallback, dict(self.extras))

    def to_json(self) -> dict[str, Any]:
        return {
            FORMAT_KEY: FORMAT_VERSION, "id": self.id, "name": self.name, "effect": self.effect,
            "effect_version": self.effect_version, "params": _plain(self.params),
            "fallback": list(self.fallback), **self.extras,
        }


def _plain(value: Any) -> Any:
    """JSON-ready copy: tuples become lists."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _slug(name: str) -> str:
    slug = re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")
    return slug[:40] or "material"


def _fallback_of(spec: EffectSpec | None, params: dict[str, Any], preset: Preset | None = None) -> RGBA:
    """A material's fallback colour: the preset's ``fallback``, else its ``color`` parameter,
    else its first colour parameter, else grey."""
    value = preset.fallback if preset is not None else None
    if value is None and spec is not None:
        colours = [param.name for param in spec.parameters if param.type == "color"]
        name = "color" if "color" in colours else next(iter(colours), None)
        value = params.get(name, spec.defaults()[name]) if name else None
    elif value is None:
        value = params.get("color")
    try:
        return parse_color(value) if value is not None else GREY
    except ValueError:
        return GREY


def _write_json(path: Path, data: dict[str, Any]) -> None:
    """Write atomically: a temporary file in the same folder, then a rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temp = tempfile.mkstemp(prefix=".tmp-", suffix=".json", dir=path.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            json.dump(data, out, indent=2, ensure_ascii=False)
            out.write("\n")
        os.replace(temp, path)
    except BaseException:
        Path(temp).unlink(missing_ok=True)
        raise


class MaterialLibrary:
    """Presets of the installed effects and the user's materials in ``folder``."""

    def __init__(self, effects: EffectLookup, folder: Path | str | None = None) -> None:
        self.effects = effects
        self.folder = Path(folder) if folder is not None else materials_dir()
        self.messages: list[str] = []
        self._presets: dict[str, LibraryEntry] = {}
        self._user: dict[str, LibraryEntry] = {}
        self.refresh()

    def refresh(self) -> None:
        """Re-read the presets and the folder (files changed by another program)."""
        self.messages = []
        self._presets = {entry.id: entry for entry in self._preset_entries(self.effects.all())}
        self._user = {}
        if self.folder.is_dir():
            for path in sorted(self.folder.glob("*.json")):
                try:
                    entry = self.read_file(path)
                except S25DFormatError as error:
                    self.messages.append(f"{error}: skipped")
                    continue
                if entry.id in self._user or entry.id in self._presets:
                    self.messages.append(f"{path}: id: {entry.id!r} is used by another material: skipped")
                    continue
                self._user[entry.id] = entry

    @staticmethod
    def _preset_entries(specs: Iterable[EffectSpec]) -> list[LibraryEntry]:
        entries = []
        for spec in specs:
            presets = spec.presets or []
            if not presets:
                entries.append(LibraryEntry(f"{PRESET_PREFIX}{spec.id}", spec.name, spec.id, spec.defaults(),
                                            spec.version, _fallback_of(spec, {}), builtin=True))
            for preset in presets:
                values, _ = coerce_params(spec, preset.params)
                entries.append(LibraryEntry(f"{PRESET_PREFIX}{preset.id}", preset.name, spec.id, values,
                                            spec.version, _fallback_of(spec, values, preset), builtin=True))
        return entries

    def entries(self) -> list[LibraryEntry]:
        """Presets (in effect order) then user materials (by name)."""
        return self.presets() + self.user_materials()

    def presets(self) -> list[LibraryEntry]:
        return list(self._presets.values())

    def user_materials(self) -> list[LibraryEntry]:
        return sorted(self._user.values(), key=lambda entry: entry.name.lower())

    def get(self, entry_id: str) -> LibraryEntry:
        entry = self._presets.get(entry_id) or self._user.get(entry_id)
        if entry is None:
            raise S25DError(f"material library: no material {entry_id!r}")
        return entry

    def _user_entry(self, entry_id: str) -> LibraryEntry:
        entry = self.get(entry_id)
        if entry.builtin:
            raise S25DError(f"material library: {entry.name!r} is a preset of {entry.effect} and cannot be changed "
                            "(duplicate it first)")
        return entry

    def _new_id(self, name: str) -> str:
        base = f"{USER_PREFIX}{_slug(name)}"
        candidate, number = base, 2
        while candidate in self._user or (self.folder / f"{candidate}.json").exists():
            candidate, number = f"{base}-{number}", number + 1
        return candidate

    def _store(self, entry: LibraryEntry) -> LibraryEntry:
        entry.path = self.folder / f"{entry.id}.json"
        _write_json(entry.path, entry.to_json())
        self._user[entry.id] = entry
        return entry

    def save_as_new(self, material: Material, name: str | None = None) -> LibraryEntry:
        """Store a document material as a new user material (values copied, checked)."""
        name = (name or material.name or "Material").strip()
        spec = self.effects.get(material.effect)
        params = dict(material.params)
        if spec is not None:
            params = self._checked(spec, params, f"material {name!r}")
        entry = LibraryEntry(self._new_id(name), name, material.effect, _plain(params),
                             material.effect_version or (spec.version if spec else ""),
                             tuple(material.fallback), extras=dict(material.extras))  # type: ignore[arg-type]
        return self._store(entry)

    def _checked(self, spec: EffectSpec, params: dict[str, Any], where: str) -> dict[str, Any]:
        """Values clamped or defaulted by the schema (messages kept); undeclared ones stay as they are."""
        values, messages = coerce_params(spec, params, where)
        self.messages.extend(messages)
        kept = {name: value for name, value in params.items() if name not in values}
        return {**values, **kept}

    def update(self, entry_id: str, params: dict[str, Any]) -> LibraryEntry:
        """Replace a user material's parameter values (the editor's "save")."""
        entry = self._user_entry(entry_id)
        spec = self.effects.get(entry.effect)
        values = dict(params)
        if spec is not None:
            values = self._checked(spec, values, f"material {entry.name!r}")
        entry.params = _plain(values)
        return self._store(entry)

    def rename(self, entry_id: str, name: str) -> LibraryEntry:
        """Give a user material a new display name (its id and file stay)."""
        if not name.strip():
            raise S25DError("material library: a material needs a name")
        entry = self._user_entry(entry_id)
        entry.name = name.strip()
        return self._store(entry)

    def duplicate(self, entry_id: str, name: str | None = None) -> LibraryEntry:
        """A new user material copying any entry (a preset too)."""
        source = self.get(entry_id)
        name = name or f"{source.name} copy"
        copy = LibraryEntry(self._new_id(name), name, source.effect, json.loads(json.dumps(_plain(source.params))),
                            source.effect_version, source.fallback, extras=dict(source.extras))
        return self._store(copy)

    def delete(self, entry_id: str) -> None:
        """Remove a user material and its file."""
        entry = self._user_entry(entry_id)
        if entry.path is not None:
            entry.path.unlink(missing_ok=True)
        del self._user[entry_id]

    def export(self, entry_id: str, path: Path | str) -> Path:
        """Write any entry to a material file someone else can import."""
        target = Path(path)
        entry = self.get(entry_id)
        data = entry.to_json()
        if entry.builtin:
            data["id"] = f"{USER_PREFIX}{_slug(entry.name)}"
        _write_json(target, data)
        return target

    def import_file(self, path: Path | str) -> LibraryEntry:
        """Add a material file to the library (a new id if its id is taken)."""
        entry = self.read_file(Path(path))
        if entry.id in self._user or entry.id in self._presets or not entry.id.startswith(USER_PREFIX):
            entry.id = self._new_id(entry.name)
        return self._store(entry)

    def read_file(self, path: Path) -> LibraryEntry:
        """Parse and check one material file; S25DFormatError names the file and the field."""
        try:
            if path.stat().st_size > MAX_FILE_BYTES:
                raise S25DFormatError(f"{path}: larger than {MAX_FILE_BYTES} bytes")
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError) as error:
            raise S25DFormatError(f"{path}: cannot read: {error}") from None
        except json.JSONDecodeError as error:
            raise S25DFormatError(f"{path}: not JSON: line {error.lineno}: {error.msg}") from None
        return self._entry_from_json(data, path)

    def _entry_from_json(self, data: Any, path: Path) -> LibraryEntry:
        if not isinstance(data, dict):
            raise S25DFormatError(f"{path}: a material file holds one JSON object")
        version = data.get(FORMAT_KEY)
        if not isinstance(version, str) or not version.startswith("1."):
            raise S25DFormatError(f"{path}: {FORMAT_KEY}: expected \"1.x\", found {version!r}")
        for key in ("name", "effect"):
            if not isinstance(data.get(key), str) or not data[key].strip():
                raise S25DFormatError(f"{path}: {key}: must be a non-empty string")
        entry_id = data.get("id", f"{USER_PREFIX}{_slug(data['name'])}")
        if not isinstance(entry_id, str) or not re.fullmatch(r"[A-Za-z0-9._-]{1,80}", entry_id):
            raise S25DFormatError(f"{path}: id: {entry_id!r} is not a valid material id")
        params = data.get("params", {})
        if not isinstance(params, dict):
            raise S25DFormatError(f"{path}: params: must be an object")
        try:
            fallback = parse_color(data.get("fallback", (0.8, 0.8, 0.8, 1.0)))
        except ValueError as error:
            raise S25DFormatError(f"{path}: fallback: {error}") from None
        effect_version = data.get("effect_version", "")
        if not isinstance(effect_version, str):
            raise S25DFormatError(f"{path}: effect_version: must be a string")
        spec = self.effects.get(data["effect"])
        if spec is None:
            self.messages.append(f"{path}: effect: {data['effect']!r} is not installed: "
                                 "the material is kept and drawn with its fallback colour")
        else:
            params = self._checked(spec, params, str(path))
        known = {FORMAT_KEY, "id", "name", "effect", "effect_version", "params", "fallback"}
        extras = {key: value for key, value in data.items() if key not in known}
        return LibraryEntry(entry_id, data["name"].strip(), data["effect"], _plain(params), effect_version,
                            fallback, path=path, extras=extras)
