"""The material library: presets of every effect, user materials as one JSON file each."""
from __future__ import annotations

import json

import pytest

from s25d.effects.library import MaterialLibrary, data_dir, materials_dir
from s25d.errors import S25DError, S25DFormatError
from s25d.model.document import Material
from s25d.plugin_host.manager import load_effects


@pytest.fixture(scope="module")
def registry():
    return load_effects(disable="third-party")


@pytest.fixture
def library(registry, tmp_path, monkeypatch) -> MaterialLibrary:
    monkeypatch.setenv("S25D_DATA_DIR", str(tmp_path / "data"))
    return MaterialLibrary(registry)


def test_data_dir_follows_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("S25D_DATA_DIR", str(tmp_path))
    assert data_dir() == tmp_path and materials_dir() == tmp_path / "materials"
    monkeypatch.delenv("S25D_DATA_DIR")
    assert "s25d" in str(data_dir())


def test_presets_cover_every_installed_effect(library, registry):
    effects = {entry.effect for entry in library.presets()}
    assert effects == {spec.id for spec in registry.all()}
    entry = library.get("preset.s25d.phong.glossy_blue")
    assert entry.builtin and entry.params["rim"] is True and entry.params["shininess"] == 90.0
    assert entry.params["ambient"] == 0.2, "preset values not given come from the defaults"


def test_a_preset_sets_its_fallback_colour(tmp_path):
    from s25d.effects import EffectSpec, Param, Preset
    from s25d.plugin_host import hookimpl

    class Plugin:
        @hookimpl
        def s25d_register_effects(self):
            sphere = "vec4 effect_sphere(vec3 n, vec3 v) { return p_ink; }"
            return [EffectSpec(id="acme.ink", name="Ink", version="1.0.0", sphere_glsl=sphere,
                               parameters=[Param("ink", "color", (0.1, 0.2, 0.9, 1.0))],
                               presets=[Preset("acme.ink.red", "Red", {"ink": (1.0, 0.0, 0.0, 1.0)}),
                                        Preset("acme.ink.paper", "Paper", fallback=(0.9, 0.85, 0.7))]),
                    EffectSpec(id="acme.bad", name="Bad", version="1.0.0", sphere_glsl=sphere,
                               parameters=[Param("ink", "color", (0.1, 0.2, 0.9, 1.0))],
                               presets=[Preset("acme.bad.x", "X", fallback=(2.0, 0.0, 0.0))])]

    registry = load_effects(disable="all", plugins=[("acme", Plugin())])
    [line] = registry.report
    assert line.startswith("plugin 'acme': effect 'acme.bad' disabled: presets.acme.bad.x.fallback: "
                           "[2.0, 0.0, 0.0, 1.0] has channels outside [0, 1] (test_library.py:")
    library = MaterialLibrary(registry, tmp_path)
    assert library.get("preset.acme.ink.paper").fallback == (0.9, 0.85, 0.7, 1.0), "the preset's own fallback"
    assert library.get("preset.acme.ink.red").fallback == (1.0, 0.0, 0.0, 1.0), "else its first colour parameter"
    assert library.get("preset.acme.ink.red").to_material("m").fallback == (1.0, 0.0, 0.0, 1.0)


def test_save_as_new_writes_one_json_file(library):
    material = Material("m1", "s25d.phong", "Shiny", {"color": [0.1, 0.2, 0.3, 1.0], "shininess": 64.0})
    entry = library.save_as_new(material, "My red")
    assert entry.id == "user.my-red" and entry.path == library.folder / "user.my-red.json"
    data = json.loads(entry.path.read_text())
    assert data["s25d_material"] == "1.0" and data["effect"] == "s25d.phong" and data["name"] == "My red"
    assert data["params"]["shininess"] == 64.0
    assert [e.id for e in MaterialLibrary(library.effects).user_materials()] == ["user.my-red"]
    second = library.save_as_new(material, "My red")
    assert second.id == "user.my-red-2"


