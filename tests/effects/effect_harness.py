"""Compile and draw an effect's snippets on their own, through the renderer's composer.

``compile_effect(spec)`` is the GLSL check the plugin host takes (``load_effects(glsl_check=...)``):
it splices each snippet into a small host program written to the GLSL contract and links
it, so a broken snippet fails with ``plugin-id: file.glsl:LINE: message``.
``draw_effect`` renders a ball of the effect (sphere, surface and strands) into an image.
"""
from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from s25d.render.gl import platform as _platform  # noqa: F401  (EGL before OpenGL.GL)

# isort: split
from OpenGL import GL

from s25d.effects.params import uniform_value
from s25d.effects.spec import EffectSpec
from s25d.errors import ShaderCompileError
from s25d.render.composer import compose_file
from s25d.render.gl.program import link_program
from s25d.resources import read_shader

HERE = Path(__file__).parent / "glsl"
KEY_LIGHT = (0.4, 0.5, 0.77)


def _load(name: str) -> str:
    local = HERE / name
    if local.is_file():
        return local.read_text(encoding="utf-8")
    return read_shader(name)


def _program(spec: EffectSpec, stages: dict[str, tuple[str, tuple[str, ...]]]) -> int:
    sources = {}
    try:
        for kind, (path, kinds) in stages.items():
            sources[kind] = compose_file(path, _load, effects=[(spec, "")] if kinds else [], kinds=kinds)
        return link_program(sources, spec.id)
    except ShaderCompileError as error:
        message = str(error)
        raise ShaderCompileError(message if message.startswith(spec.id) else f"{spec.id}: {message}") from None


def _surface_stages(spec: EffectSpec) -> dict[str, tuple[str, tuple[str, ...]]]:
    if spec.surface_glsl:
        return {"vert": ("fullscreen.vert", ()), "frag": ("surface.frag", ("sphere", "surface"))}
    return {"vert": ("fullscreen.vert", ()), "frag": ("sphere.frag", ("sphere",))}


def _strand_stages() -> dict[str, tuple[str, tuple[str, ...]]]:
    return {"vert": ("grid.vert", ()), "geom": ("strands.geom", ("geometry",)), "frag": ("strands.frag", ())}


def compile_effect(spec: EffectSpec) -> None:
    """Compile and link every snippet of ``spec``; raise ShaderCompileError naming file and line."""
    programs = [] if spec.solid and not spec.sphere_glsl else [_program(spec, _surface_stages(spec))]
    if spec.geometry_glsl:
        programs.append(_program(spec, _strand_stages()))
    for program in programs:
        GL.glDeleteProgram(program)


def _set_uniforms(program: int, spec: EffectSpec, values: dict[str, Any], size: int, time: float,
                  textures: list[int], rotation: np.ndarray) -> None:
    def loc(name: str) -> int:
        return GL.glGetUniformLocation(program, name)

    GL.glUniform1i(loc("s25d_light_count"), 1)
    GL.glUniform3f(loc("s25d_light_dir[0]"), *(np.array(KEY_LIGHT) / np.linalg.norm(KEY_LIGHT)))
    GL.glUniform3f(loc("s25d_light_color[0]"), 1.0, 1.0, 1.0)
    GL.glUniform1f(loc("s25d_time"), time)
    GL.glUniformMatrix3fv(loc("s25d_view_rotation"), 1, GL.GL_TRUE, rotation.astype(np.float32))
    GL.glUniform2f(loc("harness_size"), float(size), float(size))
    unit = 0
    for param in spec.parameters:
        where = loc(f"p_{param.name}")
        value = uniform_value(param, values[param.name])
        if param.type == "texture":
            texture = _texture(spec.default_texture(param.name) if value == "" else None)
            textures.append(texture)
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
            GL.glUniform1i(where, unit)
            unit += 1
        elif param.type == "float":
            GL.glUniform1f(where, float(value))
        elif param.type == "color":
            GL.glUniform4f(where, *value)
        else:
            GL.glUniform1i(where, int(value))


