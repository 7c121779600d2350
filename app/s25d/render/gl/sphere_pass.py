"""Proxy spheres (Section III-D): per material, a lit sphere rendered into a texture.

The shape pass looks colours up by the normal, so lighting costs one texture fetch per
fragment whatever the shape. A sphere is re-rendered only when what it depends on changes:
its effect and parameter values, the lights (in view space), and the view rotation when the
lights turn with the model or the effect's sphere code reads ``s25d_view_rotation``, and the
time when it reads ``s25d_time``. Everything else reuses the cached texture.
"""
from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from OpenGL import GL

from s25d.effects.spec import EffectSpec, params_key
from s25d.render.cpu.host_block import LightState
from s25d.render.gl.objects import Framebuffer, Program, Texture, VertexArray
from s25d.render.gl.state import get_integer

SPHERE_SIZE = 256
MAX_SPHERES = 64


@dataclass
class _Sphere:
    texture: Texture
    framebuffer: Framebuffer
    state: tuple = ()


def sphere_state(
    spec: EffectSpec, values: dict[str, Any], lights: LightState, rotation_key: tuple, time: float, light_space: str
) -> tuple:
    """The cache key of a proxy sphere: everything its pixels depend on."""
    turns = light_space == "model" or "s25d_view_rotation" in spec.sphere_glsl
    timed = "s25d_time" in spec.sphere_glsl
    return (spec.program_key(), values_key(values), lights, rotation_key if turns else (), time if timed else 0.0)


_VALUES_KEYS: dict[int, tuple[dict[str, Any], str]] = {}


def values_key(values: dict[str, Any]) -> str:
    """``params_key(values)``, remembered for the same dict: a material's resolved values are
    one dict from frame to frame until it changes (render/cpu/materials.py), and hashing them again
    (JSON, then SHA-256) is the most of a sphere's per-frame check. The renderer never
    changes a values dict after it is made."""
    kept = _VALUES_KEYS.get(id(values))
    if kept is not None and kept[0] is values:
        return kept[1]
    if len(_VALUES_KEYS) > 256:
        _VALUES_KEYS.clear()
    key = params_key(values)
    _VALUES_KEYS[id(values)] = (values, key)
    return key


class ProxySpheres:
    """Sphere textures by material id, least recently used dropped beyond MAX_SPHERES."""

    def __init__(self) -> None:
        self._spheres: OrderedDict[str, _Sphere] = OrderedDict()
        self._vao = VertexArray()
        self.renders = 0

    def texture(self, material_id: str, state: tuple, program: Program, prepare: Callable[[], None],
                framebuffer: int | None = None) -> tuple[Texture, bool]:
        """The sphere texture of a material, re-rendered with ``program`` if ``state`` changed.

        ``prepare()`` sets the program's parameter uniforms and textures before drawing.
        ``framebuffer`` is bound again after a render (None: the one bound before, asked only
        then: with Mesa's driver thread a query waits for everything queued before it).
        Returns the texture and whether it was rendered now.
        """
        sphere = self._spheres.get(material_id)
        if sphere is None:
            sphere = self._create()
            self._spheres[material_id] = sphere
            while len(self._spheres) > MAX_SPHERES:
                _, old = self._spheres.popitem(last=False)
                old.framebuffer.release()
        self._spheres.move_to_end(material_id)
        if sphere.state == state:  # (a new sphere has no state: nothing was bound here)
            return sphere.texture, False
        previous = get_integer(GL.GL_DRAW_FRAMEBUFFER_BINDING) if framebuffer is None else framebuffer
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, sphere.framebuffer.id)
        GL.glViewport(0, 0, SPHERE_SIZE, SPHERE_SIZE)
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_STENCIL_TEST)
        GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        program.use()
        prepare()
        self._vao.bind()
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, previous)
        sphere.state = state
        self.renders += 1
        return sphere.texture, True

    def _create(self) -> _Sphere:
        texture = Texture(GL.GL_TEXTURE_2D)
        texture.bind(2)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, SPHERE_SIZE, SPHERE_SIZE, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)
        framebuffer = Framebuffer()
        framebuffer.attach_texture(GL.GL_COLOR_ATTACHMENT0, texture)
        framebuffer.check("proxy sphere")
        return _Sphere(texture, framebuffer)

    def release(self) -> None:
        for sphere in self._spheres.values():
            sphere.framebuffer.release()
        self._spheres.clear()
        self._vao.release()