def test_rename_duplicate_delete(library):
    entry = library.duplicate("preset.s25d.cartoon.orange")
    assert entry.name == "Orange cel copy" and not entry.builtin
    renamed = library.rename(entry.id, "Sunset cel")
    assert renamed.id == entry.id and json.loads(entry.path.read_text())["name"] == "Sunset cel"
    copy = library.duplicate(entry.id, "Sunset cel 2")
    assert copy.params == entry.params and copy.path != entry.path
    library.delete(entry.id)
    assert not entry.path.exists()
    assert [e.name for e in MaterialLibrary(library.effects).user_materials()] == ["Sunset cel 2"]


def test_presets_cannot_be_changed(library):
    with pytest.raises(S25DError, match="is a preset of s25d.phong and cannot be changed"):
        library.rename("preset.s25d.phong.red_plastic", "x")
    with pytest.raises(S25DError):
        library.delete("preset.s25d.phong.red_plastic")
    with pytest.raises(S25DError, match="no material 'nope'"):
        library.get("nope")


def test_update_clamps_with_a_message(library):
    entry = library.save_as_new(Material("m", "s25d.cartoon", "Cel"))
    library.update(entry.id, {"bands": 40})
    assert json.loads(entry.path.read_text())["params"]["bands"] == 8
    assert any("params.bands: 40 is out of range [2, 8]: clamped to 8" in m for m in library.messages)


def test_export_and_import_round_trip(library, tmp_path):
    out = library.export("preset.s25d.envmap.gold", tmp_path / "gold.json")
    other = MaterialLibrary(library.effects, tmp_path / "other")
    entry = other.import_file(out)
    assert entry.name == "Gold" and entry.effect == "s25d.envmap" and entry.id == "user.gold"
    assert entry.params["tint"] == [1.0, 0.78, 0.34, 1.0]
    again = other.import_file(out)
    assert again.id == "user.gold-2", "an id already in the library gets a new one"


def test_bad_files_are_skipped_with_a_message_naming_file_and_field(library):
    folder = library.folder
    folder.mkdir(parents=True)
    (folder / "broken.json").write_text("{ nope")
    (folder / "noeffect.json").write_text(json.dumps({"s25d_material": "1.0", "name": "X", "effect": ""}))
    (folder / "values.json").write_text(json.dumps({
        "s25d_material": "1.0", "id": "user.values", "name": "Values", "effect": "s25d.phong",
        "params": {"shininess": 1000, "color": "red", "extra": [1, 2]}}))
    (folder / "future.json").write_text(json.dumps({
        "s25d_material": "1.3", "id": "user.future", "name": "Future", "effect": "acme.hologram",
        "params": {"flicker": 3}, "glitter": True}))
    library.refresh()
    text = "\n".join(library.messages)
    assert f"{folder / 'broken.json'}: not JSON: line 1" in text
    assert f"{folder / 'noeffect.json'}: effect: must be a non-empty string: skipped" in text
    assert "values.json: params.shininess: 1000 is out of range [1.0, 256.0]: clamped to 256.0" in text
    assert "values.json: params.color: 'red' is not a colour" in text and "refused" in text
    assert "future.json: effect: 'acme.hologram' is not installed" in text
    values = library.get("user.values")
    assert values.params["shininess"] == 256.0 and values.params["extra"] == [1, 2]
    future = library.get("user.future")
    assert future.params == {"flicker": 3} and future.extras == {"glitter": True}
    assert future.to_material("m").effect == "acme.hologram"


def test_read_file_raises_a_format_error(library, tmp_path):
    path = tmp_path / "list.json"
    path.write_text("[1, 2]")
    with pytest.raises(S25DFormatError, match="list.json: a material file holds one JSON object"):
        library.read_file(path)
    path.write_text(json.dumps({"name": "X", "effect": "s25d.phong"}))
    with pytest.raises(S25DFormatError, match='s25d_material: expected "1.x"'):
        library.read_file(path)


def test_entry_to_material_is_a_copy(library):
    entry = library.get("preset.s25d.phong.red_plastic")
    material = entry.to_material("part-material")
    material.params["color"][0] = 0.0
    assert entry.params["color"][0] != 0.0
    assert material.id == "part-material" and material.effect_version == "1.0.0"
