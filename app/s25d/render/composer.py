"""GLSL text composition: includes, #line source maps, effect snippets, schema uniforms, renaming.

Pure text, no GL, so it is tested on its own. A composed stage is a ``StageSource`` whose
``files`` table lists the files it was made of; before each run of lines from file K it
emits ``#line K*LINE_BASE+LINE K``. The line number alone says the file: Mesa reports some
errors with source-string number 0 whatever the ``#line``, so ``s25d.render.gl.program``
decodes ``files[line // LINE_BASE]:line % LINE_BASE``, and an error in a plugin's snippet
reads ``acme.rim: rim.glsl:14: ...`` on every driver.

A host template marks where effect code goes with a line ``//@s25d:effect``; everything an
effect brings (its uniforms, generated from the parameter schema, then its snippets) is
spliced there. Several effects may share one program: each gets a prefix, and the
top-level names its snippets define (and its ``p_*`` uniforms) are renamed with it.
"""
from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from s25d.effects.spec import EffectSpec
from s25d.errors import ShaderCompileError
from s25d.render.gl.program import LINE_BASE, StageSource

MAX_INCLUDE_DEPTH = 8
EFFECT_MARKER = "//@s25d:effect"
GLSL_VERSION = "#version 420 core"

_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
_UNIFORM_TYPES = {"float": "float", "int": "int", "bool": "bool", "color": "vec4", "enum": "int", "texture": "sampler2D"}
_TOP_FUNCTION = re.compile(r"^\s*(?:(?:highp|mediump|lowp|flat)\s+)*[A-Za-z_]\w*\s+([A-Za-z_]\w*)\s*\(")
_TOP_CONST = re.compile(r"^\s*const\s+[A-Za-z_]\w*(?:\s*\[\s*\w*\s*\])?\s+([A-Za-z_]\w*)")
_TOP_STRUCT = re.compile(r"^\s*struct\s+([A-Za-z_]\w*)")
_KEYWORDS = {"if", "for", "while", "return", "switch", "else", "do"}

Loader = Callable[[str], str]


@dataclass
class Snippet:
    """A piece of GLSL with the label errors should name (``plugin-id: file.glsl``)."""

    label: str
    text: str


class _Builder:
    """Accumulates output lines and the table of source labels used in #line directives."""

    def __init__(self, loader: Loader) -> None:
        self.loader = loader
        self.lines: list[str] = []
        self.line_map: list[tuple[str, int]] = []
        self.files: list[str] = []
        self.included: set[str] = set()

    def file_index(self, label: str) -> int:
        if label not in self.files:
            self.files.append(label)
        return self.files.index(label)

    def emit(self, text: str, label: str, line: int) -> None:
        self.lines.append(text)
        self.line_map.append((label, line))

    def line_directive(self, index: int, line: int) -> str:
        """``#line`` making the next line read as ``line`` of file ``index``."""
        return f"#line {index * LINE_BASE + line} {index}"

    def add_text(self, text: str, label: str, depth: int = 0, rename: Callable[[str], str] | None = None) -> None:
        """Add ``text`` (from ``label``), resolving #include recursively, with #line markers."""
        index = self.file_index(label)
        self.emit(self.line_directive(index, 1), label, 0)
        for number, raw in enumerate(text.splitlines(), start=1):
            match = _INCLUDE.match(raw)
            if match:
                self.include(match.group(1), label, number, depth + 1)
                self.emit(self.line_directive(index, number + 1), label, number)
                continue
            if raw.strip().startswith("#version"):
                raise ShaderCompileError(f"{label}:{number}: #version is written by the host, remove it")
            self.emit(rename(raw) if rename else raw, label, number)

    def include(self, name: str, label: str, number: int, depth: int) -> None:
        """Splice file ``name`` (once per stage, like ``#pragma once``) for ``label``:``number``."""
        if depth > MAX_INCLUDE_DEPTH:
            raise ShaderCompileError(f"{label}:{number}: #include nested deeper than {MAX_INCLUDE_DEPTH} levels")
        if name in self.included:
            return
        self.included.add(name)
        try:
            text = self.loader(name)
        except FileNotFoundError:
            raise ShaderCompileError(f"{label}:{number}: #include \"{name}\": file not found") from None
        self.add_text(text, name, depth)

    def source(self, label: str) -> StageSource:
        stage = StageSource(label, "\n".join(self.lines) + "\n", list(self.line_map))
        stage.files = list(self.files)
        return stage


