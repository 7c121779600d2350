"""Fur: strands grown in the geometry stage along the normal field."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_text
from s25d_effects._common import PACKAGE


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.fur",
        name="Fur",
        version="1.0.0",
        description="Hair strands along the normal field, standing out past the silhouette, over a fibrous skin.",
        parameters=[
            Param("color", "color", (0.55, 0.4, 0.3, 1.0), "Root colour", "Colour of the strands near the skin."),
            Param("tip_color", "color", (0.92, 0.85, 0.75, 1.0), "Tip colour", "Colour of the strands at their tips."),
            Param("skin_color", "color", (0.45, 0.32, 0.25, 1.0), "Skin colour", "Colour under the fur."),
            Param("length", "float", 6.0, "Length", "Strand length in model units.", 0.0, 100.0, 0.5),
            Param("density", "int", 8, "Density",
                  "Strands per 32 square pixels of the shape on screen (a grid triangle of the default 8 px cell), at most 16 per triangle.", 1, 16, 1),
            Param("stiffness", "float", 0.7, "Stiffness", "1: strands stand along the normal; 0: they droop under gravity.", 0.0, 1.0, 0.01),
        ],
        sphere_glsl=read_package_text(PACKAGE, "fur.glsl"),
        surface_glsl=read_package_text(PACKAGE, "fur_surface.glsl"),
        geometry_glsl=read_package_text(PACKAGE, "fur_geometry.glsl"),
        albedo=read_package_text(PACKAGE, "fur_albedo.glsl"),
        alpha="1",
        glsl_labels={"sphere": "fur.glsl", "surface": "fur_surface.glsl", "geometry": "fur_geometry.glsl", "albedo": "fur_albedo.glsl"},
        geometry_reach="length",  # a strand ends at most its length from its root, inside the part
        presets=[
            Preset("s25d.fur.teddy", "Teddy bear", {}),
            Preset("s25d.fur.white_rabbit", "White rabbit", {
                "color": (0.8, 0.78, 0.76, 1.0), "tip_color": (1.0, 1.0, 1.0, 1.0), "skin_color": (0.85, 0.8, 0.8, 1.0),
                "length": 4.0, "density": 12}),
            Preset("s25d.fur.shaggy", "Shaggy", {"length": 12.0, "stiffness": 0.3, "density": 10}),
        ],
    )
