"""The example plugin samples/plugins/s25d-posterize installs from its own folder and renders.

It is pip-installed (``--no-deps --no-build-isolation``, from a copy of its folder so the
source tree stays clean) into the test environment, loaded with third-party plugins
explicitly allowed, compiled, drawn, listed by ``s25d effects --json``, and uninstalled.
"""
from __future__ import annotations

import importlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from effect_harness import draw_effect
from s25d.io.archive import load_document
from s25d.plugin_host.manager import load_effects
from s25d.render.gl.shaded_pass import renderer_glsl_check
from s25d.render.renderer import render_image
from s25d.resources import sample

SAMPLE = Path(__file__).parent.parent.parent / "samples" / "plugins" / "s25d-posterize"


def pip(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pip", "--disable-pip-version-check", "-q", *args],
                          capture_output=True, text=True, timeout=180)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    source = tmp_path_factory.mktemp("posterize") / "s25d-posterize"
    shutil.copytree(SAMPLE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    result = pip("install", "--no-deps", "--no-build-isolation", str(source))
    assert result.returncode == 0, result.stderr
    importlib.invalidate_caches()
    yield source
    pip("uninstall", "-y", "s25d-posterize")
    sys.modules.pop("s25d_posterize", None)


@pytest.mark.gl
def test_posterize_installs_loads_and_renders(gl, installed):
    assert load_effects(disable="third-party").get("s25d-posterize.posterize") is None, "tests never autoload it"
    registry = load_effects(disable="", glsl_check=renderer_glsl_check)
    spec = registry.get("s25d-posterize.posterize")
    assert spec is not None and registry.report == []
    assert spec.package == "s25d-posterize" and spec.source_label == "posterize"
    assert spec.albedo == "color", "the unlit sheet holds its colour parameter"
    image = draw_effect(spec, {"levels": 3, "color": (1.0, 0.0, 0.0, 1.0)})
    red = np.unique(image[image[..., 3] == 255][:, 0])
    assert set(red.tolist()) <= {0, 127, 128, 255} and len(red) >= 2, "three flat levels per channel"
    bunny = render_image(load_document(sample("bunny.s25d")), 0.0, 20.0, 160, 200, effect="s25d-posterize.posterize",
                         effects=registry, samples=1)
    inside = bunny[..., 3] == 255
    levels = np.array([0, 85, 170, 255])
    distance = np.abs(bunny[inside][:, :3, None].astype(int) - levels).min(axis=2).max(axis=1)
    assert inside.sum() > 5000 and (distance <= 3).mean() > 0.8, "the bunny in four flat levels per channel"


def test_s25d_effects_lists_the_installed_plugin(installed):
    env_allowed = {**os.environ, "S25D_DISABLE_PLUGINS": ""}
    result = subprocess.run([sys.executable, "-m", "s25d.cli.main", "effects", "--json"], capture_output=True,
                            text=True, timeout=60, env=env_allowed)
    assert result.returncode == 0, result.stderr
    listed = {item["id"]: item for item in json.loads(result.stdout)}
    assert listed["s25d-posterize.posterize"]["package"] == "s25d-posterize"
    assert [p["name"] for p in listed["s25d-posterize.posterize"]["parameters"]] == ["color", "levels", "shininess"]
    hidden = subprocess.run([sys.executable, "-m", "s25d.cli.main", "--no-plugins", "effects", "--json"],
                            capture_output=True, text=True, timeout=60, env=env_allowed)
    assert "s25d-posterize.posterize" not in {item["id"] for item in json.loads(hidden.stdout)}


@pytest.mark.gl
def test_the_testing_snippet_of_plugins_md_runs_as_written(gl, installed):
    doc = (Path(__file__).parent.parent.parent / "docs" / "PLUGINS.md").read_text(encoding="utf-8")
    section = doc[doc.index("## Testing a plugin"):]
    snippet = section[section.index("```python\n") + len("```python\n"):section.index("```\n", section.index("```python"))]
    assert "check_effect(spec) is None" in snippet and "headless_context()" in snippet
    exec(compile(snippet, "PLUGINS.md", "exec"), {})


def test_effects_check_passes_the_installed_example(installed):
    result = subprocess.run([sys.executable, "-m", "s25d.cli.main", "effects", "--check", "s25d-posterize.posterize"],
                            capture_output=True, text=True, timeout=120, env={**os.environ, "S25D_DISABLE_PLUGINS": ""})
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines() == ["s25d-posterize.posterize 1.0.0: ok"]
