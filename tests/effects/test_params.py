"""Parameter schemas (refused at load) and parameter values (clamped or refused, with messages)."""
from __future__ import annotations

import pytest

from s25d.effects import EffectSpec, Param, Preset
from s25d.effects.params import coerce_params, resolve_material, schema_problems, uniform_value
from s25d.effects.spec import params_key
from s25d.model.document import Material

SPHERE = "vec4 effect_sphere(vec3 n, vec3 v) { return p_tint; }"


def make_spec(**changes) -> EffectSpec:
    fields = dict(
        id="acme.test", name="Test", version="1.2.3", sphere_glsl=SPHERE,
        parameters=[
            Param("gain", "float", 1.0, min=0.0, max=2.0, step=0.1),
            Param("count", "int", 3, min=1, max=8),
            Param("flip", "bool", False),
            Param("tint", "color", (1.0, 0.5, 0.0, 1.0)),
            Param("mode", "enum", "soft", choices=("soft", "hard")),
            Param("image", "texture", "assets/x.png"),
        ],
    )
    fields.update(changes)
    return EffectSpec(**fields)


def test_a_valid_spec_has_no_problems():
    assert schema_problems(make_spec()) == []
    geometry = "void effect_geometry(S25DGrid g) {}"
    assert schema_problems(make_spec(geometry_glsl=geometry, geometry_reach="gain")) == []


@pytest.mark.parametrize("changes, problem", [
    ({"id": "NoVendor"}, "id 'NoVendor' is not 'namespace.name'"),
    ({"version": "1.0"}, "version '1.0' is not SemVer"),
    ({"api_version": 2}, "api_version 2 is not supported"),
    ({"name": " "}, "name is empty"),
    ({"sphere_glsl": "vec4 f() { return vec4(1); }"}, "sphere_glsl must define vec4 effect_sphere"),
    ({"surface_glsl": "void main() {}"}, "surface_glsl must define"),
    ({"parameters": [Param("gain", "float", 5.0, min=0.0, max=2.0)]}, "parameters.gain: default 5.0 is out of range"),
    ({"parameters": [Param("gain", "float", 1.0)]}, "parameters.gain: min must be a number"),
    ({"parameters": [Param("gain", "float", 1.0, min=0, max=2, step=0)]}, "step must be a positive number"),
    ({"parameters": [Param("2x", "float", 1.0, min=0, max=2)]}, "name '2x' is not a GLSL identifier"),
    ({"parameters": [Param("a", "bool", 1)]}, "parameters.a: default 1 is not true or false"),
    ({"parameters": [Param("a", "bool", True), Param("a", "bool", True)]}, "name 'a' is declared twice"),
    ({"parameters": [Param("m", "enum", "x", choices=())]}, "choices must be non-empty strings"),
    ({"parameters": [Param("m", "enum", "x", choices=("a", "b"))]}, "default 'x' is not one of a, b"),
    ({"parameters": [Param("img", "texture", "")]}, "default '' needs a built-in PNG in textures['img']"),
    ({"parameters": [Param("k", "vector", 1)]}, "type 'vector' is not one of"),
    ({"presets": [Preset("p", "P", {"gain": "loud"})]}, "presets.p: params.gain: 'loud' is not a number"),
    ({"geometry_reach": "gain"}, "geometry_reach 'gain': the effect has no geometry_glsl"),
    ({"geometry_reach": "count", "geometry_glsl": "void effect_geometry(S25DGrid g) {}"},
     "geometry_reach 'count' must name a float parameter"),
    ({"geometry_reach": "size", "geometry_glsl": "void effect_geometry(S25DGrid g) {}"},
     "geometry_reach 'size' must name a float parameter"),
])
def test_schema_problems_name_the_field(changes, problem):
    problems = schema_problems(make_spec(**changes))
    assert any(problem in line for line in problems), problems


def test_out_of_range_values_are_clamped_with_a_message():
    values, messages = coerce_params(make_spec(), {"gain": 7.5, "count": 0, "tint": [1.5, 0.5, -1.0]}, "m.s25d: materials.a")
    assert values["gain"] == 2.0 and values["count"] == 1 and values["tint"] == (1.0, 0.5, 0.0, 1.0)
    assert messages[0] == "m.s25d: materials.a: params.gain: 7.5 is out of range [0.0, 2.0]: clamped to 2.0"
    assert "params.count: 0 is out of range [1, 8]: clamped to 1" in messages[1]
    assert "params.tint:" in messages[2] and "clamped" in messages[2]


def test_wrong_types_are_refused_and_the_default_used():
    values, messages = coerce_params(make_spec(), {"gain": "high", "count": 2.5, "flip": "yes", "mode": "wild", "image": 3})
    assert values == make_spec().defaults()
    assert len(messages) == 5 and all("refused, using the default" in line for line in messages)
    assert messages[0] == "params.gain: 'high' is not a number: refused, using the default 1.0"


def test_unknown_parameters_are_reported_and_ignored():
    values, messages = coerce_params(make_spec(), {"glow": 1})
    assert "glow" not in values and messages == ["params.glow: not a parameter of acme.test 1.2.3: ignored (kept on save)"]


def test_accepted_forms():
    values, messages = coerce_params(make_spec(), {"count": 4.0, "tint": "#ff000080", "mode": "hard"})
    assert messages == [] and values["count"] == 4 and isinstance(values["count"], int)
    assert values["tint"] == pytest.approx((1.0, 0.0, 0.0, 128 / 255))


def test_uniform_values():
    spec = make_spec()
    assert uniform_value(spec.param("mode"), "hard") == 1
    assert uniform_value(spec.param("flip"), True) == 1
    assert uniform_value(spec.param("tint"), [0.1, 0.2, 0.3]) == (0.1, 0.2, 0.3, 1.0)


def test_an_uninstalled_effect_resolves_to_the_fallback_and_the_material_is_untouched():
    material = Material("m1", "acme.gone", "Gone", {"x": 1}, "2.0.0", (0.1, 0.2, 0.3, 1.0))
    resolved = resolve_material(material, lambda effect_id: None, "bunny.s25d: materials.m1")
    assert resolved.spec is None and resolved.fallback == (0.1, 0.2, 0.3, 1.0)
    assert resolved.messages == ["bunny.s25d: materials.m1: effect 'acme.gone' is not installed: "
                                 "drawn with the fallback colour, the material is kept as it is"]
    assert material.params == {"x": 1} and material.effect == "acme.gone"


def test_resolving_never_modifies_the_material():
    spec = make_spec()
    material = Material("m1", "acme.test", params={"gain": 9.0, "extra": "kept"})
    resolved = resolve_material(material, {"acme.test": spec}.get)
    assert resolved.values["gain"] == 2.0 and material.params == {"gain": 9.0, "extra": "kept"}


def test_cache_keys_parameters_never_change_the_program_key():
    spec = make_spec()
    key = spec.program_key()
    spec.parameters[0].default = 1.5
    assert spec.program_key() == key, "dragging a parameter must never recompile"
    assert params_key({"gain": 1.0}) != params_key({"gain": 1.1})
    assert params_key({"a": 1, "b": 2}) == params_key({"b": 2, "a": 1})
    assert make_spec(sphere_glsl=SPHERE + "\n").program_key() != key
