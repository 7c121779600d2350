"""Cast shadows, the GL part: the relief pass, the shadow map pass and the spheres in shadow.

Draws a frame's ``ShadowPlan`` (render/cpu/shadows.py, where the method is described): the
relief of its parts into a coarse RGBA32F buffer, the shadow map marched from it (one R8 texel
per four target pixels, each way), blurred once (a tent over 3x3 texels: the march's jitter would
show as speckles) and bound on SHADOW_MAP_UNIT for the shape and fur passes, and
each shaded material's second proxy sphere, lit by the lights that cast no shadow, bound on
SHADOW_SPHERE_UNIT. A frame without a ShadowPlan binds a block whose count is 0: the shaders
sample nothing.
"""
from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from s25d.render.cpu.batches import Batch, grid_ranges
from s25d.render.cpu.grid import ShadedParts
from s25d.render.cpu.host_block import BLOCK_BINDING
from s25d.render.cpu.shadows import MAP_SCALE, NO_SHADOWS, RELIEF_SCALE, Box, ShadowPlan
from s25d.render.gl import GL
from s25d.render.gl.host_block import HostBlock
from s25d.render.gl.objects import Buffer, Framebuffer, Program, Texture, VertexArray
from s25d.render.gl.programs import ProgramCache, build_program
from s25d.render.gl.sphere_pass import ProxySpheres

SHADOW_BINDING = 1  # the S25DShadows uniform block
RELIEF_UNIT = 0  # read by the shadow map pass, drawn right after the relief (unit 0 is every pass's scratch)
SHADOW_MAP_UNIT = 14  # read by the shape and fur passes (shaders/lib/shadow.glsl); no pass uses it as scratch
SHADOW_SPHERE_UNIT = 15  # shaders/core/shape.frag
SHADOW_MAP_STAGES = {"vert": "core/sphere.vert", "frag": "core/shadow_map.frag"}
SHADOW_BLUR_STAGES = {"vert": "core/sphere.vert", "frag": "core/shadow_blur.frag"}
RELIEF_STAGES = {"vert": "core/grid.vert", "tesc": "core/relief.tesc", "tese": "core/grid.tese", "frag": "core/relief.frag"}
Target = tuple[Framebuffer, Texture, int, int]  # framebuffer, its colour texture, width, height


def _scissor(box: Box, scale: float, width: int, height: int) -> None:
    x0, y0 = int(math.floor(box[0] * scale)), int(math.floor(box[1] * scale))
    x1, y1 = min(width, int(math.ceil(box[2] * scale)) + 1), min(height, int(math.ceil(box[3] * scale)) + 1)
    GL.glScissor(x0, y0, max(0, x1 - x0), max(0, y1 - y0))


