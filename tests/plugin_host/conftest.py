"""Fake installed plugins: a distribution folder on sys.path with real entry point metadata.

``install_plugin(dist, module, files)`` writes ``<name>-0.1.dist-info`` (METADATA and
entry_points.txt in group ``s25d``) and the plugin's files into a temporary site folder that
is put on sys.path, so the manager discovers them through importlib.metadata exactly as it
discovers a pip-installed plugin.
"""
from __future__ import annotations

import importlib
import sys
import textwrap
from collections.abc import Callable
from pathlib import Path

import pytest

# The effect harness (compile and draw an effect on its own) lives beside the effect tests.
sys.path.insert(0, str(Path(__file__).parent.parent / "effects"))


@pytest.fixture
def install_plugin(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Callable[..., Path]:
    site = tmp_path / "site"
    site.mkdir()
    monkeypatch.syspath_prepend(str(site))
    added: list[str] = []

    def install(dist: str, module: str, files: dict[str, str], entry_name: str | None = None,
                more_entry_points: dict[str, str] | None = None) -> Path:
        info = site / f"{dist.replace('-', '_')}-0.1.dist-info"
        info.mkdir()
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 0.1\n")
        points = {entry_name or dist: module, **(more_entry_points or {})}
        (info / "entry_points.txt").write_text("[s25d]\n" + "".join(f"{name} = {value}\n" for name, value in points.items()))
        for relpath, text in files.items():
            target = site / relpath
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(textwrap.dedent(text).lstrip())
        added.extend(value.split(":")[0].split(".")[0] for value in points.values())
        importlib.invalidate_caches()
        return site

    yield install
    for name in added:
        for loaded in [m for m in sys.modules if m == name or m.startswith(name + ".")]:
            del sys.modules[loaded]
