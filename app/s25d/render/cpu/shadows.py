"""Cast shadows and self-shadowing, the CPU part: which lights cast, the shadow block, what casts.

Beyond the paper (its section V leaves shadows to future work). A frame with a light that
casts shadows (``Light.cast_shadows``, carried by the Scene) gets a ``ShadowPlan`` in its
FramePlan (render/cpu/plan.py): the S25DShadows uniform block packed here, the parts whose
relief is drawn (shaded, unclipped, back to front), the target rectangle they cover, the sizes
of the relief buffer and the shadow map, and the lights and host block of the second proxy
sphere per material (lit by the lights that cast no shadow: the colour in full shadow).
render/gl/shadow_pass.py draws it; docs/PLUGINS.md ("Shadows") says what an effect receives.

How the GL side uses the block:

1. The relief pass draws every shaded part's grid, back to front, into a coarse RGBA32F buffer:
   per texel the height of the part seen there (its anchor's depth plus its half extent times
   n_z), its index, and the slopes -n_xy / n_z of its normal field.
2. The shadow map pass (shaders/core/shadow_map.frag, lib/shadow_march.glsl) marches from each
   relief texel toward each shadow-casting light across that buffer: another part occludes by
   its height, the texel's own part by the height integrated from its slopes along the ray (so
   its creases and ridges shadow it too). Each light's penumbra widens with the distance from
   the occluder (``shadow_softness``); the shadow term adds up what the blocked lights take
   away, weighted by their share of the brightness and ``shadow_strength``. Only a part drawn
   in front of the texel's (a higher index: parts are numbered back to front) occludes it.
   The map is then blurred once (shaders/core/shadow_blur.frag).
3. The shape pass mixes the two proxy spheres by the term, or lets the effect do it.
"""
from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from s25d.effects.spec import EffectSpec
from s25d.model.document import Light
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.frame import FrameGeometry, PartDraw
from s25d.render.cpu.grid import RECORD_TEXELS
from s25d.render.cpu.host_block import LightState

MAX_SHADOW_LIGHTS = 4  # shaders/lib/shadow_block.glsl S25D_MAX_SHADOW_LIGHTS
SHADOW_FLOATS = 48  # 4 vec4 lights, 4 vec4 weights, vec4 relief info, vec4 map info, vec4 box, int count (padded)
LIGHTLESS_SHADOW = 0.4  # shaders/core/shape.frag S25D_LIGHTLESS_SHADOW
RELIEF_SCALE = 0.25  # relief texels per target pixel, each way
MAP_SCALE = 0.25  # shadow map texels per target pixel, each way (each texel marches once)
RELIEF_LEVELS = 0.35  # the relief grid's tessellation levels, times the shape pass's
STEPS = 16  # samples per light along the ray, at most (one per relief texel crossed)
BIAS_PX = 1.5  # occluders this close (target pixels, in height) above the ray do not count
BOX_MARGIN_PX = 4.0  # the covered box's margin around the parts' rectangles (their fringe)

Box = tuple[float, float, float, float]  # target pixels: x0, y0, x1, y1

_READS_LIGHT = re.compile(r"\bs25d_light_(dir|color|count)\b")
_READS_SHADOW = re.compile(r"\.\s*shadow(ed)?\b")


def shadow_defines(spec: EffectSpec) -> dict[str, str]:
    """The shape program's defines for shadows: S25D_LIGHTLESS when the effect's sphere reads no
    light (its colour in shadow is its own, darkened), S25D_EFFECT_SHADOW when its surface
    snippet reads the shadow term (it mixes the colours itself)."""
    defines = {}
    if not _READS_LIGHT.search(spec.sphere_glsl):
        defines["S25D_LIGHTLESS"] = "1"
    if _READS_SHADOW.search(spec.surface_glsl):
        defines["S25D_EFFECT_SHADOW"] = "1"
    return defines


@dataclass(frozen=True)
class ShadowLight:
    """A shadow-casting light as the shadow map pass sees it."""

    direction: tuple[float, float, float]  # view space, unit, toward the light
    spread: float  # penumbra width per unit of distance from the occluder
    weight: float  # strength times the light's share of the shadow-casting lights' brightness


@dataclass(frozen=True)
class ShadowPlan:
    """A frame's cast shadows, complete: the GL stage uploads and draws it as it is."""

    block: np.ndarray  # float32 (SHADOW_FLOATS,), shaders/lib/shadow_block.glsl
    parts: tuple[PartDraw, ...]  # whose relief is drawn: shaded, unclipped, back to front
    box: Box  # the target rectangle they cover: both passes and every march stay inside it
    relief_size: tuple[int, int]  # the relief buffer, texels
    map_size: tuple[int, int]  # the shadow map, texels
    lights: LightState  # the lights of the spheres in shadow: those that cast no shadow
    host_block: np.ndarray  # the host block (render/cpu/host_block.pack) lit by ``lights``


def penumbra_spread(softness: float) -> float:
    """A light's ``shadow_softness`` (0..1) as the penumbra's growth per unit of distance."""
    return 0.02 + 0.6 * max(0.0, min(1.0, float(softness)))


