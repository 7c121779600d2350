"""A FramePlan: everything the GL passes draw for one frame, made from a Scene in numpy alone.

The third stage of the frame pipeline (docs/DEVELOPING.md). ``plan_frame`` decides per shape
solid or shaded (``shape_plans``), builds the frame's arrays (render/cpu/frame.py), groups the
parts into batches (render/cpu/batches.py), numbers a batched geometry effect's triangles,
packs the host uniform block and plans the cast shadows (render/cpu/shadows.py). The plan is
complete when it is made: the GL stage uploads and draws it and changes nothing in it, and it
never sees the Document.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np

from s25d.effects.spec import EffectSpec
from s25d.model.anchors import view_rotation
from s25d.model.document import Material
from s25d.render.cpu.batches import Batch, group_parts, triangle_bases
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.contour import SEGMENT_PX
from s25d.render.cpu.frame import FrameGeometry, ShapePlan, build_frame
from s25d.render.cpu.grid import RECORD_TEXELS
from s25d.render.cpu.host_block import GridSettings, LightState, light_state, pack
from s25d.render.cpu.materials import Shading
from s25d.render.cpu.scene import Scene
from s25d.render.cpu.shadows import ShadowPlan, plan_shadows

Mode = Literal["color", "normals", "albedo"]
STRAND_WIDTH_PX = 1.2  # fur strand width at the root, final image pixels
Compiles = Callable[[EffectSpec, Mode], bool]


@dataclass(frozen=True)
class SphereRequest:
    """A shaded material's proxy sphere, wanted by the frame (one per material, in drawing order)."""

    material: Material
    effect: EffectSpec
    values: dict[str, Any]


@dataclass(frozen=True)
class PlanSettings:
    """The renderer's quality settings a plan is made with."""

    grid: GridSettings
    segment_px: float = SEGMENT_PX
    batch_parts: bool = True  # draw consecutive parts that cannot overlap as one (render/cpu/batches.py)


@dataclass(frozen=True)
class FramePlan:
    """One frame, ready to draw: arrays, batches (each with its shading), host block, spheres."""

    mode: Mode
    camera: Camera  # the scene target's camera (supersampled by ``factor``)
    factor: int  # supersampling per axis over the final image
    frame: FrameGeometry
    batches: list[Batch]
    host_block: np.ndarray  # float32, shaders/lib/host.glsl
    lights: LightState
    rotation_key: tuple[float, ...]  # the view rotation, rounded: a proxy sphere's cache key
    light_space: str
    time: float
    spheres: list[SphereRequest]  # the proxy spheres this frame needs (colour mode only)
    clear_color: tuple[float, float, float, float]  # premultiplied
    assets: Mapping[str, bytes]  # Scene.assets: archive name -> PNG bytes
    strand_width_px: float  # a geometry pass's strand width, scene target pixels
    shadows: ShadowPlan | None = None  # cast shadows (render/cpu/shadows.py); None: no light casts (or not colour)

    @property
    def shadings(self) -> list[Shading]:
        """The shading of each batch (``Batch.shading``), each once, in drawing order."""
        seen: dict[int, Shading] = {}
        for batch in self.batches:
            if batch.shading is not None:
                seen.setdefault(id(batch.shading), batch.shading)
        return list(seen.values())


def _fallback(shading: Shading) -> Shading:
    material = shading.material
    assert material is not None
    return Shading(material, None, {}, tuple(material.fallback))  # type: ignore[arg-type]


def shape_plans(scene: Scene, mode: Mode, compiles: Compiles) -> tuple[list[ShapePlan], list[Shading]]:
    """Per shape: shaded or solid and its solid colour (normal map: every fill is shaded), and
    its shading for this mode: an effect with no albedo stage (albedo mode) or whose programs do
    not build (``compiles``, asked once per effect) is drawn in the material's fallback colour."""
    plans, shadings = [], []
    built: dict[int, bool] = {}  # per effect, asked once a frame (not once a part)
    for shading in scene.shadings:
        if mode == "albedo" and shading.shaded and not shading.effect.albedo:  # type: ignore[union-attr]
            shading = _fallback(shading)
        if mode != "normals" and shading.shaded:
            effect = shading.effect
            assert effect is not None
            if id(effect) not in built:
                built[id(effect)] = compiles(effect, mode)
            if not built[id(effect)]:
                shading = _fallback(shading)
        plans.append(ShapePlan(mode == "normals" or shading.shaded, shading.color, mode == "color" and _opaque(shading)))
        shadings.append(shading)
    return plans, shadings


