"""GLSL checked in the renderer's own programs: built-ins compile, a broken plugin is disabled."""
from __future__ import annotations

import pytest

from s25d.render.shaded_pass import renderer_glsl_check
from s25d.cli.main import main
from s25d.plugin_host.manager import load_effects

pytestmark = pytest.mark.gl

BROKEN = '''
from s25d.effects import EffectSpec, Param
from s25d.plugin_host import hookimpl


@hookimpl
def s25d_register_effects():
    return [
        EffectSpec(id="acme.broken", name="Broken", version="1.0.0", glsl_labels={"sphere": "broken.glsl"},
                   parameters=[Param("gain", "float", 1.0, min=0.0, max=1.0)],
                   sphere_glsl="// broken on purpose\\nvec4 effect_sphere(vec3 n, vec3 v) {\\n    return vec4(n * p_gian, 1.0);\\n}\\n"),
        EffectSpec(id="acme.fine", name="Fine", version="1.0.0",
                   sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(n * 0.5 + 0.5, 1.0); }"),
    ]
'''


def test_every_builtin_compiles_in_the_renderer_programs(gl):
    registry = load_effects(disable="third-party", glsl_check=renderer_glsl_check)
    assert registry.report == [] and len(registry) == 10


def test_effects_check_disables_the_broken_effect_naming_plugin_file_and_line(gl, install_plugin, monkeypatch, capsys):
    install_plugin("acme-broken", "acme_broken", {"acme_broken.py": BROKEN})
    monkeypatch.setenv("S25D_DISABLE_PLUGINS", "")
    assert main(["effects", "--check"]) == 0
    captured = capsys.readouterr()
    assert "acme.fine 1.0.0" in captured.out and "acme.broken" not in captured.out
    assert "s25d.phong 1.0.0" in captured.out
    [line] = captured.err.strip().splitlines()
    assert line.startswith("s25d: plugin 'acme-broken' (acme-broken 0.1): effect 'acme.broken' disabled: "
                           "acme.broken: broken.glsl:3:")
    assert "p_gian" in line
