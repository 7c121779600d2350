"""docs/PLUGINS.md is complete and true: the structs, host functions, dataclass fields and
signatures it gives are those of the code and the shaders."""
from __future__ import annotations

import dataclasses
import inspect
import re
from pathlib import Path

from s25d.effects import EffectSpec, Param, Preset, read_package_file, read_package_text

ROOT = Path(__file__).parent.parent.parent
DOC = (ROOT / "docs" / "PLUGINS.md").read_text(encoding="utf-8")
SHADERS = "\n".join(path.read_text(encoding="utf-8") for path in (ROOT / "shaders").rglob("*.*"))


def struct_fields(text: str, name: str) -> list[tuple[str, str]]:
    body = re.search(rf"struct {name} \{{(.*?)\}};", text, re.S).group(1)
    return re.findall(r"^\s*(\w+)\s+(\w+(?:\[\d\])?);", body, re.M)


def test_the_structs_are_the_shaders_own():
    for name in ("S25DSurface", "S25DGrid"):
        assert struct_fields(DOC, name) == struct_fields(SHADERS, name), name


def test_every_host_function_is_given_with_the_signature_the_shaders_define():
    documented = re.findall(r"^\| `((?:float|void|vec2) (s25d_\w+)\([^`]*\))` \|", DOC, re.M)
    assert {name for _, name in documented} == {"s25d_hash", "s25d_noise", "s25d_luminance", "s25d_contour_px_exact",
                                                "s25d_emit_strand", "s25d_px_from_view"}
    for signature, _ in documented:
        assert signature in SHADERS, signature
    assert "float s25d_noise(vec2 p)" in DOC


def test_every_field_of_the_plugin_dataclasses_is_in_the_reference():
    host_filled = {"package", "package_version", "source_label"}
    for cls in (EffectSpec, Param, Preset):
        for item in dataclasses.fields(cls):
            assert f"`{item.name}`" in DOC, f"{cls.__name__}.{item.name}"
    assert all(f"`{name}`" in DOC for name in host_filled)


def test_the_signatures_given_are_the_codes():
    for function in (read_package_file, read_package_text):
        assert f"`s25d.effects.{function.__name__}{inspect.signature(function)}`".replace("'", "") in DOC
    assert "`Preset(id, name, params={}, fallback=None)`" in DOC
    assert "`Param(name, type, default, label=\"\", help=\"\", min=None, max=None, step=None, choices=())`" in DOC
