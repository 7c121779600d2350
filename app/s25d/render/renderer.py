"""The renderer: a ViewAt and a camera in, a shaded 2.5D image out, through OpenGL 4.2 core.

A frame goes through three stages (docs/DEVELOPING.md): ``scene`` (the view with its materials
resolved, lights, background and assets: render/cpu/scene.py), ``plan`` (every array, batch and
uniform of the frame, numpy alone: render/cpu/plan.py) and ``draw`` (the GL passes, which read
only the plan). ``render`` runs the three.

One ``Renderer`` per GL context. ``draw`` draws into an offscreen target it owns (with
a stencil; supersampled when asked) and copies the result into the framebuffer id it is
given (an offscreen one headless, Qt's defaultFramebufferObject() in the editor), which it
leaves bound, with the caller's viewport and GL state given back (render/gl/state.py:
bindings zero, capabilities, masks and blend function as they were). Per batch of
parts, back to front: stencil the contour, anti-aliasing fringe, cover (solid quad or tessellated
grid), fur strands, stroke; a clipped part first writes where it may be seen into the stencil
(render/cpu/clip_plan.py, fill_pass.build_clip).
``render_image`` is the headless convenience used by ``s25d render``, exports and tests.
"""
from __future__ import annotations

import math
import time as _time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from s25d.effects.spec import EffectSpec
from s25d.errors import S25DError, ShaderCompileError
from s25d.model.document import Document
from s25d.model.view import ViewAt
from s25d.render.cpu.batches import Batch, grid_ranges
from s25d.render.cpu.camera import Camera, fit_camera
from s25d.render.cpu.contour import SEGMENT_PX
from s25d.render.cpu.frame import PartDraw
from s25d.render.cpu.host_block import GridSettings
from s25d.render.cpu.materials import RGBA, EffectSource, Shading
from s25d.render.cpu.plan import STRAND_WIDTH_PX, FramePlan, Mode, PlanSettings, plan_frame
from s25d.render.cpu.scene import Scene, build_scene
from s25d.render.gl import GL
from s25d.render.gl import platform as _platform
from s25d.render.gl.effect_params import FIRST_EFFECT_TEXTURE_UNIT, ImageTextures, set_values, texture_units
from s25d.render.gl.fill_pass import FillPass, begin_clip_edge, begin_cover, begin_fringe, begin_unclipped
from s25d.render.gl.host_block import HostBlock
from s25d.render.gl.objects import Program, Texture, check_gl
from s25d.render.gl.programs import ProgramCache, build_program
from s25d.render.gl.readback import Readback
from s25d.render.gl.shaded_pass import SAMPLES_UNIT, SPHERE_UNIT, ShadedPass
from s25d.render.gl.shadow_pass import ShadowPass
from s25d.render.gl.sphere_pass import ProxySpheres, sphere_state
from s25d.render.gl.state import SavedState
from s25d.render.gl.targets import (
    Downsampler,
    MultisampleTarget,
    RenderTarget,
    blit_into,
    is_multisampled,
    stencil_bits,
    supersampling_factor,
)

Spheres = dict[str, tuple[Texture, dict[str, Any]]]  # material id -> (proxy sphere, parameter values)
Effects = EffectSource | Mapping[str, EffectSpec] | Iterable[EffectSpec] | None
"""What a Renderer takes its effects from: a registry (``get`` and ``all``), a mapping by id, a
list of specs, or None (the installed plugins, loaded once)."""

__all__ = ["Camera", "fit_camera", "Renderer", "FrameTiming", "FramePlan", "Scene", "render_image", "EffectTable",
           "EffectSource", "Mode", "STRAND_WIDTH_PX"]


@dataclass
class FrameTiming:
    """Milliseconds of the last ``draw``, by GL step (what ``s25d bench`` reads besides its own
    timing of ``plan`` and ``draw``)."""

    upload_ms: float = 0.0  # buffer and TBO updates
    draw_ms: float = 0.0  # submitting draw calls (Python + driver), not GPU completion
    proxy_ms: float = 0.0  # proxy spheres re-rendered this frame
    proxy_renders: int = 0
    draw_calls: int = 0
    shadow_ms: float = 0.0  # the relief and shadow map passes of cast shadows (render/gl/shadow_pass.py), 0 without


