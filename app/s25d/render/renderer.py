"""The renderer: a ViewAt and a camera in, a shaded 2.5D image out, through OpenGL 4.2 core.

One ``Renderer`` per GL context. ``render`` draws into an offscreen target it owns (with
a stencil; supersampled when asked) and copies the result into the framebuffer id it is
given (an offscreen one headless, Qt's defaultFramebufferObject() in the editor), which it
leaves bound, with the caller's viewport and GL state given back (render/gl/state.py:
bindings zero, capabilities, masks and blend function as they were). Per part, back to front: stencil the
contour, anti-aliasing fringe, cover (solid quad or tessellated grid), fur strands, stroke.
``render_image`` is the headless convenience used by ``s25d render``, exports and tests.
"""
from __future__ import annotations

import math

import time as _time
from dataclasses import dataclass
from collections.abc import Callable
from typing import Any, Iterable, Literal

import numpy as np

from s25d.render.gl import platform as _platform
from OpenGL import GL

from s25d.effects.spec import EffectSpec
from s25d.errors import S25DError, ShaderCompileError
from s25d.model.anchors import view_rotation
from s25d.model.document import Document
from s25d.model.view import ViewAt
from s25d.render.batches import Batch, grid_ranges, group_parts, write_triangle_bases
from s25d.render.camera import Camera, fit_camera
from s25d.render.contour import SEGMENT_PX
from s25d.render.effect_params import FIRST_EFFECT_TEXTURE_UNIT, ImageTextures, set_values, texture_units
from s25d.render.fill_pass import FillPass, begin_cover, begin_fringe, begin_unclipped
from s25d.render.frame import FrameGeometry, PartDraw, ShapePlan, build_frame
from s25d.render.gl.objects import Program, Texture, check_gl
from s25d.render.gl.state import SavedState
from s25d.render.host_block import GridSettings, HostBlock, LightState, light_state, pack
from s25d.render.materials import MaterialResolver, Shading
from s25d.render.programs import ProgramCache, build_program
from s25d.render.shaded_pass import SAMPLES_UNIT, SPHERE_UNIT, ShadedPass
from s25d.render.sphere_pass import ProxySpheres, sphere_state
from s25d.render.targets import stencil_bits
from s25d.render.targets import (
    Downsampler, MultisampleTarget, RenderTarget, blit_into, is_multisampled, supersampling_factor,
)

Mode = Literal["color", "normals"]
Spheres = dict[str, tuple[Texture, dict[str, Any]]]  # material id -> (proxy sphere, parameter values)
STRAND_WIDTH_PX = 1.2  # fur strand width at the root, final image pixels

__all__ = ["Camera", "fit_camera", "Renderer", "FrameTiming", "render_image", "EffectTable"]


@dataclass
class FrameTiming:
    """Milliseconds of the last frame, by stage (what ``s25d bench`` reads)."""

    cpu_ms: float = 0.0  # frame geometry and contour normals (numpy)
    upload_ms: float = 0.0  # buffer and TBO updates
    draw_ms: float = 0.0  # submitting draw calls (Python + driver), not GPU completion
    proxy_ms: float = 0.0  # proxy spheres re-rendered this frame
    proxy_renders: int = 0
    draw_calls: int = 0


