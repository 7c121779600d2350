"""Animated procedural texture: flowing noise or travelling stripes, driven by time."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d_effects._common import PACKAGE


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.animated",
        name="Animated texture",
        version="1.0.0",
        description="A procedural texture that moves over the surface: flowing noise (lava, water) or stripes.",
        animated=True,
        parameters=[
            Param("pattern", "enum", "flowing noise", "Pattern", "What moves over the surface.", choices=("flowing noise", "stripes")),
            Param("color_a", "color", (0.95, 0.35, 0.05, 1.0), "Colour A", "First colour of the pattern."),
            Param("color_b", "color", (1.0, 0.9, 0.3, 1.0), "Colour B", "Second colour of the pattern."),
            Param("scale", "float", 20.0, "Scale", "Size of the pattern's features in model units.", 0.1, 1000.0, 0.5),
            Param("speed", "float", 0.5, "Speed", "Pattern widths per second.", 0.0, 10.0, 0.05),
            Param("angle", "float", 30.0, "Direction", "Direction of motion, degrees.", -180.0, 180.0, 1.0),
            Param("shading", "float", 0.7, "Shading", "How much the lights shade the pattern (0: flat).", 0.0, 1.0, 0.01),
        ],
        sphere_glsl=read_package_text(PACKAGE, "animated.glsl"),
        surface_glsl=read_package_text(PACKAGE, "animated_surface.glsl"),
        albedo=read_package_text(PACKAGE, "animated_albedo.glsl"),
        alpha="1",
        glsl_labels={"sphere": "animated.glsl", "surface": "animated_surface.glsl", "albedo": "animated_albedo.glsl"},
        presets=[
            Preset("s25d.animated.lava", "Lava", {}),
            Preset("s25d.animated.candy", "Candy stripes", {
                "pattern": "stripes", "color_a": (0.95, 0.2, 0.3, 1.0), "color_b": (1.0, 1.0, 1.0, 1.0), "angle": 45.0}),
            Preset("s25d.animated.water", "Water", {
                "color_a": (0.05, 0.25, 0.6, 1.0), "color_b": (0.5, 0.85, 1.0, 1.0), "speed": 0.3, "angle": 90.0}),
        ],
    )
