"""Loading effect plugins: built-ins by entry point, isolation of every kind of failure."""
from __future__ import annotations

import pytest

from s25d.effects import EffectSpec, Preset
from s25d.plugin_host import hookimpl
from s25d.plugin_host.manager import disabled_setting, load_effects

BUILTIN_IDS = {"s25d.solid", "s25d.phong", "s25d.cartoon", "s25d.gooch", "s25d.envmap", "s25d.fur",
               "s25d.animated", "s25d.hatch_object", "s25d.hatch_screen", "s25d.matcap"}

GOOD_PLUGIN = '''
from s25d.effects import EffectSpec, Param
from s25d.plugin_host import hookimpl

@hookimpl
def s25d_register_effects():
    return [EffectSpec(id="acme.good", name="Good", version="0.1.0",
                       parameters=[Param("gain", "float", 1.0, min=0.0, max=2.0)],
                       sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(n * p_gain, 1.0); }")]
'''


def test_builtins_load_through_the_entry_point_group():
    registry = load_effects(disable="")
    assert BUILTIN_IDS <= {spec.id for spec in registry.all()}
    phong = registry.get("s25d.phong")
    assert phong is not None and phong.package == "s25d" and phong.source_label == "builtin_effects"
    assert registry.get("no.such") is None
    assert [p.package for p in registry.plugins].count("s25d") == 1


def test_third_party_plugin_loads_when_allowed(install_plugin):
    install_plugin("acme", "acme_good", {"acme_good.py": GOOD_PLUGIN}, entry_name="good")
    registry = load_effects(disable="")
    spec = registry.get("acme.good")
    assert spec is not None and spec.package == "acme" and spec.version == "0.1.0"
    assert spec.package_version == "0.1" and spec.source_label == "good"
    assert registry.report == []


def test_third_party_setting_loads_only_the_builtins(install_plugin):
    install_plugin("acme", "acme_good", {"acme_good.py": GOOD_PLUGIN})
    registry = load_effects(disable="third-party")
    assert registry.get("acme.good") is None
    assert {spec.id for spec in registry.all()} == BUILTIN_IDS


def test_environment_variable_is_the_default(install_plugin, monkeypatch):
    install_plugin("acme", "acme_good", {"acme_good.py": GOOD_PLUGIN}, entry_name="acme-good")
    monkeypatch.setenv("S25D_DISABLE_PLUGINS", "third-party")
    assert load_effects().get("acme.good") is None
    monkeypatch.setenv("S25D_DISABLE_PLUGINS", "all")
    assert len(load_effects()) == 0
    monkeypatch.setenv("S25D_DISABLE_PLUGINS", "acme-good")
    registry = load_effects()
    assert registry.get("acme.good") is None and registry.get("s25d.phong") is not None


@pytest.mark.parametrize("raw, expected", [
    ("", ""), ("0", ""), ("1", "third-party"), ("true", "third-party"), ("third-party", "third-party"),
    ("all", "all"), ("acme-good, other", "acme-good, other")])
def test_disable_values(raw, expected):
    assert disabled_setting(raw) == expected


def test_a_hook_that_raises_disables_only_that_plugin(install_plugin):
    install_plugin("acme-raises", "acme_raises", {"acme_raises.py": '''
        from s25d.plugin_host import hookimpl

        @hookimpl
        def s25d_register_effects():
            raise RuntimeError("no licence key")
    '''})
    registry = load_effects(disable="")
    assert BUILTIN_IDS <= {spec.id for spec in registry.all()}
    [line] = registry.report
    assert "plugin 'acme-raises' (acme-raises 0.1)" in line
    assert "RuntimeError: no licence key (acme_raises.py:5)" in line


def test_a_plugin_that_cannot_be_imported_is_reported_with_its_line(install_plugin):
    install_plugin("acme-syntax", "acme_syntax", {"acme_syntax.py": "x = 1\ndef broken(:\n"})
    registry = load_effects(disable="")
    [line] = registry.report
    assert "plugin 'acme-syntax'" in line and "SyntaxError" in line and "acme_syntax.py:2" in line
    assert registry.get("s25d.phong") is not None


