"""An effect that does not compile never passes in silence: ``effects --check``, ``render``,
``turntable`` and ``bake`` each say so in one line (plugin, file, line, the compiler's whole
message), and ``--check`` and ``render --effect`` exit 1."""
from __future__ import annotations

import json
import re
from dataclasses import replace

import pytest

from s25d.cli.main import main
from s25d.effects import EffectSpec
from s25d.io.archive import load_document, save_document
from s25d.model.document import Material
from s25d.plugin_host.manager import load_effects
from s25d.render.effect_check import check_effect
from s25d.render.gl.shaded_pass import renderer_glsl_check
from s25d.resources import sample

pytestmark = pytest.mark.gl

BROKEN = '''
from s25d.effects import EffectSpec, Param
from s25d.plugin_host import hookimpl


@hookimpl
def s25d_register_effects():
    return [
        EffectSpec(id="acme.broken", name="Broken", version="1.0.0", glsl_labels={"sphere": "broken.glsl"},
                   sphere_glsl='#include "lib/noise.glsl"\\n// s25d_noise takes a vec2\\n'
                               'vec4 effect_sphere(vec3 n, vec3 v) {\\n    return vec4(vec3(s25d_noise(n)), 1.0);\\n}\\n'),
        EffectSpec(id="acme.fine", name="Fine", version="1.0.0",
                   sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(n * 0.5 + 0.5, 1.0); }"),
    ]
'''
FAULT = ("plugin 'broken' (acme 0.1): effect 'acme.broken' does not compile: acme.broken: broken.glsl:4: error: "
         "no matching function for call to `s25d_noise(vec3)'; candidates are: float s25d_noise(vec2)")


@pytest.fixture
def broken(install_plugin, monkeypatch):
    install_plugin("acme", "acme_broken", {"acme_broken.py": BROKEN}, entry_name="broken")
    monkeypatch.setenv("S25D_DISABLE_PLUGINS", "")


def test_every_builtin_compiles_in_the_renderer_programs(gl):
    registry = load_effects(disable="third-party", glsl_check=renderer_glsl_check)
    assert registry.report == [] and len(registry) == 10


def test_effects_check_prints_ok_per_effect_and_fails_on_the_broken_one(gl, broken, capsys):
    assert main(["effects", "--check"]) == 1
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert "s25d.phong 1.0.0: ok" in lines and "acme.fine 1.0.0: ok" in lines and "acme.broken 1.0.0: FAILED" in lines
    assert len(lines) == 12, "one line per effect"
    assert captured.err.splitlines() == [f"s25d: {FAULT}"], "the overload's candidates are on the line"


def test_effects_check_of_named_effects(gl, broken, capsys):
    assert main(["effects", "--check", "acme.fine", "s25d.fur"]) == 0
    assert capsys.readouterr().out.splitlines() == ["acme.fine 1.0.0: ok", "s25d.fur 1.0.0: ok"]
    assert main(["effects", "--check", "acme.broken"]) == 1
    assert capsys.readouterr().out.splitlines() == ["acme.broken 1.0.0: FAILED"]
    assert main(["effects", "--check", "acme.nothing"]) == 1
    captured = capsys.readouterr()
    assert captured.out.splitlines() == ["acme.nothing: FAILED"]
    assert captured.err.splitlines() == ["s25d: effects --check: no effect 'acme.nothing' is installed"]


def test_effects_check_json(gl, broken, capsys):
    assert main(["effects", "--check", "acme.broken", "acme.fine", "--json"]) == 1
    result = json.loads(capsys.readouterr().out)
    assert result["ok"] is False and result["report"] == []
    assert [(item["id"], item["ok"], item["error"]) for item in result["effects"]] == [
        ("acme.broken", False, FAULT), ("acme.fine", True, None)]


def test_effects_check_fails_when_a_plugin_does_not_load(gl, install_plugin, monkeypatch, capsys):
    install_plugin("acme", "acme_typo", {"acme_real.py": BROKEN}, entry_name="typo")
    monkeypatch.setenv("S25D_DISABLE_PLUGINS", "")
    assert main(["effects", "--check", "s25d.phong"]) == 0, "a named effect is checked alone"
    capsys.readouterr()
    assert main(["effects", "--check", "acme.fine"]) == 1
    assert capsys.readouterr().err.splitlines()[0].startswith("s25d: plugin 'typo' (acme 0.1): disabled: cannot load"), \
        "a named effect that is missing: the plugins that did not load may be why"
    assert main(["effects", "--check"]) == 1
    captured = capsys.readouterr()
    assert "s25d.phong 1.0.0: ok" in captured.out
    assert captured.err.splitlines() == ["s25d: plugin 'typo' (acme 0.1): disabled: cannot load: entry point typo = "
                                         "acme_typo: its module 'acme_typo' is not installed (is it listed in the "
                                         "package's packages?)"]


def test_an_effect_that_draws_nothing_fails_the_check(gl):
    spec = EffectSpec(id="acme.invisible", name="Invisible", version="1.0.0",
                      sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(0.0); }",
                      source_label="invisible", package="acme")
    assert check_effect(spec) == ("plugin 'invisible' (acme): effect 'acme.invisible' draws nothing: every pixel of "
                                  "the test sphere is transparent with the default values")
    assert check_effect(replace(spec, sphere_glsl=spec.sphere_glsl.replace("vec4(0.0)", "vec4(1.0)"))) is None


def test_render_effect_broken_exits_1_and_writes_nothing(gl, broken, tmp_path, capsys):
    out = tmp_path / "out.png"
    assert main(["render", str(sample("bunny.s25d")), "--effect", "acme.broken", "--size", "32x32", "-o", str(out)]) == 1
    assert capsys.readouterr().err.splitlines() == [f"s25d: --effect: {FAULT}"]
    assert not out.exists()
    assert main(["render", str(sample("bunny.s25d")), "--effect", "acme.fine", "--size", "32x32", "-o", str(out)]) == 0
    assert out.exists() and capsys.readouterr().err == ""


@pytest.fixture
def model_using_broken(tmp_path):
    doc = load_document(sample("bunny.s25d"))
    first = next(iter(doc.materials))
    doc.materials[first] = Material(first, "acme.broken", "Broken", fallback=(0.9, 0.1, 0.1, 1.0))
    path = tmp_path / "uses_broken.s25d"
    save_document(doc, path)
    return path, first


def test_render_and_turntable_of_a_model_using_the_effect_say_so(gl, broken, model_using_broken, tmp_path, capsys):
    path, _ = model_using_broken
    expected = f"s25d: warning: uses_broken.s25d: {FAULT}; its materials are drawn in their fallback colour"
    assert main(["render", str(path), "--size", "48x48", "--samples", "1", "-o", str(tmp_path / "r.png")]) == 0
    assert capsys.readouterr().err.splitlines() == [expected]
    assert (tmp_path / "r.png").exists()
    assert main(["turntable", str(path), "--frames", "2", "--size", "32", "--samples", "1",
                 "-o", str(tmp_path / "t.gif")]) == 0
    assert capsys.readouterr().err.splitlines() == [expected]
    assert main(["bake", str(path), "--size", "32", "--samples", "1", "-o", str(tmp_path / "baked")]) == 0
    assert re.findall(r"^s25d: warning: .*$", capsys.readouterr().err, re.M) == [expected]
