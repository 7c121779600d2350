"""What each game engine expects of baked sheets: the ``--engine`` presets of ``s25d bake``.

A preset sets three conventions engines disagree on; options given explicitly win over it.

* **green**: the normal map's green channel. ``up`` stores +y (up the screen) as green 255,
  the OpenGL convention; ``down`` stores it as 0. Godot 3's 2D lights read the map in canvas
  coordinates, y down, without flipping: they need ``down``. Godot 4 flips the green channel
  when it reads a 2D normal map, so it wants ``up``, as Unity does.
* **colour space**: the colour and albedo sheets hold sRGB-encoded values (``srgb``, what every
  engine's sprite import expects by default) or linear ones (``linear``, for pipelines that
  import colour textures without sRGB decoding). Normal and depth sheets are data, always linear.
* **pivot**: which point of the cell the manifest's ``pivot`` is (``export.pivots``): the feet
  (``ground``) for engines where a sprite stands on the floor, the model's origin otherwise.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

ColorSpace = Literal["srgb", "linear"]
PivotRule = Literal["origin", "ground", "centre"]
COLOR_SPACES: tuple[ColorSpace, ...] = ("srgb", "linear")
PIVOT_RULES: tuple[PivotRule, ...] = ("origin", "ground", "centre")


@dataclass(frozen=True)
class EnginePreset:
    """The conventions of one engine."""

    green: Literal["up", "down"]
    color_space: ColorSpace
    pivot: PivotRule


ENGINES: dict[str, EnginePreset] = {
    "godot3": EnginePreset("down", "srgb", "ground"),
    "godot4": EnginePreset("up", "srgb", "ground"),
    "unity": EnginePreset("up", "srgb", "ground"),
    "generic": EnginePreset("up", "srgb", "origin"),
}
DEFAULT_ENGINE = "generic"


def engine_preset(name: str) -> EnginePreset:
    """The preset of engine ``name``; KeyError for an unknown one."""
    return ENGINES[name]
