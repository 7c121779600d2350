"""``s25d plugin new NAME``: the package it writes installs with pip, passes ``effects --check``
and its own pytest file, and is uninstalled again (tests never autoload it)."""
from __future__ import annotations

import importlib
import os
import subprocess
import sys

import pytest

from s25d.cli.main import main
from s25d.cli.plugin import plugin_names
from s25d.plugin_host.manager import load_effects


def pip(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pip", "--disable-pip-version-check", "-q", *args],
                          capture_output=True, text=True, timeout=180)


def s25d(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "s25d.cli.main", *args], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "S25D_DISABLE_PLUGINS": ""})


@pytest.mark.parametrize("dist, module, effect_id", [
    ("s25d-glow", "s25d_glow", "s25d-glow.glow"), ("Acme.Toon_Shader", "acme_toon_shader", "acme-toon-shader.acme_toon_shader"),
    ("s25d-3d", "s25d_3d", "s25d-3d.effect_3d"), ("3d-ink", "s25d_3d_ink", "3d-ink.effect_3d_ink")])
def test_names_follow_the_distribution_name(dist, module, effect_id):
    names = plugin_names(dist)
    assert (names.module, names.effect_id) == (module, effect_id)


def test_refuses_a_bad_name_or_an_existing_folder(tmp_path, capsys):
    assert main(["plugin", "new", "no spaces", "--dir", str(tmp_path)]) == 1
    assert capsys.readouterr().err.strip() == "s25d: plugin new: 'no spaces' is not a distribution name (letters, digits, '-', '_', '.')"
    (tmp_path / "s25d-glow").mkdir()
    assert main(["plugin", "new", "s25d-glow", "--dir", str(tmp_path)]) == 1
    assert capsys.readouterr().err.strip().endswith("s25d-glow: already exists")


@pytest.mark.gl
def test_the_new_plugin_installs_checks_and_passes_its_own_tests(tmp_path, capsys):
    assert main(["plugin", "new", "s25d-glow", "--dir", str(tmp_path)]) == 0
    root = tmp_path / "s25d-glow"
    assert "pip install -e" in capsys.readouterr().out
    assert sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file()) == [
        "README.md", "pyproject.toml", "s25d_glow/__init__.py", "s25d_glow/glow.glsl", "tests/test_effect.py"]
    installed = pip("install", "--no-deps", "--no-build-isolation", str(root))
    assert installed.returncode == 0, installed.stderr
    importlib.invalidate_caches()
    try:
        assert load_effects(disable="third-party").get("s25d-glow.glow") is None, "tests never autoload it"
        check = s25d("effects", "--check", "s25d-glow.glow")
        assert check.returncode == 0, check.stderr
        assert check.stdout.splitlines() == ["s25d-glow.glow 0.1.0: ok"] and check.stderr == ""
        own_tests = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(root / "tests")],
                                   capture_output=True, text=True, timeout=300, cwd=root)
        assert own_tests.returncode == 0, own_tests.stdout + own_tests.stderr
        assert "2 passed" in own_tests.stdout
    finally:
        pip("uninstall", "-y", "s25d-glow")
        sys.modules.pop("s25d_glow", None)
