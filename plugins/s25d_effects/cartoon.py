"""Cartoon (cel) shading: flat bands of light and shadow, optional outline and rim."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d_effects._common import PACKAGE, rim_params


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.cartoon",
        name="Cartoon",
        version="1.1.0",
        description="Cel shading: the light in a few flat bands, as a cartoon colourist paints it.",
        parameters=[
            Param("color", "color", (0.98, 0.75, 0.35, 1.0), "Lit colour", "Colour of the fully lit band."),
            Param("shadow_color", "color", (0.55, 0.3, 0.35, 1.0), "Shadow colour", "Colour of the darkest band."),
            Param("bands", "int", 3, "Bands", "Number of flat tones from shadow to light.", 2, 8, 1),
            Param("softness", "float", 0.1, "Band softness", "0 gives hard steps between bands, 1 a smooth ramp.", 0.0, 1.0, 0.01),
            Param("highlight", "bool", True, "Highlight", "A hard-edged white highlight."),
            Param("outline", "bool", False, "Outline", "An ink line along the silhouette of each shape."),
            Param("outline_color", "color", (0.1, 0.07, 0.07, 1.0), "Outline colour", "Colour of the outline."),
            Param("outline_width", "float", 2.5, "Outline width", "Width of the outline, pixels.", 0.0, 16.0, 0.1),
            *rim_params((1.0, 0.95, 0.8, 1.0)),
        ],
        sphere_glsl=read_package_text(PACKAGE, "cartoon.glsl"),
        surface_glsl=read_package_text(PACKAGE, "cartoon_surface.glsl"),
        albedo=read_package_text(PACKAGE, "cartoon_albedo.glsl"),
        alpha="color",
        glsl_labels={"sphere": "cartoon.glsl", "surface": "cartoon_surface.glsl", "albedo": "cartoon_albedo.glsl"},
        presets=[
            Preset("s25d.cartoon.orange", "Orange cel", {}),
            Preset("s25d.cartoon.inked", "Inked two-tone", {
                "color": (0.95, 0.95, 0.95, 1.0), "shadow_color": (0.6, 0.62, 0.75, 1.0), "bands": 2,
                "softness": 0.0, "outline": True}),
            Preset("s25d.cartoon.anime", "Anime skin with rim", {
                "color": (1.0, 0.86, 0.78, 1.0), "shadow_color": (0.86, 0.6, 0.6, 1.0), "bands": 2,
                "softness": 0.05, "highlight": False, "rim": True, "rim_width": 0.2}),
        ],
    )
