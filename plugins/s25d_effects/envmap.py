"""Environment mapping: reflections of an image (equirectangular or sphere map)."""
from __future__ import annotations

from s25d.effects import EffectSpec, Param, Preset, read_package_file, read_package_text
from s25d_effects._common import PACKAGE


def effect() -> EffectSpec:
    return EffectSpec(
        id="s25d.envmap",
        name="Environment map",
        version="1.1.0",
        description="Chrome-like reflections of an environment image; the reflection slides as the model turns.",
        parameters=[
            Param("image", "texture", "", "Environment", "The environment image (an asset of the document); empty for the built-in sky."),
            Param("mapping", "enum", "equirectangular", "Mapping",
                  "How the image wraps around: a 2:1 longitude/latitude panorama, or a sphere map (a photo of a mirror ball).",
                  choices=("equirectangular", "sphere map")),
            Param("color", "color", (0.5, 0.5, 0.55, 1.0), "Base colour", "Diffuse colour under the reflection."),
            Param("tint", "color", (1.0, 1.0, 1.0, 1.0), "Tint", "Colour the reflection is multiplied by (gold, copper...)."),
            Param("reflectivity", "float", 0.85, "Reflectivity", "0: only the base colour, 1: a perfect mirror.", 0.0, 1.0, 0.01),
            Param("fresnel", "bool", True, "Fresnel", "Stronger reflections at grazing angles, as real surfaces have."),
            Param("highlight", "float", 0.0, "Highlights", "Sharp highlights of the scene's lights on top (wet or glossy skins); 0: none.", 0.0, 1.0, 0.01),
        ],
        albedo="color",
        alpha="color",
        sphere_glsl=read_package_text(PACKAGE, "envmap.glsl"),
        glsl_labels={"sphere": "envmap.glsl"},
        textures={"image": read_package_file(PACKAGE, "textures/environment.png")},
        presets=[
            Preset("s25d.envmap.chrome", "Chrome", {}),
            Preset("s25d.envmap.gold", "Gold", {"tint": (1.0, 0.78, 0.34, 1.0), "color": (0.5, 0.35, 0.1, 1.0), "reflectivity": 0.8}),
            Preset("s25d.envmap.glazed", "Glazed ceramic", {"color": (0.15, 0.4, 0.6, 1.0), "reflectivity": 0.25}),
        ],
    )