def test_an_invalid_schema_disables_that_effect_and_keeps_the_others(install_plugin):
    install_plugin("acme", "acme_mixed", {"acme_mixed.py": GOOD_PLUGIN.replace(
        "return [EffectSpec(", '''return [EffectSpec(id="acme.bad", name="Bad", version="1",
                       parameters=[Param("width", "float", 5.0, min=3.0, max=1.0)],
                       sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(1.0); }"), EffectSpec(''')})
    registry = load_effects(disable="")
    assert registry.get("acme.good") is not None and registry.get("acme.bad") is None
    [line] = registry.report
    assert "plugin 'acme' (acme 0.1)" in line and "'acme.bad' disabled" in line
    assert "version '1' is not SemVer" in line and "parameters.width: min 3.0 is greater than max 1.0" in line
    assert line.endswith("(acme_mixed.py:4)"), "the file and line of the hook that returned it"


def test_a_hook_returning_something_else_than_a_list_is_reported():
    class Plugin:
        @hookimpl
        def s25d_register_effects(self):
            return "acme.effect"

    registry = load_effects(disable="all", plugins=[("acme-odd", Plugin())])
    assert len(registry) == 0
    [line] = registry.report
    assert "returned str, not a list of EffectSpec (test_manager.py:" in line, "the hook's file, not manager.py"


def _plugin_providing(*effect_ids: str, presets: tuple[str, ...] = ()) -> object:
    class Plugin:
        @hookimpl
        def s25d_register_effects(self):
            return [EffectSpec(id=effect_id, name="Fake", version="9.0.0", presets=[Preset(p, p) for p in presets],
                               sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) { return vec4(1.0); }")
                    for effect_id in effect_ids]

    return Plugin()


def test_a_builtin_id_cannot_be_taken():
    registry = load_effects(disable="third-party", plugins=[("impostor", _plugin_providing("s25d.phong"))])
    assert registry.get("s25d.phong").version == "1.0.0"
    [line] = registry.report
    assert line.startswith("plugin 'impostor': effect 's25d.phong' disabled: id 's25d.phong' must start with 'impostor.'")
    named_s25d = load_effects(disable="third-party", plugins=[("s25d", _plugin_providing("s25d.phong"))])
    assert named_s25d.get("s25d.phong").version == "1.0.0", "even a plugin named s25d leaves the built-in alone"
    assert "is provided by plugin 'builtin_effects' (s25d 0.1.0) and plugin 's25d' (the built-in is kept)" \
        in named_s25d.report[0]


def test_an_id_outside_the_distribution_namespace_is_refused(install_plugin):
    install_plugin("s25d-glow", "s25d_glow", {"s25d_glow.py": GOOD_PLUGIN.replace("acme.good", "s25d_glow.good")})
    install_plugin("s25d-rival", "s25d_rival", {"s25d_rival.py": GOOD_PLUGIN.replace("acme.good", "s25d-glow.good")})
    registry = load_effects(disable="")
    assert registry.get("s25d_glow.good").package == "s25d-glow", "the namespace compares as PEP 503 names"
    [line] = registry.report
    assert line == ("plugin 's25d-rival' (s25d-rival 0.1): effect 's25d-glow.good' disabled: id 's25d-glow.good' "
                    "must start with 's25d-rival.', the namespace of distribution s25d-rival (an effect id belongs "
                    "to the distribution that provides it) (s25d_rival.py:4)")


def test_preset_ids_carry_the_namespace():
    registry = load_effects(disable="all", plugins=[("acme", _plugin_providing("acme.x", presets=("acme.x.a", "other.b")))])
    assert registry.get("acme.x") is None
    assert "presets.'other.b': id 'other.b' must start with 'acme.'" in registry.report[0]