def _casting(lights: Sequence[Light]) -> list[int]:
    """The indices of the lights that cast shadows (at most MAX_SHADOW_LIGHTS, in order)."""
    return [i for i, light in enumerate(lights) if light.cast_shadows][:MAX_SHADOW_LIGHTS]


def shadow_lights(lights: Sequence[Light], state: LightState) -> list[ShadowLight]:
    """The shadow-casting ``lights`` (a Scene's, with ``state`` their view-space directions and
    colours: render/cpu/host_block.light_state)."""
    casting = [i for i in _casting(lights) if i < len(state.directions)]
    brightness = [max(sum(state.colors[i]) / 3.0, 0.0) for i in casting]
    total = sum(brightness)
    result = []
    for i, bright in zip(casting, brightness, strict=True):
        share = bright / total if total > 0 else 1.0 / len(casting)
        strength = max(0.0, min(1.0, float(lights[i].shadow_strength)))
        result.append(ShadowLight(state.directions[i], penumbra_spread(lights[i].shadow_softness), share * strength))
    return result


def unshadowed_lights(lights: Sequence[Light], state: LightState) -> LightState:
    """The lights that light a surface in shadow: those that cast no shadow (or beyond the
    MAX_SHADOW_LIGHTS that do)."""
    casting = set(_casting(lights))
    kept = [i for i in range(len(state.directions)) if i not in casting]
    return LightState(tuple(state.directions[i] for i in kept), tuple(state.colors[i] for i in kept))


def pack_shadows(casting: Sequence[ShadowLight], camera: Camera, highest: float, box: Box = (0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
    """The S25DShadows block's bytes as float32 (the count is written through a view)."""
    data = np.zeros(SHADOW_FLOATS, dtype=np.float32)
    reach = math.hypot(camera.width, camera.height)
    for i, light in enumerate(casting):
        data[4 * i : 4 * i + 4] = (*light.direction, light.spread)
        data[16 + 4 * i : 16 + 4 * i + 3] = (light.weight, reach, STEPS)
    data[32:36] = (RELIEF_SCALE, highest, BIAS_PX / camera.scale, RELIEF_LEVELS)
    data[36] = MAP_SCALE
    data[40:44] = box
    data[44:45].view(np.int32)[0] = len(casting)
    return data


NO_SHADOWS = pack_shadows([], Camera((0.0, 0.0), 1.0, 1, 1), 0.0)
NO_SHADOWS.setflags(write=False)
"""The block of a frame without shadows (count 0: the shaders sample nothing)."""


def covered_box(parts: Sequence[PartDraw], camera: Camera, margin: float = BOX_MARGIN_PX) -> Box:
    """The target-pixel rectangle around the parts' rectangles, ``margin`` pixels wider (the
    fringe), within the target."""
    if not parts:
        return (0.0, 0.0, 0.0, 0.0)
    x0 = max(0.0, min(p.rect_px[0] for p in parts) - margin)
    y0 = max(0.0, min(p.rect_px[1] for p in parts) - margin)
    x1 = min(float(camera.width), max(p.rect_px[2] for p in parts) + margin)
    y1 = min(float(camera.height), max(p.rect_px[3] for p in parts) + margin)
    return (x0, y0, max(x0, x1), max(y0, y1))


def highest_relief(texels: np.ndarray, parts: int) -> float:
    """The highest relief of a frame's shaded parts (depth + half extent, model units), from
    their records (shaders/lib/parts.glsl, texel 2): above it no part can shadow anything."""
    if parts == 0:
        return 0.0
    rows = texels[2 : RECORD_TEXELS * parts : RECORD_TEXELS]
    return float(np.max(rows[:, 1] + rows[:, 2]))


def casting_parts(frame: FrameGeometry) -> tuple[PartDraw, ...]:
    """The parts whose relief casts and receives shadows: shaded and unclipped, back to front."""
    return tuple(p for p in frame.parts if p.fill == "shaded" and p.clip is None and p.shaded_index >= 0)


def scaled_size(camera: Camera, scale: float) -> tuple[int, int]:
    """A buffer's size in texels at ``scale`` texels per target pixel, each way."""
    return (max(1, math.ceil(camera.width * scale)), max(1, math.ceil(camera.height * scale)))


def plan_shadows(lights: Sequence[Light], state: LightState, camera: Camera, frame: FrameGeometry,
                 host_block_for: Callable[[LightState], np.ndarray]) -> ShadowPlan | None:
    """The ShadowPlan of a colour frame whose scene has ``lights`` (``state``: as the host block
    has them), or None when none casts shadows; ``host_block_for(lights)`` packs the host block
    of the spheres in shadow."""
    casting = shadow_lights(lights, state)
    if not casting:
        return None
    parts = casting_parts(frame)
    box = covered_box(parts, camera)
    block = pack_shadows(casting, camera, highest_relief(frame.shaded.texels, len(frame.shaded.draws)), box)
    in_shadow = unshadowed_lights(lights, state)
    return ShadowPlan(block, parts, box, scaled_size(camera, RELIEF_SCALE), scaled_size(camera, MAP_SCALE),
                      in_shadow, host_block_for(in_shadow))