def _opaque(shading: Shading) -> bool:
    """Whether a shape's fill is drawn opaque in colour: its solid colour's alpha, or what its
    effect says its alpha is (``EffectSpec.alpha``; unknown is not opaque)."""
    if not shading.shaded:
        return shading.color[3] >= 1.0
    alpha = shading.effect.alpha  # type: ignore[union-attr]
    if alpha == "1":
        return True
    value = shading.values.get(alpha) if alpha else None
    return isinstance(value, (tuple, list)) and len(value) == 4 and float(value[3]) >= 1.0


def clear_color(scene: Scene, mode: Mode) -> tuple[float, float, float, float]:
    """The premultiplied colour a frame is cleared to: the background, or transparent for a map."""
    r, g, b, a = scene.background if mode == "color" else (0.0, 0.0, 0.0, 0.0)
    return (r * a, g * a, b * a, a)


def sphere_requests(frame: FrameGeometry, shadings: list[Shading]) -> list[SphereRequest]:
    """Each shaded material drawn by the frame, once, in drawing order."""
    wanted: dict[str, SphereRequest] = {}
    for part in frame.parts:
        shading = shadings[part.view_index]
        material, effect = shading.material, shading.effect
        if part.fill != "shaded" or material is None or effect is None or material.id in wanted:
            continue
        wanted[material.id] = SphereRequest(material, effect, shading.values)
    return list(wanted.values())


def plan_frame(
    scene: Scene,
    camera: Camera,
    factor: int,
    settings: PlanSettings,
    compiles: Compiles,
    mode: Mode = "color",
    time: float = 0.0,
) -> FramePlan:
    """The FramePlan of ``scene`` seen by ``camera`` (the scene target's, ``factor`` times the
    final image each way); ``compiles(effect, mode)`` says whether an effect's programs build."""
    grid = settings.grid.scaled(factor)
    plans, shadings = shape_plans(scene, mode, compiles)
    frame = build_frame(scene.view, camera, plans, grid, settings.segment_px, factor, normal_map=mode == "normals")
    strand_width = STRAND_WIDTH_PX * factor
    if settings.batch_parts:
        batches = group_parts(frame.parts, shadings, reach_scale=camera.scale, reach_extra=2.0 * strand_width)
        frame = _with_triangle_bases(frame, batches)
    else:
        batches = [Batch([part], shadings[part.view_index]) for part in frame.parts]
    rotation = view_rotation(scene.view.pitch, scene.view.yaw)
    lights = light_state(scene, rotation)
    shadows = None
    if mode == "color":
        shadows = plan_shadows(scene.lights, lights, camera, frame,
                               lambda others: pack(rotation, others, time, camera, grid, factor))
    return FramePlan(
        mode=mode,
        camera=camera,
        factor=factor,
        frame=frame,
        batches=batches,
        host_block=pack(rotation, lights, time, camera, grid, factor),
        lights=lights,
        rotation_key=tuple(round(v, 6) for v in rotation.ravel().tolist()),
        light_space=scene.light_space,
        time=time,
        spheres=sphere_requests(frame, shadings) if mode == "color" else [],
        clear_color=clear_color(scene, mode),
        assets=scene.assets,
        strand_width_px=strand_width,
        shadows=shadows,
    )


def _with_triangle_bases(frame: FrameGeometry, batches: list[Batch]) -> FrameGeometry:
    """``frame`` with each batched geometry part's triangle base in its record (texel 3, y;
    render/cpu/batches.triangle_bases): the records are copied only when a base is not 0."""
    bases = triangle_bases(batches, frame.shaded)
    if not bases:
        return frame
    texels = frame.shaded.texels.copy()
    for index, base in bases.items():
        texels[index * RECORD_TEXELS + 3, 1] = base
    return replace(frame, shaded=replace(frame.shaded, texels=texels))