class EffectTable:
    """Effects by id, from a registry (``.get``), a mapping or a list of EffectSpec."""

    def __init__(self, effects: Any = None) -> None:
        self._effects: dict[str, EffectSpec] = {}
        if effects is None:
            effects = _load_registry()
        if hasattr(effects, "all"):
            effects = effects.all()
        elif isinstance(effects, dict):
            effects = list(effects.values())
        for spec in effects:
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
        effects: Any = None,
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
        self.batch_parts = True  # draw consecutive parts that cannot overlap as one (render/batches.py)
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
        self._factor = 1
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

    def plan(self, doc: Document, view: ViewAt, mode: Mode) -> tuple[list[ShapePlan], list[Shading]]:
        """Per shape: shaded or solid and its solid colour (normal map: every fill is shaded)."""
        resolver = MaterialResolver(doc, self.effects, self._materials)
        plans, shadings = [], []
        compiles: dict[int, bool] = {}  # per effect, asked once a frame (not once a part)
        for shape in view.shapes:
            shading = resolver.resolve(shape)
            if mode == "color" and shading.shaded and id(shading.effect) not in compiles:
                compiles[id(shading.effect)] = self.effect_compiles(shading.effect)
            if mode == "color" and shading.shaded and not compiles[id(shading.effect)]:
                shading = Shading(shading.material, None, {}, tuple(shading.material.fallback))
            plans.append(ShapePlan(mode == "normals" or shading.shaded, shading.color))
            shadings.append(shading)
        return plans, shadings

    def effect_compiles(self, spec: EffectSpec) -> bool:
        """Build an effect's programs on first use; one that fails is drawn with fallback colours
        from then on and its error (file and line) is kept in ``effect_errors``."""
        if spec.id in self.effect_errors:
            return False
        try:
            self.shaded.sphere_program(spec)
            self.shaded.shape_program(spec)
            self.shaded.shape_program(spec, fringe=True)
            if spec.geometry_glsl:
                self.shaded.fur_program(spec)
        except ShaderCompileError as error:
            self.effect_errors[spec.id] = str(error).splitlines()[0]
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
    ) -> FrameTiming:
        """Draw ``view`` as seen by ``camera`` into ``framebuffer`` (its size is the camera's);
        ValueError for a non-finite orientation or time (they would draw garbage).

        ``progress(done, total)``, for a big export: called after each batch of parts has been
        drawn to the end (``glFinish``), it may process UI events (the caller then makes this
        renderer's context current again) and returns False to stop: RenderCancelled is raised,
        the GL state given back as always."""
        if not (math.isfinite(view.pitch) and math.isfinite(view.yaw) and math.isfinite(time)):
            raise ValueError(f"view ({view.pitch}, {view.yaw}) at time {time}: orientation and time must be finite")
        timing = FrameTiming()
        start = _time.perf_counter()
        self.shaded.begin_frame()
        k = self._factor = self.factor_for(camera)
        scene = self.scene_camera(camera)
        grid = self.grid.scaled(k)
        plans, shadings = self.plan(doc, view, mode)
        frame = build_frame(view, scene, plans, grid, self.segment_px, k, normal_map=mode == "normals")
        rotation = view_rotation(view.pitch, view.yaw)
        lights = light_state(doc, rotation)
        block = pack(rotation, lights, time, scene, grid, k)
        batches = self._batches(frame, shadings, scene)
        timing.cpu_ms = (_time.perf_counter() - start) * 1e3

        saved = SavedState.capture()  # given back in full, even if a pass raises
        try:
            # Asked now, with the saved state, while Mesa's driver thread has nothing queued: a
            # query later would wait for the uploads and sphere passes queued before it.
            stencil = stencil_bits(framebuffer)
            self._begin_state()  # whatever the caller left on (scissor, depth test) is off for every pass
            start = _time.perf_counter()
            self.host.upload(block)
            self.fill.upload(frame)
            self.shaded.upload(frame.shaded)
            timing.upload_ms = (_time.perf_counter() - start) * 1e3

            start = _time.perf_counter()
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
            spheres = {} if mode == "normals" else self._proxy_spheres(doc, frame, shadings, lights, rotation, time, timing,
                                                                         framebuffer)
            timing.proxy_ms = (_time.perf_counter() - start) * 1e3

            start = _time.perf_counter()
            # Straight into the caller's framebuffer when it has a stencil buffer and nothing is
            # supersampled: the whole image is drawn anyway (cleared to the background first),
            # and the scene target's memory and the copy out of it are saved.
            direct = k == 1 and not (self.antialias == "msaa" and self.samples > 1) and stencil >= 8
            target = None if direct else self.scene_target(scene.width, scene.height)
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer if target is None else target.id)
            GL.glViewport(0, 0, scene.width, scene.height)
            self._clear(doc, mode)
            self._begin_state()
            timing.draw_calls = self._draw_parts(doc, frame, batches, shadings, spheres, mode, progress)
            self._end_state()
            if target is not None:  # drawn into our own target: copy (resolve, shrink) it out
                if isinstance(target, MultisampleTarget) or (k == 1 and not is_multisampled(framebuffer)):
                    blit_into(target, framebuffer)  # on llvmpipe a blit costs ~0.2 ms, the drawing pass ~15
                else:
                    self.downsampler.resolve(target, k, framebuffer)
            timing.draw_ms = (_time.perf_counter() - start) * 1e3
        finally:
            saved.restore(framebuffer, texture_units_used(shadings))
        self._check("frame")
        self.timing = timing
        return timing

    def _proxy_spheres(
        self,
        doc: Document,
        frame: FrameGeometry,
        shadings: list[Shading],
        lights: LightState,
        rotation: np.ndarray,
        time: float,
        timing: FrameTiming,
        framebuffer: int | None = None,
    ) -> Spheres:
        """Each shaded material's sphere texture, re-rendered only where its state changed
        (``framebuffer``: bound again after a sphere is rendered)."""
        spheres = {}
        rotation_key = tuple(round(v, 6) for v in rotation.ravel().tolist())
        for part in frame.parts:
            shading = shadings[part.view_index]
            if part.fill != "shaded" or shading.material is None or shading.effect is None:
                continue
            material, spec, values = shading.material, shading.effect, shading.values
            if material.id in spheres:
                continue
            state = sphere_state(spec, values, lights, rotation_key, time, doc.light_space)
            program = self.shaded.sphere_program(spec)

            def prepare(program: Program = program, spec: EffectSpec = spec, values: dict[str, Any] = values) -> None:
                set_values(program, spec, values)
                self.images.bind(spec, values, doc.assets)

            texture, rendered = self.spheres.texture(material.id, state, program, prepare, framebuffer)
            timing.proxy_renders += int(rendered)
            spheres[material.id] = (texture, values)
        self._check("proxy spheres")
        return spheres

    def _clear(self, doc: Document, mode: Mode) -> None:
        r, g, b, a = doc.background if mode == "color" else (0.0, 0.0, 0.0, 0.0)
        GL.glClearColor(r * a, g * a, b * a, a)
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

    def _batches(self, frame: FrameGeometry, shadings: list[Shading], scene: Camera) -> list[Batch]:
        """The frame's parts as batches (render/batches.py), their geometry passes' triangle
        numbering written into the records before they are uploaded."""
        if not self.batch_parts:
            return [Batch([p]) for p in frame.parts]
        batches = group_parts(frame.parts, shadings, reach_scale=scene.scale, reach_extra=2.0 * STRAND_WIDTH_PX * self._factor)
        write_triangle_bases(batches, frame.shaded, shadings)
        return batches

    def _draw_parts(self, doc: Document, frame: FrameGeometry, batches: list[Batch], shadings: list[Shading],
                    spheres: dict, mode: Mode, progress: Callable[[int, int], bool] | None = None) -> int:
        calls = 0
        current_values: dict[int, str] = {}  # program id -> the material whose values it holds
        bound: dict[int, int] = {}  # texture unit -> texture id bound there this frame
        GL.glPatchParameteri(GL.GL_PATCH_VERTICES, 1)  # every grid draw; given back by SavedState
        self.fill.state.forget()  # the passes set only what changed from here on
        self.shaded.capture.forget()
        self._strand_uniforms: dict[int, tuple[float, int]] = {}
        for done, batch in enumerate(batches):
            part = batch.parts[0]  # a batch of several parts has no strokes (batches.joins)
            if part.fill != "none":
                calls += self._draw_fill(doc, frame, batch, shadings, spheres, mode, current_values, bound)
            if part.stroke_cover_first >= 0:  # a normal map draws strokes flat, n = (0, 0, 1)
                self.fill.stencil_union(part.stroke_fan)
                self.fill.fringe_solid(part.stroke_fringe, "nonzero", part.stroke_color)
                self.fill.cover_solid(part.stroke_cover_first, "nonzero")
                calls += 3
            if progress is not None:
                GL.glFinish()  # this batch is drawn: the step the caller shows
                if not progress(done + 1, len(batches)):
                    raise RenderCancelled("the render was cancelled")
        self.shaded.capture.unbind()
        self._check("shape passes")
        return calls

    def _draw_fill(
        self,
        doc: Document,
        frame: FrameGeometry,
        batch: Batch,
        shadings: list[Shading],
        spheres: Spheres,
        mode: Mode,
        current_values: dict[int, str],
        bound: dict[int, int],
    ) -> int:
        """Stencil a batch's contours and cover them, solid or shaded (grid, sphere, fur): one
        part, or consecutive parts that may be drawn as one (render/batches.py); ``bound``
        (unit -> texture) skips binding again what an earlier part of the frame bound."""
        part = batch.parts[0]
        self.fill.stencil(batch.fan, part.fill_rule, batch.fan_counts)
        if part.fill == "solid":
            self.fill.fringe_solid(batch.fringe, part.fill_rule, part.color, strip=True)
            self.fill.cover_solid_many([p.cover_first for p in batch.parts], part.fill_rule)
            return 3
        ranges = grid_ranges(batch, frame.shaded)
        if mode == "normals":
            begin_fringe(part.fill_rule, self.fill.state)
            self.shaded.normals_fringe_program().use()
            self.fill.draw_fringe(batch.fringe, strip=True)
            begin_cover(part.fill_rule, self.fill.state)
            self.shaded.normals_program().use()
            self.shaded.bind_inputs()
            return 2 + self.shaded.draw(ranges)
        shading = shadings[part.view_index]
        spec, material = shading.effect, shading.material
        texture, values = spheres[material.id]
        if bound.get(SPHERE_UNIT) != texture.id:
            texture.bind(SPHERE_UNIT)
            bound[SPHERE_UNIT] = texture.id
        if spec.surface_glsl or spec.geometry_glsl:
            self.images.bind(spec, values, doc.assets, bound)  # units from FIRST_EFFECT_TEXTURE_UNIT on
        if bound.get(SAMPLES_UNIT) != self.shaded.samples.texture.id:
            self.shaded.samples.bind(SAMPLES_UNIT)
            bound[SAMPLES_UNIT] = self.shaded.samples.texture.id
        begin_fringe(part.fill_rule, self.fill.state)
        self._use_with_values(self.shaded.shape_program(spec, fringe=True), spec, material.id, values, current_values)
        self.fill.draw_fringe(batch.fringe, strip=True)
        begin_cover(part.fill_rule, self.fill.state)
        self._use_with_values(self.shaded.shape_program(spec), spec, material.id, values, current_values)
        self.shaded.bind_grid()  # the samples are still bound from the fringe
        if spec.geometry_glsl:  # the batch's grid triangles, captured for its geometry pass
            triangles = frame.shaded.triangles
            self.shaded.capture.begin(sum([triangles[p.shaded_index] for p in batch.parts]))
        calls = 2 + self.shaded.draw(ranges)
        if spec.geometry_glsl:
            self.shaded.capture.end()
            calls += self._draw_strands(part, spec, material.id, values, frame, current_values)
        return calls

    @staticmethod
    def _use_with_values(
        program: Program, spec: EffectSpec, material_id: str, values: dict[str, Any], current_values: dict[int, str]
    ) -> None:
        """Use ``program`` with a material's values, set only when another material had it last."""
        program.use()
        if current_values.get(program.id) != material_id:
            set_values(program, spec, values)
            current_values[program.id] = material_id

    def _draw_strands(
        self,
        part: PartDraw,
        spec: EffectSpec,
        material_id: str,
        values: dict[str, Any],
        frame: FrameGeometry,
        current_values: dict[int, str],
    ) -> int:
        """The geometry (fur) pass of a batch (``part`` its first), over its fills and not clipped
        by the stencil, from the grid triangles its shape pass captured."""
        program = self.shaded.fur_program(spec)
        self._use_with_values(program, spec, material_id, values, current_values)
        uniforms = (STRAND_WIDTH_PX * self._factor, int(part.fill_rule == "evenodd"))
        if self._strand_uniforms.get(program.id) != uniforms:  # set when they change, not per part
            GL.glUniform1f(program.location("s25d_strand_width_px"), uniforms[0])
            GL.glUniform1i(program.location("s25d_fill_rule"), uniforms[1])
            self._strand_uniforms[program.id] = uniforms
        begin_unclipped(self.fill.state)
        self.shaded.capture.draw()
        return 1

    def release(self) -> None:
        """Free every GL object this renderer created (its context must be current)."""
        self.fill.release()
        self.shaded.release()
        self.spheres.release()
        self.images.release()
        self.host.release()
        self.downsampler.release()
        self.programs.release()
        if self._target is not None:
            self._target.release()
            self._target = None