class EffectTable:
    """Effects by id, from a registry (``.get``), a mapping or a list of EffectSpec."""

    def __init__(self, effects: Effects = None) -> None:
        self._effects: dict[str, EffectSpec] = {}
        specs: Iterable[EffectSpec]
        if effects is None:
            specs = _load_registry()
        elif hasattr(effects, "all"):
            specs = effects.all()
        elif isinstance(effects, Mapping):
            specs = list(effects.values())
        else:
            specs = effects  # type: ignore[assignment]
        for spec in specs:
            self._effects[spec.id] = spec

    def get(self, effect_id: str | None) -> EffectSpec | None:
        return self._effects.get(effect_id) if effect_id else None

    def all(self) -> list[EffectSpec]:
        return list(self._effects.values())


def texture_units_used(shadings: list[Shading]) -> int:
    """How many texture units (from 0) a frame with these shadings may bind."""
    effects = {id(s.effect): s.effect for s in shadings if s.effect is not None}  # each effect once
    return FIRST_EFFECT_TEXTURE_UNIT + max((len(texture_units(effect)) for effect in effects.values()), default=0)


def _load_registry() -> Iterable[EffectSpec]:
    from s25d.plugin_host.manager import load_effects

    return load_effects().all()


class RenderCancelled(Exception):
    """A render stopped by its ``progress`` callback (the user pressed Cancel)."""