def schema_uniforms(spec: EffectSpec, prefix: str = "") -> str:
    """The uniform declarations of an effect's parameters: ``uniform float p_<name>;`` etc."""
    lines = []
    for param in spec.parameters:
        glsl_type = _UNIFORM_TYPES.get(param.type)
        if glsl_type is None:
            raise ShaderCompileError(f"{spec.id}: parameter {param.name}: unknown type {param.type!r}")
        lines.append(f"uniform {glsl_type} {uniform_name(param.name, prefix)};")
    return "\n".join(lines)


def uniform_name(param_name: str, prefix: str = "") -> str:
    """The GLSL uniform of a parameter in an effect instance with ``prefix`` ("" when alone)."""
    return f"p_{prefix}{param_name}"


def defined_names(text: str) -> list[str]:
    """Top-level functions, constants and structs a snippet defines (brace depth 0)."""
    names: list[str] = []
    depth = 0
    for raw in text.splitlines():
        line = raw.split("//")[0]
        if depth == 0:
            for pattern in (_TOP_STRUCT, _TOP_CONST, _TOP_FUNCTION):
                match = pattern.match(line)
                if match and match.group(1) not in _KEYWORDS:
                    if not match.group(1).startswith("s25d_") and match.group(1) not in names:
                        names.append(match.group(1))
                    break
        depth += line.count("{") - line.count("}")
    return names


def renamer(spec: EffectSpec, snippets: list[str], prefix: str) -> Callable[[str], str] | None:
    """A function renaming an effect's own names with ``prefix`` (None when prefix is empty)."""
    if not prefix:
        return None
    names = set()
    for text in snippets:
        names.update(defined_names(text))
    mapping = {name: f"{prefix}{name}" for name in names}
    mapping.update({uniform_name(p.name): uniform_name(p.name, prefix) for p in spec.parameters})
    if not mapping:
        return None
    pattern = re.compile(r"\b(" + "|".join(re.escape(n) for n in sorted(mapping, key=len, reverse=True)) + r")\b")
    return lambda line: pattern.sub(lambda m: mapping[m.group(1)], line)


def effect_snippets(spec: EffectSpec, kinds: tuple[str, ...]) -> list[Snippet]:
    """The effect's snippets of the given kinds ("sphere", "surface", "geometry") that it has."""
    out = []
    for kind in kinds:
        text = getattr(spec, f"{kind}_glsl")
        if text:
            out.append(Snippet(f"{spec.id}: {spec.glsl_label(kind)}", text))
    return out


def compose(
    template: str,
    template_label: str,
    loader: Loader,
    effects: list[tuple[EffectSpec, str]] = (),  # type: ignore[assignment]
    kinds: tuple[str, ...] = ("sphere",),
    defines: dict[str, str] | None = None,
) -> StageSource:
    """One stage: ``#version``, ``defines``, then ``template`` with effect code at the marker.

    ``effects`` are (spec, prefix) pairs; a prefix of "" means no renaming (one effect alone).
    """
    builder = _Builder(loader)
    builder.emit(GLSL_VERSION, template_label, 0)
    for name, value in (defines or {}).items():
        builder.emit(f"#define {name} {value}", template_label, 0)
    index = builder.file_index(template_label)
    builder.emit(builder.line_directive(index, 1), template_label, 0)
    marker_seen = False
    for number, raw in enumerate(template.splitlines(), start=1):
        if raw.strip() == EFFECT_MARKER:
            marker_seen = True
            for spec, prefix in effects:
                snippets = effect_snippets(spec, kinds)
                rename = renamer(spec, [s.text for s in snippets], prefix)
                builder.add_text(schema_uniforms(spec, prefix), f"{spec.id}: parameters")
                for snippet in snippets:
                    builder.add_text(snippet.text, snippet.label, depth=1, rename=rename)
            builder.emit(builder.line_directive(index, number + 1), template_label, number)
            continue
        match = _INCLUDE.match(raw)
        if match:
            builder.include(match.group(1), template_label, number, 1)
            builder.emit(builder.line_directive(index, number + 1), template_label, number)
            continue
        builder.emit(raw, template_label, number)
    if effects and not marker_seen:
        raise ShaderCompileError(f"{template_label}: no {EFFECT_MARKER} line to splice effect code at")
    return builder.source(template_label)


def compose_file(relpath: str, loader: Loader, **kwargs) -> StageSource:
    """``compose`` on a shader file of the tree, e.g. ``compose_file("core/fan.vert", read_shader)``."""
    return compose(loader(relpath), relpath, loader, **kwargs)
