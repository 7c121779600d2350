"""EffectSpec.albedo (a colour parameter's name or GLSL defining effect_albedo) and EffectSpec.alpha
("1", a colour parameter's name, or empty), checked at load."""
from __future__ import annotations

import pytest

from s25d.effects import EffectSpec, Param
from s25d.effects.params import schema_problems

SPHERE = "vec4 effect_sphere(vec3 n, vec3 v) { return p_tint; }"


def spec_with(albedo: object) -> EffectSpec:
    return EffectSpec(
        id="acme.flat", name="Flat", version="1.0.0", sphere_glsl=SPHERE, albedo=albedo,  # type: ignore[arg-type]
        parameters=[Param("tint", "color", (1.0, 0.5, 0.0, 1.0)), Param("gain", "float", 1.0, min=0.0, max=2.0)],
    )


@pytest.mark.parametrize("albedo", ["", "tint", "vec4 effect_albedo(S25DSurface s) { return p_tint * 0.5; }"])
def test_valid_albedos(albedo):
    assert schema_problems(spec_with(albedo)) == []


@pytest.mark.parametrize(("albedo", "problem"), [
    ("gain", "albedo 'gain' must name a colour parameter"),
    ("shade", "albedo 'shade' must name a colour parameter"),
    ("vec4 f(S25DSurface s) { return p_tint; }", "albedo GLSL must define vec4 effect_albedo(S25DSurface s)"),
    (3, "albedo 3 must be a colour parameter's name or GLSL"),
])
def test_bad_albedos_name_the_field(albedo, problem):
    problems = schema_problems(spec_with(albedo))
    assert any(problem in line for line in problems), problems


def test_a_parameter_albedo_is_glsl_returning_its_uniform():
    assert spec_with("tint").albedo_glsl == "vec4 effect_albedo(S25DSurface s) { return p_tint; }"
    assert spec_with("").albedo_glsl == ""
    glsl = "vec4 effect_albedo(S25DSurface s) { return vec4(1.0); }"
    assert spec_with(glsl).albedo_glsl == glsl


@pytest.mark.parametrize("alpha", ["", "1", "tint"])
def test_valid_alphas(alpha):
    spec = spec_with("")
    spec.alpha = alpha
    assert schema_problems(spec) == []


@pytest.mark.parametrize("alpha", ["gain", "shade", "0.5", 1])
def test_bad_alphas_name_the_field(alpha):
    spec = spec_with("")
    spec.alpha = alpha  # type: ignore[assignment]
    problems = schema_problems(spec)
    assert problems == [f"alpha {alpha!r} must be \"1\" (always opaque), a colour parameter's name, or empty (unknown)"]