class Renderer:
    """Draws views of documents; needs a current GL 4.2 core context for its whole life.

    ``grid`` sets the dynamic grid's density (cell size in pixels on screen) and
    ``segment_px`` the contour segment length on screen: the quality/speed trade-off.
    Edges are always anti-aliased by fringes; ``samples`` > 1 adds supersampling (4: 2x2)
    or, with ``antialias="msaa"``, multisampling, for exports rather than interaction.
    """

    def __init__(
        self,
        effects: Effects = None,
        samples: int = 1,
        grid: GridSettings | None = None,
        segment_px: float = SEGMENT_PX,
        antialias: Literal["supersample", "msaa"] = "supersample",
    ) -> None:
        self.effects = effects if isinstance(effects, EffectTable) else EffectTable(effects)
        self.samples = max(0, int(samples))
        self.antialias = antialias
        self.grid = grid or GridSettings()
        self.segment_px = float(segment_px)
        self.batch_parts = True  # draw consecutive parts that cannot overlap as one (render/cpu/batches.py)
        self.timing = FrameTiming()
        self.debug = _platform.gl_debug_enabled()
        self.programs = ProgramCache()
        self.host = HostBlock()
        fan = self.programs.get(("fan",), lambda: build_program("fan", {"vert": "core/fan.vert", "frag": "core/fan.frag"}))
        cover = self.programs.get(
            ("cover",), lambda: build_program("cover", {"vert": "core/cover.vert", "frag": "core/cover.frag"})
        )
        fringe = self.programs.get(
            ("fringe",), lambda: build_program("fringe", {"vert": "core/fringe.vert", "frag": "core/fringe_solid.frag"})
        )
        self.fill = FillPass(fan, cover, fringe)
        self.shaded = ShadedPass(self.programs)
        self.shadows = ShadowPass(self.programs)
        self.spheres = ProxySpheres()
        self.images = ImageTextures()
        self.downsampler = Downsampler()
        self.grid.max_level = min(self.grid.max_level, int(GL.glGetIntegerv(GL.GL_MAX_TESS_GEN_LEVEL)))
        self._target: RenderTarget | MultisampleTarget | None = None
        self.effect_errors: dict[str, str] = {}
        self._materials: dict[str, tuple] = {}  # MaterialResolver's cache, from frame to frame
        self.max_size = min(
            int(GL.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE)), int(GL.glGetIntegerv(GL.GL_MAX_RENDERBUFFER_SIZE))
        )
        self._check("renderer setup")

    def _check(self, where: str) -> None:
        if self.debug:
            check_gl(where)

    def scene_target(self, width: int, height: int) -> RenderTarget | MultisampleTarget:
        if self._target is None or not self._target.matches(width, height):
            if self._target is not None:
                self._target.release()
            if self.antialias == "msaa" and self.samples > 1:
                self._target = MultisampleTarget(width, height, self.samples)
            else:
                self._target = RenderTarget(width, height)
        return self._target

    @property
    def supersampling(self) -> int:
        """Supersampling factor per axis (``samples`` = 4 draws at twice the size each way)."""
        return supersampling_factor(self.samples) if self.antialias == "supersample" else 1

    def factor_for(self, camera: Camera) -> int:
        """The supersampling factor used for an image of this size: ``supersampling``, less if the
        supersampled target would exceed the driver's largest texture."""
        largest = max(camera.width, camera.height)
        if largest > self.max_size:
            raise S25DError(f"image size {camera.width}x{camera.height}: larger than this driver's limit of {self.max_size} pixels")
        k = self.supersampling
        while k > 1 and largest * k > self.max_size:
            k -= 1
        return k

    def scene_camera(self, camera: Camera) -> Camera:
        """The camera of the supersampled scene target for a final ``camera``."""
        k = self.factor_for(camera)
        return Camera(camera.center, camera.scale * k, camera.width * k, camera.height * k)

    def scene(self, doc: Document, view: ViewAt, background: RGBA | None = None) -> Scene:
        """The Scene of ``view`` (interpolated from ``doc``): materials resolved against this
        renderer's effects; ``background`` (straight RGBA) drawn instead of the document's."""
        return build_scene(doc, view, self.effects, self._materials, background)

    def plan(self, scene: Scene, camera: Camera, time: float = 0.0, mode: Mode = "color") -> FramePlan:
        """The FramePlan of ``scene`` seen by ``camera`` (the final image's; supersampled here as
        this renderer does); ValueError for a non-finite orientation or time (they would draw
        garbage). Builds the programs of the effects it meets (``effect_compiles``), nothing else."""
        view = scene.view
        if not (math.isfinite(view.pitch) and math.isfinite(view.yaw) and math.isfinite(time)):
            raise ValueError(f"view ({view.pitch}, {view.yaw}) at time {time}: orientation and time must be finite")
        settings = PlanSettings(self.grid, self.segment_px, self.batch_parts)
        self.shaded.begin_frame()  # the effects' programs are looked up again from here on
        shadows = any(light.cast_shadows for light in scene.lights)  # the shadow variants are built too

        def compiles(spec: EffectSpec, mode: Mode) -> bool:
            return self.effect_compiles(spec, mode, shadows)

        return plan_frame(scene, self.scene_camera(camera), self.factor_for(camera), settings, compiles, mode, time)

    def effect_compiles(self, spec: EffectSpec, mode: Mode = "color", shadows: bool = False) -> bool:
        """Build an effect's programs on first use (``shadows``: those that read cast shadows
        too); one that fails is drawn with fallback colours from then on and its error (file and
        line) is kept in ``effect_errors`` (the albedo programs, built only for an albedo render,
        under ``"<id> albedo"``)."""
        if mode == "albedo":
            return self._albedo_compiles(spec)
        if spec.id in self.effect_errors:
            return False
        try:
            self.shaded.sphere_program(spec)
            for variant in (False, True) if shadows else (False,):
                self.shaded.shape_program(spec, shadows=variant)
                self.shaded.shape_program(spec, fringe=True, shadows=variant)
                if spec.geometry_glsl:
                    self.shaded.fur_program(spec, shadows=variant)
        except ShaderCompileError as error:
            self.effect_errors[spec.id] = str(error).splitlines()[0]
            return False
        return True

    def _albedo_compiles(self, spec: EffectSpec) -> bool:
        key = f"{spec.id} albedo"
        if key in self.effect_errors:
            return False
        try:
            self.shaded.albedo_program(spec)
            self.shaded.albedo_program(spec, fringe=True)
        except ShaderCompileError as error:
            self.effect_errors[key] = str(error).splitlines()[0]
            return False
        return True

    def render(
        self,
        doc: Document,
        view: ViewAt,
        camera: Camera,
        framebuffer: int = 0,
        time: float = 0.0,
        mode: Mode = "color",
        progress: Callable[[int, int], bool] | None = None,
        background: RGBA | None = None,
    ) -> FrameTiming:
        """Draw ``view`` as seen by ``camera`` into ``framebuffer`` (its size is the camera's):
        ``draw(plan(scene(doc, view, background), camera, time, mode), framebuffer, progress)``."""
        return self.draw(self.plan(self.scene(doc, view, background), camera, time, mode), framebuffer, progress)

    def draw(self, plan: FramePlan, framebuffer: int = 0, progress: Callable[[int, int], bool] | None = None) -> FrameTiming:
        """Upload and draw ``plan`` into ``framebuffer`` (the size of the plan's final image).

        ``progress(done, total)``, for a big export: called after each batch of parts has been
        drawn to the end (``glFinish``), it may process UI events (the caller then makes this
        renderer's context current again) and returns False to stop: RenderCancelled is raised,
        the GL state given back as always."""
        timing = FrameTiming()
        k, scene = plan.factor, plan.camera
        saved = SavedState.capture()  # given back in full, even if a pass raises
        try:
            # Asked now, with the saved state, while Mesa's driver thread has nothing queued: a
            # query later would wait for the uploads and sphere passes queued before it.
            stencil = stencil_bits(framebuffer)
            self._begin_state()  # whatever the caller left on (scissor, depth test) is off for every pass
            start = _time.perf_counter()
            self.host.upload(plan.host_block)
            self.fill.upload(plan.frame)
            self.shaded.upload(plan.frame.shaded)
            self.shadows.prepare(plan.shadows)
            timing.upload_ms = (_time.perf_counter() - start) * 1e3

            start = _time.perf_counter()
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
            spheres = self._proxy_spheres(plan, timing, framebuffer)
            timing.proxy_ms = (_time.perf_counter() - start) * 1e3

            if plan.shadows is not None:  # the relief buffer and the shadow map (render/gl/shadow_pass.py)
                start = _time.perf_counter()
                timing.draw_calls += self.shadows.draw_relief(plan.frame.shaded, self.shaded.bind_inputs)
                timing.shadow_ms = (_time.perf_counter() - start) * 1e3

            start = _time.perf_counter()
            # Straight into the caller's framebuffer when it has a stencil buffer and nothing is
            # supersampled: the whole image is drawn anyway (cleared to the background first),
            # and the scene target's memory and the copy out of it are saved.
            direct = k == 1 and not (self.antialias == "msaa" and self.samples > 1) and stencil >= 8
            target = None if direct else self.scene_target(scene.width, scene.height)
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer if target is None else target.id)
            GL.glViewport(0, 0, scene.width, scene.height)
            self._clear(plan.clear_color)
            self._begin_state()
            timing.draw_calls += self._draw_batches(_FrameDraw(plan, spheres), progress)
            self._end_state()
            if target is not None:  # drawn into our own target: copy (resolve, shrink) it out
                if isinstance(target, MultisampleTarget) or (k == 1 and not is_multisampled(framebuffer)):
                    blit_into(target, framebuffer)  # on llvmpipe a blit costs ~0.2 ms, the drawing pass ~15
                else:
                    self.downsampler.resolve(target, k, framebuffer)
            timing.draw_ms = (_time.perf_counter() - start) * 1e3
        finally:
            self.shadows.end_frame()
            saved.restore(framebuffer, texture_units_used(plan.shadings))
        self._check("frame")
        self.timing = timing
        return timing

    def _proxy_spheres(self, plan: FramePlan, timing: FrameTiming, framebuffer: int | None = None) -> Spheres:
        """Each shaded material's sphere texture, re-rendered only where its state changed
        (``framebuffer``: bound again after a sphere is rendered)."""
        spheres: Spheres = {}
        for request in plan.spheres:
            material, spec, values = request.material, request.effect, request.values
            state = sphere_state(spec, values, plan.lights, plan.rotation_key, plan.time, plan.light_space)
            program = self.shaded.sphere_program(spec)

            def prepare(program: Program = program, spec: EffectSpec = spec, values: dict[str, Any] = values) -> None:
                set_values(program, spec, values)
                self.images.bind(spec, values, plan.assets)

            texture, rendered = self.spheres.texture(material.id, state, program, prepare, framebuffer)
            timing.proxy_renders += int(rendered)
            spheres[material.id] = (texture, values)
            if plan.shadows is not None:  # the same sphere lit by the lights that cast no shadow
                state = sphere_state(spec, values, plan.shadows.lights, plan.rotation_key, plan.time, plan.light_space)
                rendered = self.shadows.sphere(material.id, state, program, prepare, framebuffer, self.host)
                timing.proxy_renders += int(rendered)
        self._check("proxy spheres")
        return spheres

    @staticmethod
    def _clear(color: tuple[float, float, float, float]) -> None:
        GL.glClearColor(*color)
        GL.glClearStencil(0)
        GL.glStencilMask(0xFF)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)

    def _begin_state(self) -> None:
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glEnable(GL.GL_STENCIL_TEST)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA)  # premultiplied alpha

    def _end_state(self) -> None:
        GL.glDisable(GL.GL_STENCIL_TEST)
        GL.glDisable(GL.GL_BLEND)
        GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        GL.glStencilMask(0xFF)
        GL.glUseProgram(0)
        GL.glBindVertexArray(0)
        GL.glActiveTexture(GL.GL_TEXTURE0)

    def _draw_batches(self, draw: _FrameDraw, progress: Callable[[int, int], bool] | None = None) -> int:
        calls = 0
        batches = draw.plan.batches
        GL.glPatchParameteri(GL.GL_PATCH_VERTICES, 1)  # every grid draw; given back by SavedState
        self.fill.state.forget()  # the passes set only what changed from here on
        self.shaded.capture.forget()
        for done, batch in enumerate(batches):
            part = batch.parts[0]  # a batch of several parts has no strokes, one clip run (batches.joins)
            clip = part.clip
            if clip is not None:
                calls += self.fill.build_clip(clip)
            if part.fill != "none":
                calls += self._draw_fill(draw, batch)
            if part.stroke_cover_first >= 0:  # a normal map draws strokes flat, n = (0, 0, 1)
                if clip is not None and part.fill != "none":
                    calls += self.fill.clean_clipped(clip)
                self.fill.stencil_union(part.stroke_fan)
                self.fill.fringe_solid(part.stroke_fringe, "nonzero", part.stroke_color)
                self.fill.cover_solid(part.stroke_cover_first, "nonzero")
                calls += 3
                if clip is not None:
                    calls += self.fill.clip_edge_solid(clip.fringe, clip.nested, "nonzero", part.stroke_color)
            if clip is not None:
                calls += self.fill.end_clip([p.clip for p in batch.parts if p.clip is not None])
            if progress is not None:
                GL.glFinish()  # this batch is drawn: the step the caller shows
                if not progress(done + 1, len(batches)):
                    raise RenderCancelled("the render was cancelled")
        self.shaded.capture.unbind()
        self._check("shape passes")
        return calls

    def _draw_fill(self, draw: _FrameDraw, batch: Batch) -> int:
        """Stencil a batch's contours and cover them, solid or shaded (grid, sphere, fur): one
        part, or consecutive parts that may be drawn as one (render/cpu/batches.py)."""
        part = batch.parts[0]
        clipped = self.fill.clipped
        self.fill.stencil(batch.fan, part.fill_rule, batch.fan_counts)
        if part.fill == "solid":
            self.fill.fringe_solid(batch.fringe, part.fill_rule, part.color, strip=True)
            self.fill.cover_solid_many([p.cover_first for p in batch.parts], part.fill_rule, part.keeps_clip)
            if part.clip is not None:
                return 3 + self.fill.clip_edge_solid(batch.clip_fringe, part.clip.nested, part.fill_rule, part.color)
            return 3
        shaded = draw.plan.frame.shaded
        ranges = grid_ranges(batch, shaded)
        if draw.plan.mode == "normals":
            begin_fringe(part.fill_rule, self.fill.state, clipped)
            self.shaded.normals_fringe_program().use()
            self.fill.draw_fringe(batch.fringe, strip=True)
            begin_cover(part.fill_rule, self.fill.state, clipped, part.keeps_clip)
            self.shaded.normals_program().use()
            self.shaded.bind_inputs()
            calls = 2 + self.shaded.draw(ranges)
            if part.clip is not None and batch.clip_fringe[1]:
                begin_clip_edge(part.fill_rule, self.fill.state, part.clip.nested)
                self.shaded.normals_fringe_program(clip_edge=True).use()
                self.fill.draw_fringe(batch.clip_fringe)
                calls += 1
            return calls
        shading = batch.shading
        assert shading is not None and shading.effect is not None and shading.material is not None
        if draw.plan.mode == "albedo":
            return 2 + self._draw_albedo(draw, batch, ranges)
        spec, material = shading.effect, shading.material
        texture, values = draw.spheres[material.id]
        bound = draw.bound
        if bound.get(SPHERE_UNIT) != texture.id:
            texture.bind(SPHERE_UNIT)
            bound[SPHERE_UNIT] = texture.id
        if self.shadows.active:
            self.shadows.bind_sphere(material.id, bound)
        if spec.surface_glsl or spec.geometry_glsl:
            self.images.bind(spec, values, draw.plan.assets, bound)  # units from FIRST_EFFECT_TEXTURE_UNIT on
        self._bind_samples(bound)
        begin_fringe(part.fill_rule, self.fill.state, clipped)
        shadows = draw.plan.shadows is not None  # the programs with the shadow code, else without
        draw.use(self.shaded.shape_program(spec, fringe=True, shadows=shadows), spec, material.id, values)
        self.fill.draw_fringe(batch.fringe, strip=True)
        begin_cover(part.fill_rule, self.fill.state, clipped, part.keeps_clip)
        draw.use(self.shaded.shape_program(spec, shadows=shadows), spec, material.id, values)
        self.shaded.bind_grid()  # the samples are still bound from the fringe
        if spec.geometry_glsl:  # the batch's grid triangles, captured for its geometry pass
            triangles = shaded.triangles
            self.shaded.capture.begin(sum([triangles[p.shaded_index] for p in batch.parts]))
        calls = 2 + self.shaded.draw(ranges)
        if spec.geometry_glsl:
            self.shaded.capture.end()
            calls += self._draw_strands(draw, part, spec, material.id, values)
        if part.clip is not None and batch.clip_fringe[1]:
            begin_clip_edge(part.fill_rule, self.fill.state, part.clip.nested)
            draw.use(self.shaded.shape_program(spec, clip_edge=True, shadows=shadows), spec, material.id, values)
            self.fill.draw_fringe(batch.clip_fringe)
            calls += 1
        return calls

    def _bind_samples(self, bound: dict[int, int]) -> None:
        if bound.get(SAMPLES_UNIT) != self.shaded.samples.texture.id:
            self.shaded.samples.bind(SAMPLES_UNIT)
            bound[SAMPLES_UNIT] = self.shaded.samples.texture.id

    def _draw_albedo(self, draw: _FrameDraw, batch: Batch, ranges: list[tuple[int, int]]) -> int:
        """A shaded batch in its effect's unlit albedo: fringe and grid, no proxy sphere, no strands."""
        part, shading = batch.parts[0], batch.shading
        assert shading is not None and shading.effect is not None and shading.material is not None
        spec, material, values = shading.effect, shading.material, shading.values
        self.images.bind(spec, values, draw.plan.assets, draw.bound)
        self._bind_samples(draw.bound)
        clipped = self.fill.clipped
        begin_fringe(part.fill_rule, self.fill.state, clipped)
        draw.use(self.shaded.albedo_program(spec, fringe=True), spec, material.id, values)
        self.fill.draw_fringe(batch.fringe, strip=True)
        begin_cover(part.fill_rule, self.fill.state, clipped, part.keeps_clip)
        draw.use(self.shaded.albedo_program(spec), spec, material.id, values)
        self.shaded.bind_grid()
        calls = self.shaded.draw(ranges)
        if part.clip is not None and batch.clip_fringe[1]:
            begin_clip_edge(part.fill_rule, self.fill.state, part.clip.nested)
            draw.use(self.shaded.albedo_program(spec, clip_edge=True), spec, material.id, values)
            self.fill.draw_fringe(batch.clip_fringe)
            calls += 1
        return calls

    def _draw_strands(self, draw: _FrameDraw, part: PartDraw, spec: EffectSpec, material_id: str,
                      values: dict[str, Any]) -> int:
        """The geometry (fur) pass of a batch (``part`` its first), over its fills and not clipped
        by the stencil (but by a clipped part's clip), from the grid triangles its shape pass captured."""
        program = self.shaded.fur_program(spec, shadows=draw.plan.shadows is not None)
        draw.use(program, spec, material_id, values)
        uniforms = (draw.plan.strand_width_px, int(part.fill_rule == "evenodd"))
        if draw.strand_uniforms.get(program.id) != uniforms:  # set when they change, not per part
            GL.glUniform1f(program.location("s25d_strand_width_px"), uniforms[0])
            GL.glUniform1i(program.location("s25d_fill_rule"), uniforms[1])
            draw.strand_uniforms[program.id] = uniforms
        begin_unclipped(self.fill.state, self.fill.clipped)
        self.shaded.capture.draw()
        return 1

    def release(self) -> None:
        """Free every GL object this renderer created (its context must be current)."""
        self.fill.release()
        self.shaded.release()
        self.shadows.release()
        self.spheres.release()
        self.images.release()
        self.host.release()
        self.downsampler.release()
        self.programs.release()
        if self._target is not None:
            self._target.release()
            self._target = None


