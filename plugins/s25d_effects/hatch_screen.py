"""Screen-space hatching: a tonal art map tiled in window pixels."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_file, read_package_text
from s25d_effects._common import PACKAGE
from s25d_effects.hatch_object import hatching_params


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.hatch_screen",
        name="Hatching (screen space)",
        version="1.0.0",
        description="Hatching from a tonal art map laid on the screen, like shading drawn on the glass.",
        parameters=[
            *hatching_params(),
            Param("tam", "texture", "", "Tonal art map",
                  "Square tiles side by side, lightest on the left, each holding the strokes of the lighter ones; empty for the built-in map."),
            Param("tile_px", "float", 96.0, "Tile size", "Size of one tile on screen, pixels.", 8.0, 1024.0, 1.0),
        ],
        albedo="paper",
        alpha="1",
        sphere_glsl=read_package_text(PACKAGE, "hatching_tone.glsl"),
        surface_glsl=read_package_text(PACKAGE, "hatch_screen_surface.glsl"),
        glsl_labels={"sphere": "hatching_tone.glsl", "surface": "hatch_screen_surface.glsl"},
        textures={"tam": read_package_file(PACKAGE, "textures/hatching_tam.png")},
        presets=[
            Preset("s25d.hatch_screen.pencil", "Pencil", {"ink": (0.25, 0.25, 0.28, 1.0), "angle": 0.0}),
            Preset("s25d.hatch_screen.blue_ink", "Blue ink", {"ink": (0.1, 0.15, 0.5, 1.0), "tile_px": 64.0}),
        ],
    )