def _texture(png: bytes | None) -> int:
    """A mipmapped RGBA texture of ``png``, row 0 (the image's top) at t = 0."""
    pixels = np.asarray(Image.open(io.BytesIO(png)).convert("RGBA")) if png else np.full((1, 1, 4), 255, np.uint8)
    texture = int(GL.glGenTextures(1))
    GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, pixels.shape[1], pixels.shape[0], 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(pixels))
    GL.glGenerateMipmap(GL.GL_TEXTURE_2D)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
    return texture


def _grid_triangles(cells: int = 12) -> np.ndarray:
    """Triangles of a square grid over [-50, 50]^2, as (N, 2) float32 positions."""
    edges = np.linspace(-50.0, 50.0, cells + 1)
    x0, y0 = np.meshgrid(edges[:-1], edges[:-1])
    x1, y1 = x0 + edges[1] - edges[0], y0 + edges[1] - edges[0]
    quads = np.stack([x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1], axis=-1).reshape(-1, 2)
    inside = np.linalg.norm(quads.reshape(-1, 3, 2).mean(axis=1), axis=1) < 48.0
    return quads.reshape(-1, 3, 2)[inside].reshape(-1, 2).astype(np.float32)


def view_rotation(pitch: float, yaw: float) -> np.ndarray:
    """Rx(pitch) * Ry(yaw), degrees: model space to view space (docs/DEVELOPING.md)."""
    p, y = np.radians(pitch), np.radians(yaw)
    rx = np.array([[1, 0, 0], [0, np.cos(p), -np.sin(p)], [0, np.sin(p), np.cos(p)]])
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    return rx @ ry


def draw_effect(spec: EffectSpec, values: dict[str, Any] | None = None, size: int = 160, time: float = 0.0,
                pitch: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """An (size, size, 4) uint8 image of a ball with ``spec`` seen at (pitch, yaw) (row 0 at the top)."""
    values = {**spec.defaults(), **(values or {})}
    rotation = view_rotation(pitch, yaw)
    framebuffer, color = int(GL.glGenFramebuffers(1)), int(GL.glGenRenderbuffers(1))
    vao = int(GL.glGenVertexArrays(1))
    textures: list[int] = []
    programs: list[int] = []
    buffers: list[int] = []
    try:
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, color)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, size, size)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, color)
        GL.glViewport(0, 0, size, size)
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glBindVertexArray(vao)
        programs.append(_program(spec, _surface_stages(spec)))
        GL.glUseProgram(programs[-1])
        _set_uniforms(programs[-1], spec, values, size, time, textures, rotation)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        if spec.geometry_glsl:
            programs.append(_program(spec, _strand_stages()))
            GL.glUseProgram(programs[-1])
            _set_uniforms(programs[-1], spec, values, size, time, textures, rotation)
            triangles = _grid_triangles()
            buffers.append(int(GL.glGenBuffers(1)))
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[-1])
            GL.glBufferData(GL.GL_ARRAY_BUFFER, triangles.nbytes, triangles, GL.GL_STATIC_DRAW)
            where = GL.glGetAttribLocation(programs[-1], "position")
            GL.glEnableVertexAttribArray(where)
            GL.glVertexAttribPointer(where, 2, GL.GL_FLOAT, GL.GL_FALSE, 0, None)
            GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(triangles))
        pixels = GL.glReadPixels(0, 0, size, size, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = np.frombuffer(pixels, np.uint8).reshape(size, size, 4)[::-1].copy()
    finally:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glUseProgram(0)
        GL.glBindVertexArray(0)
        GL.glDeleteVertexArrays(1, [vao])
        GL.glDeleteFramebuffers(1, [framebuffer])
        GL.glDeleteRenderbuffers(1, [color])
        for program in programs:
            GL.glDeleteProgram(program)
        if textures:
            GL.glDeleteTextures(len(textures), textures)
        if buffers:
            GL.glDeleteBuffers(len(buffers), buffers)
    return image