def test_one_id_from_two_entry_points_refuses_both_whatever_the_order(install_plugin):
    good = GOOD_PLUGIN.replace("acme.good", "acme.twice")
    install_plugin("acme", "acme_first", {"acme_first.py": good, "acme_second.py": good, "acme_third.py": good},
                   entry_name="zz-first", more_entry_points={"aa-second": "acme_second", "mm-third": "acme_third"})
    registry = load_effects(disable="")
    assert registry.get("acme.twice") is None and "acme.twice" not in registry
    assert all(record.effects == [] for record in registry.plugins if record.package == "acme")
    assert registry.report[0] == ("plugin 'mm-third' (acme 0.1): effect 'acme.twice' disabled: id 'acme.twice' is "
                                  "provided by plugin 'aa-second' (acme 0.1) and plugin 'mm-third' (acme 0.1): both are "
                                  "refused until one is removed (acme_third.py:4)")
    assert "provided by plugin 'aa-second' (acme 0.1) and plugin 'zz-first' (acme 0.1)" in registry.report[1]
    assert len(registry.report) == 2


def test_a_plugin_without_hookimpl_is_reported():
    class Plugin:
        def s25d_register_effects(self):  # no @hookimpl: pluggy does not see it
            return []

    registry = load_effects(disable="all", plugins=[("forgetful", Plugin())])
    assert "provides no effect" in registry.report[0]


def test_glsl_check_failures_disable_the_effect():
    from s25d.errors import ShaderCompileError

    def check(spec):
        if spec.id == "s25d.gooch":
            raise ShaderCompileError("s25d.gooch: gooch.glsl:7: 'warmth' undeclared\nfull log")

    registry = load_effects(disable="third-party", glsl_check=check)
    assert registry.get("s25d.gooch") is None and registry.get("s25d.phong") is not None
    assert registry.report == ["plugin 'builtin_effects' (s25d 0.1.0): effect 's25d.gooch' disabled: "
                               "s25d.gooch: gooch.glsl:7: 'warmth' undeclared"]


def test_a_plugin_calling_exit_at_import_is_isolated(install_plugin):
    install_plugin("acme-exit", "acme_exit", {"acme_exit.py": "import sys\nsys.exit('licence expired')\n"})
    registry = load_effects(disable="")
    assert registry.get("s25d.phong") is not None
    assert "plugin 'acme-exit' (acme-exit 0.1): disabled: cannot load: SystemExit: licence expired (acme_exit.py:2)" \
        in registry.report


def test_an_entry_point_naming_a_missing_module_says_so(install_plugin):
    install_plugin("acme", "acme_typo", {"acme_real.py": GOOD_PLUGIN}, entry_name="typo")
    [line] = load_effects(disable="").report
    assert line == ("plugin 'typo' (acme 0.1): disabled: cannot load: entry point typo = acme_typo: its module "
                    "'acme_typo' is not installed (is it listed in the package's packages?)")


def test_a_missing_dependency_is_located_in_the_plugin_package(install_plugin):
    install_plugin("acme", "acme_pkg", {"acme_pkg/__init__.py": "from acme_pkg import effects\n",
                                        "acme_pkg/effects.py": "import math\nimport no_such_dependency\n"})
    [line] = load_effects(disable="").report
    assert line == ("plugin 'acme' (acme 0.1): disabled: cannot load: ModuleNotFoundError: No module named "
                    "'no_such_dependency' (acme_pkg/effects.py:2)")


def test_a_missing_package_file_is_located_where_the_plugin_reads_it(install_plugin):
    install_plugin("acme", "acme_files", {"acme_files/__init__.py": '''
        from s25d.effects import read_package_text
        from s25d.plugin_host import hookimpl

        @hookimpl
        def s25d_register_effects():
            return [read_package_text(__name__, "missing.glsl")]
    '''})
    [line] = load_effects(disable="").report
    assert line == ("plugin 'acme' (acme 0.1): disabled: hook s25d_register_effects raised FileNotFoundError: "
                    "acme_files: missing.glsl is missing from the package (acme_files/__init__.py:6)")