@dataclass
class _FrameDraw:
    """One ``draw``'s plan, proxy spheres and what its passes have set so far (set only what changes)."""

    plan: FramePlan
    spheres: Spheres
    current_values: dict[int, str] = field(default_factory=dict)  # program id -> the material whose values it holds
    bound: dict[int, int] = field(default_factory=dict)  # texture unit -> texture id bound there this frame
    strand_uniforms: dict[int, tuple[float, int]] = field(default_factory=dict)  # program id -> its strand uniforms

    def use(self, program: Program, spec: EffectSpec, material_id: str, values: dict[str, Any]) -> None:
        """Use ``program`` with a material's values, set only when another material had it last."""
        program.use()
        if self.current_values.get(program.id) != material_id:
            set_values(program, spec, values)
            self.current_values[program.id] = material_id


def view_of(doc: Document, pitch: float, yaw: float) -> ViewAt:
    """The document interpolated at (pitch, yaw)."""
    from s25d.model.interpolate import interpolate_view

    return interpolate_view(doc, pitch, yaw)


def render_view_image(
    doc: Document,
    view: ViewAt,
    camera: Camera,
    time: float = 0.0,
    mode: Mode = "color",
    effects: Effects = None,
    samples: int = 4,
    renderer: Renderer | None = None,
    progress: Callable[[int, int], bool] | None = None,
) -> np.ndarray:
    """Render an already interpolated view headless; (H, W, 4) uint8, straight alpha, top row first
    (``progress``: see ``Renderer.render``)."""
    from s25d.render.context import headless_context

    headless_context()
    own = renderer is None
    renderer = renderer or Renderer(effects, samples=samples)
    readback = Readback(camera.width, camera.height)
    try:
        renderer.render(doc, view, camera, framebuffer=readback.framebuffer, time=time, mode=mode, progress=progress)
        return readback.read()
    finally:
        readback.release()
        if own:
            renderer.release()


def render_image(
    doc: Document,
    pitch: float,
    yaw: float,
    width: int,
    height: int,
    time: float = 0.0,
    mode: Mode = "color",
    effect: str | None = None,
    samples: int = 4,
    effects: Effects = None,
    camera: Camera | None = None,
    progress: Callable[[int, int], bool] | None = None,
    renderer: Renderer | None = None,
) -> np.ndarray:
    """Render ``doc`` at (pitch, yaw) headless, framed to fit; (H, W, 4) uint8 straight alpha.

    ``effect`` renders every part with that effect's default material; ``progress``: see
    ``Renderer.render``; ``renderer``, when given, draws it (and keeps what it compiled and
    its ``effect_errors``), else a renderer of its own for this image.
    """
    view = view_of(doc, pitch, yaw)
    if effect is not None:
        from s25d.render.cpu.materials import with_effect_everywhere

        doc, view = with_effect_everywhere(doc, view, effect)
    camera = camera or fit_camera(view, width, height)
    return render_view_image(doc, view, camera, time=time, mode=mode, effects=effects, samples=samples,
                             renderer=renderer, progress=progress)
