"""The shaded cover pass: the tessellated dynamic grid of each shaded part, clipped by the stencil.

One static quad patch per grid tile (a vertex holding its rectangle and part index), all
parts' patches in one buffer and all contour samples in one texture buffer, each uploaded
once per frame. Per part: the program of its material's effect (or the normal-map one),
its proxy sphere bound, and one draw per patch range.
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np
from OpenGL import GL

from s25d.effects.spec import EffectSpec
from s25d.render.cpu.grid import PATCH_DTYPE, ShadedParts
from s25d.render.cpu.shadows import shadow_defines
from s25d.render.gl.effect_params import bind_sampler_units
from s25d.render.gl.objects import LIVE, Buffer, Program, TextureBuffer, VertexArray
from s25d.render.gl.programs import ProgramCache, build_program

SAMPLES_UNIT = 1
SPHERE_UNIT = 2
GRID_STAGES = {"vert": "core/grid.vert", "tesc": "core/grid.tesc", "tese": "core/grid.tese"}
CAPTURE_VARYINGS = ["te_px", "te_nxy", "te_winding", "te_part"]
CAPTURE_BYTES = 24  # per captured vertex: vec2, vec2, float, int
FRINGE_STAGES = {"vert": "core/fringe.vert"}
CLIP_EDGE_STAGES = {"vert": "core/fringe_clip.vert"}  # a clip edge's fringe: the part's own field per vertex


class GridCapture:
    """A part's tessellated grid triangles, captured by transform feedback in the shape pass
    and drawn again by the fur pass without evaluating the normal field a second time."""

    def __init__(self) -> None:
        self.buffer = Buffer(GL.GL_TRANSFORM_FEEDBACK_BUFFER, GL.GL_DYNAMIC_COPY)
        self.feedback = int(np.ravel(GL.glGenTransformFeedbacks(1))[0])
        LIVE["transform_feedback"] += 1
        self.vao = VertexArray()
        self._bound = False
        self.buffer.upload(np.zeros(CAPTURE_BYTES // 4, np.float32))
        self._attach()

    def _attach(self) -> None:
        self.vao.attribute(self.buffer, 0, 2, CAPTURE_BYTES, 0)
        self.vao.attribute(self.buffer, 1, 2, CAPTURE_BYTES, 8)
        self.vao.attribute(self.buffer, 2, 1, CAPTURE_BYTES, 16)
        self.vao.attribute(self.buffer, 3, 1, CAPTURE_BYTES, 20, integer=True)
        GL.glBindVertexArray(0)

    def begin(self, triangles: int) -> None:
        """Start capturing (room for ``triangles`` triangles) into the buffer; the feedback object
        and buffer stay bound from one part to the next until ``unbind``."""
        needed = max(1, 3 * triangles) * CAPTURE_BYTES
        if needed > self.buffer.capacity:
            GL.glBindBuffer(GL.GL_TRANSFORM_FEEDBACK_BUFFER, self.buffer.id)
            self.buffer.capacity = max(needed, 2 * self.buffer.capacity)
            GL.glBufferData(GL.GL_TRANSFORM_FEEDBACK_BUFFER, self.buffer.capacity, None, self.buffer.usage)
            self._bound = False
        if not self._bound:
            GL.glBindTransformFeedback(GL.GL_TRANSFORM_FEEDBACK, self.feedback)
            GL.glBindBufferBase(GL.GL_TRANSFORM_FEEDBACK_BUFFER, 0, self.buffer.id)
            self._bound = True
        GL.glBeginTransformFeedback(GL.GL_TRIANGLES)

    def end(self) -> None:
        GL.glEndTransformFeedback()

    def forget(self) -> None:
        """Bind again at the next ``begin`` (a frame starts with the default object bound)."""
        self._bound = False

    def unbind(self) -> None:
        """Give the default feedback object back (after a frame's last capture)."""
        if self._bound:
            GL.glBindTransformFeedback(GL.GL_TRANSFORM_FEEDBACK, 0)
            self._bound = False

    def draw(self) -> None:
        """Draw what was captured last (as triangles) with the current program."""
        self.vao.bind()
        GL.glDrawTransformFeedback(GL.GL_TRIANGLES, self.feedback)

    def release(self) -> None:
        if self.feedback:
            GL.glDeleteTransformFeedbacks(1, [self.feedback])
            self.feedback = 0
            LIVE["transform_feedback"] -= 1
        self.vao.release()
        self.buffer.release()


class ShadedPass:
    """Owns the grid's patch buffer, the samples TBO and the grid programs."""

    def __init__(self, programs: ProgramCache) -> None:
        self.programs = programs
        self.samples = TextureBuffer()
        self.patch_buffer = Buffer()
        self.vao = VertexArray()
        stride = PATCH_DTYPE.itemsize
        self.vao.attribute(self.patch_buffer, 0, 4, stride, 0)
        self.vao.attribute(self.patch_buffer, 1, 1, stride, 16, integer=True)
        self.vao.attribute(self.patch_buffer, 2, 2, stride, 20)  # tessellation levels
        self.capture = GridCapture()
        self._frame_programs: dict[tuple[int, str], Program] = {}
        GL.glBindVertexArray(0)

    def begin_frame(self) -> None:
        """Forget the programs looked up last frame: within a frame an effect's program is
        found by the spec's identity (its program key, a hash check, is asked once a frame)."""
        self._frame_programs.clear()

    def _memo(self, spec: EffectSpec, kind: str, lookup: Callable[[], Program]) -> Program:
        key = (id(spec), kind)
        program = self._frame_programs.get(key)
        if program is None:
            program = self._frame_programs[key] = lookup()
        return program

    def upload(self, shaded: ShadedParts) -> None:
        """One update of the samples TBO and one of the patch buffer for the whole frame."""
        self.samples.upload(shaded.texels)
        self.patch_buffer.upload(shaded.patches)

    def normals_program(self) -> Program:
        return self.programs.get(
            ("grid-normals",), lambda: build_program("normal map", {**GRID_STAGES, "frag": "core/normals.frag"})
        )

    def normals_fringe_program(self, clip_edge: bool = False) -> Program:
        """The normal map's fringe program; ``clip_edge``: along a clip edge (``shape_program``)."""
        return self.programs.get(
            ("fringe-normals", clip_edge),
            lambda: build_program(
                "normal map fringe", (CLIP_EDGE_STAGES if clip_edge else FRINGE_STAGES) | {"frag": "core/normals.frag"},
                defines={"S25D_FRINGE": "1"},
            ),
        )

    def shape_program(self, spec: EffectSpec, fringe: bool = False, clip_edge: bool = False, shadows: bool = False) -> Program:
        """The shape pass program of an effect (its surface snippet spliced in, if any);
        ``fringe``: the same fragment code on the anti-aliasing fringe's vertices, ``clip_edge``
        on a clip edge's fringe (the part's own normal field at each vertex). The grid
        program of an effect with a geometry snippet also captures its triangles for the fur pass.
        ``shadows``: the variant that reads the cast shadows (S25D_SHADOWS), for a frame with a
        shadow-casting light; the other has the shadow code compiled out."""
        kind = ("shape-clip-edge" if clip_edge else "shape-fringe" if fringe else "shape") + ("+shadows" if shadows else "")
        return self._memo(spec, kind, lambda: self._shape_program(spec, fringe or clip_edge, clip_edge, shadows))

    def _shape_program(self, spec: EffectSpec, fringe: bool, clip_edge: bool = False, shadows: bool = False) -> Program:
        def build() -> Program:
            defines = {"S25D_HAS_SURFACE": "1"} if spec.surface_glsl else {}
            if "contour_px" in spec.surface_glsl:
                defines["S25D_CONTOUR"] = "1"  # the grid computes the distance to the contour
            if fringe:
                defines["S25D_FRINGE"] = "1"
            if shadows:  # and how the effect takes the shadow term
                defines.update({"S25D_SHADOWS": "1", **shadow_defines(spec)})
            stages = CLIP_EDGE_STAGES if clip_edge else FRINGE_STAGES if fringe else GRID_STAGES
            program = build_program(
                f"{spec.id}: shape", {**stages, "frag": "core/shape.frag"}, spec,
                kinds={"frag": ("surface",) if spec.surface_glsl else ()}, defines=defines,
                feedback=CAPTURE_VARYINGS if spec.geometry_glsl and not fringe else None,
            )
            bind_sampler_units(program, spec)
            return program

        kind = ("shape-clip-edge" if clip_edge else "shape-fringe" if fringe else "shape") + ("+shadows" if shadows else "")
        return self.programs.get((kind, spec.program_key()), build)

    def albedo_program(self, spec: EffectSpec, fringe: bool = False, clip_edge: bool = False) -> Program:
        """The albedo pass program of an effect: the shape pass with ``effect_albedo`` (from
        ``spec.albedo``) in place of the proxy sphere and the surface snippet, for the unlit sheet;
        ``fringe`` and ``clip_edge`` as for ``shape_program``."""
        kind = "albedo-clip-edge" if clip_edge else "albedo-fringe" if fringe else "albedo"
        return self._memo(spec, kind, lambda: self._albedo_program(spec, fringe or clip_edge, clip_edge))

    def _albedo_program(self, spec: EffectSpec, fringe: bool, clip_edge: bool = False) -> Program:
        def build() -> Program:
            defines = {"S25D_ALBEDO": "1"}
            if "contour_px" in spec.surface_glsl + spec.albedo_glsl:
                defines["S25D_CONTOUR"] = "1"
            if fringe:
                defines["S25D_FRINGE"] = "1"
            stages = CLIP_EDGE_STAGES if clip_edge else FRINGE_STAGES if fringe else GRID_STAGES
            program = build_program(
                f"{spec.id}: albedo", {**stages, "frag": "core/shape.frag"}, spec,
                kinds={"frag": ("surface", "albedo")}, defines=defines,
            )
            bind_sampler_units(program, spec)
            return program

        kind = "albedo-clip-edge" if clip_edge else "albedo-fringe" if fringe else "albedo"
        return self.programs.get((kind, spec.program_key(), spec.albedo), build)

    def sphere_program(self, spec: EffectSpec) -> Program:
        """The proxy-sphere program of an effect."""
        return self._memo(spec, "sphere", lambda: self._sphere_program(spec))

    def _sphere_program(self, spec: EffectSpec) -> Program:
        def build() -> Program:
            program = build_program(
                f"{spec.id}: sphere", {"vert": "core/sphere.vert", "frag": "core/sphere.frag"}, spec,
                kinds={"frag": ("sphere",)},
            )
            bind_sampler_units(program, spec)
            return program

        return self.programs.get(("sphere", spec.program_key()), build)

    def fur_program(self, spec: EffectSpec, shadows: bool = False) -> Program:
        """The geometry pass program of an effect with a geometry snippet (fur); ``shadows`` as
        for ``shape_program``."""
        kind = "geometry+shadows" if shadows else "geometry"
        return self._memo(spec, kind, lambda: self._fur_program(spec, shadows))

    def _fur_program(self, spec: EffectSpec, shadows: bool = False) -> Program:
        def build() -> Program:
            program = build_program(
                f"{spec.id}: geometry",
                {"vert": "core/fur_capture.vert", "geom": "core/fur.geom", "frag": "core/strand.frag"}, spec,
                kinds={"geom": ("geometry",)}, defines={"S25D_SHADOWS": "1"} if shadows else None,
            )
            bind_sampler_units(program, spec)
            return program

        kind = "geometry+shadows" if shadows else "geometry"
        return self.programs.get((kind, spec.program_key()), build)

    def bind_inputs(self) -> None:
        """The samples texture buffer on its unit, and the grid's patches (one vertex each)."""
        self.samples.bind(SAMPLES_UNIT)
        self.bind_grid()
        GL.glPatchParameteri(GL.GL_PATCH_VERTICES, 1)

    def bind_grid(self) -> None:
        """The grid's patch vertex array (GL_PATCH_VERTICES must be 1: Renderer sets it per frame)."""
        self.vao.bind()

    def draw(self, ranges: list[tuple[int, int]]) -> int:
        """Draw a part's patch ranges with the current program; returns the number of draws."""
        for first, count in ranges:
            GL.glDrawArrays(GL.GL_PATCHES, first, count)
        return len(ranges)

    def release(self) -> None:
        self.capture.release()
        self.vao.release()
        self.patch_buffer.release()
        self.samples.release()


def renderer_glsl_check(spec: EffectSpec) -> None:
    """Compile ``spec`` in the renderer's real programs (sphere, shape, fringe, geometry, albedo), then
    free them.

    Needs a current GL 4.2 core context; raises ShaderCompileError naming the file and line.
    It is the ``glsl_check`` of ``plugin_host.load_effects`` for callers that have a context.
    """
    programs = ProgramCache()
    shaded = ShadedPass(programs)
    try:
        shaded.sphere_program(spec)
        shaded.shape_program(spec)
        shaded.shape_program(spec, fringe=True)
        if spec.geometry_glsl:
            shaded.fur_program(spec)
        if spec.albedo_glsl:
            shaded.albedo_program(spec)
    finally:
        shaded.release()
        programs.release()
