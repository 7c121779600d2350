"""The host uniform block's contents (shaders/lib/host.glsl), packed std140 once per frame.

Every program reads lights, time, view rotation, viewport and grid settings from this one
block at binding 0, so switching programs costs no uniform calls.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from s25d.model.document import Light
from s25d.render.cpu.camera import Camera

MAX_LIGHTS = 8
BLOCK_BINDING = 0
BLOCK_FLOATS = 92  # 368 bytes: see the offsets in pack()


@dataclass(frozen=True)
class LightState:
    """Lights as every shader sees them: view space directions and colours (a cache key)."""

    directions: tuple[tuple[float, float, float], ...]
    colors: tuple[tuple[float, float, float], ...]


class Lit(Protocol):
    """What the lights are read from: a Document or a Scene."""

    @property
    def lights(self) -> Sequence[Light]: ...

    @property
    def light_space(self) -> str: ...


def light_state(doc: Lit, rotation: np.ndarray) -> LightState:
    """The lights of ``doc`` (a Document or a Scene) in view space: turned by ``rotation`` when
    they live in model space."""
    dirs, colors = [], []
    turn = rotation.tolist() if doc.light_space == "model" else None
    for light in doc.lights[:MAX_LIGHTS]:  # in plain floats: a few lights, every frame
        x, y, z = (float(v) for v in light.direction)
        if turn is not None:
            x, y, z = (row[0] * x + row[1] * y + row[2] * z for row in turn)
        size = max(math.sqrt(x * x + y * y + z * z), 1e-12)
        dirs.append((round(x / size, 6), round(y / size, 6), round(z / size, 6)))
        r, g, b = (round(float(c) * float(light.intensity), 6) for c in light.color)
        colors.append((r, g, b))
    return LightState(tuple(dirs), tuple(colors))


@dataclass
class GridSettings:
    """Dynamic grid density: target cell size on screen, and the level range per patch."""

    cell_px: float = 8.0
    min_level: int = 16
    max_level: int = 64
    constraint_radius_px: float = 40.0
    constraint_softening_px: float = 5.0

    def scaled(self, factor: float) -> GridSettings:
        """The same density for an image ``factor`` times larger (supersampling)."""
        return GridSettings(
            self.cell_px * factor, self.min_level, self.max_level,
            self.constraint_radius_px * factor, self.constraint_softening_px * factor,
        )


def pack(
    rotation: np.ndarray, lights: LightState, time: float, camera: Camera, grid: GridSettings, supersampling: int = 1
) -> np.ndarray:
    """The block's bytes as float32 (ints are written through a view)."""
    data = np.zeros(BLOCK_FLOATS, dtype=np.float32)
    for col in range(3):
        data[col * 4 : col * 4 + 3] = rotation[:, col]
    for i, (d, c) in enumerate(zip(lights.directions, lights.colors)):
        data[12 + 4 * i : 15 + 4 * i] = d
        data[44 + 4 * i : 47 + 4 * i] = c
    data[76] = time
    data[77:78].view(np.int32)[0] = len(lights.directions)
    data[78:80] = (camera.width, camera.height)
    inv = 1.0 / camera.scale
    data[80:84] = (inv, camera.center[0] - camera.width * 0.5 * inv, camera.center[1] - camera.height * 0.5 * inv, camera.scale)
    data[84:88] = (grid.cell_px, grid.min_level, grid.max_level, grid.constraint_radius_px)
    data[88:90] = (supersampling, grid.constraint_softening_px)
    return data
