"""The composer (pure text, no GL) and compile errors mapped back to file and line (GL)."""
from __future__ import annotations

import pytest

from s25d.effects.spec import EffectSpec, Param
from s25d.errors import ShaderCompileError
from s25d.render.composer import MAX_INCLUDE_DEPTH, compose, defined_names, schema_uniforms

FILES = {
    "lib/a.glsl": 'float a_value() { return 1.0; }\n#include "lib/b.glsl"\nfloat after_b = 0.0;\n',
    "lib/b.glsl": "float b_value() { return 2.0; }\n",
    "main.frag": '#include "lib/a.glsl"\n#include "lib/b.glsl"\n//@s25d:effect\nvoid main() {}\n',
}


def loader(name: str) -> str:
    if name not in FILES:
        raise FileNotFoundError(name)
    return FILES[name]


def spec(**kwargs) -> EffectSpec:
    base = dict(
        id="acme.rim", name="Rim", version="1.0.0",
        parameters=[Param("width", "float", 0.5), Param("tint", "color", (1, 1, 1, 1)), Param("mode", "enum", "a", choices=("a", "b")),
                    Param("on", "bool", True), Param("image", "texture", ""), Param("count", "int", 3)],
        sphere_glsl="const float RIM_K = 2.0;\nfloat rim(float x) { return x * p_width; }\nvec4 effect_sphere(vec3 n, vec3 v) { return vec4(rim(n.z)); }\n",
        glsl_labels={"sphere": "rim.glsl"},
    )
    base.update(kwargs)
    return EffectSpec(**base)


def test_includes_resolve_once_with_line_directives_and_a_source_map():
    stage = compose(FILES["main.frag"], "main.frag", loader)
    lines = stage.text.splitlines()
    assert lines[0] == "#version 420 core"
    assert stage.text.count("float b_value()") == 1, "each file is included once per stage"
    assert stage.files[:3] == ["main.frag", "lib/a.glsl", "lib/b.glsl"]
    after = lines.index("float after_b = 0.0;")
    assert lines[after - 1] == "#line 100003 1", "back in lib/a.glsl at its line 3"
    assert stage.origin(100003) == ("lib/a.glsl", 3)


def test_include_depth_is_limited_and_missing_files_are_named():
    deep = {f"lib/{i}.glsl": f'#include "lib/{i + 1}.glsl"\n' for i in range(MAX_INCLUDE_DEPTH + 2)}
    with pytest.raises(ShaderCompileError, match="nested deeper"):
        compose('#include "lib/0.glsl"\n', "deep.frag", deep.__getitem__)
    with pytest.raises(ShaderCompileError, match=r'main\.frag:1: #include "lib/none.glsl": file not found'):
        compose('#include "lib/none.glsl"\n', "main.frag", loader)


def test_uniforms_come_from_the_schema():
    text = schema_uniforms(spec())
    assert "uniform float p_width;" in text
    assert "uniform vec4 p_tint;" in text
    assert "uniform int p_mode;" in text
    assert "uniform bool p_on;" in text
    assert "uniform sampler2D p_image;" in text
    assert "uniform int p_count;" in text


def test_effect_snippets_are_spliced_at_the_marker_with_their_label():
    stage = compose(FILES["main.frag"], "main.frag", loader, effects=[(spec(), "")], kinds=("sphere",))
    assert stage.text.index("uniform float p_width;") < stage.text.index("vec4 effect_sphere") < stage.text.index("void main()")
    assert "acme.rim: rim.glsl" in stage.files


def test_names_are_mangled_per_instance_when_effects_share_a_program():
    assert set(defined_names(spec().sphere_glsl)) == {"RIM_K", "rim", "effect_sphere"}
    other = spec(id="acme.other", glsl_labels={"sphere": "other.glsl"})
    stage = compose(FILES["main.frag"], "main.frag", loader, effects=[(spec(), "e0_"), (other, "e1_")], kinds=("sphere",))
    for prefix in ("e0_", "e1_"):
        assert f"float {prefix}rim(float x) {{ return x * p_{prefix}width; }}" in stage.text
        assert f"vec4 {prefix}effect_sphere(" in stage.text
        assert f"uniform float p_{prefix}width;" in stage.text
    assert "s25d_" not in stage.text.replace("#", "")


def test_a_snippet_may_not_write_version():
    with pytest.raises(ShaderCompileError, match="rim.glsl:1: #version"):
        compose(FILES["main.frag"], "main.frag", loader, effects=[(spec(sphere_glsl="#version 330\n"), "")])


@pytest.mark.gl
def test_compile_errors_name_the_plugin_file_and_line(gl):
    from s25d.render.gl.programs import ProgramCache
    from s25d.render.gl.shaded_pass import ShadedPass

    broken = spec(sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) {\n    float x = 1.0;\n    return undefined_thing;\n}\n")
    programs = ProgramCache()
    shaded = ShadedPass(programs)
    try:
        with pytest.raises(ShaderCompileError) as error:
            shaded.sphere_program(broken)
        first = str(error.value).splitlines()[0]
        assert first.startswith("acme.rim: rim.glsl:3: ")
        assert "undefined_thing" in str(error.value)
    finally:
        shaded.release()
        programs.release()


@pytest.mark.gl
def test_core_shader_errors_name_the_shader_file(gl):
    from s25d.render.gl.programs import build_program

    files = {"core/bad.frag": '#include "lib/host.glsl"\nout vec4 o;\nvoid main() { o = vec4(nope); }\n'}

    def load(name: str) -> str:
        if name in files:
            return files[name]
        from s25d.resources import read_shader

        return read_shader(name)

    with pytest.raises(ShaderCompileError, match=r"^core/bad\.frag:3: "):
        build_program("bad", {"vert": "core/fan.vert", "frag": "core/bad.frag"}, loader=load)