class ShadowPass:
    """Owns the relief buffer, the shadow map, their programs, the shadow block, the spheres in
    shadow and the host block they are lit by. ``prepare(plan.shadows)`` each frame."""

    def __init__(self, programs: ProgramCache) -> None:
        self.programs = programs
        self.block = Buffer(GL.GL_UNIFORM_BUFFER, GL.GL_DYNAMIC_DRAW)
        self.host = HostBlock()  # lit by the lights that cast no shadow
        self.spheres = ProxySpheres()
        self.plan: ShadowPlan | None = None
        self.textures: dict[str, Texture] = {}  # material id -> its sphere in shadow, this frame
        self._relief: Target | None = None
        self._map: Target | None = None
        self._blurred: Target | None = None
        self._vao = VertexArray()
        self._uploaded: bytes = b""
        self._host_uploaded = False

    @property
    def active(self) -> bool:
        """Whether this frame has shadows."""
        return self.plan is not None

    def shadow_map_program(self) -> Program:
        return self.programs.get(("shadow-map",), lambda: build_program("shadow map", SHADOW_MAP_STAGES))

    def shadow_blur_program(self) -> Program:
        return self.programs.get(("shadow-blur",), lambda: build_program("shadow blur", SHADOW_BLUR_STAGES))

    def relief_program(self) -> Program:
        defines = {"S25D_RELIEF": "1", "S25D_CONTOUR": "1"}
        return self.programs.get(("relief",), lambda: build_program("relief", RELIEF_STAGES, defines=defines))

    def prepare(self, plan: ShadowPlan | None) -> None:
        """Upload and bind this frame's shadow block (count 0 without ``plan``)."""
        self.plan = plan
        self.textures = {}
        self._host_uploaded = False
        data = NO_SHADOWS if plan is None else plan.block
        raw = data.tobytes()
        if raw != self._uploaded:
            self.block.upload(data)
            self._uploaded = raw
        GL.glBindBufferBase(GL.GL_UNIFORM_BUFFER, SHADOW_BINDING, self.block.id)

    def draw_relief(self, shaded: ShadedParts, bind_inputs: Callable[[], None]) -> int:
        """Draw the plan's relief into the relief buffer, march the shadow map from it, blur it and
        bind that on SHADOW_MAP_UNIT; leaves blending and the stencil test off and the blurred
        map's framebuffer bound. Returns the draw calls."""
        plan = self.plan
        assert plan is not None
        (width, height), (map_width, map_height) = plan.relief_size, plan.map_size
        self._relief = relief = self._target(self._relief, width, height, GL.GL_RGBA32F, GL.GL_NEAREST, "relief buffer")
        self._map = shadow_map = self._target(self._map, map_width, map_height, GL.GL_R8, GL.GL_LINEAR, "shadow map")
        self._blurred = blurred = self._target(self._blurred, map_width, map_height, GL.GL_R8, GL.GL_LINEAR, "blurred shadow map")
        box = plan.box  # both passes only there: the shape pass reads the map nowhere else
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, relief[0].id)
        GL.glViewport(0, 0, width, height)
        _scissor(box, RELIEF_SCALE, width, height)
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_STENCIL_TEST)
        GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        GL.glClearBufferfv(GL.GL_COLOR, 0, np.array([-1e30, -1.0, 0.0, 0.0], np.float32))
        calls = 0
        if plan.parts:
            self.relief_program().use()
            bind_inputs()
            for first, count in grid_ranges(Batch(list(plan.parts)), shaded):
                GL.glDrawArrays(GL.GL_PATCHES, first, count)
                calls += 1
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, shadow_map[0].id)
        GL.glViewport(0, 0, map_width, map_height)
        _scissor(box, MAP_SCALE, map_width, map_height)
        relief[1].bind(RELIEF_UNIT)
        self.shadow_map_program().use()
        self._vao.bind()
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, blurred[0].id)  # the same viewport and scissor
        shadow_map[1].bind(RELIEF_UNIT)
        self.shadow_blur_program().use()
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        blurred[1].bind(SHADOW_MAP_UNIT)
        return calls + 2

    @staticmethod
    def _target(kept: Target | None, width: int, height: int, internal: int, filtering: int, what: str) -> Target:
        """``kept`` if it has this size, else a new texture framebuffer (``kept`` released)."""
        if kept is not None and kept[2:] == (width, height):
            return kept
        if kept is not None:
            kept[0].release()  # and its texture
        texture = Texture(GL.GL_TEXTURE_2D)
        texture.bind(RELIEF_UNIT)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, internal, width, height, 0, GL.GL_RGBA, GL.GL_FLOAT, None)
        for name in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, name, filtering)
        for name in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, name, GL.GL_CLAMP_TO_EDGE)
        framebuffer = Framebuffer()
        framebuffer.attach_texture(GL.GL_COLOR_ATTACHMENT0, texture)
        framebuffer.check(what)
        return framebuffer, texture, width, height

    def sphere(self, material_id: str, state: tuple, program: Program, prepare: Callable[[], None],
               framebuffer: int | None, main_host: HostBlock) -> bool:
        """The material's sphere in shadow (lit by the plan's lights), re-rendered when ``state``
        changed; kept in ``textures``. Returns whether it was rendered now."""
        plan = self.plan
        assert plan is not None
        switched = False

        def lit_in_shadow() -> None:
            nonlocal switched
            if not self._host_uploaded:
                self.host.buffer.upload(plan.host_block)
                self._host_uploaded = True
            GL.glBindBufferBase(GL.GL_UNIFORM_BUFFER, BLOCK_BINDING, self.host.buffer.id)
            switched = True
            prepare()

        texture, rendered = self.spheres.texture(material_id, state, program, lit_in_shadow, framebuffer)
        if switched:
            GL.glBindBufferBase(GL.GL_UNIFORM_BUFFER, BLOCK_BINDING, main_host.buffer.id)
        self.textures[material_id] = texture
        return rendered

    def bind_sphere(self, material_id: str, bound: dict[int, int]) -> None:
        """Bind a material's sphere in shadow on SHADOW_SPHERE_UNIT (``bound``: what is bound where)."""
        texture = self.textures.get(material_id)
        if texture is not None and bound.get(SHADOW_SPHERE_UNIT) != texture.id:
            texture.bind(SHADOW_SPHERE_UNIT)
            bound[SHADOW_SPHERE_UNIT] = texture.id

    def end_frame(self) -> None:
        """Unbind what the frame bound on the shadow units (the caller's state wants zero there)."""
        if self.active:
            for unit in sorted({RELIEF_UNIT, SHADOW_MAP_UNIT, SHADOW_SPHERE_UNIT}):
                GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
                GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
            GL.glActiveTexture(GL.GL_TEXTURE0)

    def release(self) -> None:
        for kept in (self._relief, self._map, self._blurred):
            if kept is not None:
                kept[0].release()
        self._relief = self._map = self._blurred = None
        self._vao.release()
        self.spheres.release()
        self.host.release()
        self.block.release()