class _Readback:
    """A single-sample RGBA8 framebuffer the scene is resolved into and read from."""

    def __init__(self, width: int, height: int) -> None:
        self.target = RenderTarget(width, height)

    def read(self) -> np.ndarray:
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self.target.id)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        raw = GL.glReadPixels(0, 0, self.target.width, self.target.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, 0)
        image = np.frombuffer(raw, dtype=np.uint8).reshape(self.target.height, self.target.width, 4)
        return unpremultiply(image[::-1])

    def release(self) -> None:
        self.target.release()


def unpremultiply(image: np.ndarray) -> np.ndarray:
    """Premultiplied RGBA8 to straight alpha (what PNG files hold)."""
    alpha = image[..., 3:4].astype(np.float64)
    rgb = image[..., :3].astype(np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        straight = np.where(alpha > 0, np.round(rgb * 255.0 / np.maximum(alpha, 1)), 0.0)
    out = np.empty_like(image)
    out[..., :3] = np.clip(straight, 0, 255).astype(np.uint8)
    out[..., 3] = image[..., 3]
    return out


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
    effects: Any = None,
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
    readback = _Readback(camera.width, camera.height)
    try:
        renderer.render(doc, view, camera, framebuffer=readback.target.id, time=time, mode=mode, progress=progress)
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
    effects: Any = None,
    camera: Camera | None = None,
    progress: Callable[[int, int], bool] | None = None,
) -> np.ndarray:
    """Render ``doc`` at (pitch, yaw) headless, framed to fit; (H, W, 4) uint8 straight alpha.

    ``effect`` renders every part with that effect's default material; ``progress``: see
    ``Renderer.render``.
    """
    view = view_of(doc, pitch, yaw)
    if effect is not None:
        from s25d.render.materials import with_effect_everywhere

        doc, view = with_effect_everywhere(doc, view, effect)
    camera = camera or fit_camera(view, width, height)
    return render_view_image(doc, view, camera, time=time, mode=mode, effects=effects, samples=samples, progress=progress)
