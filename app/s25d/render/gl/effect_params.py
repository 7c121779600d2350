"""Setting an effect's parameter values as the uniforms ``p_<name>`` of a program.

Values only ever become uniforms (and bound textures): a parameter change never relinks.
Texture parameters name a document asset ("assets/x.png") or "" for the effect's built-in
image; decoded images are uploaded once and cached by their bytes.
"""
from __future__ import annotations

import hashlib
import io
from collections.abc import Mapping
from typing import Any

import numpy as np
from OpenGL import GL

from s25d.effects.spec import EffectSpec
from s25d.errors import S25DError
from s25d.render.composer import uniform_name
from s25d.render.gl.objects import Program, Texture

FIRST_EFFECT_TEXTURE_UNIT = 3  # 0: spare, 1: contour samples TBO, 2: proxy sphere
MAX_CACHED_IMAGES = 32


def texture_units(spec: EffectSpec) -> dict[str, int]:
    """The texture unit of each texture parameter, in schema order (worked out once per
    parameter list: a frame asks for every part that binds an effect's images)."""
    params = tuple(map(id, spec.parameters))
    kept = spec.__dict__.get("_texture_units")
    if kept is not None and kept[0] == params:
        return kept[1]
    names = [p.name for p in spec.parameters if p.type == "texture"]
    units = {name: FIRST_EFFECT_TEXTURE_UNIT + i for i, name in enumerate(names)}
    spec.__dict__["_texture_units"] = (params, units)
    return units


def bind_sampler_units(program: Program, spec: EffectSpec) -> None:
    """Point the program's sampler uniforms at their units (once, when it is built)."""
    program.use()
    for name, unit in texture_units(spec).items():
        loc = program.location(uniform_name(name))
        if loc >= 0:
            GL.glUniform1i(loc, unit)


def _as_rgba(value: Any) -> tuple[float, float, float, float]:
    values = [float(v) for v in value]
    if len(values) < 3:
        return (1.0, 0.0, 1.0, 1.0)
    r, g, b, a = (values + [1.0])[:4]
    return (r, g, b, a)


def set_values(program: Program, spec: EffectSpec, values: dict[str, Any]) -> None:
    """Write the non-texture parameter values into the program's ``p_*`` uniforms."""
    program.use()
    for param in spec.parameters:
        loc = program.location(uniform_name(param.name))
        if loc < 0 or param.type == "texture":
            continue
        value = values.get(param.name, param.default)
        if param.type == "float":
            GL.glUniform1f(loc, float(value))
        elif param.type in ("int", "bool"):
            GL.glUniform1i(loc, int(value))
        elif param.type == "enum":
            index = param.choices.index(value) if value in param.choices else int(value) if isinstance(value, (int, float)) else 0
            GL.glUniform1i(loc, index)
        elif param.type == "color":
            GL.glUniform4f(loc, *_as_rgba(value))


class ImageTextures:
    """PNG bytes to GL textures (RGBA8, mipmapped, repeat), cached by content."""

    def __init__(self) -> None:
        self._textures: dict[str, Texture] = {}
        self._digests: dict[int, tuple[bytes, str]] = {}  # id(png) -> (png, its digest)

    def digest(self, png: bytes) -> str:
        """The content key of ``png``, hashed once per bytes object: hashing a large image for every
        part of every frame cost milliseconds (environment maps, tonal art maps)."""
        known = self._digests.get(id(png))
        if known is not None and known[0] is png:
            return known[1]
        key = hashlib.sha1(png).hexdigest()
        if len(self._digests) >= 4 * MAX_CACHED_IMAGES:
            self._digests.clear()
        self._digests[id(png)] = (png, key)
        return key

    def texture(self, png: bytes, label: str) -> Texture:
        key = self.digest(png)
        cached = self._textures.get(key)
        if cached is not None:
            return cached
        image = decode_png(png, label)
        texture = Texture(GL.GL_TEXTURE_2D)
        texture.bind(0)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, image.shape[1], image.shape[0], 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, image)
        GL.glGenerateMipmap(GL.GL_TEXTURE_2D)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
        if len(self._textures) >= MAX_CACHED_IMAGES:
            oldest = next(iter(self._textures))
            self._textures.pop(oldest).release()
        self._textures[key] = texture
        return texture

    def bind(self, spec: EffectSpec, values: dict[str, Any], assets: Mapping[str, bytes],
             bound: dict[int, int] | None = None) -> None:
        """Bind every texture parameter's image to its unit (built-in image for "" or a missing
        asset); ``bound`` (unit -> texture id, kept up to date) skips what is bound already."""
        for name, unit in texture_units(spec).items():
            value = values.get(name) or ""
            png = assets.get(value) if value else None
            png = png if png is not None else spec.default_texture(name)
            if png is None:
                continue
            texture = self.texture(png, f"{spec.id}: {name}")
            if bound is None or bound.get(unit) != texture.id:
                texture.bind(unit)
                if bound is not None:
                    bound[unit] = texture.id

    def release(self) -> None:
        for texture in self._textures.values():
            texture.release()
        self._textures.clear()


def decode_png(png: bytes, label: str) -> np.ndarray:
    """PNG bytes to an (H, W, 4) uint8 array, row 0 the image's top."""
    from PIL import Image

    try:
        with Image.open(io.BytesIO(png)) as image:
            return np.ascontiguousarray(np.asarray(image.convert("RGBA"), dtype=np.uint8))
    except Exception as error:  # noqa: BLE001 - any decoder failure is a bad asset
        raise S25DError(f"{label}: cannot decode image: {error}") from None
